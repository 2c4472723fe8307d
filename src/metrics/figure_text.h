#pragma once
// Helpers shared by the figure data tables (report_figures.cc, run_figures.cc): the number format
// of their CSVs, a continuous (unwrapped) angle sequence and the yaws of Fig. 9.

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "core/rotation.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// Shortest round-trip-safe text of a double for the figure CSVs (%.9g).
inline std::string FigureNum(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

namespace internal {
inline void CsvField(std::ostream& o, double value) { o << FigureNum(value); }
inline void CsvField(std::ostream& o, bool value) { o << (value ? 1 : 0); }
template <typename T>
void CsvField(std::ostream& o, const T& value) {
  o << value;
}
}  // namespace internal

/// One line of a figure CSV: the fields separated by commas, doubles as FigureNum writes them,
/// bools as 1 or 0, anything else as it streams.
template <typename First, typename... Rest>
void CsvLine(std::ostream& o, const First& first, const Rest&... rest) {
  internal::CsvField(o, first);
  ((o << ',', internal::CsvField(o, rest)), ...);
  o << '\n';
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

/// The UAV's and the wall's yaw from motion capture [deg], row after row, each unwrapped; the
/// wall's is shifted by the whole turns that put it next to the UAV's at the first row, so the
/// two are drawn side by side (Fig. 9).
class MocapYaws {
 public:
  struct Yaws {
    double body_deg;
    double wall_deg;
  };
  Yaws Next(const LogRow& row) {
    const double yaw_WB = body_.Next(YawOf(row.mocap_q_WB.toRotationMatrix()));
    const double yaw_WS = wall_.Next(YawOf(row.mocap_q_W_wall.toRotationMatrix()));
    if (first_) {
      wall_shift_deg_ = 360.0 * std::round((yaw_WB - yaw_WS) / 360.0);
      first_ = false;
    }
    return {yaw_WB, yaw_WS + wall_shift_deg_};
  }

 private:
  Unwrapper body_, wall_;
  bool first_ = true;
  double wall_shift_deg_ = 0.0;
};

}  // namespace tacsim::metrics
