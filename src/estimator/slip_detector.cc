#include "estimator/slip_detector.h"

#include <algorithm>
#include <cmath>

namespace tacsim::estimator {

SlipDecision DetectSlip(const SlipDetectorParams& params, int64_t m19_x, int64_t m19_z,
                        int64_t m13_x, int64_t m13_z, double dphi_rad) noexcept {
  SlipDecision d;
  const double k0 = params.k_x19_m_per_count;
  const double k1 = params.k_x13_m_per_count;
  d.x19_O_m = k0 * Eigen::Vector2d(static_cast<double>(m19_x), static_cast<double>(m19_z));
  const Eigen::Vector2d x13_at_ball_m(k1 * params.x13_sign_x * static_cast<double>(m13_x),
                                      k1 * params.x13_sign_z * static_cast<double>(m13_z));
  // rigid plate: the X13 contact moved by dphi e_y x r more than O (only along z_O for r on x_O)
  const double rotation_z_m = -dphi_rad * params.x13_offset_x_m;
  d.x13_O_m = x13_at_ball_m - Eigen::Vector2d(0.0, rotation_z_m);

  const double len19 = d.x19_O_m.norm();
  const double len13 = d.x13_O_m.norm();
  const double longer_m = std::max(len19, len13);
  d.tolerance_m = params.margin_counts * std::max(k0, k1) +
                  params.noise_m_per_sqrtm * std::sqrt(2.0 * longer_m) + params.ratio * longer_m +
                  params.rotation_uncertainty * std::abs(rotation_z_m);
  if (len19 < len13 - d.tolerance_m) {
    d.flag = SlipFlag::kX19;
    d.fused_O_m = d.x13_O_m;
  } else if (len13 < len19 - d.tolerance_m) {
    d.flag = SlipFlag::kX13;
    d.fused_O_m = d.x19_O_m;
  } else {
    d.flag = SlipFlag::kNone;
    d.fused_O_m = d.x19_O_m;
  }
  return d;
}

}  // namespace tacsim::estimator
