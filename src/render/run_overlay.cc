#include "render/run_overlay.h"

#include <cmath>
#include <cstdio>

namespace tacsim::render {

PathTrace::PathTrace(size_t capacity, double spacing_m)
    : capacity_(capacity), spacing_m_(spacing_m) {
  points_.reserve(capacity);
}

void PathTrace::Add(const Eigen::Vector3d& p_W, bool active) {
  if (!active) {
    segment_open_ = false;
    return;
  }
  if (segment_open_ && (p_W - points_.back().p_W).norm() < spacing_m_) return;
  if (points_.size() >= capacity_) {
    ++dropped_;
    return;
  }
  points_.push_back({p_W, !segment_open_});
  segment_open_ = true;
}

RunOverlay::RunOverlay(size_t capacity, double spacing_m)
    : true_path_(capacity, spacing_m), estimated_path_(capacity, spacing_m) {}

void RunOverlay::OnTick(const sim::Simulation& simulation) {
  const Truth& truth = simulation.plant().truth();
  const control::MissionOutput& mission = simulation.mission_output();
  const estimator::EstimatorOutput& estimate = simulation.estimate();
  const BallTruth& ball = truth.ball[0];
  const Eigen::Matrix3d R_WS_true = truth.q_W_wall.toRotationMatrix();

  // the true S origin: the true TCP at the mission's first stable contact
  if (!have_p_WO_contact_ && mission.t_contact_us >= 0) {
    p_WO_contact_ = truth.p_WO;
    have_p_WO_contact_ = true;
  }

  true_path_.Add(truth.p_WO, ball.in_contact);
  // the estimate means something only while the mission holds contact (the estimator itself
  // stays valid after a departure that is not a contact loss)
  const bool estimate_shown = mission.wall_frame_valid && mission.odometry_valid && estimate.valid;
  estimated_path_.Add(mission.p_WO_c + mission.R_WS * estimate.p_SO, estimate_shown);

  status_.t_s = 1e-6 * static_cast<double>(truth.t_us);
  status_.state = mission.state;
  status_.d_m = truth.d_m;
  status_.theta_rad = truth.theta_rad;
  status_.normal_force_n = ball.normal_force_n;
  status_.ball_contact = ball.in_contact;
  status_.odometry_valid = estimate_shown && have_p_WO_contact_;
  if (status_.odometry_valid) {
    const Eigen::Vector3d p_SO_true = R_WS_true.transpose() * (truth.p_WO - p_WO_contact_);
    status_.odometry_error_m = (estimate.p_SO - p_SO_true).norm();
  }

  arrow_.active = ball.in_contact && ball.normal_force_n > 0.0;
  arrow_.p_WC = ball.p_WC;
  wall_normal_W_ = R_WS_true.col(1);
  arrow_.f_W = ball.normal_force_n * wall_normal_W_;
}

void FormatStatus(const OverlayStatus& status, std::string* titles, std::string* values) {
  char t[64], state[64], d[64], theta[64], force[64], error[64];
  std::snprintf(t, sizeof(t), "%.2f s", status.t_s);
  std::snprintf(state, sizeof(state), "%s", control::ToString(status.state));
  std::snprintf(d, sizeof(d), "%.1f mm", 1e3 * status.d_m);
  std::snprintf(theta, sizeof(theta), "%.2f deg", status.theta_rad * 180.0 / M_PI);
  if (status.ball_contact) {
    std::snprintf(force, sizeof(force), "%.2f N", status.normal_force_n);
  } else {
    std::snprintf(force, sizeof(force), "no contact");
  }
  if (status.odometry_valid) {
    std::snprintf(error, sizeof(error), "%.1f mm", 1e3 * status.odometry_error_m);
  } else {
    std::snprintf(error, sizeof(error), "-");
  }
  *titles = "time\nstate\nd\ntheta\nnormal force\nodometry error";
  *values = std::string(t) + "\n" + state + "\n" + d + "\n" + theta + "\n" + force + "\n" + error;
}

}  // namespace tacsim::render
