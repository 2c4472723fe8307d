// The resets the mission's transitions rely on, each checked by its effect: the
// distance PID cleared when contact is lost, the trajectory clock held through
// LOST_CONTACT, the yaw law restarted from the re-approach heading at a regain,
// the contact detector's trackball origin and hold timer restarted at the
// approach (and after the approach turn), and Mission::Reset leaving nothing of
// a previous mission. Also the components' own Reset against a fresh object.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "control/contact_detector.h"
#include "control/distance_pid.h"
#include "control/mission.h"
#include "control/yaw_aligner.h"
#include "core/rotation.h"
#include "mission_fake_world.h"

namespace tacsim::control {
namespace {

using test::FakeWorld;

constexpr int64_t kTickUs = 50000;
const Eigen::Vector3d kStart(0.0, 0.0, 0.16);
const Eigen::Vector2d kWallPoint(0.0, 2.0);

struct Recorded {
  std::vector<MissionInputs> inputs;  ///< inputs[0] is the Reset sample
  std::vector<MissionOutput> outputs;
  MissionOutcome outcome = MissionOutcome::kInProgress;

  int FirstEvent(MissionEventType type) const {
    for (size_t i = 0; i < outputs.size(); ++i) {
      if (outputs[i].events.Contains(type)) return static_cast<int>(i);
    }
    return -1;
  }
};

MissionParams LineParams() {
  MissionParams p;
  p.distance_control = false;
  p.trajectory.type = "line";
  p.trajectory.length_m = 0.5;
  p.trajectory.speed_mps = 0.1;
  return p;
}

FakeWorld MakeWorld(double wall_yaw_deg) {
  return FakeWorld(EeGeometry{}, wall_yaw_deg * kDegToRad, kWallPoint, kStart, kPi);
}

MissionSetup ApproachSetup(const MissionParams& params) {
  return MakeApproachSetup(params, EeGeometry{}, kStart, kPi, kWallPoint, 0.0);
}

// Closed loop against the fake world. `tamper` may change the sensed inputs
// (inputs[k+1] is the k-th Step's); `stop` ends the flight early after a Step.
Recorded Fly(Mission* mission, const MissionParams& params, FakeWorld* world,
             const std::function<void(MissionInputs*)>& tamper = nullptr,
             const std::function<bool(const MissionOutput&)>& stop = nullptr) {
  Recorded r;
  r.inputs.push_back(world->Sense(0));
  mission->Reset(ApproachSetup(params), r.inputs[0]);
  for (int64_t t = kTickUs; t <= 300'000'000 && !mission->done(); t += kTickUs) {
    MissionInputs in = world->Sense(t);
    if (tamper) tamper(&in);
    r.inputs.push_back(in);
    r.outputs.push_back(mission->Step(in));
    world->Apply(r.outputs.back());
    if (stop && stop(r.outputs.back())) break;
  }
  r.outcome = mission->outcome();
  return r;
}

// The wall steps back `depth_m` from `after_us` after the first FOLLOW tick for
// `for_us`: a contact loss during the path. Fly's `stop` must be
// Watch(follow_start_us) (or call it).
void AddRecess(FakeWorld* world, const int64_t* follow_start_us, int64_t after_us, int64_t for_us,
               double depth_m) {
  world->recess = [follow_start_us, after_us, for_us, depth_m](int64_t t_us) {
    const int64_t since_us = *follow_start_us < 0 ? -1 : t_us - *follow_start_us;
    return since_us > after_us && since_us < after_us + for_us ? depth_m : 0.0;
  };
}

// Latches the time of the first FOLLOW tick; never stops the flight.
bool Watch(const MissionOutput& out, int64_t* follow_start_us) {
  if (*follow_start_us < 0 && out.state == MissionState::kFollow) *follow_start_us = out.t_us;
  return false;
}

// Distance control (Kd = 0: the first-order fake has no velocity state for D to
// act on).
MissionParams PidParams() {
  MissionParams p = LineParams();
  p.distance_control = true;
  p.pid_kd = 0.0;
  return p;
}

// Distance control on a lagging vehicle over a 5 mm bump, the wall stepping
// back 10 cm for 2 s 2 s into FOLLOW.
Recorded FlyPidLoss(Mission* mission, const MissionParams& params) {
  FakeWorld world = MakeWorld(0.0);
  world.lag = 0.05;
  world.profile = [](double along_m) { return along_m > 0.05 ? 0.005 : 0.0; };
  int64_t follow_start_us = -1;
  AddRecess(&world, &follow_start_us, 2'000'000, 2'000'000, 0.1);
  return Fly(mission, params, &world, nullptr,
             [&](const MissionOutput& out) { return Watch(out, &follow_start_us); });
}

TEST(MissionResetTest, LostContactEntryClearsTheDistancePid) {
  const MissionParams params = PidParams();
  Mission mission(params, EeGeometry{});
  const Recorded r = FlyPidLoss(&mission, params);
  const int lost = r.FirstEvent(MissionEventType::kContactLost);
  const int regained = r.FirstEvent(MissionEventType::kContactRegained);
  ASSERT_GT(lost, 0) << "no contact loss";
  ASSERT_GT(regained, lost) << "no regain";
  ASSERT_EQ(r.outputs[lost - 1].state, MissionState::kFollow) << "state before the loss";
  ASSERT_GT(std::abs(r.outputs[lost - 1].pid_offset_m), 1e-4)
      << "PID offset before the loss [m]: the test needs a PID with state to "
         "clear";
  ASSERT_LT(regained + 1, static_cast<int>(r.outputs.size()));
  for (int i = lost; i <= regained; ++i) {
    EXPECT_EQ(r.outputs[i].pid_offset_m, 0.0)
        << "PID offset [m] in LOST_CONTACT, " << i - lost << " ticks after the loss";
  }
  // the first PID update after the regain is a fresh PID's on the joint samples
  // since the loss: nothing of the integral or the velocity history from before
  // the loss
  DistancePid fresh(ToDistancePidParams(params));
  for (int i = lost; i <= regained + 1; ++i) fresh.ObserveJoint(r.inputs[i + 1].joint);
  const double expected_m = fresh.Update();
  ASSERT_EQ(r.outputs[regained + 1].state, MissionState::kFollow);
  EXPECT_EQ(r.outputs[regained + 1].pid_offset_m, expected_m)
      << "PID offset [m] at the first FOLLOW tick after the regain (a fresh "
         "PID gives "
      << expected_m << ")";
}

TEST(MissionResetTest, TrajectoryClockHoldsThroughLostContactAndResumesFromTheHeldTime) {
  const MissionParams params = LineParams();
  FakeWorld world = MakeWorld(0.0);
  int64_t follow_start_us = -1;
  AddRecess(&world, &follow_start_us, 2'000'000, 1'500'000, 0.05);
  Mission mission(params, EeGeometry{});
  const Recorded r = Fly(&mission, params, &world, nullptr,
                         [&](const MissionOutput& out) { return Watch(out, &follow_start_us); });
  ASSERT_EQ(r.outcome, MissionOutcome::kCompleted) << "mission outcome";
  ASSERT_GT(r.FirstEvent(MissionEventType::kContactLost), 0) << "no contact loss";
  double follow_s = 0.0;  // FOLLOW time after its first tick, paused outside FOLLOW
  for (size_t i = 1; i < r.outputs.size(); ++i) {
    const MissionOutput& out = r.outputs[i];
    const bool running =
        out.state == MissionState::kFollow && r.outputs[i - 1].state == MissionState::kFollow;
    if (running) follow_s += 0.05;
    if (out.state == MissionState::kDepart) break;
    EXPECT_NEAR(out.trajectory_time_s, follow_s, 1e-9)
        << "trajectory time [s] at t = " << 1e-6 * static_cast<double>(out.t_us) << " s ("
        << ToString(out.state) << ")";
  }
}

TEST(MissionResetTest, RegainRestartsTheYawLawFromTheReapproachHeading) {
  MissionParams params = LineParams();
  params.align_gate_deg = 1.0;  // the loss comes during the alignment
  FakeWorld world = MakeWorld(12.0);
  int64_t first_touch_us = -1;
  world.recess = [&world, &first_touch_us](int64_t t_us) {
    if (first_touch_us < 0 && world.touching()) first_touch_us = t_us;
    const int64_t since_us = first_touch_us < 0 ? -1 : t_us - first_touch_us;
    // the first stable contact comes 3 s after the first touch
    return since_us > 3'500'000 && since_us < 5'000'000 ? 0.05 : 0.0;
  };
  Mission mission(params, EeGeometry{});
  const Recorded r = Fly(&mission, params, &world);
  const int lost = r.FirstEvent(MissionEventType::kContactLost);
  const int regained = r.FirstEvent(MissionEventType::kContactRegained);
  ASSERT_GT(lost, 0) << "no contact loss";
  ASSERT_GT(regained, lost) << "no regain";
  const double turned_rad =
      WrapAngle(r.outputs[regained].yaw_des_rad - r.outputs[lost].yaw_des_rad);
  ASSERT_GT(std::abs(turned_rad), 2.0 * kDegToRad)
      << "yaw turned in the re-approach [rad]: the test needs the heading to "
         "change";
  // after the regain the yaw law goes on from the heading that faced the wall:
  // one law step per tick at most, no jump back to the heading from before the
  // loss
  const double max_step_rad = params.align_rate_dps * kDegToRad * 0.05;
  for (size_t i = regained + 1; i < r.outputs.size(); ++i) {
    const MissionOutput& out = r.outputs[i];
    if (out.state != MissionState::kAlign && out.state != MissionState::kFollow) break;
    const double step_rad = WrapAngle(out.yaw_des_rad - r.outputs[i - 1].yaw_des_rad);
    EXPECT_LE(std::abs(step_rad), max_step_rad + 1e-12)
        << "yaw setpoint step [rad] " << i - regained << " ticks after the regain";
  }
}

TEST(MissionResetTest, ApproachStartZeroesTheTrackballForTheContactCondition) {
  const MissionParams params = LineParams();
  FakeWorld world = MakeWorld(0.0);
  Mission mission(params, EeGeometry{});
  // the ball rolled 0.14 m (1000 counts) during the take-off, after the mission
  // was armed
  const Recorded r =
      Fly(&mission, params, &world, [](MissionInputs* in) { in->trackball.counts_x += 1000; });
  const int contact = r.FirstEvent(MissionEventType::kContactDetected);
  ASSERT_GT(contact, 0) << "no stable contact";
  EXPECT_LT(r.inputs[contact + 1].joint.d_m, -params.contact_d_threshold_m)
      << "compression d [m] at the stable contact (the take-off roll counted "
         "as contact)";
  EXPECT_EQ(r.outcome, MissionOutcome::kCompleted) << "mission outcome";
}

TEST(MissionResetTest, ApproachTurnRestartsTheContactHoldTimer) {
  const MissionParams params = LineParams();
  FakeWorld world = MakeWorld(30.0);
  Mission mission(params, EeGeometry{});
  const Recorded r = Fly(&mission, params, &world);
  const int turn = r.FirstEvent(MissionEventType::kApproachTurn);
  const int contact = r.FirstEvent(MissionEventType::kContactDetected);
  ASSERT_GT(turn, 0) << "no approach turn";
  ASSERT_GT(contact, turn) << "no stable contact after the approach turn";
  // the approach restarts on the tick after the last turning one
  int restart = -1;
  for (int i = contact; i > turn; --i) {
    if (r.outputs[i - 1].yaw_rate_ff_radps != 0.0) {
      restart = i;
      break;
    }
  }
  ASSERT_GT(restart, turn) << "no turning tick between the turn event and the contact";
  const double held_s =
      1e-6 * static_cast<double>(r.outputs[contact].t_us - r.outputs[restart].t_us);
  EXPECT_GT(held_s, params.contact_hold_s)
      << "time [s] from the approach restart to the stable contact (the hold "
         "timer must restart)";
}

// Every field of two mission outputs, bit for bit.
void ExpectSameOutput(const MissionOutput& a, const MissionOutput& b, int tick) {
  SCOPED_TRACE("tick " + std::to_string(tick));
  EXPECT_EQ(a.t_us, b.t_us) << "t_us";
  EXPECT_EQ(a.state, b.state) << "state";
  EXPECT_EQ(a.p_WB_des, b.p_WB_des) << "p_WB_des";
  EXPECT_EQ(a.yaw_des_rad, b.yaw_des_rad) << "yaw_des_rad";
  EXPECT_EQ(a.v_WB_ff_mps, b.v_WB_ff_mps) << "v_WB_ff_mps";
  EXPECT_EQ(a.yaw_rate_ff_radps, b.yaw_rate_ff_radps) << "yaw_rate_ff_radps";
  EXPECT_EQ(a.in_contact, b.in_contact) << "in_contact";
  EXPECT_EQ(a.aligned, b.aligned) << "aligned";
  EXPECT_EQ(a.trajectory_active, b.trajectory_active) << "trajectory_active";
  EXPECT_EQ(a.odometry_valid, b.odometry_valid) << "odometry_valid";
  EXPECT_EQ(a.wall_frame_valid, b.wall_frame_valid) << "wall_frame_valid";
  EXPECT_EQ(a.t_contact_us, b.t_contact_us) << "t_contact_us";
  EXPECT_EQ(a.t_aligned_us, b.t_aligned_us) << "t_aligned_us";
  EXPECT_EQ(a.R_WS, b.R_WS) << "R_WS";
  EXPECT_EQ(a.p_WO_c, b.p_WO_c) << "p_WO_c";
  EXPECT_EQ(a.yaw_WS_rad, b.yaw_WS_rad) << "yaw_WS_rad";
  EXPECT_EQ(a.trajectory_time_s, b.trajectory_time_s) << "trajectory_time_s";
  EXPECT_EQ(a.p_SO_des, b.p_SO_des) << "p_SO_des";
  EXPECT_EQ(a.p_WO_des, b.p_WO_des) << "p_WO_des";
  EXPECT_EQ(a.pid_offset_m, b.pid_offset_m) << "pid_offset_m";
  EXPECT_EQ(a.normal_offset_m, b.normal_offset_m) << "normal_offset_m";
  ASSERT_EQ(a.events.size(), b.events.size()) << "number of events";
  for (int k = 0; k < a.events.size(); ++k) {
    EXPECT_EQ(a.events[k].t_us, b.events[k].t_us) << "event " << k << " t_us";
    EXPECT_EQ(a.events[k].type, b.events[k].type) << "event " << k << " type";
    EXPECT_EQ(a.events[k].from, b.events[k].from) << "event " << k << " from";
    EXPECT_EQ(a.events[k].to, b.events[k].to) << "event " << k << " to";
  }
}

TEST(MissionResetTest, ResetArmsASecondMissionWithNothingLeftOfTheFirst) {
  const MissionParams params = PidParams();
  // the reference: a fresh mission over a bump with a contact loss, distance
  // control on
  Mission fresh(params, EeGeometry{});
  const Recorded reference = FlyPidLoss(&fresh, params);
  ASSERT_EQ(reference.outcome, MissionOutcome::kCompleted) << "reference mission outcome";
  ASSERT_GT(reference.FirstEvent(MissionEventType::kContactLost), 0) << "reference: no loss";

  // the reused mission first flies against a 30 deg wall (approach turn), loses
  // contact in FOLLOW, regains it and is stopped 2 s later, its PID, yaw law
  // and detector all wound up
  Mission reused(params, EeGeometry{});
  FakeWorld world = MakeWorld(30.0);
  world.lag = 0.05;
  int64_t follow_start_us = -1;
  AddRecess(&world, &follow_start_us, 1'000'000, 2'000'000, 0.1);
  bool regained = false;
  int follow_ticks = 0;
  const Recorded first = Fly(&reused, params, &world, nullptr, [&](const MissionOutput& out) {
    Watch(out, &follow_start_us);
    regained = regained || out.events.Contains(MissionEventType::kContactRegained);
    if (regained && out.state == MissionState::kFollow) ++follow_ticks;
    return follow_ticks > 40;
  });
  ASSERT_EQ(reused.state(), MissionState::kFollow) << "first mission's last state";
  ASSERT_GT(first.FirstEvent(MissionEventType::kApproachTurn), 0) << "first mission: no turn";
  ASSERT_GT(first.FirstEvent(MissionEventType::kContactRegained), 0) << "first mission: no regain";
  ASSERT_NE(reused.last_output().pid_offset_m, 0.0) << "first mission's last PID offset [m]";

  // the same inputs as the fresh mission's, open loop: the outputs must match
  // bit for bit
  reused.Reset(ApproachSetup(params), reference.inputs[0]);
  for (size_t i = 0; i < reference.outputs.size(); ++i) {
    const MissionOutput out = reused.Step(reference.inputs[i + 1]);
    ExpectSameOutput(out, reference.outputs[i], static_cast<int>(i));
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_EQ(reused.outcome(), reference.outcome) << "outcome of the second mission";
}

TEST(MissionResetTest, ResetOutputMatchesAFreshMissionsResetOutput) {
  const MissionParams params = LineParams();
  Mission fresh(params, EeGeometry{});
  Mission reused(params, EeGeometry{});
  FakeWorld world = MakeWorld(0.0);
  Fly(&reused, params, &world);  // a whole mission first
  FakeWorld world2 = MakeWorld(0.0);
  const MissionInputs initial = world2.Sense(0);
  fresh.Reset(ApproachSetup(params), initial);
  reused.Reset(ApproachSetup(params), initial);
  ExpectSameOutput(reused.last_output(), fresh.last_output(), -1);
  EXPECT_EQ(reused.outcome(), MissionOutcome::kInProgress) << "outcome after Reset";
  EXPECT_FALSE(reused.ContactStartedThisTick()) << "contact started after Reset";
}

// --- the components' Reset against a fresh object
// -----------------------------------------------

JointSample Joint(int64_t t_us, double d_m, double d_vel_mps = 0.0) {
  JointSample j;
  j.t_us = t_us;
  j.d_m = d_m;
  j.d_vel_mps = d_vel_mps;
  return j;
}

TrackballSample Ball(int64_t t_us, int64_t x, int64_t z) {
  TrackballSample b;
  b.t_us = t_us;
  b.counts_x = x;
  b.counts_z = z;
  return b;
}

TEST(ComponentResetTest, DistancePidResetEqualsAFreshPid) {
  const DistancePidParams params;
  DistancePid used(params);
  for (int i = 0; i < 40; ++i) {
    used.ObserveJoint(Joint(i * kTickUs, -0.001 - 0.0001 * i, 0.01 * (i % 3)));
    used.Update();
  }
  ASSERT_NE(used.integral_term_m(), 0.0) << "integral term before Reset [m]";
  used.Reset();
  DistancePid fresh(params);
  EXPECT_EQ(used.offset_m(), fresh.offset_m()) << "PID offset after Reset [m]";
  EXPECT_EQ(used.error_m(), fresh.error_m()) << "PID error after Reset [m]";
  EXPECT_EQ(used.integral_term_m(), fresh.integral_term_m()) << "PID integral term after Reset [m]";
  EXPECT_EQ(used.mean_velocity_mps(), fresh.mean_velocity_mps())
      << "PID mean velocity after Reset [m/s]";
  // the sample time of the last observation is forgotten too: the same t_us
  // enters the history
  for (int i = 0; i < 5; ++i) {
    const JointSample j = Joint(39 * kTickUs, -0.004, 0.02 * i);
    used.ObserveJoint(j);
    fresh.ObserveJoint(j);
    EXPECT_EQ(used.Update(), fresh.Update()) << "PID offset [m], update " << i << " after Reset";
    EXPECT_EQ(used.mean_velocity_mps(), fresh.mean_velocity_mps())
        << "PID mean velocity [m/s], update " << i << " after Reset";
  }
}

TEST(ComponentResetTest, ContactDetectorResetEqualsAFreshDetector) {
  ContactDetectorParams params;
  params.k_m_per_count = kPi * 0.019 / 425.0;
  ContactDetector used(params);
  used.Reset(Ball(0, 0, 0));
  int64_t t = 0;
  // stable contact, loss, then half a regain streak
  for (int i = 0; i < 70; ++i, t += kTickUs) used.Update(t, Joint(t, -0.002), Ball(t, 10 * i, 0));
  ASSERT_TRUE(used.in_contact()) << "detector in contact";
  for (int i = 0; i < 12; ++i, t += kTickUs) used.Update(t, Joint(t, 0.0), Ball(t, 700, 0));
  ASSERT_EQ(used.phase(), ContactPhase::kLost) << "detector phase after the loss";
  for (int i = 0; i < 3; ++i, t += kTickUs) used.Update(t, Joint(t, -0.002), Ball(t, 700, 0));
  const TrackballSample origin = Ball(t, 700, 0);
  used.Reset(origin);
  ContactDetector fresh(params);
  fresh.Reset(origin);
  EXPECT_EQ(used.phase(), fresh.phase()) << "detector phase after Reset";
  EXPECT_EQ(used.condition(), fresh.condition()) << "contact condition after Reset";
  EXPECT_EQ(used.trackball_displacement_m(), fresh.trackball_displacement_m())
      << "trackball displacement after Reset [m]";
  for (int i = 0; i < 120; ++i, t += kTickUs) {
    const JointSample j = Joint(t, i < 20 ? 0.0 : -0.002);
    const TrackballSample b = Ball(t, 700 + (i > 90 ? 5 * i : 0), 0);
    EXPECT_EQ(used.Update(t, j, b), fresh.Update(t, j, b)) << "contact event, tick " << i;
    EXPECT_EQ(used.phase(), fresh.phase()) << "detector phase, tick " << i;
    EXPECT_EQ(used.trackball_displacement_m(), fresh.trackball_displacement_m())
        << "trackball displacement [m], tick " << i;
  }
}

TEST(ComponentResetTest, ContactDetectorRegainHoldCountsFromTheFirstPressedTickAfterTheLoss) {
  ContactDetectorParams params;
  ContactDetector detector(params);
  detector.Reset(Ball(0, 0, 0));
  int64_t t = 0;
  for (int i = 0; i < 70; ++i, t += kTickUs) detector.Update(t, Joint(t, -0.002), Ball(t, 0, 0));
  ASSERT_TRUE(detector.in_contact());
  // released: lost once lost_s passed without evidence
  int64_t lost_us = -1;
  for (int i = 0; i < 20 && lost_us < 0; ++i, t += kTickUs) {
    if (detector.Update(t, Joint(t, 0.0), Ball(t, 0, 0)) == ContactEvent::kContactLost) {
      lost_us = t;
    }
  }
  ASSERT_GE(lost_us, 0) << "no loss";
  // pressed again at once: the regain needs regain_hold_s of its own
  const int64_t pressed_us = t;
  int64_t regained_us = -1;
  for (int i = 0; i < 40 && regained_us < 0; ++i, t += kTickUs) {
    if (detector.Update(t, Joint(t, -0.002), Ball(t, 0, 0)) == ContactEvent::kContactRegained) {
      regained_us = t;
    }
  }
  ASSERT_GE(regained_us, 0) << "no regain";
  EXPECT_GT(regained_us - pressed_us, static_cast<int64_t>(params.regain_hold_s * 1e6))
      << "regain hold [us] after the first pressed tick";
  EXPECT_LE(regained_us - pressed_us, static_cast<int64_t>(params.regain_hold_s * 1e6) + kTickUs)
      << "regain hold [us] after the first pressed tick";
}

TEST(ComponentResetTest, YawAlignerResetEqualsAFreshAlignerStartedThere) {
  const YawAlignerParams params;
  YawAligner used(params);
  used.Reset(0.3);
  for (int i = 0; i < 30; ++i) used.Step(0.1);
  ASSERT_NE(used.last_increment_rad(), 0.0);
  used.Reset(-1.2);
  YawAligner fresh(params);
  fresh.Reset(-1.2);
  EXPECT_EQ(used.gamma_des_rad(), fresh.gamma_des_rad()) << "gamma_des after Reset [rad]";
  EXPECT_EQ(used.last_increment_rad(), fresh.last_increment_rad())
      << "last yaw increment after Reset [rad]";
}

}  // namespace
}  // namespace tacsim::control
