#include "control/state_filter.h"

#include <cmath>

namespace tacsim::control {

void MocapStateFilter::OnMocap(const MocapSample& body) {
  if (has_previous_ && body.t_us > previous_.t_us) {
    const double dt_s = 1e-6 * static_cast<double>(body.t_us - previous_.t_us);
    const Eigen::Vector3d v_raw = (body.p_W - previous_.p_W) / dt_s;
    const double alpha = 1.0 - std::exp(-2.0 * 3.14159265358979323846 * velocity_filter_hz_ * dt_s);
    state_.v_WB_W += alpha * (v_raw - state_.v_WB_W);
  }
  state_.p_WB = body.p_W;
  state_.q_WB = body.q_W;
  state_.t_us = body.t_us;
  state_.valid = true;
  previous_ = body;
  has_previous_ = true;
}

void MocapStateFilter::OnGyro(int64_t t_us, const Eigen::Vector3d& w_WB_B) {
  state_.w_WB_B = w_WB_B;
  if (t_us > state_.t_us) state_.t_us = t_us;
}

}  // namespace tacsim::control
