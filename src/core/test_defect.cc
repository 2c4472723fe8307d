// The defect catalogue and the environment switch: compiled into tacsim_core only with the CMake
// option TACSIM_TEST_DEFECTS=ON (src/core/CMakeLists.txt).
#include "core/test_defect.h"

#include <cstdio>
#include <cstdlib>

#if !TACSIM_TEST_DEFECT_HOOKS
#error "core/test_defect.cc belongs to a TACSIM_TEST_DEFECTS=ON build only"
#endif

namespace tacsim::core {
namespace {

TestDefect ReadActiveTestDefect() {
  const char* value = std::getenv("TACSIM_TEST_DEFECT");
  if (value == nullptr || *value == '\0') return TestDefect::kNone;
  const std::string name = value;
  for (const TestDefectInfo& info : TestDefectCatalogue()) {
    if (name == info.name) return info.defect;
  }
  std::fprintf(stderr, "TACSIM_TEST_DEFECT: unknown defect '%s'; the catalogue:", value);
  for (const TestDefectInfo& info : TestDefectCatalogue()) std::fprintf(stderr, " %s", info.name);
  std::fprintf(stderr, "\n");
  std::abort();
}

}  // namespace

const std::vector<TestDefectInfo>& TestDefectCatalogue() {
  using D = TestDefect;
  // the defects every flight shows are caught by the paper sets' bands
  constexpr const char* kPaperBands = "regression.paper_sets_nominal_meet_bands";
  static const std::vector<TestDefectInfo> catalogue = {
      {D::kThetaSign, "theta_sign", "theta reaches eqs 1 and 5 with the wrong sign", kPaperBands},
      {D::kKScale5Pct, "k_scale_5pct", "trackball constant 5 % too large", kPaperBands},
      {D::kPhiOffset2Deg, "phi_offset_2deg", "EE-IMU heading 2 deg off", kPaperBands},
      {D::kKOff2Pct, "k_off_2pct", "trackball constant 2 % too large", kPaperBands},
      {D::kHeadingOffset1Deg, "heading_offset_1deg", "EE-IMU heading 1 deg off", kPaperBands},
      {D::kMedianWindowIgnored, "median_window_ignored",
       "the increment median runs with window 1 whatever is set",
       "estimator_unit_tests.OdometryPathTest.MedianThreeRemovesATickBurstAtRest"},
      {D::kTrackballAxesSwapped, "trackball_axes_swapped", "x and z counts trade places in eq 2",
       "estimator_unit_tests.OdometryEquationsTest.Eq2to4NeutralHeadingMapsOAxesOntoSAxes"},
      {D::kStalePhiSample, "stale_phi_sample",
       "eq 3 rotates by the heading held at the previous trackball sample",
       "estimator_unit_tests.OdometryEquationsTest.Eq3UsesTheHeadingHeldAtEachSample"},
      {D::kIkTiltDropped, "ik_tilt_dropped", "eq 5 rotates the arm by Rz(-theta) only",
       "estimator_unit_tests.OdometryEquationsTest.Eq5WithAndWithoutTheImuTilt"},
      {D::kContactDetectionLate, "contact_detection_late", "stable contact declared 0.5 s late",
       "control_unit_tests.ContactDetectorTest."
       "CompressionHeldForMoreThanThreeSecondsIsStableContact"},
      {D::kContactLossIgnored, "contact_loss_ignored", "the contact detector never reports a loss",
       "control_unit_tests.ContactDetectorTest."
       "LossNeedsSmallCompressionAndNoRollingAndRegainNeedsCompression"},
      {D::kDistancePidSign, "distance_pid_sign", "the spring PID pushes the setpoint the wrong way",
       "control_unit_tests.DistancePidTest.TooLittleCompressionMovesTheSetpointTowardTheWall"},
      {D::kYawAlignerSign, "yaw_aligner_sign",
       "the 2-point yaw controller turns away from the wall",
       "control_unit_tests.YawAlignerTest."
       "WallTurnedCounterClockwiseGivesPositiveThetaAndTurnsTheBodyCounterClockwise"},
      {D::kTrackballRemainderDropped, "trackball_remainder_dropped",
       "sub-count travel of each physics step is thrown away",
       "sensors_unit_tests.TrackballSensorTest.QuantisationDoesNotDriftOverSubCountMotion"},
      {D::kTickLossEffectDisabled, "tick_loss_effect_disabled",
       "tick_loss flags its hits but the counts still arrive",
       "faults_integration_tests.FaultFlight."
       "TickLossLosesItsShareWhileSampleDropLosesAlmostNothing"},
      {D::kSampleDropEffectDisabled, "sample_drop_effect_disabled",
       "sample_drop flags its hits but the samples still arrive",
       "sensors_unit_tests.TrackballSensorTest.FaultHookScalesIncrementsAndDropsSamples"},
      {D::kSlipNotInjected, "slip_not_injected", "a slip window never takes the traction away",
       "faults_unit_tests.FaultInjector.SlipLosesTractionForItsShareOfEveryPeriodAndBrakesTheBall"},
      {D::kCoverageThreshold2p5mm, "coverage_threshold_2p5mm",
       "coverage counts compression from 2.5 mm instead of 1 mm",
       "metrics_unit_tests.CoverageTest.CompressionThresholdIsOneMillimetre"},
      {D::kSeedIgnored, "seed_ignored", "tacsim run --seed N keeps the scenario's seed",
       "app.run_is_deterministic"},
  };
  return catalogue;
}

TestDefect ActiveTestDefect() {
  static const TestDefect active = ReadActiveTestDefect();
  return active;
}

std::string TestDefectName(TestDefect defect) {
  for (const TestDefectInfo& info : TestDefectCatalogue()) {
    if (info.defect == defect) return info.name;
  }
  return "none";
}

}  // namespace tacsim::core
