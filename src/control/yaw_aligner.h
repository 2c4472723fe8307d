#pragma once
// The two-point yaw controller of the alignment (paper eqs 11-13).
//
// gamma_des(t_i) = gamma_des(t_{i-1}) + delta, with
//   delta = 0                                  if |theta| < band
//   delta = rate * T_s * sign(theta)           otherwise,
// theta in the PAPER sign (R_BE = Rz(theta), theta = yaw of the EE relative to the body, CCW
// positive). Why +sign: in contact the passive joint lines the EE up with the wall, so
// theta = yaw(S) - yaw(B). A wall turned CCW relative to the body gives theta > 0, and the body
// must turn CCW (gamma up) until theta returns to 0. (The authors' code writes -sign with their
// opposite theta sign: the same law.)

#include "control/mission_params.h"

namespace tacsim::control {

// YawAlignerParams: a view of MissionParams (control/mission_params.yaml)

class YawAligner {
 public:
  explicit YawAligner(const YawAlignerParams& params) : params_(params) {}

  /// Starts the law at gamma_des(t_c) [rad] (paper: the mocap body yaw at first contact).
  void Reset(double gamma_des_rad);

  /// Eq 12 alone: the increment for a measured theta [rad] (paper sign).
  double Increment(double theta_rad) const;

  /// One planner tick (eq 11); returns the new gamma_des [rad], not wrapped (continuous).
  double Step(double theta_rad);

  /// Desired body yaw [rad], continuous (not wrapped); R_WB_des = Rz(gamma_des) (eq 13).
  double gamma_des_rad() const { return s_.gamma_des_rad; }
  /// Increment of the last Step [rad].
  double last_increment_rad() const { return s_.last_increment_rad; }

 private:
  /// Everything Reset clears; Reset assigns State{} and then gamma_des(t_c).
  struct State {
    double gamma_des_rad = 0.0;
    double last_increment_rad = 0.0;
  };

  YawAlignerParams params_;
  State s_;
};

}  // namespace tacsim::control
