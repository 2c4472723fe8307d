#pragma once
// PX4-like cascaded flight controller gains (the scenario's `flight_control:` section). The fields
// are documented by their Visit strings (`tacsim keys`).

#include <array>

#include "core/param_rules.h"

namespace tacsim::control {

struct FlightControlParams {
  double position_rate_hz = 100.0;
  double attitude_rate_hz = 500.0;
  std::array<double, 3> pos_p{1.5, 1.5, 1.2};
  std::array<double, 3> vel_p{5.0, 5.0, 6.0};
  std::array<double, 3> vel_i{4.0, 4.0, 2.0};
  std::array<double, 3> vel_d{0.0, 0.0, 0.0};
  double vel_i_limit_mps2 = 3.0;
  double max_speed_xy_mps = 1.0;
  double max_speed_z_mps = 0.8;
  double max_tilt_deg = 25.0;
  std::array<double, 3> att_p{6.5, 6.5, 2.8};
  std::array<double, 3> rate_p{20.0, 20.0, 8.0};
  std::array<double, 3> rate_i{5.0, 5.0, 2.0};
  std::array<double, 3> rate_d{0.2, 0.2, 0.0};
  double max_rate_rp_dps = 220.0;
  double max_rate_yaw_dps = 60.0;
  double velocity_filter_hz = 30.0;
  double mocap_timeout_s = 0.5;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("position_rate_hz", &position_rate_hz, "position/velocity loop rate [Hz]");
    a->Visit("attitude_rate_hz", &attitude_rate_hz, "attitude/rate loop rate [Hz]");
    a->Visit("pos_p", &pos_p, "position P gains x, y, z [1/s]");
    a->Visit("vel_p", &vel_p, "velocity P gains [1/s]");
    a->Visit("vel_i", &vel_i, "velocity I gains [1/s^2]");
    a->Visit("vel_d", &vel_d, "velocity D gains [-]");
    a->Visit("vel_i_limit_mps2", &vel_i_limit_mps2, "velocity I-term anti-windup limit [m/s^2]");
    a->Visit("max_speed_xy_mps", &max_speed_xy_mps, "horizontal speed limit [m/s]");
    a->Visit("max_speed_z_mps", &max_speed_z_mps, "vertical speed limit [m/s]");
    a->Visit("max_tilt_deg", &max_tilt_deg, "tilt limit [deg]");
    a->Visit("att_p", &att_p, "attitude P gains roll, pitch, yaw [1/s]");
    a->Visit("rate_p", &rate_p, "rate P gains (angular acceleration per rate error) [1/s]");
    a->Visit("rate_i", &rate_i, "rate I gains [1/s^2]");
    a->Visit("rate_d", &rate_d, "rate D gains [-]");
    a->Visit("max_rate_rp_dps", &max_rate_rp_dps, "roll/pitch rate limit [deg/s]");
    a->Visit("max_rate_yaw_dps", &max_rate_yaw_dps, "yaw rate limit [deg/s]");
    a->Visit("velocity_filter_hz", &velocity_filter_hz,
             "low-pass of the mocap-differenced velocity estimate [Hz]");
    a->Visit("mocap_timeout_s", &mocap_timeout_s,
             "motion capture silent this long in flight ends the run, \"position feedback lost\" "
             "(as PX4 leaves position control when its vision source times out) [s]");
  }
};

/// The one rulebook of the flight controller's parameters (keys relative to `flight_control:`;
/// the loop rates need the physics rate and are checked with the tick clock): the scenario
/// validation reports every broken rule, FlightController refuses the first.
void CheckRules(const FlightControlParams& params, RuleCheck* rules);

}  // namespace tacsim::control
