#include "sim/bare_step_timer.h"

#include <algorithm>

namespace tacsim::sim {

namespace {

// contype / conaffinity bits of the reference model: wall 1, balls 2, floor 4, legs 8
constexpr int kWallBit = 1, kBallBit = 2, kFloorBit = 4, kLegBit = 8;

// The flight model with every collision geom switched off but the balls (against the wall) and
// the landing-gear legs, the vehicle's capsules (against the floor).
mjModel* MakeReferenceModel(const MujocoWorld& world) {
  mjModel* m = mj_copyModel(nullptr, world.model());
  const ModelIds& ids = world.ids();
  for (int g = 0; g < m->ngeom; ++g) {
    int type = 0, affinity = 0;
    if (g == ids.wall_geom) {
      type = kWallBit;
      affinity = kBallBit;
    } else if (g == ids.floor_geom) {
      type = kFloorBit;
      affinity = kLegBit;
    } else if (g == ids.ball_geom[0] || g == ids.ball_geom[1]) {
      type = kBallBit;
      affinity = kWallBit;
    } else if (m->geom_bodyid[g] == ids.body && m->geom_type[g] == mjGEOM_CAPSULE &&
               m->geom_contype[g] != 0) {
      type = kLegBit;
      affinity = kFloorBit;
    }
    m->geom_contype[g] = type;
    m->geom_conaffinity[g] = affinity;
  }
  return m;
}

}  // namespace

BareStepTimer::BareStepTimer(const MujocoWorld& world, int64_t steps, Collisions collisions)
    : reference_model_(collisions == Collisions::kReference ? MakeReferenceModel(world) : nullptr),
      model_(reference_model_ != nullptr ? reference_model_ : world.model()),
      snapshot_(mj_makeData(model_)),
      nu_(world.model()->nu),
      nv_(world.model()->nv) {
  mj_copyData(snapshot_, world.model(), world.data());
  ctrl_.reserve(static_cast<size_t>(steps * nu_));
  qfrc_applied_.reserve(static_cast<size_t>(steps * nv_));
}

BareStepTimer::~BareStepTimer() {
  mj_deleteData(snapshot_);
  if (reference_model_ != nullptr) mj_deleteModel(reference_model_);
}

void BareStepTimer::Record(const MujocoWorld& world) {
  ctrl_.insert(ctrl_.end(), world.data()->ctrl, world.data()->ctrl + nu_);
  const mjtNum* applied = world.data()->qfrc_applied;
  qfrc_applied_.insert(qfrc_applied_.end(), applied, applied + nv_);
}

int64_t BareStepTimer::ReplayNext(int64_t steps) {
  const int64_t end = std::min(recorded_steps(), next_step_ + steps);
  const int64_t done = end - next_step_;
  for (; next_step_ < end; ++next_step_) {
    for (int k = 0; k < nu_; ++k) snapshot_->ctrl[k] = ctrl_[next_step_ * nu_ + k];
    for (int k = 0; k < nv_; ++k) snapshot_->qfrc_applied[k] = qfrc_applied_[next_step_ * nv_ + k];
    mj_step(model_, snapshot_);
  }
  return done;
}

}  // namespace tacsim::sim
