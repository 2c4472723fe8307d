#pragma once
// Tactile-inertial state estimator (the paper's future work "contact-based flight
// control"): the body position and velocity the flight controller needs, from the first stable
// contact on, without motion capture.
//
// Frame: the wall frame S latched at t_c (origin = TCP at t_c, R_WS = Rz(yaw_WS), eqs 8-10).
// Per axis of S an independent Kalman filter with the state [p_SB, v_SB, b] (position, velocity,
// acceleration bias):
//   predict (body IMU, ~500 Hz): a_S = R_SW (R_WB f_B) + g, p += v dt + (a - b) dt^2 / 2,
//     v += (a - b) dt; white acceleration noise and a bias random walk (TactileInertialParams).
//     R_WB = Rz(psi_offset) R_WI: roll and pitch from the body IMU's attitude filter, its
//     arbitrary heading shifted by psi_offset (latched from mocap at t_c, then corrected).
//   correct:
//     - along the wall (x_S, z_S): the tactile odometry's p_SB (eq 5) per trackball sample;
//     - along the normal (y_S): the TCP lies on the wall, y_SO = 0, so
//       y_SB = -(R_SB TcpInBody(d, theta)).y per joint sample (d, theta at the encoder rate);
//     - heading: the plate is aligned with the wall, so yaw_WB = yaw_WS - theta per joint sample
//       (a first-order correction of psi_offset with yaw_time_constant_s). A joint sample whose
//       heading is off by more than joint_gate_deg (a failed servo read) is not used at all.
// After a contact loss the filter runs on the IMU alone (TactileFresh bounds it by hold_s); the
// odometry kept its estimate while the body moved unseen, so the wall fixes are re-anchored to
// the IMU's prediction at the re-contact (RebaseWallFixes).
// A fix carries its own measurement time: its innovation is taken against the state predicted
// for that time (a ring buffer of past predictions), and the correction of the position is
// carried into the buffer, so a delayed or irregular fix biases nothing. The bias is estimated in
// S rather than in the IMU's axes: in contact the yaw changes by a few degrees only, and a tilt
// error of the attitude filter (g times the error, the largest "bias") is a wall-frame bias.
//
// MuJoCo-free, allocation-free (fixed-size state and buffer).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "core/kinematics.h"
#include "core/samples.h"
#include "core/vehicle_state.h"
#include "estimator/tactile_inertial_params.h"

namespace tacsim::estimator {

/// The latched wall frame S in W (the mission's estimate at t_c).
struct WallFrameInW {
  double yaw_WS_rad = 0.0;                           ///< R_WS = Rz(yaw_WS_rad)
  Eigen::Vector3d p_WO_c = Eigen::Vector3d::Zero();  ///< origin of S in W [m]
};

/// The body state at t_c the filter starts from (motion capture and its velocity filter).
struct InitialBodyState {
  int64_t t_us = 0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
};

/// What the filter publishes: the flight controller's feedback in W (the VehicleState; t_us is
/// the time of the last prediction or fix), and the state in S.
struct InertialEstimate : VehicleState {
  Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_SB_S = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_S = Eigen::Vector3d::Zero();  ///< estimated bias [m/s^2]
  double psi_offset_rad = 0.0;  ///< heading of W minus the attitude filter's heading
  int64_t t_last_fix_us = -1;   ///< last position fix (wall or normal) [us]
  int64_t wall_fixes = 0;
  int64_t normal_fixes = 0;
  int64_t yaw_fixes = 0;
  int64_t fixes_too_old = 0;      ///< fixes older than the prediction buffer: not used
  int64_t joint_fixes_gated = 0;  ///< joint samples beyond joint_gate_deg: not used
  int wall_rebases = 0;           ///< re-anchorings of the wall fixes after contact losses
  /// added to the odometry's x_S, z_S since the last rebase (0 before any) [m]
  Eigen::Vector2d wall_fix_offset_xz = Eigen::Vector2d::Zero();
};

class TactileInertialFilter {
 public:
  /// Samples kept for delayed fixes: 1 s at 512 Hz.
  static constexpr int kHistoryCapacity = 512;

  TactileInertialFilter(const TactileInertialParams& params, const EeGeometry& geometry);

  /// Clears everything (not started).
  void Reset();
  /// Starts at t_c from the body state and the attitude filter's sample of that time.
  void Start(const WallFrameInW& wall, const InitialBodyState& body,
             const AttitudeSample& body_attitude);
  bool started() const { return s_.started; }

  /// Prediction to imu.t_us with the body IMU's specific force and the attitude filter's
  /// orientation of the same sample. Ignored before Start and for a time that does not advance.
  void OnImu(const ImuSample& imu, const AttitudeSample& body_attitude);
  /// The odometry's body position in S (eq 5) measured at t_us: corrects x_S and z_S.
  void OnWallFix(int64_t t_us, const Eigen::Vector3d& p_SB);
  /// After a contact loss: the odometry kept its estimate while the body moved unseen, so the
  /// next wall fix is re-anchored to the state predicted (on the IMU) for its time, and the
  /// later ones carry the same offset: the odometry counts as a relative sensor from there on.
  void RebaseWallFixes() { s_.rebase_wall_fixes = true; }
  /// A joint sample in contact (TCP on the wall): corrects y_S and the heading.
  void OnJointsInContact(const JointSample& joints);

  const InertialEstimate& estimate() const { return s_.estimate; }
  /// Microseconds since the last position fix at t_us (-1 before the first one).
  int64_t FixAgeMicros(int64_t t_us) const;

 private:
  struct HistoryEntry {
    int64_t t_us = 0;
    Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();
    double yaw_WI_rad = 0.0;  ///< the attitude filter's heading at t_us
  };

  void Predict(double dt_s, const Eigen::Vector3d& a_S);
  /// Kalman update of one axis with a position measured at t_us; false when too old.
  bool CorrectPosition(int axis, int64_t t_us, double measured_m, double sigma_m);
  void Push(int64_t t_us, double yaw_WI_rad);
  /// Predicted position (axis) and attitude-filter heading at t_us from the buffer; false when
  /// t_us is older than the oldest entry.
  bool Lookup(int64_t t_us, int axis, double* position_m, double* yaw_WI_rad) const;
  void Publish();

  TactileInertialParams params_;
  EeGeometry geometry_;
  /// Everything Reset clears; Reset assigns State{} (Start then sets the initial state).
  struct State {
    bool started = false;
    WallFrameInW wall;
    Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
    Eigen::Vector3d x[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                            Eigen::Vector3d::Zero()};  ///< per axis of S: position, velocity, bias
    Eigen::Matrix3d P[3] = {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(),
                            Eigen::Matrix3d::Zero()};
    Eigen::Quaterniond q_WI = Eigen::Quaterniond::Identity();
    double psi_offset_rad = 0.0;
    int64_t t_us = 0;
    int64_t t_last_yaw_fix_us = -1;
    bool rebase_wall_fixes = false;
    Eigen::Vector2d wall_fix_offset_xz = Eigen::Vector2d::Zero();
    Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
    std::array<HistoryEntry, kHistoryCapacity> history;
    int history_size = 0;
    int history_head = 0;  ///< index of the newest entry
    InertialEstimate estimate;
  };
  State s_;
};

}  // namespace tacsim::estimator
