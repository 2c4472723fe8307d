#include "sim/bare_step_timer.h"

#include <algorithm>

namespace tacsim::sim {

BareStepTimer::BareStepTimer(const MujocoWorld& world, int64_t steps)
    : model_(world.model()), snapshot_(mj_makeData(world.model())), nu_(world.model()->nu) {
  mj_copyData(snapshot_, model_, world.data());
  ctrl_.reserve(static_cast<size_t>(steps * nu_));
}

BareStepTimer::~BareStepTimer() { mj_deleteData(snapshot_); }

void BareStepTimer::Record(const MujocoWorld& world) {
  ctrl_.insert(ctrl_.end(), world.data()->ctrl, world.data()->ctrl + nu_);
}

int64_t BareStepTimer::ReplayNext(int64_t steps) {
  const int64_t end = std::min(recorded_steps(), next_step_ + steps);
  const int64_t done = end - next_step_;
  for (; next_step_ < end; ++next_step_) {
    for (int k = 0; k < nu_; ++k) snapshot_->ctrl[k] = ctrl_[next_step_ * nu_ + k];
    mj_step(model_, snapshot_);
  }
  return done;
}

}  // namespace tacsim::sim
