#include "sim/fault_physics.h"

namespace tacsim::sim {

FaultPhysics::FaultPhysics(MujocoWorld* world) : world_(world) {
  const mjModel* m = world_->model();
  const ModelIds& ids = world_->ids();
  for (int i = 0; i < 2; ++i) {
    nominal_friction_[i] = m->geom_friction[3 * ids.ball_geom[i]];
    nominal_condim_[i] = m->geom_condim[ids.ball_geom[i]];
    for (int k = 0; k < 3; ++k) nominal_damping_[i][k] = m->dof_damping[ids.ball_qvel[i] + k];
  }
}

void FaultPhysics::Apply(const faults::PhysicsFaults& faults, const Eigen::Vector3d& n_W_away) {
  mjModel* m = world_->model();
  mjData* d = world_->data();
  const ModelIds& ids = world_->ids();
  for (int i = 0; i < 2; ++i) {
    const faults::BallPhysicsOverride& o = faults.ball[i];
    if (o.active) {
      m->geom_friction[3 * ids.ball_geom[i]] = o.friction;
      // no friction at all: a frictionless contact (condim 1, the ball's priority decides it);
      // a pyramidal cone with mu ~ 0 is ill-conditioned and makes the ball chatter on the wall
      m->geom_condim[ids.ball_geom[i]] = o.friction > 0.0 ? nominal_condim_[i] : 1;
      for (int k = 0; k < 3; ++k) m->dof_damping[ids.ball_qvel[i] + k] = o.damping_nmspr;
      ball_overridden_[i] = true;
    } else if (ball_overridden_[i]) {
      m->geom_friction[3 * ids.ball_geom[i]] = nominal_friction_[i];
      m->geom_condim[ids.ball_geom[i]] = nominal_condim_[i];
      for (int k = 0; k < 3; ++k) m->dof_damping[ids.ball_qvel[i] + k] = nominal_damping_[i][k];
      ball_overridden_[i] = false;
    }
  }
  if (faults.push_off_force_n != 0.0) {
    const Eigen::Vector3d f_W = faults.push_off_force_n * n_W_away;
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * ids.body + k] = f_W[k];
    force_applied_ = true;
  } else if (force_applied_) {
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * ids.body + k] = 0.0;
    force_applied_ = false;
  }
}

}  // namespace tacsim::sim
