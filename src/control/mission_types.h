#pragma once
// Inputs, outputs, states and events of the wall-following mission (control/mission.h). Plain
// fixed-size data: a Step copies them without allocating.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

#include "control/mission_names.h"
#include "core/samples.h"

namespace tacsim::control {

// MissionState, MissionEventType, MissionOutcome and their name tables: control/mission_names.yaml
const char* ToString(MissionState state);
const char* ToString(MissionEventType type);
/// snake_case name as metrics.json writes it: "in_progress", "completed", "approach_timeout", ...
const char* ToString(MissionOutcome outcome);

struct MissionEvent {
  int64_t t_us = 0;
  MissionEventType type = MissionEventType::kStateChanged;
  MissionState from = MissionState::kIdle;  ///< state before the event
  MissionState to = MissionState::kIdle;    ///< state after the event (== from unless a change)
};

/// The events of one tick, in order; fixed capacity, no allocation.
class MissionEventList {
 public:
  static constexpr int kCapacity = 8;

  void Clear() {
    size_ = 0;
    dropped_ = 0;
  }
  void Push(const MissionEvent& event) {
    if (size_ < kCapacity) {
      events_[size_++] = event;
    } else {
      ++dropped_;
    }
  }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// Events that did not fit (never expected: a tick produces at most 5).
  int dropped() const { return dropped_; }
  const MissionEvent& operator[](int i) const { return events_[i]; }
  const MissionEvent* begin() const { return events_.data(); }
  const MissionEvent* end() const { return events_.data() + size_; }
  /// True when an event of `type` happened this tick.
  bool Contains(MissionEventType type) const {
    for (const MissionEvent& e : *this) {
      if (e.type == type) return true;
    }
    return false;
  }

 private:
  std::array<MissionEvent, kCapacity> events_{};
  int size_ = 0;
  int dropped_ = 0;
};

/// What the caller knows before take-off (the planner does not know the wall pose).
struct MissionSetup {
  /// Where the approach drives the TCP (O), in W [m]: a point "behind" the expected wall surface
  /// (see MakeApproachSetup). The body target follows by IK at d = 0, theta = 0.
  Eigen::Vector3d p_WO_approach_target = Eigen::Vector3d::Zero();
  /// Body yaw during take-off and approach [rad] (180 deg faces a wall at world +y); empty =
  /// keep the mocap yaw at Reset (so a randomised take-off heading persists to the wall).
  std::optional<double> approach_yaw_rad;
};

/// The latest samples at a planner tick (the planner runs at planner_rate_hz).
struct MissionInputs {
  int64_t t_us = 0;           ///< time of this tick [us], strictly increasing
  MocapSample body;           ///< latest motion-capture pose of body B in W
  JointSample joint;          ///< latest joint sample (paper sign)
  TrackballSample trackball;  ///< latest cumulative trackball counts
};

/// Everything a tick decides. Frames as named; positions in m, angles in rad.
struct MissionOutput {
  int64_t t_us = 0;
  MissionState state = MissionState::kIdle;

  // setpoint for the flight controller
  Eigen::Vector3d p_WB_des = Eigen::Vector3d::Zero();     ///< body position setpoint in W [m]
  double yaw_des_rad = 0.0;                               ///< body yaw setpoint, wrapped [-pi, pi)
  Eigen::Vector3d v_WB_ff_mps = Eigen::Vector3d::Zero();  ///< velocity feed-forward in W [m/s]
  double yaw_rate_ff_radps = 0.0;                         ///< yaw-rate feed-forward [rad/s]

  // flags
  bool in_contact = false;         ///< contact established and not lost (kContact..kFollow)
  bool aligned = false;            ///< alignment gate passed (latched from t_aligned)
  bool trajectory_active = false;  ///< kFollow
  bool odometry_valid = false;     ///< the estimator's output is meaningful (== in_contact)
  bool wall_frame_valid = false;   ///< R_WS, p_WO_c hold the estimate (from t_c on)

  int64_t t_contact_us = -1;  ///< t_c, -1 before the first stable contact
  int64_t t_aligned_us = -1;  ///< first time the gate passed, -1 before

  // wall frame estimate (eqs 8-10) and the path
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_WO_c = Eigen::Vector3d::Zero();    ///< origin of S in W [m]
  double yaw_WS_rad = 0.0;                             ///< R_WS = Rz(yaw_WS_rad)
  double trajectory_time_s = 0.0;                      ///< time along the path (paused on loss)
  Eigen::Vector3d p_SO_des = Eigen::Vector3d::Zero();  ///< path point in S [m] (eq 14)
  Eigen::Vector3d p_WO_des = Eigen::Vector3d::Zero();  ///< desired TCP in W [m], incl. offsets
  double pid_offset_m = 0.0;                           ///< distance-PID offset along +y_S [m]
  double normal_offset_m = 0.0;  ///< total offset along +y_S [m]: PID + re-approach bias

  MissionEventList events;  ///< what happened at this tick
};

}  // namespace tacsim::control
