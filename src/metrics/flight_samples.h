#pragma once
// One trackball message of a real flight with the latest sample of every other stream, in the
// authors' units and sign conventions, and its conversion into a log row in the paper convention.
// The real-flight CSV reader (flight_csv.h) and the rosbag2 reader (flight_bag.h) both fill
// these samples, so the adapter from the authors' conventions exists once.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "metrics/flight_csv.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

struct FlightSample {
  std::int64_t t_us = 0;  ///< stamp of the trackball message
  /// the driver's cumulative mouse axes X and Y in counts (since its reset)
  std::int64_t mouse_counts[2] = {0, 0};
  /// the same of the second (X13) trackball, paired with this sample (0 when not recorded)
  std::int64_t mouse2_counts[2] = {0, 0};
  std::int64_t joint_t_us = 0;
  double joint_d_m = 0.0;             ///< linear joint, <= 0 in compression
  double joint_theta_code_rad = 0.0;  ///< revolute joint in the authors' sign (-theta_paper)
  std::int64_t imu_t_us = 0;
  Eigen::Quaterniond imu_q_WI = Eigen::Quaterniond::Identity();  ///< EE IMU, normalised
  Eigen::Vector3d body_p = Eigen::Vector3d::Zero();              ///< /mocap_pose
  Eigen::Quaterniond body_q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d wall_p = Eigen::Vector3d::Zero();  ///< /wall_pose, before the yaw offset
  Eigen::Quaterniond wall_q = Eigen::Quaterniond::Identity();
  /// stable contact when the flight recorded it; else the options' contact window decides
  std::optional<bool> in_contact;
};

/// The log row of one sample: mouse axes to O by options.axis_map, theta_paper = -theta_code,
/// the EE attitude from the IMU's gravity direction, the wall pose turned by
/// options.wall_yaw_offset_deg, the motion-capture poses also as the truth columns.
LogRow FlightSampleToLogRow(const FlightSample& sample, const FlightCsvOptions& options);

/// FlightSampleToLogRow of every sample.
std::vector<LogRow> FlightSamplesToLogRows(const std::vector<FlightSample>& samples,
                                           const FlightCsvOptions& options);

}  // namespace tacsim::metrics
