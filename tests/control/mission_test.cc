#include "control/mission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/turn_clearance.h"
#include "core/rotation.h"
#include "core/vehicle_outline.h"
#include "mission_fake_world.h"

namespace tacsim::control {
namespace {

using test::FakeWorld;

constexpr int64_t kTickUs = 50000;
const Eigen::Vector3d kStart(0.0, 0.0, 0.16);  // body origin on the ground
const Eigen::Vector2d kWallPoint(0.0, 2.0);

// One recorded tick.
struct Tick {
  MissionOutput out;
  double d_m = 0.0;
  double theta_rad = 0.0;
  Eigen::Vector3d tip_S = Eigen::Vector3d::Zero();  ///< true tip in the true wall frame
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  bool contact_started = false;
};

struct Flight {
  std::vector<Tick> ticks;
  std::vector<MissionEvent> events;
  MissionOutcome outcome = MissionOutcome::kInProgress;

  std::vector<MissionState> StateChanges() const {
    std::vector<MissionState> states;
    for (const MissionEvent& e : events) {
      if (e.type == MissionEventType::kStateChanged) states.push_back(e.to);
    }
    return states;
  }
  int Count(MissionEventType type) const {
    return static_cast<int>(std::count_if(events.begin(), events.end(),
                                          [&](const MissionEvent& e) { return e.type == type; }));
  }
  const MissionEvent* First(MissionEventType type) const {
    for (const MissionEvent& e : events) {
      if (e.type == type) return &e;
    }
    return nullptr;
  }
  int IndexAt(int64_t t_us) const {
    for (size_t i = 0; i < ticks.size(); ++i) {
      if (ticks[i].out.t_us == t_us) return static_cast<int>(i);
    }
    return -1;
  }
};

MissionParams BaseParams() {
  MissionParams p;
  p.distance_control = false;  // an instantly following vehicle cannot close the PID loop
  p.trajectory.type = "line";
  p.trajectory.length_m = 0.3;
  p.trajectory.speed_mps = 0.1;
  return p;
}

Flight Fly(const MissionParams& params, FakeWorld* world, double max_s = 300.0) {
  const EeGeometry geometry;
  Mission mission(params, geometry);
  const MissionSetup setup =
      MakeApproachSetup(params, geometry, kStart, kPi, kWallPoint, /*expected_wall_yaw_rad=*/0.0);
  mission.Reset(setup, world->Sense(0));
  Flight flight;
  for (int64_t t = kTickUs; t <= static_cast<int64_t>(max_s * 1e6) && !mission.done();
       t += kTickUs) {
    const MissionInputs in = world->Sense(t);
    Tick tick;
    tick.out = mission.Step(in);
    tick.contact_started = mission.ContactStartedThisTick();
    tick.d_m = in.joint.d_m;
    tick.theta_rad = in.joint.theta_rad;
    tick.tip_S = world->InTrueWall(world->TipW());
    tick.p_WB = in.body.p_W;
    for (const MissionEvent& e : tick.out.events) flight.events.push_back(e);
    flight.ticks.push_back(tick);
    world->Apply(tick.out);
  }
  flight.outcome = mission.outcome();
  return flight;
}

FakeWorld MakeWorld(double wall_yaw_deg) {
  return FakeWorld(EeGeometry{}, wall_yaw_deg * kDegToRad, kWallPoint, kStart, kPi);
}

std::string Names(const std::vector<MissionState>& states) {
  std::string s;
  for (MissionState state : states) s += std::string(ToString(state)) + " ";
  return s;
}

TEST(MissionTest, NominalFlightPassesEveryStateInOrderAndReachesDone) {
  FakeWorld world = MakeWorld(10.0);
  const Flight flight = Fly(BaseParams(), &world);
  ASSERT_FALSE(flight.ticks.empty());
  EXPECT_EQ(flight.ticks.back().out.state, MissionState::kDone) << "mission did not finish";
  const std::vector<MissionState> expected = {
      MissionState::kTakeoff, MissionState::kApproach, MissionState::kContact, MissionState::kAlign,
      MissionState::kFollow,  MissionState::kDepart,   MissionState::kLand,    MissionState::kDone};
  EXPECT_EQ(flight.StateChanges(), expected) << "state sequence: " << Names(flight.StateChanges());
  EXPECT_EQ(flight.Count(MissionEventType::kContactDetected), 1) << "contact events";
  EXPECT_EQ(flight.Count(MissionEventType::kAligned), 1) << "aligned events";
  EXPECT_EQ(flight.Count(MissionEventType::kTrajectoryStarted), 1) << "trajectory starts";
  EXPECT_EQ(flight.Count(MissionEventType::kTrajectoryFinished), 1) << "trajectory ends";
  EXPECT_EQ(flight.Count(MissionEventType::kContactLost), 0) << "unexpected contact loss";
  EXPECT_EQ(flight.outcome, MissionOutcome::kCompleted) << "mission outcome";

  // t_c: the first tick past 3 s of |d| > 1 mm, flagged to the estimator on that tick only
  const MissionEvent* contact = flight.First(MissionEventType::kContactDetected);
  ASSERT_NE(contact, nullptr);
  int first_pressed = -1;
  int started_ticks = 0;
  for (size_t i = 0; i < flight.ticks.size(); ++i) {
    if (first_pressed < 0 && std::abs(flight.ticks[i].d_m) > 0.001) first_pressed = i;
    if (flight.ticks[i].contact_started) {
      ++started_ticks;
      EXPECT_EQ(flight.ticks[i].out.t_us, contact->t_us) << "ContactStartedThisTick tick";
      EXPECT_EQ(flight.ticks[i].out.t_contact_us, contact->t_us) << "t_c in the output";
    }
  }
  EXPECT_EQ(started_ticks, 1) << "ContactStartedThisTick true on exactly one tick";
  ASSERT_GE(first_pressed, 0);
  EXPECT_EQ(contact->t_us - flight.ticks[first_pressed].out.t_us, 3050000)
      << "stable-contact hold (3 s, detected on the next 20 Hz tick)";

  // wall frame estimate (eqs 8-10): the true frame, the origin on the true surface
  const MissionOutput& at_contact = flight.ticks[flight.IndexAt(contact->t_us)].out;
  EXPECT_TRUE(at_contact.wall_frame_valid);
  EXPECT_NEAR(WrapAngle(at_contact.yaw_WS_rad - (kPi + 10.0 * kDegToRad)), 0.0, 1e-9)
      << "estimated wall yaw";
  EXPECT_NEAR(world.InTrueWall(at_contact.p_WO_c).y(), 0.0, 1e-9)
      << "p_WO(t_c) off the true wall surface";

  // take-off and approach at the approach yaw; the alignment turned the body toward the wall
  double max_follow_error_m = 0.0;
  double min_follow_compression_m = 1.0;
  int follow_ticks = 0;
  const Tick* last_follow = nullptr;
  for (const Tick& tick : flight.ticks) {
    if (tick.out.state == MissionState::kTakeoff || tick.out.state == MissionState::kApproach) {
      EXPECT_NEAR(WrapAngle(tick.out.yaw_des_rad - kPi), 0.0, 1e-12) << "approach yaw";
    }
    if (tick.out.state == MissionState::kFollow) {
      max_follow_error_m = std::max(max_follow_error_m, std::abs(tick.d_m + 0.003));
      min_follow_compression_m = std::min(min_follow_compression_m, -tick.d_m);
      EXPECT_TRUE(tick.out.trajectory_active && tick.out.odometry_valid && tick.out.aligned);
      EXPECT_NEAR(tick.out.trajectory_time_s, 0.05 * follow_ticks, 1e-9)
          << "trajectory clock advances one period per FOLLOW tick";
      ++follow_ticks;
      last_follow = &tick;
    }
  }
  // 0.3 m at 0.1 m/s: path time 0 .. 2.95 s (60 ticks), the end at 3.0 s, held 1 s (20 ticks);
  // DEPART on the tick at 4.0 s
  EXPECT_EQ(follow_ticks, 80) << "FOLLOW ticks (path + end hold)";
  // the IK assumes theta = 0; with |theta| < 5 deg (the gate) the tip sits off the IK point by
  // at most |p_EO.x| sin 5 + 0.47 (1 - cos 5) = 1.8 + 1.8 mm along the normal
  EXPECT_LT(max_follow_error_m, 0.003) << "|d - d_des| during FOLLOW (IK with d_des, theta 0)";
  EXPECT_GT(min_follow_compression_m, 0.001) << "contact kept during FOLLOW";
  ASSERT_NE(last_follow, nullptr);
  // the TCP drew the 0.3 m line along the true wall's x axis (eq 14)
  const Eigen::Vector3d drawn = last_follow->tip_S - world.InTrueWall(at_contact.p_WO_c);
  EXPECT_NEAR(drawn.x(), 0.3, 0.004) << "line length along x_S on the true wall";
  EXPECT_NEAR(drawn.z(), 0.0, 0.002) << "line stays horizontal on the true wall";
  EXPECT_LT(std::abs(last_follow->theta_rad), 2.05 * kDegToRad) << "theta after alignment";
  EXPECT_LT(std::abs(WrapAngle(last_follow->out.yaw_des_rad - (kPi + 10.0 * kDegToRad))),
            2.05 * kDegToRad)
      << "body yaw aligned with the wall normal";
  // landed back at the take-off height
  EXPECT_NEAR(flight.ticks.back().p_WB.z(), kStart.z(), 1e-9) << "body height at DONE";
}

TEST(MissionTest, AlignmentOffKeepsTheYawConstant) {
  MissionParams params = BaseParams();
  params.alignment = false;
  FakeWorld world = MakeWorld(4.0);
  const Flight flight = Fly(params, &world);
  EXPECT_EQ(flight.ticks.back().out.state, MissionState::kDone) << "mission did not finish";
  for (const Tick& tick : flight.ticks) {
    EXPECT_EQ(tick.out.yaw_des_rad, WrapAngle(kPi))
        << "yaw setpoint changed in " << ToString(tick.out.state);
    EXPECT_EQ(tick.out.yaw_rate_ff_radps, 0.0);
  }
  // the gate opens on the first ALIGN tick (the tick after contact), although theta = 4 deg
  const MissionEvent* contact = flight.First(MissionEventType::kContactDetected);
  const MissionEvent* aligned = flight.First(MissionEventType::kAligned);
  ASSERT_NE(contact, nullptr);
  ASSERT_NE(aligned, nullptr);
  EXPECT_EQ(aligned->t_us - contact->t_us, kTickUs) << "gate with alignment off";
}

TEST(MissionTest, InitialDesiredYawIsTheMocapYawOrTheApproachYawInCompatMode) {
  // the vehicle holds its yaw 3 deg off the setpoint, so the mocap yaw at t_c is 183 deg
  for (bool compat : {false, true}) {
    MissionParams params = BaseParams();
    params.align_initial_yaw_compat = compat;
    params.align_band_deg = 30.0;  // freeze the law so gamma_des(t_c) stays visible
    FakeWorld world = MakeWorld(0.0);
    world.yaw_bias_rad = 3.0 * kDegToRad;
    const Flight flight = Fly(params, &world, 60.0);
    const MissionEvent* contact = flight.First(MissionEventType::kContactDetected);
    ASSERT_NE(contact, nullptr);
    const double expected = compat ? kPi : kPi + 3.0 * kDegToRad;
    EXPECT_NEAR(WrapAngle(flight.ticks[flight.IndexAt(contact->t_us)].out.yaw_des_rad - expected),
                0.0, 1e-9)
        << "gamma_des(t_c), compat = " << compat;
  }
}

TEST(MissionTest, ContactLossGoesToLostContactAndResumesWhereItStopped) {
  MissionParams params = BaseParams();
  params.trajectory.length_m = 0.5;
  FakeWorld world = MakeWorld(0.0);
  // the wall steps 3 cm back beyond 0.15 m along x_S (the TCP starts at about -0.02 m)
  world.profile = [](double along_m) { return along_m > 0.15 ? -0.03 : 0.0; };
  const Flight flight = Fly(params, &world);
  EXPECT_EQ(flight.ticks.back().out.state, MissionState::kDone) << "mission did not finish";
  const std::vector<MissionState> expected = {MissionState::kTakeoff, MissionState::kApproach,
                                              MissionState::kContact, MissionState::kAlign,
                                              MissionState::kFollow,  MissionState::kLostContact,
                                              MissionState::kFollow,  MissionState::kDepart,
                                              MissionState::kLand,    MissionState::kDone};
  EXPECT_EQ(flight.StateChanges(), expected) << "state sequence: " << Names(flight.StateChanges());
  EXPECT_EQ(flight.Count(MissionEventType::kContactLost), 1) << "contact-lost events";
  EXPECT_EQ(flight.Count(MissionEventType::kContactRegained), 1) << "contact-regained events";

  const int lost = flight.IndexAt(flight.First(MissionEventType::kContactLost)->t_us);
  const int regained = flight.IndexAt(flight.First(MissionEventType::kContactRegained)->t_us);
  ASSERT_GT(lost, 0);
  ASSERT_GT(regained, lost);
  const MissionOutput& before = flight.ticks[lost - 1].out;
  ASSERT_EQ(before.state, MissionState::kFollow);
  // the path and its clock hold during the re-approach, the odometry is flagged invalid
  for (int i = lost; i < regained; ++i) {
    const MissionOutput& out = flight.ticks[i].out;
    EXPECT_EQ(out.state, MissionState::kLostContact);
    EXPECT_EQ(out.trajectory_time_s, before.trajectory_time_s) << "trajectory clock paused";
    EXPECT_EQ(out.p_SO_des, before.p_SO_des) << "path point held";
    EXPECT_FALSE(out.odometry_valid || out.in_contact) << "odometry valid without contact";
    // it starts at least reapproach_backoff_m in front of the last contact, holds until the
    // vehicle settled, then closes in at 0.1 m/s, the last back-off at 0.02 m/s
    EXPECT_GE(out.normal_offset_m, before.normal_offset_m - params.reapproach_max_m)
        << "re-approach beyond its limit";
    if (i == lost) {
      EXPECT_GE(out.normal_offset_m, before.normal_offset_m + params.reapproach_backoff_m - 1e-12)
          << "re-approach start";
    } else {
      const double step_m = out.normal_offset_m - flight.ticks[i - 1].out.normal_offset_m;
      const bool hold = std::abs(step_m) < 1e-12;
      const bool fast = std::abs(step_m + 0.005) < 1e-12;
      const bool slow = std::abs(step_m + 0.001) < 1e-12;
      EXPECT_TRUE(hold || fast || slow) << "re-approach step " << step_m << " m";
    }
  }
  // it resumes at the point where it stopped, then the clock runs again
  const MissionOutput& resumed = flight.ticks[regained].out;
  EXPECT_EQ(resumed.state, MissionState::kFollow);
  EXPECT_EQ(resumed.p_SO_des, before.p_SO_des) << "resume point";
  EXPECT_NEAR(flight.ticks[regained + 1].out.trajectory_time_s, before.trajectory_time_s + 0.05,
              1e-9)
      << "clock after the resume";
  // the depth where the TCP touches the wall again (3 cm in) is kept as a bias; the setpoint
  // that ran ahead while the contact was confirmed is not
  EXPECT_NEAR(resumed.normal_offset_m, -0.03, 0.002) << "re-approach bias";
  for (int i = regained; i < static_cast<int>(flight.ticks.size()); ++i) {
    if (flight.ticks[i].out.state != MissionState::kFollow) break;
    EXPECT_LT(flight.ticks[i].d_m, -0.001) << "contact after the regain";
  }
  // the whole line was drawn: 0.5 m along x_S
  double max_x = -1.0;
  for (const Tick& tick : flight.ticks) {
    if (tick.out.in_contact) max_x = std::max(max_x, tick.out.p_SO_des.x());
  }
  EXPECT_NEAR(max_x, 0.5, 1e-9) << "path end";
}

// The wall steps back 5 cm for 1.5 s while the yaw law is still turning toward the wall:
// the re-approach first turns to face the wall frame latched at the first contact (at the
// approach turn rate, pivoting about the TCP), so the plate comes back flat; without the turn it
// comes back at the angle it left.
Flight FlyAlignmentLoss(bool face_wall) {
  MissionParams params = BaseParams();
  params.reapproach_face_wall = face_wall;
  params.align_gate_deg = 1.0;  // the loss comes before the gate opens
  FakeWorld world = MakeWorld(12.0);
  int64_t first_contact_us = -1;  // outlives the flight: Fly runs below
  world.recess = [&world, &first_contact_us](int64_t t_us) {
    if (first_contact_us < 0 && world.touching()) first_contact_us = t_us;
    const int64_t since_us = first_contact_us < 0 ? -1 : t_us - first_contact_us;
    // the first stable contact comes 3 s after the first touch
    return since_us > 3500000 && since_us < 5000000 ? 0.05 : 0.0;
  };
  return Fly(params, &world);
}

TEST(MissionTest, ReapproachTurnsToFaceTheLatchedWallBeforeClosingIn) {
  const MissionParams params = BaseParams();
  for (const bool face_wall : {true, false}) {
    SCOPED_TRACE(face_wall ? "reapproach_face_wall: true" : "reapproach_face_wall: false");
    const Flight flight = FlyAlignmentLoss(face_wall);
    EXPECT_EQ(flight.outcome, MissionOutcome::kCompleted) << "mission outcome";
    const MissionEvent* lost = flight.First(MissionEventType::kContactLost);
    const MissionEvent* regained = flight.First(MissionEventType::kContactRegained);
    ASSERT_NE(lost, nullptr) << "no contact loss";
    ASSERT_NE(regained, nullptr) << "no regain";
    ASSERT_EQ(lost->from, MissionState::kAlign) << "the loss must come during the alignment";
    const int i_lost = flight.IndexAt(lost->t_us);
    const int i_regained = flight.IndexAt(regained->t_us);
    int i_last_touch = i_lost;
    while (i_last_touch > 0 && flight.ticks[i_last_touch].d_m == 0.0) --i_last_touch;
    const double theta_at_loss_deg = flight.ticks[i_last_touch].theta_rad / kDegToRad;
    ASSERT_GT(std::abs(theta_at_loss_deg), 4.0) << "theta when contact was lost [deg]";
    const double max_step_rad = params.approach_turn_rate_dps * kDegToRad * 0.05;
    for (int i = i_lost + 1; i <= i_regained; ++i) {
      const double step_rad =
          WrapAngle(flight.ticks[i].out.yaw_des_rad - flight.ticks[i - 1].out.yaw_des_rad);
      EXPECT_LE(std::abs(step_rad), max_step_rad + 1e-12) << "yaw step in the re-approach";
      // it closes in only once it faces the wall: no offset step while it still turns
      if (std::abs(step_rad) > 1e-12) {
        EXPECT_EQ(flight.ticks[i].out.normal_offset_m, flight.ticks[i - 1].out.normal_offset_m)
            << "re-approach offset moved while turning";
      }
    }
    const double theta_at_regain_deg = flight.ticks[i_regained].theta_rad / kDegToRad;
    if (face_wall) {
      EXPECT_LT(std::abs(theta_at_regain_deg), 0.1) << "theta at the regain [deg]";
      // the wall frame latched at the first contact faces the true wall (12 deg: yaw -168 deg)
      EXPECT_NEAR(WrapAngle(flight.ticks[i_regained].out.yaw_des_rad - (kPi + 12.0 * kDegToRad)),
                  0.0, 1e-6)
          << "yaw setpoint at the regain";
    } else {
      EXPECT_NEAR(theta_at_regain_deg, theta_at_loss_deg, 0.1) << "theta at the regain [deg]";
    }
  }
}

// Vehicle with a 1 s position lag (5 % of the error per 50 ms tick): with the physical sign the
// PID (Kd = 0) holds d at d_des across a 5 mm wall bump; without it the bump stays in d; with the
// authors' sign the loop runs away to the end of the stroke.
double CompressionErrorAtPathEnd(bool distance_control, bool compat_sign, bool* lost) {
  MissionParams params = BaseParams();
  params.distance_control = distance_control;
  params.pid_reference_compat_sign = compat_sign;
  params.pid_kd = 0.0;  // the first-order fake has no velocity state for D to act on
  params.trajectory.length_m = 0.6;
  FakeWorld world = MakeWorld(0.0);
  world.lag = 0.05;
  world.profile = [](double along_m) { return along_m > 0.1 ? 0.005 : 0.0; };
  const Flight flight = Fly(params, &world);
  *lost = flight.Count(MissionEventType::kContactLost) > 0;
  const MissionEvent* finished = flight.First(MissionEventType::kTrajectoryFinished);
  if (finished == nullptr) return 1.0;
  return flight.ticks[flight.IndexAt(finished->t_us)].d_m - params.d_setpoint_m;
}

TEST(MissionTest, DistanceControlHoldsTheCompressionWithThePhysicalSign) {
  bool lost = false;
  const double with_pid = CompressionErrorAtPathEnd(true, false, &lost);
  EXPECT_FALSE(lost) << "contact lost with the physical PID";
  // P alone would leave 5 mm / (1 + Kp) = 0.53 mm of the bump; the integral takes off more
  EXPECT_LT(std::abs(with_pid), 0.00045) << "d - d_des at the path end, physical PID";
  const double without = CompressionErrorAtPathEnd(false, false, &lost);
  EXPECT_NEAR(without, -0.005, 0.001) << "d - d_des at the path end without distance control";
  const double compat = CompressionErrorAtPathEnd(true, true, &lost);
  EXPECT_GT(std::abs(compat), 0.01) << "the authors' sign should run away (d - d_des)";
  RecordProperty("d_error_physical_m", std::to_string(with_pid));
  RecordProperty("d_error_off_m", std::to_string(without));
  RecordProperty("d_error_compat_m", std::to_string(compat));
}

TEST(MissionTest, NoContactWithinTheTimeoutBacksOffAndLands) {
  MissionParams params = BaseParams();
  params.approach_timeout_s = 5.0;
  FakeWorld world(EeGeometry{}, 0.0, Eigen::Vector2d(0.0, 8.0), kStart, kPi);  // far away
  const Flight flight = Fly(params, &world);
  const std::vector<MissionState> expected = {MissionState::kTakeoff, MissionState::kApproach,
                                              MissionState::kDepart, MissionState::kLand,
                                              MissionState::kDone};
  EXPECT_EQ(flight.StateChanges(), expected) << "state sequence: " << Names(flight.StateChanges());
  EXPECT_EQ(flight.Count(MissionEventType::kApproachTimeout), 1);
  EXPECT_EQ(flight.outcome, MissionOutcome::kApproachTimeout) << "mission outcome";
  // backing off means -y_W here (+y_B at yaw 180 deg)
  const MissionEvent* depart = nullptr;
  for (const MissionEvent& e : flight.events) {
    if (e.type == MissionEventType::kStateChanged && e.to == MissionState::kDepart) depart = &e;
  }
  ASSERT_NE(depart, nullptr);
  const int i = flight.IndexAt(depart->t_us);
  const int j = i + 20;
  ASSERT_LT(j, static_cast<int>(flight.ticks.size()));
  EXPECT_LT(flight.ticks[j].out.p_WB_des.y(), flight.ticks[i].out.p_WB_des.y())
      << "back-off direction";
}

TEST(MissionTest, AlignmentThatNeverReachesTheGateTimesOut) {
  MissionParams params = BaseParams();
  params.align_rate_dps = 0.0;
  params.align_timeout_s = 4.0;
  FakeWorld world = MakeWorld(10.0);
  const Flight flight = Fly(params, &world);
  EXPECT_EQ(flight.Count(MissionEventType::kAlignTimeout), 1) << "align timeout events";
  EXPECT_EQ(flight.Count(MissionEventType::kTrajectoryStarted), 0) << "path started unaligned";
  EXPECT_EQ(flight.ticks.back().out.state, MissionState::kDone);
  EXPECT_EQ(flight.outcome, MissionOutcome::kAlignTimeout)
      << "a landed mission that never flew its path is no success";
}

// A wall 30 deg off the line of sight: the plate lies at 30 deg, so the approach stops and turns
// toward the wall (the fake plate has no wrong-way swing and no push, so theta's sign decides),
// then presses on; the paper's contact and alignment take over from a small angle.
TEST(MissionTest, ApproachTurnsTowardAWallAtALargeAngle) {
  FakeWorld world = MakeWorld(30.0);
  const Flight flight = Fly(BaseParams(), &world);
  EXPECT_EQ(flight.Count(MissionEventType::kApproachTurn), 1) << "approach turns";
  EXPECT_EQ(flight.outcome, MissionOutcome::kCompleted) << "mission outcome";
  const MissionEvent* contact = flight.First(MissionEventType::kContactDetected);
  ASSERT_NE(contact, nullptr) << "no stable contact after the turn";
  const double theta_deg = flight.ticks[flight.IndexAt(contact->t_us)].theta_rad / kDegToRad;
  EXPECT_LT(std::abs(theta_deg), BaseParams().approach_turn_release_deg + 1.0)
      << "theta at contact after the approach turn [deg]";
  // off (the paper's approach): no turn, the contact comes at the full angle
  MissionParams paper = BaseParams();
  paper.approach_turn_deg = 0.0;
  FakeWorld paper_world = MakeWorld(30.0);
  const Flight paper_flight = Fly(paper, &paper_world);
  EXPECT_EQ(paper_flight.Count(MissionEventType::kApproachTurn), 0) << "turns with the turn off";
}

// The wall at 30 deg pushes the body sideways the wrong way (a soft spring's first touch): the
// probe picks the wrong direction, the turn makes |theta| grow, and the mission reverses it
// once and flies the mission; the other push sign turns the right way at once.
TEST(MissionTest, ApproachTurnThatMakesThetaGrowReversesAndCompletes) {
  const double push_m = 2.0 * BaseParams().approach_turn_push_m;
  int reversed_flights = 0;
  for (double sign : {-1.0, 1.0}) {
    FakeWorld world = MakeWorld(30.0);
    world.sideways_push_m = sign * push_m;
    const Flight flight = Fly(BaseParams(), &world);
    EXPECT_EQ(flight.Count(MissionEventType::kApproachTurn), 1) << "push " << sign * push_m;
    EXPECT_EQ(flight.outcome, MissionOutcome::kCompleted)
        << "mission outcome with a sideways push of " << sign * push_m << " m";
    const int reversals = flight.Count(MissionEventType::kApproachTurnReversed);
    EXPECT_LE(reversals, 1) << "turn reversals, push " << sign * push_m;
    reversed_flights += reversals;
  }
  EXPECT_EQ(reversed_flights, 1) << "one push sign sets the wrong direction, the other the right";
}

// With the reversal off, the wrong-way turn gives up (approach_timeout, backing off) before the
// vehicle's outline comes within approach_turn_clearance_m of the wall the plate lies on.
TEST(MissionTest, WrongWayTurnGivesUpBeforeTheClearanceRunsOut) {
  MissionParams params = BaseParams();
  params.approach_turn_reverse_deg = 0.0;
  for (double sign : {-1.0, 1.0}) {
    FakeWorld world = MakeWorld(30.0);
    world.sideways_push_m = sign * 2.0 * params.approach_turn_push_m;
    const Flight flight = Fly(params, &world);
    if (flight.outcome == MissionOutcome::kCompleted) continue;  // the right-way push
    EXPECT_EQ(flight.outcome, MissionOutcome::kApproachTimeout) << "wrong-way turn outcome";
    const MissionEvent* turn = flight.First(MissionEventType::kApproachTurn);
    const MissionEvent* gave_up = flight.First(MissionEventType::kApproachTimeout);
    ASSERT_NE(turn, nullptr);
    ASSERT_NE(gave_up, nullptr);
    // from the turn's second step to the give-up (the first sees the depth the probe left)
    const int64_t turning_us =
        turn->t_us + static_cast<int64_t>(params.approach_turn_probe_s * 1e6) + kTickUs;
    double nearest_m = 1.0;
    for (const Tick& tick : flight.ticks) {
      if (tick.out.t_us <= turning_us || tick.out.t_us > gave_up->t_us) continue;
      if (tick.d_m == 0.0) continue;  // not touching: no wall the plate lies on
      nearest_m = std::min(nearest_m, FlatPlateWallClearance(VehicleOutline{}, EeGeometry{},
                                                             tick.d_m, tick.theta_rad));
    }
    // one planner tick of the turn (6 deg/s * 0.05 s) beyond the limit at most
    EXPECT_GT(nearest_m, params.approach_turn_clearance_m - 0.005)
        << "closest approach of the outline to the wall [m]";
    return;
  }
  ADD_FAILURE() << "neither push sign turned the wrong way";
}

TEST(MissionTest, ApproachTargetLiesBehindTheExpectedWallStraightAhead) {
  MissionParams params;
  params.approach_depth_m = 0.05;  // takeoff_altitude_m = 1.65 (default)
  const EeGeometry geometry;
  // wall at yaw 0 through (0, 2): the TCP at hover is Rz(180) (-0.02044, -0.4713, -0.08388) off
  // the body at (0, 0, 1.81), i.e. at (0.02044, 0.4713, 1.72612); straight ahead (+y_W) to 5 cm
  // behind the surface: (0.02044, 2.05, 1.72612)
  const MissionSetup straight = MakeApproachSetup(params, geometry, kStart, kPi, kWallPoint, 0.0);
  EXPECT_LT((straight.p_WO_approach_target - Eigen::Vector3d(0.02044, 2.05, 1.72612)).norm(), 1e-12)
      << "approach target: " << straight.p_WO_approach_target.transpose();
  ASSERT_TRUE(straight.approach_yaw_rad.has_value());
  EXPECT_EQ(*straight.approach_yaw_rad, kPi);
  // an expected wall at 15 deg: still on the line of sight x = 0.02044, 5 cm behind the plane
  const double yaw = 15.0 * kDegToRad;
  const MissionSetup turned = MakeApproachSetup(params, geometry, kStart, kPi, kWallPoint, yaw);
  const Eigen::Vector3d n_W(std::sin(yaw), -std::cos(yaw), 0.0);
  const Eigen::Vector3d q_W(kWallPoint.x(), kWallPoint.y(), 0.0);
  EXPECT_NEAR(n_W.dot(turned.p_WO_approach_target - q_W), -0.05, 1e-12) << "depth behind wall";
  EXPECT_NEAR(turned.p_WO_approach_target.x(), 0.02044, 1e-12) << "line of sight";
}

TEST(MissionTest, MisuseIsRejected) {
  MissionParams bad = BaseParams();
  bad.trajectory.type = "spiral";
  EXPECT_THROW(Mission(bad, EeGeometry{}), std::invalid_argument);
  Mission mission(BaseParams(), EeGeometry{});
  EXPECT_THROW(mission.Step(MissionInputs{}), std::logic_error) << "Step before Reset";
  MissionInputs in;
  in.t_us = 0;
  mission.Reset(MissionSetup{}, in);
  in.t_us = kTickUs;
  mission.Step(in);
  EXPECT_THROW(mission.Step(in), std::invalid_argument) << "repeated t_us";
}

TEST(MissionTest, EventListHasFixedCapacityAndNames) {
  MissionEventList list;
  for (int i = 0; i < MissionEventList::kCapacity + 3; ++i) list.Push(MissionEvent{});
  EXPECT_EQ(list.size(), MissionEventList::kCapacity);
  EXPECT_EQ(list.dropped(), 3);
  list.Clear();
  EXPECT_TRUE(list.empty());
  EXPECT_STREQ(ToString(MissionState::kLostContact), "LOST_CONTACT");
  EXPECT_STREQ(ToString(MissionEventType::kContactRegained), "contact_regained");
}

}  // namespace
}  // namespace tacsim::control
