// Replay and calibration on synthetic logs whose trackball counts come from a known path with a
// known scale error and heading error: the estimator re-run with the fitted parameters must give
// back the path, and the fit must recover the parameters.

#include "metrics/calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/replay.h"
#include "metrics/run_metrics.h"
#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {

using test::kDeg;
using test::kK0;

// a wavy line: 0.1 m/s along x_S with a 4 cm vertical sine, 30 s
std::vector<Eigen::Vector2d> WavyPath(double direction_deg = 0.0) {
  return test::SamplePath(
      [&](double t) -> Eigen::Vector2d {
        const Eigen::Vector2d p(0.1 * t, 0.04 * std::sin(2.0 * kPi * 0.1 * t / 0.6));
        return test::RotateAboutWallNormal(p, -direction_deg * kDeg);
      },
      30.0);
}

// a run to calibrate on: the rows with the transitions and phase they log
CalibrationRun RunOf(const std::vector<LogRow>& rows) {
  CalibrationRun run;
  run.rows = rows;
  run.transitions = TransitionsFromLog(rows);
  run.phase = PhaseTimesFromLog(rows);
  return run;
}

// a run whose ball reads k_true per count and whose O frame is turned by heading_error_deg more
// than the logged phi says
CalibrationRun MakeRun(const std::vector<Eigen::Vector2d>& path, double k_true_scale,
                       double heading_error_deg, double phi_logged_deg = 0.0) {
  test::SyntheticOptions o;
  o.phi_imu_rad = phi_logged_deg * kDeg;
  std::vector<LogRow> rows = test::MakeLog(path, path, o);
  test::WriteCounts(path, k_true_scale * kK0, (phi_logged_deg + heading_error_deg) * kDeg,
                    o.pre_contact_rows, &rows);
  return RunOf(rows);
}

TEST(ReplayTest, CorrectParametersGiveBackTheTruePath) {
  const std::vector<Eigen::Vector2d> path = WavyPath();
  const CalibrationRun run = MakeRun(path, 1.04, 1.0, 5.0);
  estimator::EstimatorParams params;
  params.k_scale = 1.04;
  params.phi_offset_deg = 1.0;
  const std::vector<LogRow> rows = ReplayEstimator(run.rows, params, run.transitions);
  for (size_t i = 0; i < rows.size(); ++i) {
    const int k = static_cast<int>(i) - 10;
    if (k < 0) continue;
    const Eigen::Vector2d p(rows[i].p_SO_est.x(), rows[i].p_SO_est.z());
    ASSERT_LT((p - path[k]).norm(), 2.0 * 1.04 * kK0) << "replayed p_SO at row " << i;
    ASSERT_TRUE(rows[i].est_valid) << "est_valid at row " << i;
  }
  EXPECT_FALSE(rows[0].est_valid) << "no estimate before contact";
}

TEST(ReplayTest, ReplayWithTheLoggedParametersIsBitIdenticalToADirectRun) {
  // replay twice: same bits; the estimate columns are the only ones that change
  const CalibrationRun run = MakeRun(WavyPath(), 1.0, 0.0);
  estimator::EstimatorParams params;
  params.median_window = 3;
  const std::vector<LogRow> a = ReplayEstimator(run.rows, params, run.transitions);
  const std::vector<LogRow> b = ReplayEstimator(a, params, run.transitions);
  EXPECT_EQ(CountEstimateDifferences(a, b), 0) << "replay of a replay";
  EXPECT_GT(CountEstimateDifferences(run.rows, a), 0) << "hand-made estimate vs replay";
  EXPECT_EQ(a[50].tb_counts_x, run.rows[50].tb_counts_x) << "samples untouched";
}

TEST(ReplayTest, BodyImuTiltSourceWarns) {
  const CalibrationRun run = MakeRun(WavyPath(), 1.0, 0.0);
  estimator::EstimatorParams params;
  params.tilt_source = "body_imu";
  std::string warning;
  const std::vector<LogRow> rows = ReplayEstimator(run.rows, params, run.transitions, &warning);
  EXPECT_NE(warning.find("body_imu"), std::string::npos) << warning;
  EXPECT_TRUE(rows[50].est_valid) << "replayed with the EE attitude instead";
}

TEST(ReplayTest, WindowMeanPairingWarnsAndPairsTheOneLoggedAttitude) {
  // log.csv holds one EE attitude per trackball row: the window mean is that sample, so the
  // replay equals the held pairing bit for bit, and says so
  const CalibrationRun run = MakeRun(WavyPath(20.0), 1.0, 0.0);
  estimator::EstimatorParams held;
  held.tilt_compensation = true;
  estimator::EstimatorParams windowed = held;
  windowed.attitude_pairing = "window_mean";
  std::string warning;
  const std::vector<LogRow> a = ReplayEstimator(run.rows, held, run.transitions);
  const std::vector<LogRow> b = ReplayEstimator(run.rows, windowed, run.transitions, &warning);
  EXPECT_NE(warning.find("attitude_pairing"), std::string::npos) << warning;
  EXPECT_EQ(CountEstimateDifferences(a, b), 0) << "window_mean replay against held replay";
  EXPECT_TRUE(b[50].est_valid) << "replayed estimate valid";
}

TEST(CalibrationTest, RecoversKnownScaleAndHeadingOffset) {
  // the ball reads 3.7 % long per count and the plate is turned 0.8 deg beyond the logged phi
  const std::vector<CalibrationRun> runs = {MakeRun(WavyPath(), 1.037, 0.8, 2.0),
                                            MakeRun(WavyPath(20.0), 1.037, 0.8, -3.0)};
  const CalibrationResult fit = Calibrate(runs);
  EXPECT_NEAR(fit.k_scale, 1.037, 0.005 * 1.037) << "k_scale within 0.5 %";
  EXPECT_NEAR(fit.phi_offset_deg, 0.8, 0.1) << "phi_offset_deg within 0.1 deg";
  EXPECT_FALSE(fit.k_scale_at_bound);
  EXPECT_FALSE(fit.phi_offset_at_bound);
  EXPECT_GT(std::abs(fit.on_track_median_before_pct), 3.0)
      << "raw on-track median ~ +3.6 % (odometry short)";
  EXPECT_LT(std::abs(fit.on_track_median_after_pct), 0.05) << "calibrated on-track median";
  EXPECT_LT(std::abs(fit.off_track_median_after_pct), 0.05) << "calibrated off-track median";
  EXPECT_GT(fit.segments, 100);
}

TEST(CalibrationTest, RecoversAShortBallAndANegativeOffsetWithTheMedianFilter) {
  // the paper's case: raw odometry ~4 % short -> k_scale ~ 1/0.96
  const std::vector<CalibrationRun> runs = {MakeRun(WavyPath(), 1.0 / 0.96, -1.5)};
  CalibrationOptions options;
  options.median_window = 3;
  const CalibrationResult fit = Calibrate(runs, options);
  EXPECT_NEAR(fit.k_scale, 1.0 / 0.96, 0.005 / 0.96) << "k_scale within 0.5 %";
  EXPECT_NEAR(fit.phi_offset_deg, -1.5, 0.1) << "phi_offset_deg within 0.1 deg";
  EXPECT_EQ(fit.median_window, 3);
}

TEST(CalibrationTest, FunctionalWindowFitIgnoresTheSlidingStretches) {
  // the ball slides (sees nothing) over 0.15 m of every 0.5 m of the path: the fit over all
  // segments absorbs the loss into k, the fit on the functional windows recovers the ball's scale
  const std::vector<Eigen::Vector2d> path = WavyPath();
  std::vector<Eigen::Vector2d> seen = {path[0]};
  double s_m = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d step = path[i] - path[i - 1];
    s_m += step.norm();
    const bool sliding = std::fmod(s_m, 0.5) > 0.35;
    seen.push_back(seen.back() + (sliding ? Eigen::Vector2d::Zero() : step));
  }
  test::SyntheticOptions o;
  std::vector<LogRow> rows = test::MakeLog(path, path, o);
  test::WriteCounts(seen, 1.04 * kK0, 0.0, o.pre_contact_rows, &rows);
  const CalibrationRun run = RunOf(rows);
  const CalibrationResult all = Calibrate({run});
  CalibrationOptions options;
  options.functional_only = true;
  const CalibrationResult functional = Calibrate({run}, options);
  EXPECT_GT(all.k_scale, 1.04 * 1.1) << "k_scale fitted over all segments takes up the slip";
  EXPECT_NEAR(functional.k_scale, 1.04, 0.005 * 1.04) << "k_scale fitted on functional windows";
  EXPECT_LT(functional.segments, all.segments) << "the sliding stretches are left out";
  EXPECT_GT(functional.segments, 50);
}

TEST(CalibrationTest, FitAgainstThePhysicalTruthIgnoresTheMotionCaptureLength) {
  // the mocap truth reads the path 5 % long (the simulated contact point does not): the fit
  // against the mocap takes the 5 % into k, the fit against the contact-point truth does not
  const std::vector<Eigen::Vector2d> path = WavyPath();
  std::vector<Eigen::Vector2d> mocap_path;
  for (const Eigen::Vector2d& p : path) mocap_path.push_back(1.05 * p);
  test::SyntheticOptions o;
  std::vector<LogRow> rows = test::MakeLog(mocap_path, mocap_path, o);
  const std::vector<LogRow> physical = test::MakeLog(path, path, o);
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].p_WO = physical[i].p_WO;  // the simulation's tip, body and wall
    rows[i].p_WB = physical[i].p_WB;
    rows[i].q_WB = physical[i].q_WB;
  }
  test::WriteCounts(path, 1.02 * kK0, 0.0, o.pre_contact_rows, &rows);
  const CalibrationRun run = RunOf(rows);
  const CalibrationResult mocap = Calibrate({run});
  CalibrationOptions options;
  options.truth = TruthSource::kPhysical;
  const CalibrationResult contact_point = Calibrate({run}, options);
  EXPECT_NEAR(mocap.k_scale, 1.02 * 1.05, 0.005) << "k_scale against the mocap truth";
  EXPECT_NEAR(contact_point.k_scale, 1.02, 0.005) << "k_scale against the contact-point truth";
  EXPECT_NEAR(contact_point.phi_offset_deg, 0.0, 0.1) << "phi_offset_deg";
  EXPECT_LT(std::abs(contact_point.on_track_median_after_pct), 0.05)
      << "calibrated on-track median against the contact-point truth";
}

TEST(CalibrationTest, FitIsAbsoluteWhateverTheRunsFlewWith) {
  // the starting k_scale / offset of the runs do not change the fitted absolute values
  std::vector<CalibrationRun> runs = {MakeRun(WavyPath(), 1.02, 0.5)};
  const CalibrationResult a = Calibrate(runs);
  runs[0].params.k_scale = 1.3;
  runs[0].params.phi_offset_deg = -4.0;
  const CalibrationResult b = Calibrate(runs);
  EXPECT_NEAR(a.k_scale, b.k_scale, 1e-6) << "k_scale";
  EXPECT_NEAR(a.phi_offset_deg, b.phi_offset_deg, 1e-4) << "phi_offset_deg";
}

TEST(CalibrationTest, NoSegmentsIsAnError) {
  CalibrationRun run = MakeRun(test::Line(0.02), 1.0, 0.0);
  EXPECT_THROW(Calibrate({run}), std::runtime_error);
}

TEST(CalibrationTest, SearchFindsARootOrTheSmallestMagnitude) {
  EXPECT_NEAR(FindZeroOrMinimum([](double x) { return 2.0 - x; }, 0.0, 5.0, 1e-9), 2.0, 1e-8);
  EXPECT_NEAR(
      FindZeroOrMinimum([](double x) { return (x - 1.0) * (x - 1.0) + 1.0; }, -3.0, 4.0, 1e-9), 1.0,
      1e-6)
      << "golden section without a sign change";
}

}  // namespace
}  // namespace tacsim::metrics
