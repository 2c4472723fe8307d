#pragma once
// Text forms of scenario values shared by the YAML writer, the reference generator and the
// validation messages.

#include <array>
#include <optional>
#include <string>

#include "core/number_text.h"  // FormatNumber: "0.1", "1e-06", "120", ".inf"

namespace tacsim {

/// FormatNumber, with ".0" added to integral values so the YAML reads as a float ("120.0").
std::string FormatDouble(double value);

/// A YAML scalar for `text`: plain when that reads back as the same string, else double-quoted.
std::string FormatString(const std::string& text);

/// "[a, b, c]" with FormatDouble elements.
template <size_t N>
std::string FormatArray(const std::array<double, N>& values) {
  std::string text = "[";
  for (size_t i = 0; i < N; ++i) {
    if (i > 0) text += ", ";
    text += FormatDouble(values[i]);
  }
  return text + "]";
}

/// FormatDouble of the value, or "null".
inline std::string FormatOptional(const std::optional<double>& value) {
  return value ? FormatDouble(*value) : std::string("null");
}

}  // namespace tacsim
