#include "scenario/yaml_format.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tacsim {
namespace {

// scalars that a YAML reader would take for something other than a string
bool LooksLikeNonString(const std::string& text) {
  const YAML::Node node(text);
  double as_double = 0.0;
  bool as_bool = false;
  return YAML::convert<double>::decode(node, as_double) ||
         YAML::convert<bool>::decode(node, as_bool) || text == "~" || text == "null" ||
         text == "Null" || text == "NULL";
}

}  // namespace

std::string FormatDouble(double value) {
  std::string text = FormatNumber(value);
  if (text.find_first_not_of("-0123456789") == std::string::npos) return text + ".0";
  // "1e-06" -> "1.0e-06": YAML 1.1 readers need the dot to see a float
  const size_t exponent = text.find('e');
  if (exponent != std::string::npos && text.find('.') == std::string::npos) {
    text.insert(exponent, ".0");
  }
  return text;
}

std::string FormatString(const std::string& text) {
  YAML::Emitter emitter;
  if (text.empty() || LooksLikeNonString(text)) emitter << YAML::DoubleQuoted;
  emitter << text;
  return emitter.c_str();
}

}  // namespace tacsim
