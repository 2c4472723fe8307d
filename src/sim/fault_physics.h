#pragma once
// Applies faults::PhysicsFaults to the MuJoCo model and data before mj_step1 of a tick: a
// trackball's sliding friction (geom_friction, read in mj_collision; the ball geom has
// priority 1 so its value and condim win the mix, mujoco notes P8; friction 0 is made a condim-1
// contact) and its joint damping (dof_damping of the ball's three dofs) for slip, and a push-off
// force on the body (xfrc_applied) for contact loss. The nominal values are captured at
// construction and written back once when an override ends; nothing is touched while no fault is
// active.

#include <Eigen/Core>

#include "faults/physics_faults.h"
#include "sim/mujoco_world.h"

namespace tacsim::sim {

class FaultPhysics {
 public:
  /// Captures the nominal values of `world` (which must outlive this object).
  explicit FaultPhysics(MujocoWorld* world);

  /// Writes this tick's overrides, or restores the nominal values of those that just ended.
  /// `n_W_away` is the unit wall normal pointing away from the wall (+y_S in W). Allocation-free.
  void Apply(const faults::PhysicsFaults& faults, const Eigen::Vector3d& n_W_away);

 private:
  MujocoWorld* world_;
  double nominal_friction_[2] = {0, 0};
  int nominal_condim_[2] = {3, 3};
  double nominal_damping_[2][3] = {{0, 0, 0}, {0, 0, 0}};
  bool ball_overridden_[2] = {false, false};
  bool force_applied_ = false;
};

}  // namespace tacsim::sim
