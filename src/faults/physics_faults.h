#pragma once
// What a fault asks of the physics in one tick. Plain data; src/sim applies it to the MuJoCo model
// before mj_step1 and restores the nominal values when an override ends.

namespace tacsim::faults {

/// Run-time contact and bearing parameters of one trackball (slip: traction lost, ball braked;
/// slip_duty_cycle.h, mujoco notes 5b).
struct BallPhysicsOverride {
  bool active = false;         ///< false: the model's nominal values
  double friction = 0.0;       ///< sliding friction of the ball geom (priority 1: it wins the mix)
  double damping_nmspr = 0.0;  ///< viscous damping of the ball joint's three dofs [N m s/rad]
};

struct PhysicsFaults {
  BallPhysicsOverride ball[2];  ///< [0] X19 sensing ball, [1] X13 second ball
  /// contact_loss: force on the body's centre of mass along the wall normal, away from the wall
  /// [N]; 0 = none.
  double push_off_force_n = 0.0;
};

}  // namespace tacsim::faults
