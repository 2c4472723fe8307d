#pragma once
// The reference for `tacsim bench`: the same physics as a stretch of the full SIL loop, stepped
// with bare mj_step. It snapshots the state before the stretch, records the rotor commands the
// full loop applied at every step (and the generalized forces it applied: the isotropic bearing
// friction), then replays them on the snapshot, so both loops integrate the same trajectory with
// the same contacts on the same compiled model.

#include <cstdint>
#include <vector>

#include "sim/mujoco_world.h"

namespace tacsim::sim {

class BareStepTimer {
 public:
  enum class Collisions {
    kAsBuilt,    ///< the flight model as compiled
    kReference,  ///< a copy in which only the balls (with the wall) and the legs (with the
                 ///< floor) can collide: the physical minimum of the collision work
  };
  /// Snapshots `world`'s state; reserves room for `steps` recorded commands.
  BareStepTimer(const MujocoWorld& world, int64_t steps,
                Collisions collisions = Collisions::kAsBuilt);
  ~BareStepTimer();
  BareStepTimer(const BareStepTimer&) = delete;
  BareStepTimer& operator=(const BareStepTimer&) = delete;

  /// Records the controls and applied generalized forces `world` holds after one full-loop step.
  void Record(const MujocoWorld& world);
  /// Replays the next `steps` recorded controls (continuing where the last call stopped) with
  /// bare mj_step, so the bare loop can be timed in turns with the full one; returns the steps
  /// replayed (fewer at the end of the recording).
  int64_t ReplayNext(int64_t steps);
  int64_t recorded_steps() const { return static_cast<int64_t>(ctrl_.size() / nu_); }

 private:
  mjModel* reference_model_ = nullptr;  ///< owned copy for Collisions::kReference
  const mjModel* model_;
  mjData* snapshot_;
  int nu_;
  int nv_;
  std::vector<mjtNum> ctrl_;
  std::vector<mjtNum> qfrc_applied_;
  int64_t next_step_ = 0;  ///< ReplayNext's position in the recording
};

}  // namespace tacsim::sim
