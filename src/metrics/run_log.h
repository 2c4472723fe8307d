#pragma once
// The run log: one row per estimator tick (each trackball sample, 20 Hz by default) holding
// ground truth in W, the sensor samples the onboard software received, its estimate and the
// controller's state. Rows are preallocated for the whole run and written out after it (or when
// it fails), so the hot loop never allocates or touches the disk.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace tacsim::metrics {

struct LogRow {
  int64_t t_us = 0;
  int mission_state = 0;
  // truth in W
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();
  double d_m = 0.0, theta_rad = 0.0;
  Eigen::Vector3d p_W_wall = Eigen::Vector3d::Zero();
  double yaw_W_wall_rad = 0.0;
  double normal_force_n[2] = {0, 0};
  double slip_speed_mps = 0.0;  ///< sensing ball, material at contact rel. wall
  bool ball_contact[2] = {false, false};
  // samples received onboard
  int64_t tb_counts_x = 0, tb_counts_z = 0;    ///< X19 cumulative
  int64_t tb2_counts_x = 0, tb2_counts_z = 0;  ///< X13 cumulative
  int64_t tb_t_us = 0;
  double joint_d_m = 0.0, joint_d_vel_mps = 0.0, joint_theta_rad = 0.0, joint_theta_vel_radps = 0.0;
  int64_t joint_t_us = 0;
  double phi_imu_rad = 0.0, theta_imu_rad = 0.0;
  int64_t imu_t_us = 0;
  Eigen::Vector3d mocap_p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond mocap_q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d mocap_p_W_wall = Eigen::Vector3d::Zero();
  Eigen::Quaterniond mocap_q_W_wall = Eigen::Quaterniond::Identity();
  // estimate (wall frame S)
  bool est_valid = false;
  Eigen::Vector3d p_SO_est = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_SB_est = Eigen::Vector3d::Zero();
  double gamma_SB_est_rad = 0.0;
  // controller
  Eigen::Vector3d p_WB_des = Eigen::Vector3d::Zero();
  double yaw_des_rad = 0.0;
  double pid_offset_m = 0.0;
  bool in_contact = false, aligned = false, trajectory_active = false;
  uint32_t fault_flags = 0;  ///< bit i: fault i of the scenario active
  // dual-ball slip: appended columns, so older logs (without them) still read
  /// truth: contact-point slip distance of each ball ([0] X19, [1] X13) summed over the physics
  /// ticks since the previous row [m]
  double true_slip_m[2] = {0, 0};
  int est_slip = 0;  ///< estimator's slip flag: 0 none, 1 X19 suspected, 2 X13 suspected
  // contact-based flight control: appended columns
  /// body position the flight controller was fed (mocap filter or tactile-inertial estimate),
  /// in the wall frame S the mission latched at t_c (zero before t_c) [m]
  Eigen::Vector3d p_SB_feedback = Eigen::Vector3d::Zero();
  bool feedback_tactile = false;  ///< the feedback was the tactile-inertial estimate
  Eigen::Vector3d p_SO_des = Eigen::Vector3d::Zero();  ///< commanded path point in S (y = 0)
};

/// Columns appended after the first published layout, in the order they were appended; a
/// log.csv without the newest groups (whole groups, newest first) reads with zeros there.
constexpr size_t kLogColumnsAddedForSlip = 3;
constexpr size_t kLogColumnsAddedForFeedback = 6;

/// Largest magnitude of an integer column (times in microseconds, counts) the log readers accept:
/// 2^53, the last integer a parsed double holds exactly; the difference of two such values
/// cannot overflow the int64 arithmetic of the estimator and the metrics.
constexpr double kMaxLogInteger = 9007199254740992.0;

/// Names of the log.csv columns, in order.
const std::vector<std::string>& LogColumns();
/// True for the header of a log.csv this version writes, or of one written before the feedback
/// columns, or before the slip and the feedback columns were appended.
bool IsLogHeader(const std::vector<std::string>& header);

class RunLog {
 public:
  void Reserve(size_t rows) { rows_.reserve(rows); }
  /// Appends a row; false (and nothing stored) if the preallocated capacity is exhausted.
  bool Append(const LogRow& row) {
    if (rows_.size() == rows_.capacity()) return false;
    rows_.push_back(row);
    return true;
  }
  const std::vector<LogRow>& rows() const { return rows_; }
  std::vector<LogRow>& mutable_rows() { return rows_; }

 private:
  std::vector<LogRow> rows_;
};

/// Writes the rows as CSV (full precision, so a replay reproduces the estimate exactly).
void WriteLogCsv(const std::vector<LogRow>& rows, const std::string& path);
/// Reads a log.csv written by WriteLogCsv; throws std::runtime_error with file:line on malformed
/// input (and nothing else, whatever the bytes: fuzz/fuzz_log_csv.cc).
std::vector<LogRow> ReadLogCsv(const std::string& path);
/// ReadLogCsv on an open stream; `name` is the file name used in the messages.
std::vector<LogRow> ParseLogCsv(std::istream& in, const std::string& name);

}  // namespace tacsim::metrics
