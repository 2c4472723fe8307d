#pragma once
// Numbers as people read and write them in scenario files and messages.

#include <string>

namespace tacsim {

/// The fewest significant digits that read back to exactly `value`, without an exponent for
/// ordinary magnitudes; YAML's .nan, .inf and -.inf for the others.
std::string FormatNumber(double value);

}  // namespace tacsim
