#include "app/band_line.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tacsim::app {
namespace {

std::string Value(double value) {
  if (std::isnan(value)) return "n/a";
  std::ostringstream s;
  s << std::setprecision(6) << value;
  return s.str();
}

}  // namespace

std::string BandLine(const metrics::BandCheck& check) {
  // the outcome band shows the outcome's name where the others show a number
  const bool outcome = check.metric == metrics::kMissionOutcomeMetric;
  std::string line = std::string(check.pass ? "  ok   " : "  FAIL ") + check.metric + " = " +
                     (outcome && !check.note.empty() ? check.note : Value(check.value));
  if (!check.bound.empty()) line += ", want " + check.bound;
  if (!outcome && !check.note.empty()) line += " (" + check.note + ")";
  return line;
}

}  // namespace tacsim::app
