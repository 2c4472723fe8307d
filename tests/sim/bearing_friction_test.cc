// The two trackball bearing models on a free ball (no contact, no gravity) against the analytic
// Coulomb decay: the isotropic model slows the ball along its own rotation axis at f / I, the
// per-dof frictionloss slows each of the ball's own axes at f / I and so turns the axis.
#include "sim/bearing_friction.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "sim/mujoco_world.h"

namespace tacsim::sim {
namespace {

constexpr double kRadius = 0.0095;  // the X19
constexpr double kDensity = 1200.0;
constexpr double kFriction = 1e-4;  // the default end_effector.ball_bearing_friction_nm

std::string FreeBallXml(double frictionloss) {
  return "<mujoco><option timestep='0.001' gravity='0 0 0'/><worldbody><body name='ball'>"
         "<joint name='ball' type='ball' frictionloss='" +
         std::to_string(frictionloss) + "'/><geom type='sphere' size='" + std::to_string(kRadius) +
         "' density='" + std::to_string(kDensity) +
         "' contype='0' conaffinity='0'/></body></worldbody></mujoco>";
}

class FreeBall {
 public:
  explicit FreeBall(double frictionloss)
      : model_(LoadModelFromXml(FreeBallXml(frictionloss), "free ball")) {
    data_ = mj_makeData(model_);
  }
  ~FreeBall() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  mjModel* model() const { return model_; }
  mjData* data() const { return data_; }
  double inertia() const { return model_->body_inertia[3]; }
  Eigen::Vector3d rate() const {
    return Eigen::Vector3d(data_->qvel[0], data_->qvel[1], data_->qvel[2]);
  }

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

TEST(IsotropicBearingFriction, SlowsAFreeBallAlongItsOwnAxisAtFOverI) {
  FreeBall ball(0.0);
  const IsotropicBearingFriction friction(ball.model(), {0, -1}, kFriction, 0.5);
  const double inertia = ball.inertia();
  EXPECT_NEAR(inertia, 0.4 * kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 5), 1e-12)
      << "ball moment of inertia [kg m^2] against 2/5 m r^2";
  const Eigen::Vector3d w0(6.0, 3.0, -2.0);  // rad/s, 7 rad/s
  for (int k = 0; k < 3; ++k) ball.data()->qvel[k] = w0[k];
  const double decel = kFriction / inertia;  // rad/s^2
  const int steps = 5;                       // ~1.4 rad/s of the 7 at the default friction
  for (int i = 0; i < steps; ++i) {
    mj_step1(ball.model(), ball.data());
    friction.Apply(ball.data());
    mj_step2(ball.model(), ball.data());
  }
  const Eigen::Vector3d w = ball.rate();
  EXPECT_NEAR(w.norm(), w0.norm() - decel * 0.001 * steps, 1e-9)
      << "|w| [rad/s] after " << steps << " steps against |w0| - f t / I";
  EXPECT_LT(w.normalized().cross(w0.normalized()).norm(), 1e-12)
      << "sine of the angle the rotation axis turned";
}

TEST(IsotropicBearingFriction, BringsTheBallToRestWithoutChatter) {
  FreeBall ball(0.0);
  const IsotropicBearingFriction friction(ball.model(), {0, -1}, kFriction, 0.5);
  const Eigen::Vector3d w0(1.0, -0.5, 0.25);
  for (int k = 0; k < 3; ++k) ball.data()->qvel[k] = w0[k];
  double previous = w0.norm();
  for (int i = 0; i < 2000; ++i) {
    mj_step1(ball.model(), ball.data());
    friction.Apply(ball.data());
    mj_step2(ball.model(), ball.data());
    const Eigen::Vector3d w = ball.rate();
    ASSERT_LE(w.norm(), previous + 1e-15) << "|w| [rad/s] grew at step " << i;
    ASSERT_GE(w.dot(w0), 0.0) << "the rate reversed at step " << i;
    previous = w.norm();
  }
  EXPECT_LT(previous, 1e-3) << "|w| [rad/s] after 2 s";
}

TEST(IsotropicBearingFriction, SmoothingIsRaisedToTheStableFloorOfALightBall) {
  FreeBall ball(0.0);
  const IsotropicBearingFriction friction(ball.model(), {0, -1}, kFriction, 1e-3);
  EXPECT_NEAR(friction.smoothing_radps(0), kFriction * 0.001 / ball.inertia(), 1e-12)
      << "smoothing [rad/s] below f dt / I is raised to it";
  EXPECT_THROW(IsotropicBearingFriction(ball.model(), {0, -1}, kFriction, 0.0),
               std::invalid_argument);
}

// the contrast: MuJoCo's frictionloss acts per ball-fixed axis; where it saturates (a rate it
// cannot stop within its constraint time), each component slows at f / I, so the axis turns
// toward the largest component (why the per_dof model drives a spin in contact)
TEST(PerDofBearingFriction, SlowsEachBallAxisAtFOverIAndTurnsTheRotationAxis) {
  FreeBall ball(kFriction);
  const double decel = kFriction / ball.inertia();
  const Eigen::Vector3d w0(60.0, 30.0, -20.0);
  for (int k = 0; k < 3; ++k) ball.data()->qvel[k] = w0[k];
  const int steps = 5;
  for (int i = 0; i < steps; ++i) mj_step(ball.model(), ball.data());
  const Eigen::Vector3d w = ball.rate();
  for (int k = 0; k < 3; ++k) {
    const double expected = w0[k] - std::copysign(decel * 0.001 * steps, w0[k]);
    // MuJoCo's frictionloss is a soft constraint: within 5 % of the decrement
    EXPECT_NEAR(w[k], expected, 0.05 * decel * 0.001 * steps) << "w[" << k << "] [rad/s]";
  }
  EXPECT_GT(std::acos(w.normalized().dot(w0.normalized())), 0.01)
      << "the rotation axis [rad] should turn under per-axis friction";
}

}  // namespace
}  // namespace tacsim::sim
