#include "core/number_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tacsim {

std::string FormatNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  // the fewest significant digits that read back exactly; no exponent for ordinary magnitudes
  const double magnitude = std::abs(value);
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
  char buffer[40];
  std::string shortest;
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) != value) continue;
    if (shortest.empty()) shortest = buffer;
    if (!plain || std::strchr(buffer, 'e') == nullptr) return buffer;
  }
  return shortest;
}

}  // namespace tacsim
