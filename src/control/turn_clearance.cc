#include "control/turn_clearance.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"

namespace tacsim::control {

double FlatPlateWallClearance(const VehicleOutline& outline, const EeGeometry& geometry, double d_m,
                              double theta_rad) {
  const Eigen::Matrix3d R_BE = Rz(theta_rad);
  const Eigen::Vector3d n_B = R_BE * Eigen::Vector3d::UnitY();  // the wall's normal, out to B
  const Eigen::Vector3d p_B = TcpInBody(geometry, d_m, theta_rad);
  return OutlineClearance(outline, n_B, p_B);
}

double ClearanceLimitTheta(const VehicleOutline& outline, const EeGeometry& geometry, double d_m,
                           double margin_m) {
  const double quarter_turn = 0.5 * kPi;
  double limit = quarter_turn;
  for (double sign : {-1.0, 1.0}) {
    auto clear = [&](double theta_abs) {
      return FlatPlateWallClearance(outline, geometry, d_m, sign * theta_abs) >= margin_m;
    };
    if (!clear(0.0)) return 0.0;
    if (clear(quarter_turn)) continue;
    // the clearance falls as the wall turns (a rotor disk swings toward it): bisect the edge
    double lo = 0.0, hi = quarter_turn;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (clear(mid) ? lo : hi) = mid;
    }
    limit = std::min(limit, lo);
  }
  return limit;
}

}  // namespace tacsim::control
