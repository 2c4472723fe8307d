#include "estimator/tactile_odometry.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "core/kinematics.h"
#include "core/rotation.h"
#include "core/test_defect.h"
#include "estimator/estimator_rules.h"

namespace tacsim::estimator {
std::string TactileOdometry::ValidateParams(const EstimatorParams& params) {
  RuleCheck rules;
  CheckRules(params, &rules);
  return rules.FirstMessage();
}

TactileOdometry::TactileOdometry(const EstimatorParams& params) : params_(params) {
  const std::string error = ValidateParams(params_);
  if (!error.empty()) throw std::invalid_argument("estimator." + error);
  k_m_per_count_ =
      params_.k_scale * kPi * params_.ball_diameter_m / static_cast<double>(params_.counts_per_rev);
  phi_offset_rad_ = params_.phi_offset_deg * kDegToRad;
  // the rules above admit only names of the tables
  tilt_source_ = *ValueOf(kTiltSources, params_.tilt_source);
  fusion_ = *ValueOf(kFusionModes, params_.fusion);
  pairing_ = *ValueOf(kAttitudePairings, params_.attitude_pairing);
  slip_params_.k_x19_m_per_count = k_m_per_count_;
  slip_params_.k_x13_m_per_count = params_.k_scale * kPi * params_.second_ball_diameter_m /
                                   static_cast<double>(params_.second_counts_per_rev);
  slip_params_.x13_sign_x = params_.second_sign_x;
  slip_params_.x13_sign_z = params_.second_sign_z;
  // the X13 contact mirrors the X19 one (= O) about the pivot axis (src/sim/model_builder.cc)
  slip_params_.x13_offset_x_m = -2.0 * params_.geometry.p_EO_m.x();
  slip_params_.margin_counts = params_.slip_margin_counts;
  slip_params_.ratio = params_.slip_ratio;
  slip_params_.noise_m_per_sqrtm = params_.slip_noise_m_per_sqrtm;
  Reset();
}

void TactileOdometry::Reset() noexcept {
  s_ = State{};
  StartSegment();
}

void TactileOdometry::OnJoints(const JointSample& sample) noexcept {
  s_.joints = sample;
  ++s_.counts.joint_samples;
}

void TactileOdometry::OnEeAttitude(const AttitudeSample& sample) noexcept {
  s_.ee_attitude = sample;
  ++s_.counts.ee_attitude_samples;
  if (pairing_ == AttitudePairing::kWindowMean) {
    // phi summed relative to the window's first sample, so a heading near +-180 deg averages
    if (s_.window.count == 0) s_.window.phi_ref_rad = s_.ee_attitude.phi_rad;
    s_.window.phi_sum_rad += WrapAngle(s_.ee_attitude.phi_rad - s_.window.phi_ref_rad);
    s_.window.theta_sum_rad += s_.ee_attitude.theta_rad;
    ++s_.window.count;
  }
}

void TactileOdometry::ClearAttitudeWindow() { s_.window = AttitudeWindow{}; }

void TactileOdometry::PairedAttitude(double* heading_rad, double* pitch_rad) const {
  if (pairing_ == AttitudePairing::kHeld || s_.window.count == 0) {
    // paper (or no EE attitude arrived since the previous trackball sample): the held sample
    *heading_rad = HeadingRad();
    *pitch_rad = s_.ee_attitude.theta_rad;
    return;
  }
  const double n = static_cast<double>(s_.window.count);
  *heading_rad = WrapAngle(s_.window.phi_ref_rad + s_.window.phi_sum_rad / n) + phi_offset_rad_;
  *pitch_rad = s_.window.theta_sum_rad / n;
}

void TactileOdometry::OnBodyAttitude(const AttitudeSample& sample) noexcept {
  s_.body_attitude = sample;
  ++s_.counts.body_attitude_samples;
}

void TactileOdometry::StartContact(int64_t t_us) noexcept {
  if (s_.phase == ContactPhase::kInContact) return;
  if (s_.phase == ContactPhase::kBeforeContact) {
    s_.t_contact_us = t_us;
  } else if (s_.flush_pending) {
    // lost and regained between two trackball samples
    Flush();
  }
  s_.phase = ContactPhase::kInContact;
  s_.segment_start_us = t_us;
  StartSegment();
}

void TactileOdometry::StopContact(int64_t t_us) noexcept {
  if (s_.phase != ContactPhase::kInContact) return;
  s_.phase = ContactPhase::kContactLost;
  s_.stop_us = t_us;
  s_.flush_pending = true;
  ++s_.counts.contact_losses;
}

double TactileOdometry::HeadingRad() const { return s_.ee_attitude.phi_rad + phi_offset_rad_; }

void TactileOdometry::StartSegment() {
  // the filters start from a ball at rest under the current heading
  const int window =
      core::TestDefectActive(core::TestDefect::kMedianWindowIgnored) ? 1 : params_.median_window;
  s_.median_x.Reset(window, 0);
  s_.median_z.Reset(window, 0);
  s_.median_fused_x.Reset(window, 0.0);
  s_.median_fused_z.Reset(window, 0.0);
  s_.heading_history_rad.fill(HeadingRad());
  s_.pitch_history_rad.fill(s_.ee_attitude.theta_rad);
  s_.heading_next = 0;
  s_.flush_pending = false;
}

void TactileOdometry::Integrate(int64_t m_x, int64_t m_z, double heading_rad, double pitch_rad) {
  if (fusion_ == FusionMode::kDualBall) {
    IntegrateWith(&s_.median_fused_x, &s_.median_fused_z, static_cast<double>(m_x),
                  static_cast<double>(m_z), heading_rad, pitch_rad);
  } else {
    IntegrateWith(&s_.median_x, &s_.median_z, m_x, m_z, heading_rad, pitch_rad);
  }
}

void TactileOdometry::IntegrateDual(int64_t m_x, int64_t m_z, double heading_rad,
                                    double pitch_rad) {
  if (!s_.x13_pending) {
    // no X13 sample came with this one (OnTrackball called directly): the X19 alone
    Integrate(m_x, m_z, heading_rad, pitch_rad);
    return;
  }
  // the plate's rotation about the pivot over the window: held heading now minus then
  const SlipDecision decision = DetectSlip(slip_params_, m_x, m_z, s_.pending_x13_m_x,
                                           s_.pending_x13_m_z, HeadingRad() - s_.prev_heading_rad);
  s_.call.slip = decision.flag;
  s_.call.slip_tolerance_m = decision.tolerance_m;
  if (decision.flag == SlipFlag::kX19) {
    // the X13 travel moved to O, in X19 counts so the median and its spike gate work as usual
    IntegrateWith(&s_.median_fused_x, &s_.median_fused_z, decision.fused_O_m.x() / k_m_per_count_,
                  decision.fused_O_m.y() / k_m_per_count_, heading_rad, pitch_rad);
  } else {
    Integrate(m_x, m_z, heading_rad, pitch_rad);
  }
}

template <typename T>
void TactileOdometry::IntegrateWith(MedianFilter<T>* median_x, MedianFilter<T>* median_z, T m_x,
                                    T m_z, double heading_rad, double pitch_rad) {
  const T med_x = median_x->Push(m_x);
  const T med_z = median_z->Push(m_z);
  const T f_x = Gate(med_x, median_x->Centre());
  const T f_z = Gate(med_z, median_z->Centre());
  // the median output is the increment of the sample `delay` steps back: use its heading
  const int window = median_x->window();
  const int delay = median_x->delay_samples();
  s_.heading_history_rad[s_.heading_next] = heading_rad;
  s_.pitch_history_rad[s_.heading_next] = pitch_rad;
  const int paired = (s_.heading_next - delay + window) % window;
  const double paired_heading_rad = s_.heading_history_rad[paired];
  s_.heading_next = (s_.heading_next + 1) % window;

  // eqs 2-4
  const Eigen::Vector3d dp_OO(k_m_per_count_ * static_cast<double>(f_x), 0.0,
                              k_m_per_count_ * static_cast<double>(f_z));
  const Eigen::Vector3d dp_SO =
      params_.tilt_compensation ? TravelInS(dp_OO, paired_heading_rad, s_.pitch_history_rad[paired])
                                : Eigen::Vector3d(Ry(paired_heading_rad) * dp_OO);
  s_.p_SO += dp_SO;
  s_.path_length_m += dp_SO.norm();
  s_.call.dp_SO += dp_SO;
  if constexpr (std::is_integral_v<T>) {
    s_.call.m_x += f_x;
    s_.call.m_z += f_z;
  } else {
    s_.call.m_x += std::llround(f_x);
    s_.call.m_z += std::llround(f_z);
  }
  s_.call.heading_rad = paired_heading_rad;
}

Eigen::Vector3d TactileOdometry::TravelInS(const Eigen::Vector3d& dp_OO, double heading_rad,
                                           double pitch_rad) const {
  // The ball rolls on the wall: its rotation w = (a, 0, b) in S has no component along the wall
  // normal that moves the contact (spin is invisible anyway), and it carries the contact by
  // r (-b, a) along (x_S, z_S). The sensor, fixed in the plate P = Ry(heading) Rx(pitch) in S,
  // reads r (-w_P.z, w_P.x) with w_P = R_PS w. Two equations, two unknowns; with pitch = 0 this
  // is exactly Ry(heading) dp_OO (eq 4).
  const Eigen::Matrix3d R_PS = (Ry(heading_rad) * Rx(pitch_rad)).transpose();
  // (w_P.x, w_P.z) = [[m00, m01], [m10, m11]] (a, b), all times 1 / r (r cancels)
  const double m00 = R_PS(0, 0), m01 = R_PS(0, 2), m10 = R_PS(2, 0), m11 = R_PS(2, 2);
  const double w_x = dp_OO.z(), w_z = -dp_OO.x();
  const double det = m00 * m11 - m01 * m10;  // = cos(pitch), > 0 for a plate on a wall
  const double a = (m11 * w_x - m01 * w_z) / det;
  const double b = (m00 * w_z - m10 * w_x) / det;
  return Eigen::Vector3d(-b, 0.0, a);
}

template <typename T>
T TactileOdometry::Gate(T median, T centre) const {
  // keep the measured (centre) increment unless it is a spike
  const T gate = static_cast<T>(params_.median_spike_counts);
  if (gate > 0 && centre - median <= gate && median - centre <= gate) return centre;
  return median;
}

void TactileOdometry::Flush() {
  const double heading_rad = HeadingRad();
  for (int i = 0; i < s_.median_x.delay_samples(); ++i) {
    Integrate(0, 0, heading_rad, s_.ee_attitude.theta_rad);
  }
  s_.flush_pending = false;
}

bool TactileOdometry::OnTrackball(const TrackballSample& sample, EstimatorOutput* out) noexcept {
  s_.call = CallAccumulators{};
  s_.call.heading_rad = HeadingRad();

  // eq 2: increments from the cumulative counts; the first sample ever is only a baseline
  const bool first_sample = !s_.has_prev_counts;
  int64_t m_raw_x = first_sample ? 0 : sample.counts_x - s_.prev_counts_x;
  int64_t m_raw_z = first_sample ? 0 : sample.counts_z - s_.prev_counts_z;
  if (core::TestDefectActive(core::TestDefect::kTrackballAxesSwapped)) std::swap(m_raw_x, m_raw_z);
  s_.prev_counts_x = sample.counts_x;
  s_.prev_counts_z = sample.counts_z;
  s_.has_prev_counts = true;

  const bool after_start = sample.t_us > s_.segment_start_us;
  const bool before_stop = s_.phase == ContactPhase::kInContact || sample.t_us <= s_.stop_us;
  const bool integrate =
      s_.phase != ContactPhase::kBeforeContact && after_start && before_stop && !first_sample;
  if (s_.phase == ContactPhase::kContactLost && s_.flush_pending && sample.t_us > s_.stop_us)
    Flush();
  if (integrate) {
    double heading_rad = 0.0, pitch_rad = 0.0;
    PairedAttitude(&heading_rad, &pitch_rad);
    if (core::TestDefectActive(core::TestDefect::kStalePhiSample))
      heading_rad = s_.prev_heading_rad;
    if (fusion_ == FusionMode::kDualBall) {
      IntegrateDual(m_raw_x, m_raw_z, heading_rad, pitch_rad);
    } else {
      Integrate(m_raw_x, m_raw_z, heading_rad, pitch_rad);
    }
    ++s_.counts.trackball_samples_integrated;
  } else {
    ++s_.counts.trackball_samples_dropped;
  }

  // eq 1 from the held joints and attitude
  const AttitudeSample& tilt =
      tilt_source_ == TiltSourceMode::kBodyImu ? s_.body_attitude : s_.ee_attitude;
  const double theta_rad = s_.joints.theta_rad;
  const Eigen::Matrix3d R_SB = Rz(-theta_rad) * Ry(tilt.phi_rad) * Rx(tilt.theta_rad);
  // eqs 5-7
  const bool use_tilt =
      params_.ik_use_tilt && !core::TestDefectActive(core::TestDefect::kIkTiltDropped);
  const Eigen::Matrix3d R_SB_arm = use_tilt ? R_SB : Rz(-theta_rad);
  const Eigen::Vector3d p_SB =
      BodyFromTcp(params_.geometry, s_.p_SO, R_SB_arm, s_.joints.d_m, theta_rad);

  const bool in_contact_at_t = s_.phase != ContactPhase::kBeforeContact &&
                               sample.t_us >= s_.t_contact_us &&
                               sample.t_us >= s_.segment_start_us && before_stop;
  const bool inputs_ok =
      s_.counts.ee_attitude_samples > 0 && s_.counts.joint_samples > 0 &&
      (tilt_source_ == TiltSourceMode::kEeImu || s_.counts.body_attitude_samples > 0);

  EstimatorOutput& o = s_.output;
  o.t_us = sample.t_us;
  o.valid = in_contact_at_t && inputs_ok;
  if (in_contact_at_t) {
    o.phase = ContactPhase::kInContact;
  } else if (s_.phase == ContactPhase::kBeforeContact || sample.t_us < s_.t_contact_us) {
    o.phase = ContactPhase::kBeforeContact;
  } else {
    o.phase = ContactPhase::kContactLost;
  }
  o.t_contact_us = s_.t_contact_us;
  o.p_SO = s_.p_SO;
  o.R_SB = R_SB;
  o.yaw_SB_rad = WrapAngle(-theta_rad);
  o.p_SB = p_SB;
  o.heading_rad = s_.call.heading_rad;
  o.tilt_phi_rad = tilt.phi_rad;
  o.tilt_theta_rad = tilt.theta_rad;
  o.d_m = s_.joints.d_m;
  o.theta_rad = theta_rad;
  o.m_raw_x = m_raw_x;
  o.m_raw_z = m_raw_z;
  o.m_x = s_.call.m_x;
  o.m_z = s_.call.m_z;
  o.dp_SO = s_.call.dp_SO;
  o.path_length_m = s_.path_length_m;
  o.slip = s_.call.slip;
  o.m_raw_x13_x = s_.x13_pending ? s_.pending_x13_m_x : 0;
  o.m_raw_x13_z = s_.x13_pending ? s_.pending_x13_m_z : 0;
  o.slip_tolerance_m = s_.call.slip_tolerance_m;
  o.counts = s_.counts;
  o.joint_age_us = s_.counts.joint_samples > 0 ? sample.t_us - s_.joints.t_us : -1;
  o.attitude_age_us = s_.counts.ee_attitude_samples > 0 ? sample.t_us - s_.ee_attitude.t_us : -1;
  s_.x13_pending = false;
  s_.prev_heading_rad = HeadingRad();
  ClearAttitudeWindow();
  if (out != nullptr) *out = o;
  return o.valid;
}

bool TactileOdometry::OnTrackballs(const TrackballSample& x19, const TrackballSample& x13,
                                   EstimatorOutput* out) noexcept {
  if (fusion_ == FusionMode::kNone) return OnTrackball(x19, out);
  // the X13 increment, baselined on its own first sample like the X19's
  const bool first_sample = !s_.has_prev_x13_counts;
  s_.pending_x13_m_x = first_sample ? 0 : x13.counts_x - s_.prev_x13_counts_x;
  s_.pending_x13_m_z = first_sample ? 0 : x13.counts_z - s_.prev_x13_counts_z;
  s_.prev_x13_counts_x = x13.counts_x;
  s_.prev_x13_counts_z = x13.counts_z;
  s_.has_prev_x13_counts = true;
  s_.x13_pending = true;
  return OnTrackball(x19, out);
}

}  // namespace tacsim::estimator
