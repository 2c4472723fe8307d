#pragma once
// Dual-ball slip detection: both trackballs sit on one rigid plate, so their
// increments of one trackball sample must describe one plate motion. A slipping ball turns less
// than the wall moves under it, so slip only ever SHORTENS a ball's travel: the ball whose travel,
// moved to the TCP O, is clearly shorter than the other's is the suspect.

#include <Eigen/Core>
#include <cstdint>

namespace tacsim::estimator {

/// Which ball the detector suspects of slipping in one trackball sample.
enum class SlipFlag : int {
  kNone = 0,  ///< both balls agree (within the tolerance)
  kX19 = 1,   ///< the sensing ball read clearly less than the second ball
  kX13 = 2,   ///< the second ball read clearly less than the sensing ball
};

struct SlipDetectorParams {
  double k_x19_m_per_count = 0.0;  ///< X19 constant k0 [m/count]
  double k_x13_m_per_count = 0.0;  ///< X13 constant k1 [m/count]
  int x13_sign_x = 1;              ///< X13 count axis sign against x_O (mounting)
  int x13_sign_z = 1;              ///< X13 count axis sign against z_O
  /// X13 contact point minus the X19 contact point (= O) along x_O [m]; the balls sit on the
  /// plate's x axis (the X13 sits mirrored about the pivot axis, so -2 p_EO.x).
  double x13_offset_x_m = -0.04;
  double margin_counts = 3.0;  ///< absolute tolerance in counts of the coarser ball
  double ratio = 0.02;         ///< relative tolerance: share of the longer travel
  /// travel-noise tolerance: n_sigma sigma of the difference of two random-walk travels,
  /// noise * sqrt(2 L) for the longer travel L [m/sqrt(m)]
  double noise_m_per_sqrtm = 0.003;
  /// share of the rotation term |dphi| |r| added to the tolerance (IMU noise and the zero-order
  /// hold of the attitude against the count window)
  double rotation_uncertainty = 0.2;
};

/// One sample's decision.
struct SlipDecision {
  SlipFlag flag = SlipFlag::kNone;
  Eigen::Vector2d x19_O_m = Eigen::Vector2d::Zero();    ///< X19 travel (x_O, z_O) [m]
  Eigen::Vector2d x13_O_m = Eigen::Vector2d::Zero();    ///< X13 travel moved to O [m]
  Eigen::Vector2d fused_O_m = Eigen::Vector2d::Zero();  ///< travel of O used for eq 3 [m]
  double tolerance_m = 0.0;  ///< the margin the shorter travel had to fall below [m]
};

/// Compares the two balls' raw increments of one trackball sample.
///
/// X13 travel in O axes: d13 = k1 (s_x m13_x, s_z m13_z). Rigid plate rotating by dphi about the
/// wall normal y_O between the samples: a point at r = (r_x, 0, 0) from O moves by
/// dphi e_y x r = (0, 0, -dphi r_x) more than O, so X13's travel moved to O is
/// (d13_x, d13_z + dphi r_x). Rule (|.| = Euclidean length in the wall plane):
///   L   = max(|d19|, |d13,O|)
///   tol = margin_counts max(k0, k1) + noise sqrt(2 L) + ratio L + rotation_uncertainty |dphi r_x|
///   |d19| < |d13,O| - tol  -> X19 slips, fused = d13,O
///   |d13,O| < |d19| - tol  -> X13 slips, fused = d19
///   else                   -> no slip,   fused = d19 (the paper's calibrated ball)
/// The margin covers the count quantisation (each ball's increment is within 1 count per axis of
/// its true value, so the two lengths differ by up to sqrt(2) (k0 + k1) ~ 2.8 counts without any
/// slip), the noise term the balls' random-walk travel noise (independent per ball, so the
/// difference has sqrt(2) sigma sqrt(L); 0.003 = 1.5 sigma of the paper sets' 0.002 m/sqrt(m):
/// with the margin the whole tolerance stays ~4 sigma of the no-slip difference at 0.1 m/s), the
/// ratio a scale mismatch between the balls, the rotation term the error of the held heading.
SlipDecision DetectSlip(const SlipDetectorParams& params, int64_t m19_x, int64_t m19_z,
                        int64_t m13_x, int64_t m13_z, double dphi_rad) noexcept;

}  // namespace tacsim::estimator
