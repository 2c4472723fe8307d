#pragma once
// Helpers shared by the figure data tables (report_figures.cc, run_figures.cc): the number format
// of their CSVs and a continuous (unwrapped) angle sequence.

#include <cstdio>
#include <string>

#include "core/rotation.h"

namespace tacsim::metrics {

/// Shortest round-trip-safe text of a double for the figure CSVs (%.9g).
inline std::string FigureNum(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

/// Continuous angle sequence in degrees from wrapped angles in radians.
class Unwrapper {
 public:
  double Next(double angle_rad) {
    if (!started_) {
      value_ = angle_rad;
      started_ = true;
    } else {
      value_ += WrapAngle(angle_rad - last_);
    }
    last_ = angle_rad;
    return value_ * kRadToDeg;
  }

 private:
  bool started_ = false;
  double last_ = 0.0, value_ = 0.0;
};

}  // namespace tacsim::metrics
