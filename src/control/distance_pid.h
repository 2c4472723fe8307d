#pragma once
// Distance control on the linear compliance (paper section IV-B).
//
// e = d - d_des (d <= 0 in compression, d_des = -3 mm), v = mean of the last two joint-velocity
// samples, I = integral of e dt (T_s per Update), and the offset u along +y_S (out of the wall):
//   physical (default):  u = -(Kp e + Ki I) - Kd v
//   authors' code:       u = +(Kp e + Ki I) - Kd v      (pid_reference_compat_sign)
// Too little compression (d > d_des, e > 0) thus moves the body setpoint toward the wall (u < 0).
// The D term has the stabilising sign in both: d rising (pulling away) also pushes in.
// Anti-windup: |Ki I| <= integral_limit_m (the integral state is clamped). Output: |u| <=
// output_limit_m.

#include <cstdint>

#include "control/mission_params.h"
#include "core/samples.h"

namespace tacsim::control {

// DistancePidParams: a view of MissionParams (control/mission_params.yaml)

class DistancePid {
 public:
  explicit DistancePid(const DistancePidParams& params) : params_(params) {}

  /// Integral, output and velocity history to zero (contact loss, new mission).
  void Reset();

  /// Records the latest joint sample; a sample with a new t_us enters the velocity history.
  /// Call every planner tick, also while the controller is held.
  void ObserveJoint(const JointSample& joint);

  /// One controller period with the last observed sample; returns the new offset u [m] along
  /// +y_S. Not calling Update holds u.
  double Update();

  /// Offset along +y_S from the last Update [m] (held between updates).
  double offset_m() const { return s_.offset_m; }
  double error_m() const { return s_.error_m; }
  /// Ki * I [m] (within +-integral_limit_m).
  double integral_term_m() const { return params_.ki * s_.integral_ms; }
  /// Mean of the last two joint-velocity samples [m/s].
  double mean_velocity_mps() const;

 private:
  /// Everything Reset clears; Reset assigns State{}.
  struct State {
    double d_m = 0.0;
    bool have_sample = false;
    int64_t last_t_us = 0;
    double velocity_mps[2] = {0.0, 0.0};  ///< newest first
    int velocity_count = 0;
    double integral_ms = 0.0;  ///< integral of e [m s]
    double error_m = 0.0;
    double offset_m = 0.0;
  };

  DistancePidParams params_;
  State s_;
};

}  // namespace tacsim::control
