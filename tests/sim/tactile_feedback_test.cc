// Integration: contact-based flight control. The five paper sets' nominal regression
// flights flown twice, mission.feedback mocap and tactile (motion capture dropped from the first
// contact on), scored by the metrics code against the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "metrics/run_metrics.h"
#include "scenario/scenario_io.h"
#include "sim/simulation.h"

namespace tacsim::sim {
namespace {

faults::FaultSpec MocapDroppedFromContact() {
  faults::FaultSpec dropout;
  dropout.type = "mocap_dropout";
  dropout.anchor = "contact";
  dropout.start_s = 0.0;
  return dropout;
}

Scenario NominalSet(int set) {
  return LoadScenarioFile(std::string(TACSIM_SOURCE_DIR) + "/tests/regression/scenarios/paper_set" +
                          std::to_string(set) + "_nominal.yaml");
}

Scenario OnTactileFeedback(Scenario scenario) {
  scenario.mission.feedback = "tactile";
  scenario.faults.push_back(MocapDroppedFromContact());
  return scenario;
}

metrics::RunMetrics Score(const RunResult& result) {
  metrics::PhaseTimes phase;
  phase.t_contact_us = result.t_contact_us;
  phase.t_aligned_us = result.t_aligned_us;
  for (const RunEvent& event : result.events) {
    if (event.type == "trajectory_finished") {
      phase.t_end_us = event.t_us;
      break;
    }
  }
  return metrics::ComputeRunMetrics(result.log, phase, EeGeometry());
}

class TactileFeedback : public ::testing::TestWithParam<int> {};

TEST_P(TactileFeedback, FliesThePathWithoutMotionCaptureAsWellAsWithIt) {
  const int set = GetParam();
  const Scenario mocap_scenario = NominalSet(set);
  const RunResult mocap = Simulation(mocap_scenario).Run();
  const RunResult tactile = Simulation(OnTactileFeedback(mocap_scenario)).Run();
  ASSERT_TRUE(mocap.ok) << "set " << set << " mocap feedback: " << mocap.failure;
  ASSERT_TRUE(tactile.ok) << "set " << set << " tactile feedback: " << tactile.failure;
  EXPECT_EQ(tactile.mission_outcome, "completed") << "set " << set << " tactile: mission outcome";
  const metrics::RunMetrics m = Score(mocap);
  const metrics::RunMetrics t = Score(tactile);
  std::printf(
      "set %d: coverage %.1f / %.1f %%, TCP tracking RMS %.1f / %.1f mm, fed body error at the "
      "path end %.1f mm (odometry %.1f mm) [mocap / tactile]\n",
      set, m.coverage_pct, t.coverage_pct, 1e3 * m.feedback.tcp_tracking_rms_m,
      1e3 * t.feedback.tcp_tracking_rms_m, 1e3 * t.feedback.body_error_final_m,
      1e3 * t.feedback.odometry_body_error_final_m);
  EXPECT_TRUE(t.feedback.tactile) << "set " << set << ": the log records the tactile feedback";
  EXPECT_FALSE(m.feedback.tactile) << "set " << set << ": the log records the mocap feedback";
  EXPECT_GE(t.coverage_pct, m.coverage_pct - 2.0)
      << "set " << set << ": coverage [%] on the tactile feedback against the mocap-fed run";
  EXPECT_GT(t.feedback.tracking_rows, 100) << "set " << set << ": rows of the path";
  EXPECT_LT(t.feedback.tcp_tracking_rms_m, 0.02)
      << "set " << set << ": RMS of the true TCP against the commanded wall path [m]";
  // the loop adds little to the odometry's own error (+1 mm where that error is tiny)
  EXPECT_LT(t.feedback.body_error_final_m, 1.5 * t.feedback.odometry_body_error_final_m + 0.001)
      << "set " << set << ": fed body position error at the path end [m]";
}

INSTANTIATE_TEST_SUITE_P(PaperSets, TactileFeedback, ::testing::Values(1, 2, 3, 4, 5),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "set" + std::to_string(info.param);
                         });

// Across the envelope: wall angle, path speed and friction drawn uniformly (Python
// random.Random(19) over [-25, 25] deg, [0.05, 0.2] m/s, [0.4, 1.0]; the four hardest of ten
// draws: the steep walls, where the plate presses only 0.4-0.9 mm while aligning, and the fast
// paths). Measured on all ten (2026-12-20, isotropic bearing, README): every run completes, the
// fed position ends 0.6-4.6 mm off (the odometry's own error 0.7-4.7 mm), the tracking RMS is
// 7.4-29.5 mm and exceeds 2 cm above ~0.14 m/s.
struct EnvelopeDraw {
  double wall_yaw_deg, speed_mps, friction;
};

class TactileFeedbackEnvelope : public ::testing::TestWithParam<EnvelopeDraw> {};

TEST_P(TactileFeedbackEnvelope, CompletesAndFeedsTheOdometrysPosition) {
  const EnvelopeDraw draw = GetParam();
  Scenario scenario = OnTactileFeedback(NominalSet(4));
  scenario.wall.yaw_deg = draw.wall_yaw_deg;
  scenario.wall.friction = draw.friction;
  scenario.randomize.friction = 0.0;
  scenario.mission.trajectory.speed_mps = draw.speed_mps;
  const RunResult run = Simulation(scenario).Run();
  ASSERT_TRUE(run.ok) << "wall " << draw.wall_yaw_deg << " deg: " << run.failure;
  EXPECT_EQ(run.mission_outcome, "completed") << "wall " << draw.wall_yaw_deg << " deg";
  const metrics::RunMetrics t = Score(run);
  std::printf(
      "wall %.1f deg, %.3f m/s, friction %.2f: coverage %.1f %%, TCP tracking RMS %.1f mm, "
      "fed body error %.1f mm (odometry %.1f mm)\n",
      draw.wall_yaw_deg, draw.speed_mps, draw.friction, t.coverage_pct,
      1e3 * t.feedback.tcp_tracking_rms_m, 1e3 * t.feedback.body_error_final_m,
      1e3 * t.feedback.odometry_body_error_final_m);
  EXPECT_GE(t.coverage_pct, 90.0) << "wall " << draw.wall_yaw_deg << " deg: coverage [%]";
  EXPECT_LT(t.feedback.body_error_final_m, 1.5 * t.feedback.odometry_body_error_final_m + 0.001)
      << "wall " << draw.wall_yaw_deg << " deg: fed body position error at the path end [m]";
  EXPECT_LT(t.feedback.tcp_tracking_rms_m, 0.02 + 0.15 * std::max(0.0, draw.speed_mps - 0.1))
      << "wall " << draw.wall_yaw_deg << " deg, " << draw.speed_mps
      << " m/s: TCP tracking RMS [m] (2 cm at the paper's 0.1 m/s, +1.5 cm per 0.1 m/s above)";
}

INSTANTIATE_TEST_SUITE_P(RandomDraws, TactileFeedbackEnvelope,
                         ::testing::Values(EnvelopeDraw{-19.6, 0.099, 0.59},
                                           EnvelopeDraw{-14.9, 0.131, 0.63},
                                           EnvelopeDraw{11.7, 0.17, 0.65},
                                           EnvelopeDraw{-20.0, 0.159, 0.85}));

// After t_c the tactile feedback uses no motion capture at all: dropping it changes nothing
TEST(TactileFeedbackDropout, MotionCaptureDroppedFromContactChangesNothing) {
  const Scenario tactile = OnTactileFeedback(NominalSet(4));
  Scenario with_mocap = tactile;
  with_mocap.faults.clear();
  const RunResult dropped = Simulation(tactile).Run();
  const RunResult received = Simulation(with_mocap).Run();
  ASSERT_TRUE(dropped.ok && received.ok) << dropped.failure << received.failure;
  ASSERT_EQ(dropped.log.size(), received.log.size()) << "log rows";
  for (size_t i = 0; i < dropped.log.size(); ++i) {
    ASSERT_EQ(dropped.log[i].p_WB, received.log[i].p_WB) << "true body position, row " << i;
    ASSERT_EQ(dropped.log[i].p_SB_feedback, received.log[i].p_SB_feedback)
        << "fed body position, row " << i;
  }
}

// A contact loss: the vehicle flies on the IMU, re-approaches and resumes; a hold shorter than
// the re-approach ends the run with a named reason
TEST(TactileFeedbackContactLoss, HoldsOnTheImuForHoldSecondsAndNoLonger) {
  const Scenario scenario = LoadScenarioFile(std::string(TACSIM_SOURCE_DIR) +
                                             "/scenarios/faults/contact_loss_tactile.yaml");
  const RunResult resumed = Simulation(scenario).Run();
  ASSERT_TRUE(resumed.ok) << resumed.failure;
  EXPECT_EQ(resumed.mission_outcome, "completed") << "mission after the re-approach";
  Scenario short_hold = scenario;
  short_hold.estimator.inertial.hold_s = 6.0;
  const RunResult lost = Simulation(short_hold).Run();
  EXPECT_FALSE(lost.ok) << "a 6 s hold is shorter than the 7.3 s re-approach";
  EXPECT_NE(lost.failure.find("position feedback lost: no tactile fix"), std::string::npos)
      << lost.failure;
  EXPECT_EQ(lost.mission_outcome, "sim_failed");
}

// Contact that cannot be regained: the push-off held to the end of the flight (8 N, which the
// re-approach cannot overcome). With the default hold the run fails hold_s after the loss was
// noticed; with a hold longer than the flight the mission's re-approach gives up instead
// (reapproach_max_m past the last contact), departs and lands on the IMU, and says so.
TEST(TactileFeedbackContactLoss, ContactThatCannotBeRegainedEndsAtTheHoldOrTheReapproachLimit) {
  Scenario scenario = LoadScenarioFile(std::string(TACSIM_SOURCE_DIR) +
                                       "/scenarios/faults/contact_loss_tactile.yaml");
  ASSERT_EQ(scenario.faults[0].type, "contact_loss");
  scenario.faults[0].push_force_n = 8.0;
  scenario.faults[0].end_s = 59.0;
  const RunResult held = Simulation(scenario).Run();
  EXPECT_FALSE(held.ok) << "contact never regained, yet the run succeeded";
  EXPECT_NE(held.failure.find("no tactile fix for 10 s (estimator.inertial.hold_s)"),
            std::string::npos)
      << held.failure;
  EXPECT_EQ(held.mission_outcome, "sim_failed");
  const auto lost = std::find_if(held.events.begin(), held.events.end(),
                                 [](const RunEvent& e) { return e.type == "contact_lost"; });
  ASSERT_NE(lost, held.events.end()) << "no contact_lost event";
  // the last fix came before the loss was noticed (the mission notices it ~0.5 s late)
  const double after_loss_s = held.failure_time_s - 1e-6 * lost->t_us;
  EXPECT_GT(after_loss_s, 9.0) << "failure [s] after the contact_lost event";
  EXPECT_LE(after_loss_s, 10.0 + 1e-3) << "failure [s] after the contact_lost event";

  Scenario long_hold = scenario;
  long_hold.estimator.inertial.hold_s = 60.0;
  const RunResult gave_up = Simulation(long_hold).Run();
  ASSERT_TRUE(gave_up.ok) << gave_up.failure;
  EXPECT_EQ(gave_up.mission_outcome, "recovery_failed") << "mission outcome";
  EXPECT_FALSE(gave_up.mission_complete) << "a mission that gave up is not complete";
  const auto landed = std::find_if(
      gave_up.events.begin(), gave_up.events.end(),
      [](const RunEvent& e) { return e.type == "state_changed" && e.detail == "LAND->DONE"; });
  EXPECT_NE(landed, gave_up.events.end()) << "the vehicle did not land after giving up";
}

}  // namespace
}  // namespace tacsim::sim
