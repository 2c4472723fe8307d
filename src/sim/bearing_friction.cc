#include "sim/bearing_friction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tacsim::sim {

IsotropicBearingFriction::IsotropicBearingFriction(const mjModel* m, std::array<int, 2> ball_dofs,
                                                   double friction_nm, double smoothing_radps)
    : ball_dofs_(ball_dofs), friction_nm_(friction_nm), active_(friction_nm > 0.0) {
  if (!(smoothing_radps > 0.0)) {
    throw std::invalid_argument("end_effector.ball_bearing_smoothing_radps must be > 0");
  }
  for (int i = 0; i < 2; ++i) {
    smoothing_radps_[i] = smoothing_radps;
    if (ball_dofs_[i] < 0) continue;
    // the smallest principal moment of the ball's body about its centre (the joint's)
    const mjtNum* inertia = m->body_inertia + 3 * m->dof_bodyid[ball_dofs_[i]];
    const double inertia_min = std::min({inertia[0], inertia[1], inertia[2]});
    smoothing_radps_[i] = std::max(smoothing_radps, friction_nm * m->opt.timestep / inertia_min);
  }
}

void IsotropicBearingFriction::Apply(mjData* d) const {
  if (!active_) return;
  for (int i = 0; i < 2; ++i) {
    if (ball_dofs_[i] < 0) continue;
    // the ball joint's rate: the ball relative to the plate, in the ball's frame; the torque
    // opposite it is the same vector in any frame
    const mjtNum* w = d->qvel + ball_dofs_[i];
    const double rate = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double scale = -friction_nm_ / std::max(rate, smoothing_radps_[i]);
    for (int k = 0; k < 3; ++k) d->qfrc_applied[ball_dofs_[i] + k] = scale * w[k];
  }
}

}  // namespace tacsim::sim
