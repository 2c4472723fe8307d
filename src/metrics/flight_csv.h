#pragma once
// The real-flight CSV layout (docs/metrics.md "Real-flight CSV"): one row per trackball message
// with the latest value of every other topic, in the authors' units and sign conventions. The
// reader converts it into log rows in the paper convention (the adapter from the authors'
// conventions lives here and nowhere else), so `tacsim replay` scores a real flight with the same
// estimator and metrics as a simulated one.

#include <iosfwd>
#include <string>
#include <vector>

#include "core/kinematics.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// Where a mouse axis of the trackball driver goes in the odometry frame O.
struct TrackballAxisMap {
  int x_source = 1;  ///< mouse axis feeding x_O: 0 = X, 1 = Y
  int x_sign = 1;
  int z_source = 0;  ///< mouse axis feeding z_O
  int z_sign = 1;
};

/// Parses "x=+Y,z=+X" (each side: x or z = optional sign and X or Y); throws
/// std::invalid_argument with what is wrong.
TrackballAxisMap ParseTrackballAxisMap(const std::string& text);

struct FlightCsvOptions {
  /// metres per count of the driver's cumulative position (pi * D / N, the driver's own scale)
  double trackball_m_per_count = 3.14159265358979323846 * 0.019 / 425.0;
  /// the same of the second (X13) trackball's driver
  double trackball_x13_m_per_count = 3.14159265358979323846 * 0.013 / 300.0;
  TrackballAxisMap axis_map;
  /// contact window when the file has no in_contact column [s]; -1 = none
  double t_contact_s = -1.0;
  double t_end_s = -1.0;
  /// rotation about z applied to the wall pose so that its axes are S's [deg]
  double wall_yaw_offset_deg = 0.0;
  /// end-effector geometry for the true TCP columns (forward kinematics of the mocap pose)
  EeGeometry geometry;
};

/// True when the header (first line of the file) is the real-flight layout (has t_s and
/// joint_theta_code_rad).
bool IsFlightCsvHeader(const std::vector<std::string>& header);

/// The first line of `path` split at commas; throws naming the file when unreadable or empty.
std::vector<std::string> ReadCsvHeader(const std::string& path);

/// Reads the real-flight CSV; throws std::runtime_error naming file:line (and the column) on
/// missing columns, non-numbers, times that go backwards, or no contact information.
std::vector<LogRow> ReadFlightCsv(const std::string& path, const FlightCsvOptions& options);
/// ReadFlightCsv on an open stream; `name` is the file name used in the messages.
std::vector<LogRow> ParseFlightCsv(std::istream& in, const std::string& name,
                                   const FlightCsvOptions& options);

}  // namespace tacsim::metrics
