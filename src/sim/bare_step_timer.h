#pragma once
// The reference for `tacsim bench`: the same physics as a stretch of the full SIL loop, stepped
// with bare mj_step. It snapshots the state before the stretch, records the rotor commands the
// full loop applied at every step, then replays them on the snapshot, so both loops integrate the
// same trajectory with the same contacts on the same compiled model.

#include <cstdint>
#include <vector>

#include "sim/mujoco_world.h"

namespace tacsim::sim {

class BareStepTimer {
 public:
  /// Snapshots `world`'s state; reserves room for `steps` recorded commands.
  BareStepTimer(const MujocoWorld& world, int64_t steps);
  ~BareStepTimer();
  BareStepTimer(const BareStepTimer&) = delete;
  BareStepTimer& operator=(const BareStepTimer&) = delete;

  /// Records the controls `world` holds after one full-loop step.
  void Record(const MujocoWorld& world);
  /// Replays the recorded controls with bare mj_step; returns the wall-clock seconds.
  double Replay();
  int64_t recorded_steps() const { return static_cast<int64_t>(ctrl_.size() / nu_); }

 private:
  const mjModel* model_;
  mjData* snapshot_;
  int nu_;
  std::vector<mjtNum> ctrl_;
};

}  // namespace tacsim::sim
