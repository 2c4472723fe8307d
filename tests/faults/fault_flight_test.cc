// Integration: faults in closed-loop flights (issue 5). Each fault's measured effect matches its
// parameter, faults are deterministic per seed, the errors degrade the documented way while the
// mission completes and recovers, and fault windows reach events and log flags.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/rotation.h"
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

// calibration of the slip table (run by hand: --gtest_also_run_disabled_tests): a 4 s window in
// FOLLOW with the sensing ball's friction and damping set from the test, share of motion lost
RunResult FlyWithBallOverride(double friction, double damping, double t0_s, double t1_s) {
  Simulation simulation(Base());
  const ModelIds& ids = simulation.plant().world().ids();
  mjModel* m = simulation.plant().world().model();
  const double nominal_mu = m->geom_friction[3 * ids.ball_geom[0]];
  const double nominal_c = m->dof_damping[ids.ball_qvel[0]];
  const int64_t t0 = std::llround(t0_s * 1000), t1 = std::llround(t1_s * 1000);
  while (true) {
    const bool inside = simulation.tick() >= t0 && simulation.tick() < t1;
    m->geom_friction[3 * ids.ball_geom[0]] = inside ? friction : nominal_mu;
    for (int k = 0; k < 3; ++k) m->dof_damping[ids.ball_qvel[0] + k] = inside ? damping : nominal_c;
    if (!simulation.Step()) break;
  }
  return simulation.Finish();
}

TEST(FaultFlight, DISABLED_SlipCalibrationSweep) {
  const double t0 = kFollowStartS + 1.0, t1 = t0 + 4.0;
  for (double mu : {0.05, 0.02, 0.01, 0.0}) {
    for (double c : {1e-6, 1e-5, 2e-5, 3e-5, 5e-5, 7e-5, 1e-4, 1.5e-4, 2e-4, 3e-4, 5e-4, 1e-3}) {
      const RunResult r = FlyWithBallOverride(mu, c, t0, t1);
      const PathLengths w = Measure(r, [&](const metrics::LogRow& row) {
        return row.t_us >= t0 * 1e6 && row.t_us < t1 * 1e6;
      });
      std::printf("mu %.3f damping %.2e: lost %.4f (true %.4f odom %.4f) ok %d done %d\n", mu, c,
                  w.lost_share(), w.true_m, w.odom_m, r.ok, r.mission_complete);
      std::fflush(stdout);
    }
  }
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

INSTANTIATE_TEST_SUITE_P(Calibrated, SlipSeverity, ::testing::Values(0.25, 0.5, 0.8),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "pct" + std::to_string(std::lround(100 * info.param));
                         });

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
  for (const char* name : {"slip", "slip_low_friction", "tick_loss", "sample_drop",
                           "encoder_read_failure", "contact_loss", "sensor_bias"}) {
    const std::string path = std::string(TACSIM_SOURCE_DIR) + "/scenarios/faults/" + name + ".yaml";
    EXPECT_NO_THROW(LoadScenarioFile(path)) << path;
  }
}

}  // namespace
}  // namespace tacsim::sim
