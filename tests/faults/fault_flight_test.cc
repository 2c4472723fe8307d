// Integration: faults in closed-loop flights. Each fault's measured effect matches its
// parameter, faults are deterministic per seed, the errors degrade the documented way while the
// mission completes and recovers, and fault windows reach events and log flags.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/rotation.h"
#include "metrics/slip_scoring.h"
#include "scenario/scenario_io.h"
#include "sim/simulation.h"

namespace tacsim::sim {
namespace {

using control::MissionState;

// a 0.6 m line at 0.1 m/s on the 0 deg wall; FOLLOW runs from about kFollowStartS
constexpr char kBase[] =
    "name: faults_base\nseed: 1\nduration_s: 60\n"
    "mission: {trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}}\n";
constexpr double kFollowStartS = 17.7;  // checked by every test that relies on it

Scenario Base() { return LoadScenarioString(kBase, "faults_base.yaml"); }

faults::FaultSpec Fault(const std::string& type, double start_s, double end_s,
                        double probability = 1.0) {
  faults::FaultSpec spec;
  spec.type = type;
  spec.start_s = start_s;
  spec.end_s = end_s;
  spec.probability = probability;
  return spec;
}

// in-plane (x_S, z_S) path lengths over a set of log rows
struct PathLengths {
  double true_m = 0.0;
  double odom_m = 0.0;
  Eigen::Vector2d true_delta = Eigen::Vector2d::Zero();
  Eigen::Vector2d odom_delta = Eigen::Vector2d::Zero();
  int rows = 0;
  double lost_share() const { return 1.0 - odom_m / true_m; }
};

Eigen::Vector2d InPlane(const Eigen::Vector3d& p_S) { return {p_S.x(), p_S.z()}; }

template <typename Select>
PathLengths Measure(const RunResult& result, Select select) {
  PathLengths out;
  const metrics::LogRow* prev = nullptr;
  const metrics::LogRow* first = nullptr;
  const metrics::LogRow* last = nullptr;
  for (const metrics::LogRow& row : result.log) {
    if (!select(row) || !row.est_valid) {
      prev = nullptr;
      continue;
    }
    if (first == nullptr) first = &row;
    last = &row;
    ++out.rows;
    if (prev != nullptr) {
      out.true_m += InPlane(result.R_WS_true.transpose() * (row.p_WO - prev->p_WO)).norm();
      out.odom_m += InPlane(row.p_SO_est - prev->p_SO_est).norm();
    }
    prev = &row;
  }
  if (first != nullptr) {
    out.true_delta = InPlane(result.R_WS_true.transpose() * (last->p_WO - first->p_WO));
    out.odom_delta = InPlane(last->p_SO_est - first->p_SO_est);
  }
  return out;
}

// the second (X13) ball's in-plane travel from its counts over the selected rows [m]
template <typename Select>
double X13TravelM(const RunResult& result, Select select) {
  const double counts_per_m = 300 / (kPi * 0.013);  // sensors.trackball defaults
  double travel_m = 0.0;
  const metrics::LogRow* prev = nullptr;
  for (const metrics::LogRow& row : result.log) {
    if (!select(row)) {
      prev = nullptr;
      continue;
    }
    if (prev != nullptr) {
      travel_m += std::hypot(static_cast<double>(row.tb2_counts_x - prev->tb2_counts_x),
                             static_cast<double>(row.tb2_counts_z - prev->tb2_counts_z)) /
                  counts_per_m;
    }
    prev = &row;
  }
  return travel_m;
}

bool InFollow(const metrics::LogRow& row) {
  return row.mission_state == static_cast<int>(MissionState::kFollow) && row.ball_contact[0];
}

double FollowStartS(const RunResult& result) {
  for (const metrics::LogRow& row : result.log) {
    if (row.mission_state == static_cast<int>(MissionState::kFollow)) return 1e-6 * row.t_us;
  }
  return -1.0;
}

RunResult Fly(const Scenario& scenario) {
  Simulation simulation(scenario);
  return simulation.Run();
}

void ExpectCompleted(const RunResult& result) {
  ASSERT_TRUE(result.ok) << result.failure;
  EXPECT_TRUE(result.mission_complete) << "mission reached DONE";
}

int CountEvents(const RunResult& result, const std::string& type, const std::string& prefix) {
  int n = 0;
  for (const RunEvent& e : result.events) {
    if (e.type == type && e.detail.rfind(prefix, 0) == 0) ++n;
  }
  return n;
}

TEST(FaultFlight, NominalFlightTimingAndOdometry) {
  const RunResult result = Fly(Base());
  ExpectCompleted(result);
  const double t_follow = FollowStartS(result);
  EXPECT_NEAR(t_follow, kFollowStartS, 1.5) << "FOLLOW start the windows below are placed by";
  const PathLengths follow = Measure(result, InFollow);
  EXPECT_GT(follow.true_m, 0.55);
  EXPECT_NEAR(follow.lost_share(), 0.0, 0.005);
  std::printf("nominal: FOLLOW at %.2f s, end %.2f s, true %.4f m odom %.4f m\n", t_follow,
              result.sim_time_s, follow.true_m, follow.odom_m);
}

constexpr double kWindowStartS = kFollowStartS + 1.0;  // 4 s inside the 6 s of path motion
constexpr double kWindowEndS = kWindowStartS + 4.0;

bool InWindow(const metrics::LogRow& row) {
  return row.t_us >= kWindowStartS * 1e6 && row.t_us < kWindowEndS * 1e6;
}

class SlipSeverity : public ::testing::TestWithParam<double> {};

TEST_P(SlipSeverity, WindowLosesItsShareOfTheOdometryDistance) {
  const double severity = GetParam();
  Scenario scenario = Base();
  faults::FaultSpec slip = Fault("slip", kWindowStartS, kWindowEndS);
  slip.severity = severity;
  scenario.faults.push_back(slip);
  const RunResult result = Fly(scenario);
  ExpectCompleted(result);
  ASSERT_NEAR(FollowStartS(result), kFollowStartS, 0.5) << "window inside FOLLOW";
  const PathLengths window = Measure(result, InWindow);
  std::printf("slip severity %.2f: window lost %.4f of %.4f m\n", severity, window.lost_share(),
              window.true_m);
  EXPECT_NEAR(window.lost_share(), severity, 0.05)
      << "true " << window.true_m << " m, odometry " << window.odom_m << " m";
  // slip makes the odometry short: a positive on-track error L_true - L_odom over the path
  const PathLengths follow = Measure(result, [](const metrics::LogRow& row) {
    return row.mission_state == static_cast<int>(MissionState::kFollow);
  });
  const double on_track_error_m = follow.true_delta.norm() - follow.odom_delta.norm();
  EXPECT_GT(on_track_error_m, 0.8 * severity * window.true_m) << "L_true - L_odom [m]";
  // the window reached events.csv and the log flags
  EXPECT_EQ(CountEvents(result, "fault_start", "faults[0] slip"), 1);
  EXPECT_EQ(CountEvents(result, "fault_stop", "faults[0] slip"), 1);
  for (const RunEvent& e : result.events) {
    if (e.type == "fault_start") {
      EXPECT_EQ(e.t_us, std::llround(kWindowStartS * 1e6));
    }
    if (e.type == "fault_stop") {
      EXPECT_EQ(e.t_us, std::llround(kWindowEndS * 1e6));
    }
  }
  for (const metrics::LogRow& row : result.log) {
    EXPECT_EQ(row.fault_flags, InWindow(row) ? 1u : 0u) << "t " << row.t_us;
  }
}

INSTANTIATE_TEST_SUITE_P(Severities, SlipSeverity, ::testing::Values(0.25, 0.5, 0.8),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "pct" + std::to_string(std::lround(100 * info.param));
                         });

// A user's case in closed loop: slip for the whole flight on a tilted wall at
// another speed loses its severity of the odometry distance over FOLLOW (the old damping table
// lost 16 % for 0.3 on the +30 deg wall), and the second ball keeps its counts.
struct FlightCase {
  double wall_yaw_deg;
  double speed_mps;
  double severity;
};

class SlipInFlight : public ::testing::TestWithParam<FlightCase> {};

TEST_P(SlipInFlight, WholeFlightSlipLosesItsSeverityOfTheOdometryDistance) {
  const FlightCase& c = GetParam();
  Scenario scenario = Base();
  scenario.wall.yaw_deg = c.wall_yaw_deg;
  // take off facing the wall but 5 deg off, so ALIGN has something to do
  scenario.vehicle.start_yaw_deg = 180.0 + c.wall_yaw_deg + 5.0;
  scenario.mission.trajectory.speed_mps = c.speed_mps;
  faults::FaultSpec slip = Fault("slip", 0.0, -1.0);
  slip.severity = c.severity;
  scenario.faults.push_back(slip);
  const RunResult result = Fly(scenario);
  ExpectCompleted(result);
  const PathLengths follow = Measure(result, InFollow);
  // the second ball's counts over FOLLOW against the true travel: x13 keeps rolling
  const double x13_m = X13TravelM(result, InFollow);
  const double x13_lost = 1.0 - x13_m / follow.true_m;
  std::printf(
      "slip in flight: wall %+.0f deg %.2f m/s severity %.2f: lost %.4f of %.3f m, "
      "x13 lost %.4f\n",
      c.wall_yaw_deg, c.speed_mps, c.severity, follow.lost_share(), follow.true_m, x13_lost);
  EXPECT_NEAR(follow.lost_share(), c.severity, 0.05)
      << "share of the odometry distance lost over FOLLOW, true " << follow.true_m << " m";
  EXPECT_LT(std::abs(x13_lost), 0.03) << "x13 share of the travel lost while only x19 slips";
}

INSTANTIATE_TEST_SUITE_P(Envelope, SlipInFlight,
                         ::testing::Values(FlightCase{30.0, 0.1, 0.3}, FlightCase{-40.0, 0.3, 0.5},
                                           FlightCase{40.0, 0.05, 0.7}),
                         [](const ::testing::TestParamInfo<FlightCase>& info) {
                           const FlightCase& c = info.param;
                           return std::string(c.wall_yaw_deg < 0 ? "m" : "p") +
                                  std::to_string(std::lround(std::abs(c.wall_yaw_deg))) + "deg_" +
                                  std::to_string(std::lround(1000 * c.speed_mps)) + "mmps_pct" +
                                  std::to_string(std::lround(100 * c.severity));
                         });

TEST(FaultFlight, SlipSeverityZeroIsNoFaultAndSlipIsDeterministicPerSeed) {
  Scenario zero = Base();
  faults::FaultSpec none = Fault("slip", kWindowStartS, kWindowEndS);
  none.severity = 0.0;
  zero.faults.push_back(none);
  const RunResult nominal = Fly(Base());
  const RunResult with_zero = Fly(zero);
  ExpectCompleted(with_zero);
  const double nominal_m = Measure(nominal, InFollow).odom_m;
  const double zero_m = Measure(with_zero, InFollow).odom_m;
  EXPECT_NEAR(zero_m / nominal_m, 1.0, 0.005) << "severity 0: odometry distance as without fault";
  ASSERT_EQ(nominal.log.size(), with_zero.log.size());
  for (size_t i = 0; i < nominal.log.size(); ++i) {
    ASSERT_EQ(nominal.log[i].p_SO_est, with_zero.log[i].p_SO_est)
        << "severity 0 never touches the model: estimate identical at row " << i;
  }
  // the same slip flown twice with the same seed: identical, also the second ball's counts
  Scenario slip = Base();
  faults::FaultSpec half = Fault("slip", kWindowStartS, kWindowEndS);
  half.severity = 0.5;
  half.ball = "both";
  slip.faults.push_back(half);
  const RunResult a = Fly(slip);
  const RunResult b = Fly(slip);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (size_t i = 0; i < a.log.size(); ++i) {
    ASSERT_EQ(a.log[i].tb_counts_x, b.log[i].tb_counts_x) << "x19 counts, row " << i;
    ASSERT_EQ(a.log[i].tb2_counts_x, b.log[i].tb2_counts_x) << "x13 counts, row " << i;
    ASSERT_EQ(a.log[i].p_WO, b.log[i].p_WO) << "true TCP, row " << i;
  }
}

// with estimator.fusion = dual_ball the X13 stands in for a slipping X19 in closed loop
TEST(FaultFlight, DualBallRecoversTheSensingBallsSlip) {
  Scenario paper = Base();
  faults::FaultSpec slip = Fault("slip", kWindowStartS, kWindowEndS);
  slip.severity = 0.5;
  paper.faults.push_back(slip);
  Scenario dual = paper;
  dual.estimator.fusion = "dual_ball";
  const RunResult paper_result = Fly(paper);
  const RunResult dual_result = Fly(dual);
  ExpectCompleted(dual_result);
  const double paper_lost = Measure(paper_result, InWindow).lost_share();
  const double dual_lost = Measure(dual_result, InWindow).lost_share();
  std::printf("x19 slip 0.5: odometry lost %.4f (paper) / %.4f (dual_ball) in the window\n",
              paper_lost, dual_lost);
  EXPECT_NEAR(paper_lost, 0.5, 0.05) << "paper odometry share lost in the window";
  EXPECT_LT(std::abs(dual_lost), 0.03) << "dual_ball odometry share lost in the window";
  metrics::PhaseTimes phase;
  phase.t_contact_us = dual_result.t_contact_us;
  const metrics::SlipDetectionScore score = metrics::ScoreSlipDetection(dual_result.log, phase);
  EXPECT_GE(score.precision, 0.9) << "slip_detection precision against the contact truth";
  EXPECT_GE(score.recall, 0.9) << "slip_detection recall against the contact truth";
  EXPECT_EQ(score.ball_correct, score.true_positive) << "true positives naming the X19";
  EXPECT_GT(score.true_positive, 20) << "flagged slipping samples (4 s at half duty)";
}

TEST(FaultFlight, DualBallNominalFlightIsThePapersOdometry) {
  Scenario dual = Base();
  dual.estimator.fusion = "dual_ball";
  const RunResult paper_result = Fly(Base());
  const RunResult dual_result = Fly(dual);
  ExpectCompleted(dual_result);
  ASSERT_EQ(paper_result.log.size(), dual_result.log.size()) << "log rows";
  int flagged = 0, flagged_x19 = 0, differing = 0, valid = 0;
  for (size_t i = 0; i < dual_result.log.size(); ++i) {
    valid += dual_result.log[i].est_valid ? 1 : 0;
    flagged += dual_result.log[i].est_slip != 0 ? 1 : 0;
    flagged_x19 += dual_result.log[i].est_slip == 1 ? 1 : 0;
    differing += dual_result.log[i].p_SO_est != paper_result.log[i].p_SO_est ? 1 : 0;
  }
  // target: fewer than 1 flagged sample per 100 on a nominal flight (measured: 1 X13
  // flag in this flight); an X13 flag keeps the X19's increment, so the odometry is the paper's
  ASSERT_GT(valid, 100) << "rows with a valid estimate";
  EXPECT_LT(100.0 * flagged / valid, 1.0) << "flagged samples per 100 on a nominal flight";
  EXPECT_EQ(flagged_x19, 0) << "X19 flags on a nominal flight";
  EXPECT_EQ(differing, 0) << "rows whose p_SO differs from the paper estimator's";
}

TEST(FaultFlight, SlipOfTheSecondBallLeavesTheOdometryAlone) {
  Scenario scenario = Base();
  faults::FaultSpec slip = Fault("slip", kWindowStartS, kWindowEndS);
  slip.severity = 0.8;
  slip.ball = "x13";
  scenario.faults.push_back(slip);
  const RunResult nominal = Fly(Base());
  const RunResult result = Fly(scenario);
  ExpectCompleted(result);
  const PathLengths window = Measure(result, InWindow);
  const PathLengths nominal_window = Measure(nominal, InWindow);
  EXPECT_LT(std::abs(window.lost_share() - nominal_window.lost_share()), 0.01)
      << "odometry (x19) share lost in the window while only x13 slips";
  // the x13 counts fall short by the severity over the window
  const double x13_lost = 1.0 - X13TravelM(result, InWindow) / X13TravelM(nominal, InWindow);
  std::printf("x13 slip 0.8: x13 lost %.4f, odometry lost %.4f (nominal %.4f)\n", x13_lost,
              window.lost_share(), nominal_window.lost_share());
  EXPECT_NEAR(x13_lost, 0.8, 0.05) << "x13 share of its counts lost against the nominal flight";
}

TEST(FaultFlight, SlipEmergesByItselfOnALowFrictionWall) {
  // mu N r below the ball bearing's friction torque: the ball slides without any fault
  Scenario scenario = Base();
  scenario.wall.friction = 0.02;
  const RunResult result = Fly(scenario);
  ExpectCompleted(result);
  const PathLengths follow = Measure(result, InFollow);
  EXPECT_GT(follow.lost_share(), 0.03) << "positive on-track error without a fault";
  EXPECT_LT(follow.lost_share(), 0.5);
  std::printf("low-friction wall: lost %.3f of %.3f m\n", follow.lost_share(), follow.true_m);
}

TEST(FaultFlight, TickLossLosesItsShareWhileSampleDropLosesAlmostNothing) {
  Scenario tick_loss = Base();
  tick_loss.faults.push_back(Fault("tick_loss", 0.0, -1.0, 0.1));
  Scenario sample_drop = Base();
  sample_drop.faults.push_back(Fault("sample_drop", 0.0, -1.0, 0.1));
  const RunResult nominal = Fly(Base());
  const RunResult lost = Fly(tick_loss);
  const RunResult dropped = Fly(sample_drop);
  ExpectCompleted(lost);
  ExpectCompleted(dropped);
  const double nominal_share = Measure(nominal, InFollow).lost_share();
  const PathLengths l = Measure(lost, InFollow);
  const PathLengths d = Measure(dropped, InFollow);
  EXPECT_NEAR(l.lost_share() - nominal_share, 0.1, 0.02) << "missed ticks: counts lost";
  EXPECT_LT(std::abs(d.lost_share() - nominal_share), 0.01)
      << "dropped samples: cumulative counts carry the distance";
  // the dropped samples are missing from the log (one row per received sample)
  EXPECT_LT(dropped.log.size(), 0.93 * nominal.log.size());
  EXPECT_EQ(CountEvents(lost, "fault_stop", "faults[0] tick_loss hits="), 1);
}

TEST(FaultFlight, EncoderReadFailureReadsPlus14p59DegWithAVelocitySpike) {
  Scenario scenario = Base();
  scenario.faults.push_back(Fault("encoder_read_failure", kWindowStartS, kWindowEndS, 0.1));
  const RunResult result = Fly(scenario);
  ExpectCompleted(result);
  int failed = 0, failed_outside = 0;
  for (const metrics::LogRow& row : result.log) {
    // raw 0 with the firmware zero 3930: wrap(-2 pi 3930 / 4096) = +14.59 deg
    if (std::abs(row.joint_theta_rad * kRadToDeg - 14.59) < 0.05) {
      ++(InWindow(row) ? failed : failed_outside);
      EXPECT_GT(std::abs(row.joint_theta_vel_radps), 1.0) << "velocity spike at " << row.t_us;
    }
  }
  EXPECT_GT(failed, 3) << "log rows that received a failed read";
  EXPECT_EQ(failed_outside, 0);
}

TEST(FaultFlight, SensorBiasRotatesAndLengthensTheOdometry) {
  Scenario scenario = Base();
  faults::FaultSpec bias = Fault("sensor_bias", 0.0, -1.0);
  bias.phi_bias_deg = 2.0;
  bias.k_scale_error = 0.05;
  scenario.faults.push_back(bias);
  const RunResult nominal = Fly(Base());
  const RunResult biased = Fly(scenario);
  ExpectCompleted(biased);
  const PathLengths n = Measure(nominal, InFollow);
  const PathLengths b = Measure(biased, InFollow);
  const auto angle_deg = [](const PathLengths& p) {
    const double a = std::atan2(p.odom_delta.y(), p.odom_delta.x()) -
                     std::atan2(p.true_delta.y(), p.true_delta.x());
    return std::remainder(a, 2 * kPi) * kRadToDeg;
  };
  EXPECT_NEAR(std::abs(angle_deg(b) - angle_deg(n)), 2.0, 0.2) << "odometry rotated by phi_bias";
  EXPECT_NEAR((b.odom_m / b.true_m) / (n.odom_m / n.true_m), 1.05, 0.005)
      << "odometry lengthened by k_scale_error";
  std::printf("bias: rotation %.3f deg, length ratio %.4f\n", angle_deg(b) - angle_deg(n),
              (b.odom_m / b.true_m) / (n.odom_m / n.true_m));
}

TEST(FaultFlight, ContactLossIsRecoveredAndCostsCoverage) {
  Scenario scenario = Base();
  scenario.faults.push_back(Fault("contact_loss", kWindowStartS + 1.0, kWindowStartS + 2.5));
  const RunResult nominal = Fly(Base());
  const RunResult result = Fly(scenario);
  ExpectCompleted(result);
  int lost = 0, resumed = 0;
  for (const RunEvent& e : result.events) {
    if (e.detail == "FOLLOW->LOST_CONTACT") ++lost;
    if (e.detail == "LOST_CONTACT->FOLLOW") ++resumed;
  }
  EXPECT_GE(lost, 1) << "the push-off lost the contact";
  EXPECT_EQ(resumed, lost) << "and the controller came back to FOLLOW";
  const auto contact_rows = [](const RunResult& r) {
    int rows = 0;
    for (const metrics::LogRow& row : r.log) {
      rows += row.ball_contact[0] && row.mission_state >= static_cast<int>(MissionState::kAlign) &&
                      row.mission_state <= static_cast<int>(MissionState::kLostContact)
                  ? 1
                  : 0;
    }
    return rows;
  };
  int contact_phase_rows = 0, nominal_phase_rows = 0;
  for (const metrics::LogRow& row : result.log) {
    contact_phase_rows += row.t_us >= result.t_contact_us &&
                          row.mission_state <= static_cast<int>(MissionState::kLostContact);
  }
  for (const metrics::LogRow& row : nominal.log) {
    nominal_phase_rows += row.t_us >= nominal.t_contact_us &&
                          row.mission_state <= static_cast<int>(MissionState::kLostContact);
  }
  const double coverage = static_cast<double>(contact_rows(result)) / contact_phase_rows;
  const double nominal_coverage = static_cast<double>(contact_rows(nominal)) / nominal_phase_rows;
  EXPECT_LT(coverage, nominal_coverage - 0.02) << "share of the contact phase with the ball on";
  std::printf("contact loss: coverage %.3f vs nominal %.3f\n", coverage, nominal_coverage);
}

// the largest distance of the body from its nominal-run position at the same time, over rows in
// [from_s, to_s)
double LargestDeviationM(const RunResult& run, const RunResult& nominal, double from_s,
                         double to_s) {
  double largest = 0.0;
  for (size_t i = 0; i < run.log.size() && i < nominal.log.size(); ++i) {
    const double t_s = 1e-6 * static_cast<double>(run.log[i].t_us);
    if (t_s < from_s || t_s >= to_s) continue;
    largest = std::max(largest, (run.log[i].p_WB - nominal.log[i].p_WB).norm());
  }
  return largest;
}

TEST(FaultFlight, ShortMocapDropoutIsFlownThroughBlindAndALongOneEndsTheRun) {
  const RunResult nominal = Fly(Base());
  // 0.3 s without motion capture while following: the position loop holds its last state (the
  // vehicle flies on the stale position), the mission completes and the body comes back
  Scenario brief = Base();
  brief.faults.push_back(Fault("mocap_dropout", kWindowStartS, kWindowStartS + 0.3));
  const RunResult flown = Fly(brief);
  ExpectCompleted(flown);
  const double during_m = LargestDeviationM(flown, nominal, kWindowStartS, kWindowStartS + 1.0);
  const double after_m = LargestDeviationM(flown, nominal, kWindowStartS + 3.0, kWindowEndS);
  EXPECT_GT(during_m, 1e-4) << "the dropout changed the flight";
  EXPECT_LT(during_m, 0.05) << "largest body deviation from the nominal run in the dropout [m]";
  EXPECT_LT(after_m, 0.01) << "largest body deviation 3 s after the dropout [m]";
  std::printf("mocap dropout 0.3 s: body deviation %.4f m during, %.4f m 3 s after\n", during_m,
              after_m);

  // 2 s without it: the run fails once the feedback is older than flight_control.mocap_timeout_s
  Scenario lost = Base();
  lost.faults.push_back(Fault("mocap_dropout", kWindowStartS, kWindowStartS + 2.0));
  const RunResult failed = Fly(lost);
  EXPECT_FALSE(failed.ok) << "a 2 s dropout must end the run";
  EXPECT_NE(failed.failure.find("position feedback lost"), std::string::npos) << failed.failure;
  EXPECT_NEAR(failed.failure_time_s, kWindowStartS + 0.5, 0.02)
      << "the run ends at the timeout after the last sample";
  EXPECT_FALSE(failed.mission_complete);
}

bool SameEvents(const RunResult& a, const RunResult& b) {
  if (a.events.size() != b.events.size()) return false;
  for (size_t i = 0; i < a.events.size(); ++i) {
    if (a.events[i].t_us != b.events[i].t_us || a.events[i].type != b.events[i].type ||
        a.events[i].detail != b.events[i].detail) {
      return false;
    }
  }
  return true;
}

TEST(FaultFlight, FaultsAreDeterministicPerSeed) {
  Scenario scenario = Base();
  scenario.duration_s = 25.0;
  scenario.faults.push_back(Fault("tick_loss", 0.0, -1.0, 0.05));
  scenario.faults.push_back(Fault("sample_drop", 10.0, 20.0, 0.05));
  scenario.faults.push_back(Fault("encoder_read_failure", 10.0, 20.0, 0.05));
  const RunResult a = Fly(scenario);
  const RunResult b = Fly(scenario);
  scenario.seed = 2;
  const RunResult c = Fly(scenario);
  EXPECT_TRUE(SameEvents(a, b)) << "same seed: identical fault events";
  ASSERT_EQ(a.log.size(), b.log.size());
  for (size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].tb_counts_x, b.log[i].tb_counts_x);
    EXPECT_EQ(a.log[i].joint_theta_rad, b.log[i].joint_theta_rad);
    EXPECT_EQ(a.log[i].fault_flags, b.log[i].fault_flags);
  }
  // different seed: different draws (the hit counts in the stop events differ)
  std::vector<std::string> stops_a, stops_c;
  for (const RunEvent& e : a.events) {
    if (e.type == "fault_stop") stops_a.push_back(e.detail);
  }
  for (const RunEvent& e : c.events) {
    if (e.type == "fault_stop") stops_c.push_back(e.detail);
  }
  ASSERT_EQ(stops_a.size(), 3u);
  EXPECT_NE(stops_a, stops_c);
  // the log flags follow the windows
  for (const metrics::LogRow& row : a.log) {
    const bool window = row.t_us >= 10000000 && row.t_us < 20000000;
    EXPECT_EQ(row.fault_flags, window ? 7u : 1u) << "t " << row.t_us;
  }
}

TEST(FaultFlight, ExampleScenariosLoadAndValidate) {
  for (const char* name :
       {"slip", "slip_low_friction", "tick_loss", "sample_drop", "encoder_read_failure",
        "contact_loss", "sensor_bias", "mocap_dropout"}) {
    const std::string path = std::string(TACSIM_SOURCE_DIR) + "/scenarios/faults/" + name + ".yaml";
    EXPECT_NO_THROW(LoadScenarioFile(path)) << path;
  }
}

}  // namespace
}  // namespace tacsim::sim
