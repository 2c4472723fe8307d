#include "estimator/estimator_rules.h"

#include "estimator/median_filter.h"

namespace tacsim::estimator {

void CheckRules(const EstimatorParams& p, RuleCheck* r) {
  r->Positive("k_scale", p.k_scale);
  r->Finite("phi_offset_deg", p.phi_offset_deg);
  r->OddInRange("median_window", p.median_window, 1, kMaxMedianWindow, "(1 = off)");
  r->NonNegative("median_spike_counts", p.median_spike_counts);
  r->Positive("ball_diameter_m", p.ball_diameter_m);
  r->Positive("counts_per_rev", p.counts_per_rev);
  r->OneOf("tilt_source", p.tilt_source, kTiltSources);
  r->OneOf("fusion", p.fusion, kFusionModes);
  r->OneOf("attitude_pairing", p.attitude_pairing, kAttitudePairings);
  const TactileInertialParams& in = p.inertial;
  r->NonNegative("inertial.accel_noise_mps2_per_sqrthz", in.accel_noise_mps2_per_sqrthz);
  r->NonNegative("inertial.accel_bias_walk_mps3_per_sqrthz", in.accel_bias_walk_mps3_per_sqrthz);
  r->Positive("inertial.wall_fix_noise_m", in.wall_fix_noise_m);
  r->Positive("inertial.normal_fix_noise_m", in.normal_fix_noise_m);
  r->Positive("inertial.pressed_d_m", in.pressed_d_m);
  r->Positive("inertial.yaw_time_constant_s", in.yaw_time_constant_s);
  r->Positive("inertial.joint_gate_deg", in.joint_gate_deg);
  r->Positive("inertial.hold_s", in.hold_s);
  r->Positive("second_ball_diameter_m", p.second_ball_diameter_m);
  r->Positive("second_counts_per_rev", p.second_counts_per_rev);
  r->UnitSign("second_sign_x", p.second_sign_x);
  r->UnitSign("second_sign_z", p.second_sign_z);
  r->NonNegative("slip_margin_counts", p.slip_margin_counts);
  r->NonNegative("slip_noise_m_per_sqrtm", p.slip_noise_m_per_sqrtm);
  r->InHalfOpenRange("slip_ratio", p.slip_ratio, 0.0, 1.0);
  // not scenario keys (the geometry comes from the end effector's), but the estimator's inputs
  r->Require(p.geometry.p_BE0_m.allFinite() && p.geometry.p_EO_m.allFinite(), "geometry",
             "p_BE0 and p_EO must be finite");
}

}  // namespace tacsim::estimator
