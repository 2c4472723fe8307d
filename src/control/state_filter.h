#pragma once
// Vehicle state for the flight controller from motion capture (position, attitude at ~120 Hz) and
// the body gyro (angular rate), as PX4's EKF2 uses external vision: velocity by differencing
// consecutive mocap positions with a first-order low-pass.

#include "control/vehicle_state.h"
#include "core/samples.h"

namespace tacsim::control {

class MocapStateFilter {
 public:
  explicit MocapStateFilter(double velocity_filter_hz) : velocity_filter_hz_(velocity_filter_hz) {}

  void Reset() { *this = MocapStateFilter(velocity_filter_hz_); }
  void OnMocap(const MocapSample& body);
  void OnGyro(int64_t t_us, const Eigen::Vector3d& w_WB_B);
  const VehicleState& state() const { return state_; }
  /// Microseconds since the last motion-capture sample at `t_us` (-1 before the first one).
  int64_t MocapAgeMicros(int64_t t_us) const { return has_previous_ ? t_us - previous_.t_us : -1; }

 private:
  double velocity_filter_hz_;
  VehicleState state_;
  MocapSample previous_;
  bool has_previous_ = false;
};

}  // namespace tacsim::control
