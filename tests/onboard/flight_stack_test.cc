// The flight stack on its own, without the simulator: its configuration checks, and the position
// feedback it declares lost, against the timeout that flight_control.mocap_timeout_s states.

#include "onboard/flight_stack.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tacsim::onboard {
namespace {

TEST(FlightStack, RejectsAPlannerRateThatDoesNotDivideTheLoopRate) {
  FlightStackConfig config;
  config.mission.planner_rate_hz = 30.0;  // 1000 / 30 is no whole number of ticks
  EXPECT_THROW(FlightStack{config}, std::invalid_argument);
  config.mission.planner_rate_hz = 20.0;
  config.loop_rate_hz = 7;  // 1 MHz / 7 us is no whole microsecond
  EXPECT_THROW(FlightStack{config}, std::invalid_argument);
}

TEST(FlightStack, DeclaresTheMotionCaptureLostJustAfterItsTimeout) {
  FlightStackConfig config;
  const double timeout_s = config.flight_control.mocap_timeout_s;
  FlightStack stack(config);
  control::MissionSetup setup;
  setup.p_WO_approach_target = Eigen::Vector3d(0.0, 2.0, 1.0);
  stack.Arm(setup);
  SensorReadings latest;
  latest.mocap_body.t_us = 0;
  SensorFlags fresh;
  fresh.mocap_body = true;  // one pose at t = 0, then none
  const Tick last_fresh_tick = static_cast<Tick>(timeout_s * 1000.0);
  for (Tick tick = 0; tick <= last_fresh_tick + 1; ++tick) {
    const FlightStackOutput& out = stack.Step(tick, latest, fresh, /*mocap_link_up=*/true);
    fresh.mocap_body = false;
    const FeedbackLoss expected =
        tick <= last_fresh_tick ? FeedbackLoss::kNone : FeedbackLoss::kMocapTimeout;
    ASSERT_EQ(out.feedback_loss, expected)
        << "feedback loss at tick " << tick << " (mocap_timeout_s " << timeout_s << ")";
  }
  EXPECT_TRUE(stack.mission_started());
}

TEST(FlightStack, IgnoresThePoseOfALinkThatIsDown) {
  FlightStackConfig config;
  FlightStack stack(config);
  stack.Arm(control::MissionSetup{});
  SensorReadings latest;
  latest.mocap_body.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  SensorFlags fresh;
  fresh.mocap_body = true;
  stack.Step(0, latest, fresh, /*mocap_link_up=*/false);
  EXPECT_FALSE(stack.feedback_state().valid) << "a pose sent over a dead link reached the filter";
  stack.Step(1, latest, fresh, /*mocap_link_up=*/true);
  EXPECT_TRUE(stack.feedback_state().p_WB.isApprox(latest.mocap_body.p_W))
      << "feedback position " << stack.feedback_state().p_WB.transpose();
}

}  // namespace
}  // namespace tacsim::onboard
