#pragma once
// Isotropic dry friction of the trackball bearings (end_effector.ball_bearing_model: isotropic).
// MuJoCo's joint frictionloss acts on each of a ball joint's three degrees of freedom, whose axes
// are the ball's own: its torque is not opposite the ball's rotation unless that rotation lies on
// one of them. A ball in a cup of support bearings feels a torque opposite its rotation relative
// to the plate whatever the axis; this applies that torque, -f w / max(|w|, w_s), as a
// generalized force on the ball dofs before each mj_step2. It is explicit, so below w_s the
// friction fades linearly to zero, and w_s is at least f dt / I of each ball (the rate the
// friction takes out of the ball alone in one step), or the step would overshoot and chatter.

#include <mujoco/mujoco.h>

#include <array>

namespace tacsim::sim {

class IsotropicBearingFriction {
 public:
  IsotropicBearingFriction() = default;
  /// `ball_dofs`: the first dof of each ball joint (-1: none); `smoothing_radps` > 0 (else
  /// std::invalid_argument), raised per ball to f dt / I where that is larger.
  IsotropicBearingFriction(const mjModel* m, std::array<int, 2> ball_dofs, double friction_nm,
                           double smoothing_radps);

  /// Writes the friction torque of the current relative rates (d->qvel) into d->qfrc_applied.
  void Apply(mjData* d) const;

  /// the rate below which ball i's friction fades (after the time-step floor)
  double smoothing_radps(int i) const { return smoothing_radps_[i]; }

 private:
  std::array<int, 2> ball_dofs_{-1, -1};
  double friction_nm_ = 0.0;
  std::array<double, 2> smoothing_radps_{1.0, 1.0};
  bool active_ = false;
};

}  // namespace tacsim::sim
