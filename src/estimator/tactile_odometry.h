#pragma once
// Tactile odometry (paper section III, eqs 1-7): dead reckoning of the trackball tip on the wall
// plus the body pose through the end-effector kinematics. Plain sample structs in, one
// EstimatorOutput per trackball sample out; no allocation, no exceptions and no I/O after
// construction, so the same code can run onboard or on a replayed flight log.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "core/samples.h"
#include "estimator/estimator_output.h"
#include "estimator/estimator_params.h"
#include "estimator/median_filter.h"

namespace tacsim::estimator {

/// The paper's odometry filter.
///
/// Per trackball sample (20 Hz) in contact:
///   m        = cumulative counts - previous cumulative counts, per O axis       (eq 2)
///   m'       = causal median of the last median_window increments, per axis (1 = off); with
///              median_spike_counts > 0 the centre increment is kept unless it is a spike
///   p_SO    += Ry(phi_IMU + phi_offset) * k * (m'_x, 0, m'_z),  k = k_scale pi D / N (eqs 3-4)
///              (tilt_compensation: the rolling solved in the wall plane, see TravelInS;
///              attitude_pairing window_mean: phi_IMU and theta_IMU averaged over the EE attitude
///              samples since the previous trackball sample instead of the latest one)
///   R_SB     = Rz(-theta) Ry(phi_IMU) Rx(theta_IMU),  gamma_SB = -theta             (eq 1)
///   p_SB     = p_SO - R * (p_BE0 - e_y d + Rz(theta) p_EO)                       (eqs 5-7)
/// where R = R_SB (ik_use_tilt, paper) or Rz(-theta). phi_offset enters eq 4 only, since the
/// paper tuned it on the TCP track. With a median window w the filtered increment is the centred
/// median of the sample (w - 1) / 2 steps back, so it is paired with the heading held at that
/// sample; p_SO then lags by (w - 1) / 2 samples, and the last increments are flushed (as if the
/// ball stopped) when contact is lost.
///
/// Timing: joints and attitudes are zero-order held (the latest received value is used). The
/// controller calls StartContact(t_c) at the first stable contact: samples stamped at or before
/// t_c only set the baseline (the cumulative counts at t_c), later ones are integrated (when no
/// sample preceded t_c, the first one after it is the baseline, so pre-contact ticks never leak).
/// StopContact(t) keeps the estimate, flags it invalid and drops the ticks of samples stamped
/// after t; a later StartContact(t) resumes integration from the kept estimate (t_c and S stay
/// those of the first contact). The cumulative counts must all come from one driver reset.
class TactileOdometry {
 public:
  /// Throws std::invalid_argument with ValidateParams' message when `params` is invalid.
  explicit TactileOdometry(const EstimatorParams& params = EstimatorParams{});

  /// Empty when `params` is usable, else "key: what is wrong" (keys relative to `estimator:`).
  static std::string ValidateParams(const EstimatorParams& params);

  /// Back to the constructed state: no contact, no held inputs, p_SO = 0, counters 0.
  void Reset() noexcept;

  /// Holds the joint state (d, theta) for eqs 1 and 5.
  void OnJoints(const JointSample& sample) noexcept;
  /// Holds the EE-IMU attitude: phi_rad (about the plate's y axis = wall normal) is the heading
  /// of eq 4 (and the roll of eq 1 when tilt_source = ee_imu), theta_rad the pitch of eq 1.
  void OnEeAttitude(const AttitudeSample& sample) noexcept;
  /// Holds the flight-controller attitude, used in eq 1 only when tilt_source = body_imu.
  void OnBodyAttitude(const AttitudeSample& sample) noexcept;

  /// First call: latches t_c = t_us and starts integrating samples stamped after it. After a
  /// StopContact: resumes integration for samples stamped after t_us. Ignored while in contact.
  void StartContact(int64_t t_us) noexcept;
  /// Ends a contact: samples stamped after t_us are no longer integrated and outputs are
  /// invalid until the next StartContact. Ignored when not in contact.
  void StopContact(int64_t t_us) noexcept;

  /// Integrates one trackball sample and writes the output to `*out` (when not null) and to
  /// output(). Returns out->valid. Never allocates or throws.
  bool OnTrackball(const TrackballSample& sample, EstimatorOutput* out) noexcept;
  /// OnTrackball with the second ball's (X13) sample of the same tick. With fusion = dual_ball the
  /// two increments are compared (slip_detector.h) and the fused one is integrated; with
  /// fusion = none this is exactly OnTrackball(x19). Never allocates or throws.
  bool OnTrackballs(const TrackballSample& x19, const TrackballSample& x13,
                    EstimatorOutput* out) noexcept;

  /// The latest output (default-constructed before the first trackball sample).
  const EstimatorOutput& output() const { return s_.output; }
  ContactPhase phase() const { return s_.phase; }
  /// Latched t_c [us], or -1 before the first contact.
  int64_t t_contact_us() const { return s_.t_contact_us; }
  /// Trackball constant k = k_scale * pi * D / N [m/count].
  double k_m_per_count() const { return k_m_per_count_; }
  const EstimatorParams& params() const { return params_; }

 private:
  // resets the median filters and the heading history at the start of a contact segment
  void StartSegment();
  // pushes one raw increment through the median and eq 3-4; adds the result to p_SO
  void Integrate(int64_t m_x, int64_t m_z, double heading_rad, double pitch_rad);
  // dual_ball: compares the X19 increment with the pending X13 one, integrates the fused one
  void IntegrateDual(int64_t m_x, int64_t m_z, double heading_rad, double pitch_rad);
  // the median and eqs 3-4 on increments in X19 counts (int64: paper; double: fused)
  template <typename T>
  void IntegrateWith(MedianFilter<T>* median_x, MedianFilter<T>* median_z, T m_x, T m_z,
                     double heading_rad, double pitch_rad);
  // the median, or the window's centre increment when it is within median_spike_counts of it
  template <typename T>
  T Gate(T median, T centre) const;
  // pushes zero increments so the median's last (w - 1) / 2 inputs reach p_SO
  void Flush();
  double HeadingRad() const;
  // attitude_pairing: the heading (phi_IMU + phi_offset) and theta_IMU paired with this
  // trackball sample's increment (held: the latest; window_mean: the mean since the last sample)
  void PairedAttitude(double* heading_rad, double* pitch_rad) const;
  void ClearAttitudeWindow();
  // eqs 3-4: the O-frame travel into S (Ry(heading), or the tilt-compensated projection)
  Eigen::Vector3d TravelInS(const Eigen::Vector3d& dp_OO, double heading_rad,
                            double pitch_rad) const;

  /// EE attitude samples since the previous trackball sample (attitude_pairing window_mean).
  struct AttitudeWindow {
    int count = 0;
    double phi_ref_rad = 0.0;  ///< the window's first phi (the sum is relative to it)
    double phi_sum_rad = 0.0;
    double theta_sum_rad = 0.0;
  };
  /// What one OnTrackball call integrated; cleared at the start of every call.
  struct CallAccumulators {
    int64_t m_x = 0;
    int64_t m_z = 0;
    double heading_rad = 0.0;
    Eigen::Vector3d dp_SO = Eigen::Vector3d::Zero();
    SlipFlag slip = SlipFlag::kNone;
    double slip_tolerance_m = 0.0;
  };
  /// Everything Reset clears: Reset assigns State{} and restarts the segment (no heap: the
  /// median filters and histories are fixed arrays).
  struct State {
    // contact state
    ContactPhase phase = ContactPhase::kBeforeContact;
    int64_t t_contact_us = -1;
    int64_t segment_start_us = 0;  ///< samples stamped at or before it only set the baseline
    int64_t stop_us = 0;           ///< samples stamped after it are dropped while kContactLost
    bool flush_pending = false;

    // held inputs
    JointSample joints;
    AttitudeSample ee_attitude;
    AttitudeSample body_attitude;

    // attitude_pairing window_mean: EE attitude samples since the previous trackball sample
    AttitudeWindow window;

    // trackball
    bool has_prev_counts = false;
    int64_t prev_counts_x = 0;
    int64_t prev_counts_z = 0;
    MedianFilter<int64_t> median_x;
    MedianFilter<int64_t> median_z;
    std::array<double, kMaxMedianWindow> heading_history_rad{};
    std::array<double, kMaxMedianWindow> pitch_history_rad{};  ///< theta_IMU, paired like heading
    // second ball (dual_ball): increments in X19 counts pass through their own double medians
    bool has_prev_x13_counts = false;
    int64_t prev_x13_counts_x = 0;
    int64_t prev_x13_counts_z = 0;
    bool x13_pending = false;  ///< OnTrackballs handed an X13 increment for this call
    int64_t pending_x13_m_x = 0;
    int64_t pending_x13_m_z = 0;
    double prev_heading_rad = 0.0;  ///< heading held at the previous trackball sample
    MedianFilter<double> median_fused_x;
    MedianFilter<double> median_fused_z;
    int heading_next = 0;

    // estimate and per-call accumulators
    Eigen::Vector3d p_SO = Eigen::Vector3d::Zero();
    double path_length_m = 0.0;
    OdometryCounts counts;
    CallAccumulators call;
    EstimatorOutput output;
  };

  // configuration and the constants derived from it
  EstimatorParams params_;
  double k_m_per_count_ = 0.0;
  double phi_offset_rad_ = 0.0;
  TiltSourceMode tilt_source_ = TiltSourceMode::kEeImu;  ///< the params' names, read once
  FusionMode fusion_ = FusionMode::kNone;
  AttitudePairing pairing_ = AttitudePairing::kHeld;
  SlipDetectorParams slip_params_;
  State s_;
};

}  // namespace tacsim::estimator
