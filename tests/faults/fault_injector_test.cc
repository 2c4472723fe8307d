// Unit: the fault schedule (windows, transitions, flags), the per-sample draws (rates, the ticks
// they are drawn on, determinism per seed, stream independence) and what each type asks of the
// sensors and the physics.
#include "faults/fault_injector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace tacsim::faults {
namespace {

constexpr int64_t kRateHz = 1000;

FaultSpec Spec(const std::string& type, double start_s = 0.0, double end_s = -1.0,
               double probability = 1.0) {
  FaultSpec spec;
  spec.type = type;
  spec.start_s = start_s;
  spec.end_s = end_s;
  spec.probability = probability;
  return spec;
}

// the sensor schedules of the default scenario: trackball 20 Hz, joints 25 Hz
SampleSchedule Due(Tick tick) { return {tick % 50 == 0, tick % 40 == 0}; }

TEST(FaultInjector, WindowOpensAndClosesOnTheTickClockWithOneTransitionEach) {
  FaultInjector injector({Spec("slip", 1.0, 2.5)}, kRateHz, 1);
  std::vector<Tick> starts, stops;
  for (Tick tick = 0; tick < 4000; ++tick) {
    injector.Update(tick, Due(tick));
    for (int k = 0; k < injector.transition_count(); ++k) {
      (injector.transition(k).started ? starts : stops).push_back(tick);
    }
    const bool inside = tick >= 1000 && tick < 2500;
    EXPECT_EQ(injector.active_flags(), inside ? 1u : 0u) << "tick " << tick;
    // severity 0.5: no traction for the first 0.1 s of every 0.2 s from the window start
    const bool lost = inside && (tick - 1000) % 200 < 100;
    EXPECT_EQ(injector.physics_faults().ball[0].active, lost) << "tick " << tick;
  }
  EXPECT_EQ(starts, std::vector<Tick>{1000});
  EXPECT_EQ(stops, std::vector<Tick>{2500});
}

TEST(FaultInjector, AnchoredWindowCountsFromItsEventAndStaysClosedBeforeIt) {
  FaultSpec at_contact = Spec("slip", 0.5, 1.5);
  at_contact.anchor = "contact";
  FaultSpec at_path = Spec("tick_loss", 0.0, -1.0);
  at_path.anchor = "path_start";
  FaultInjector injector({at_contact, at_path}, kRateHz, 1);
  const Tick contact_tick = 1700, path_tick = 3000;
  for (Tick tick = 0; tick < 5000; ++tick) {
    injector.Update(tick, Due(tick));
    const bool slip_open = tick >= contact_tick + 500 && tick < contact_tick + 1500;
    const bool loss_open = tick >= path_tick;
    EXPECT_EQ(injector.active_flags(), (slip_open ? 1u : 0u) | (loss_open ? 2u : 0u))
        << "tick " << tick << ": slip window is [contact + 0.5 s, contact + 1.5 s), tick loss "
        << "from the path start on";
    // the events are reported after the tick's Update, as Simulation::Step does
    if (tick == contact_tick) injector.MarkAnchor(FaultAnchor::kContact, tick);
    if (tick == path_tick - 1) injector.MarkAnchor(FaultAnchor::kPathStart, tick + 1);
    // a later report of the same event does not move the window
    if (tick == contact_tick + 200) injector.MarkAnchor(FaultAnchor::kContact, tick);
  }
}

TEST(FaultInjector, WindowAnchoredToAnEventThatNeverHappensNeverOpens) {
  FaultSpec spec = Spec("slip", 0.0, -1.0);
  spec.anchor = "path_start";
  FaultInjector injector({spec}, kRateHz, 1);
  for (Tick tick = 0; tick < 3000; ++tick) {
    injector.Update(tick, Due(tick));
    ASSERT_EQ(injector.active_flags(), 0u) << "tick " << tick;
  }
  injector.Reset();
  injector.MarkAnchor(FaultAnchor::kPathStart, 10);
  injector.Update(10, Due(10));
  EXPECT_EQ(injector.active_flags(), 1u) << "opens at its anchor";
  injector.Reset();
  injector.Update(11, Due(11));
  EXPECT_EQ(injector.active_flags(), 0u) << "Reset forgets the anchors";
}

TEST(FaultInjector, OpenWindowStopsAtStopAllAndFlagsUseOneBitPerFault) {
  FaultInjector injector({Spec("sensor_bias", 0.0), Spec("tick_loss", 0.5, -1.0, 0.0)}, kRateHz, 1);
  injector.Update(0, Due(0));
  EXPECT_EQ(injector.active_flags(), 1u);
  injector.Update(500, Due(500));
  EXPECT_EQ(injector.active_flags(), 3u);
  injector.StopAll();
  ASSERT_EQ(injector.transition_count(), 2);
  EXPECT_FALSE(injector.transition(0).started);
  EXPECT_EQ(injector.transition(1).index, 1);
  EXPECT_EQ(injector.active_flags(), 0u);
}

TEST(FaultInjector, TickLossHitsItsShareOfPhysicsSteps) {
  FaultInjector injector({Spec("tick_loss", 0.0, -1.0, 0.1)}, kRateHz, 7);
  int lost = 0;
  constexpr int kTicks = 100000;
  for (Tick tick = 0; tick < kTicks; ++tick) {
    injector.Update(tick, Due(tick));
    const double scale = injector.sensor_faults().trackball[0].increment_scale;
    EXPECT_TRUE(scale == 0.0 || scale == 1.0);
    lost += scale == 0.0 ? 1 : 0;
    // tick loss never suppresses a sample or touches the second ball
    EXPECT_FALSE(injector.sensor_faults().trackball[0].drop_sample);
    EXPECT_EQ(injector.sensor_faults().trackball[1].increment_scale, 1.0);
  }
  EXPECT_NEAR(static_cast<double>(lost) / kTicks, 0.1, 0.005);
  EXPECT_EQ(injector.hits(0), lost);
}

TEST(FaultInjector, SampleDropIsDrawnOnlyOnTrackballTicks) {
  FaultInjector injector({Spec("sample_drop", 0.0, -1.0, 0.1)}, kRateHz, 7);
  int dropped = 0, samples = 0;
  for (Tick tick = 0; tick < 200000; ++tick) {
    const SampleSchedule due = Due(tick);
    injector.Update(tick, due);
    const bool drop = injector.sensor_faults().trackball[0].drop_sample;
    if (!due.trackball_due) {
      EXPECT_FALSE(drop) << "tick " << tick;
    }
    samples += due.trackball_due ? 1 : 0;
    dropped += drop ? 1 : 0;
    // a dropped sample loses no counts: the increments keep accumulating
    EXPECT_EQ(injector.sensor_faults().trackball[0].increment_scale, 1.0);
  }
  EXPECT_NEAR(static_cast<double>(dropped) / samples, 0.1, 0.015);
}

TEST(FaultInjector, EncoderReadFailureIsDrawnOnlyOnJointTicks) {
  FaultInjector injector({Spec("encoder_read_failure", 0.0, -1.0, 0.2)}, kRateHz, 3);
  int failed = 0, messages = 0;
  for (Tick tick = 0; tick < 100000; ++tick) {
    const SampleSchedule due = Due(tick);
    injector.Update(tick, due);
    const bool failure = injector.sensor_faults().joints.rotary_read_failure;
    if (!due.joints_due) {
      EXPECT_FALSE(failure) << "tick " << tick;
    }
    messages += due.joints_due ? 1 : 0;
    failed += failure ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(failed) / messages, 0.2, 0.02);
}

TEST(FaultInjector, SensorBiasSetsThePhiOffsetAndTheScaleError) {
  FaultSpec bias = Spec("sensor_bias", 0.0);
  bias.phi_bias_deg = 2.0;
  bias.k_scale_error = 0.05;
  FaultInjector injector({bias}, kRateHz, 1);
  injector.Update(0, Due(0));
  EXPECT_NEAR(injector.sensor_faults().ee_imu.phi_bias_rad, 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(injector.sensor_faults().trackball[0].increment_scale, 1.05);
  EXPECT_EQ(injector.sensor_faults().body_imu.phi_bias_rad, 0.0);
}

TEST(FaultInjector, ContactLossAsksForThePushOffForce) {
  FaultSpec loss = Spec("contact_loss", 1.0, 2.0);
  loss.push_force_n = 5.0;
  FaultInjector injector({loss}, kRateHz, 1);
  injector.Update(999, Due(999));
  EXPECT_EQ(injector.physics_faults().push_off_force_n, 0.0);
  injector.Update(1000, Due(1000));
  EXPECT_EQ(injector.physics_faults().push_off_force_n, 5.0);
  injector.Update(2000, Due(2000));
  EXPECT_EQ(injector.physics_faults().push_off_force_n, 0.0);
}

TEST(FaultInjector, MocapDropoutSilencesBodyAndWallMarkersForItsWindowOnly) {
  FaultInjector injector({Spec("mocap_dropout", 1.0, 1.5)}, kRateHz, 1);
  for (Tick tick = 0; tick < 2000; ++tick) {
    injector.Update(tick, Due(tick));
    const bool inside = tick >= 1000 && tick < 1500;
    const sensors::SensorFaults& faults = injector.sensor_faults();
    EXPECT_EQ(faults.mocap_body.link_down, inside) << "body markers at tick " << tick;
    EXPECT_EQ(faults.mocap_wall.link_down, inside) << "wall markers at tick " << tick;
    EXPECT_FALSE(faults.mocap_body.drop_sample) << "the mocap system still records the body";
    EXPECT_FALSE(faults.trackball[0].drop_sample) << "the trackball is untouched";
    EXPECT_FALSE(faults.body_imu.drop_sample) << "the IMU is untouched";
  }
}

TEST(FaultInjector, SlipLosesTractionForItsShareOfEveryPeriodAndBrakesTheBall) {
  for (double severity : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    FaultSpec slip = Spec("slip", 0.3, 2.3);
    slip.severity = severity;
    FaultInjector injector({slip}, kRateHz, 1);
    int lost_ticks = 0;
    for (Tick tick = 0; tick < 3000; ++tick) {
      injector.Update(tick, Due(tick));
      const BallPhysicsOverride& ball = injector.physics_faults().ball[0];
      if (ball.active) {
        ++lost_ticks;
        EXPECT_EQ(ball.friction, 0.0) << "no traction while slipping";
        EXPECT_EQ(ball.damping_nmspr, kSlipBrakeNmspr) << "the housing holds the ball";
        EXPECT_GE(tick, 300);
        EXPECT_LT(tick, 2300);
      }
      EXPECT_FALSE(injector.physics_faults().ball[1].active) << "x19 only by default";
    }
    EXPECT_EQ(lost_ticks, std::lround(2000 * severity)) << "share of the window without traction";
  }
}

TEST(FaultInjector, SlipActsOnTheBallsItNames) {
  for (const char* name : {"x19", "x13", "both"}) {
    FaultSpec slip = Spec("slip");
    slip.severity = 1.0;
    slip.ball = name;
    FaultInjector injector({slip}, kRateHz, 1);
    injector.Update(0, Due(0));
    const std::string ball = name;
    EXPECT_EQ(injector.physics_faults().ball[0].active, ball != "x13") << ball;
    EXPECT_EQ(injector.physics_faults().ball[1].active, ball != "x19") << ball;
  }
  FaultSpec bad = Spec("slip");
  bad.ball = "x21";
  EXPECT_THROW(FaultInjector({bad}, kRateHz, 1), std::invalid_argument);
}

TEST(FaultInjector, StrongestOverlappingSlipOfABallWins) {
  FaultSpec weak = Spec("slip", 0.0, 2.0);
  weak.severity = 0.2;
  FaultSpec strong = Spec("slip", 1.0, 3.0);
  strong.severity = 0.8;
  FaultSpec other_ball = Spec("slip", 0.0, 3.0);
  other_ball.severity = 0.1;
  other_ball.ball = "x13";
  FaultInjector injector({weak, strong, other_ball}, kRateHz, 1);
  int lost_x19 = 0, lost_x13 = 0;
  for (Tick tick = 0; tick < 3000; ++tick) {
    injector.Update(tick, Due(tick));
    if (tick >= 1000 && tick < 2000) lost_x19 += injector.physics_faults().ball[0].active;
    lost_x13 += injector.physics_faults().ball[1].active;
  }
  EXPECT_EQ(lost_x19, 800) << "0.8 wins over 0.2 where they overlap";
  EXPECT_EQ(lost_x13, 300) << "the x13 window keeps its own severity";
}

TEST(FaultInjector, DescribesSlipWithItsBallAndPeriod) {
  FaultSpec slip = Spec("slip");
  slip.severity = 0.3;
  slip.ball = "both";
  FaultInjector injector({slip}, kRateHz, 1);
  injector.Update(0, Due(0));
  ASSERT_EQ(injector.transition_count(), 1);
  EXPECT_EQ(injector.Describe(injector.transition(0)),
            "faults[0] slip severity=0.3 ball=both period_s=0.2");
}

std::vector<Tick> HitTicks(const std::vector<FaultSpec>& specs, uint64_t seed, int index) {
  FaultInjector injector(specs, kRateHz, seed);
  std::vector<Tick> hits;
  int64_t last = 0;
  for (Tick tick = 0; tick < 20000; ++tick) {
    injector.Update(tick, Due(tick));
    if (injector.hits(index) != last) hits.push_back(tick);
    last = injector.hits(index);
  }
  return hits;
}

TEST(FaultInjector, DrawsAreDeterministicPerSeedAndDifferAcrossSeeds) {
  const std::vector<FaultSpec> specs = {Spec("tick_loss", 0.0, -1.0, 0.05),
                                        Spec("encoder_read_failure", 0.0, -1.0, 0.1)};
  EXPECT_EQ(HitTicks(specs, 11, 0), HitTicks(specs, 11, 0));
  EXPECT_EQ(HitTicks(specs, 11, 1), HitTicks(specs, 11, 1));
  EXPECT_NE(HitTicks(specs, 11, 0), HitTicks(specs, 12, 0));
  EXPECT_NE(HitTicks(specs, 11, 1), HitTicks(specs, 12, 1));
}

TEST(FaultInjector, EachFaultHasItsOwnStream) {
  // fault 1's draws do not depend on fault 0's probability
  const std::vector<Tick> alone =
      HitTicks({Spec("tick_loss", 0.0, -1.0, 0.5), Spec("sample_drop", 0.0, -1.0, 0.3)}, 5, 1);
  const std::vector<Tick> other =
      HitTicks({Spec("tick_loss", 0.0, -1.0, 0.01), Spec("sample_drop", 0.0, -1.0, 0.3)}, 5, 1);
  EXPECT_EQ(alone, other);
}

TEST(FaultInjector, ResetRestartsTheStreams) {
  FaultInjector injector({Spec("tick_loss", 0.0, -1.0, 0.3)}, kRateHz, 9);
  for (Tick tick = 0; tick < 1000; ++tick) injector.Update(tick, Due(tick));
  const int64_t first = injector.hits(0);
  injector.Reset();
  for (Tick tick = 0; tick < 1000; ++tick) injector.Update(tick, Due(tick));
  EXPECT_EQ(injector.hits(0), first);
}

TEST(FaultInjector, DescribesTransitionsForEvents) {
  FaultInjector injector({Spec("sample_drop", 0.0, 0.2, 1.0)}, kRateHz, 1);
  injector.Update(0, Due(0));
  ASSERT_EQ(injector.transition_count(), 1);
  EXPECT_EQ(injector.Describe(injector.transition(0)), "faults[0] sample_drop probability=1");
  for (Tick tick = 1; tick <= 200; ++tick) injector.Update(tick, Due(tick));
  ASSERT_EQ(injector.transition_count(), 1);
  EXPECT_EQ(injector.Describe(injector.transition(0)), "faults[0] sample_drop hits=4");
}

TEST(FaultInjector, RejectsUnknownAnchors) {
  FaultSpec spec = Spec("slip");
  spec.anchor = "landing";
  EXPECT_THROW(FaultInjector({spec}, kRateHz, 1), std::invalid_argument);
}

TEST(FaultInjector, RejectsUnknownTypesAndTooManyFaults) {
  EXPECT_THROW(FaultInjector({Spec("gremlins")}, kRateHz, 1), std::invalid_argument);
  EXPECT_THROW(FaultInjector(std::vector<FaultSpec>(33, Spec("slip")), kRateHz, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace tacsim::faults
