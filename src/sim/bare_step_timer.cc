#include "sim/bare_step_timer.h"

#include <chrono>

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

double BareStepTimer::Replay() {
  const int64_t steps = recorded_steps();
  const auto start = std::chrono::steady_clock::now();
  for (int64_t i = 0; i < steps; ++i) {
    for (int k = 0; k < nu_; ++k) snapshot_->ctrl[k] = ctrl_[i * nu_ + k];
    mj_step(model_, snapshot_);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace tacsim::sim
