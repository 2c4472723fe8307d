#pragma once
// Reads the ground truth of one tick out of mjData (after mj_step1: positions, velocities and
// velocity-stage sensors are current; accelerometers come from the previous step's mj_step2).

#include "core/truth.h"
#include "sim/mujoco_world.h"

namespace tacsim::sim {

void ExtractTruth(const MujocoWorld& world, Truth* truth);

}  // namespace tacsim::sim
