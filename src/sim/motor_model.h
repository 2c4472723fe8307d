#pragma once
// First-order motor/rotor lag with separate spin-up and spin-down time constants (X500: about
// 12.5 ms up, 25 ms down), discretised exactly for the physics step.

#include <algorithm>
#include <cmath>

namespace tacsim::sim {

class MotorModel {
 public:
  MotorModel(double tau_up_s, double tau_down_s, double max_thrust_n, double dt_s)
      : alpha_up_(1.0 - std::exp(-dt_s / tau_up_s)),
        alpha_down_(1.0 - std::exp(-dt_s / tau_down_s)),
        max_thrust_n_(max_thrust_n) {}

  /// Advances one physics step towards `command_n`; returns the thrust to apply.
  double Step(double command_n) {
    const double target = std::clamp(command_n, 0.0, max_thrust_n_);
    thrust_n_ += (target > thrust_n_ ? alpha_up_ : alpha_down_) * (target - thrust_n_);
    return thrust_n_;
  }
  double thrust_n() const { return thrust_n_; }
  void Reset(double thrust_n = 0.0) { thrust_n_ = thrust_n; }

 private:
  double alpha_up_;
  double alpha_down_;
  double max_thrust_n_;
  double thrust_n_ = 0.0;
};

}  // namespace tacsim::sim
