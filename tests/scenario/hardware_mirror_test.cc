// The estimator's hardware constants follow the simulated trackball unless the scenario sets
// them; an explicit value that differs is kept and warned about, once, at the estimator key.

#include "scenario/hardware_mirror.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenario/scenario_io.h"
#include "scenario_test_util.h"

namespace tacsim {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;

struct Loaded {
  Scenario scenario;
  std::vector<Diagnostic> warnings;
};

Loaded Load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  Loaded loaded;
  loaded.scenario = LoadScenarioString(yaml, test::kFile, overrides, nullptr, &loaded.warnings);
  return loaded;
}

TEST(HardwareMirror, DefaultsAgreeAndGiveNoWarning) {
  const Loaded l = Load("name: t\n");
  EXPECT_EQ(l.scenario.estimator.counts_per_rev, l.scenario.sensors.trackball.counts_per_rev);
  EXPECT_EQ(l.scenario.estimator.ball_diameter_m, l.scenario.sensors.trackball.ball_diameter_m);
  EXPECT_EQ(l.scenario.estimator.counts_per_rev, 425) << "the paper's default resolution changed";
  EXPECT_THAT(l.warnings, IsEmpty());
}

TEST(HardwareMirror, UnsetEstimatorKeysFollowTheSensor) {
  const Loaded l =
      Load("name: t\nsensors:\n  trackball: {counts_per_rev: 850, ball_diameter_m: 0.025}\n");
  EXPECT_EQ(l.scenario.estimator.counts_per_rev, 850)
      << "estimator.counts_per_rev did not follow sensors.trackball.counts_per_rev";
  EXPECT_EQ(l.scenario.estimator.ball_diameter_m, 0.025)
      << "estimator.ball_diameter_m did not follow sensors.trackball.ball_diameter_m";
  EXPECT_THAT(l.warnings, IsEmpty());
}

TEST(HardwareMirror, OverridesOfTheSensorAreFollowedToo) {
  const Loaded l = Load("name: t\n", {"sensors.trackball.counts_per_rev=1000"});
  EXPECT_EQ(l.scenario.estimator.counts_per_rev, 1000);
  EXPECT_THAT(l.warnings, IsEmpty());
}

TEST(HardwareMirror, ExplicitEqualValueGivesNoWarning) {
  const Loaded l = Load(
      "name: t\nsensors:\n  trackball: {counts_per_rev: 850}\nestimator: {counts_per_rev: 850}\n");
  EXPECT_EQ(l.scenario.estimator.counts_per_rev, 850);
  EXPECT_THAT(l.warnings, IsEmpty());
}

TEST(HardwareMirror, ExplicitMismatchIsKeptWithOneWarningNamingBothKeys) {
  const Loaded l = Load(
      "name: t\nsensors:\n  trackball: {counts_per_rev: 850}\nestimator:\n  counts_per_rev: 425\n");
  EXPECT_EQ(l.scenario.estimator.counts_per_rev, 425) << "an explicit onboard value must be kept";
  ASSERT_THAT(l.warnings, SizeIs(1));
  const std::string line = l.warnings[0].ToString();
  EXPECT_EQ(l.warnings[0].key_path, "estimator.counts_per_rev");
  EXPECT_THAT(line, HasSubstr(std::string(test::kFile) + ":5:"))
      << "the warning must point at the estimator key: " << line;
  EXPECT_THAT(line, HasSubstr("sensors.trackball.counts_per_rev = 850"));
  EXPECT_THAT(line, HasSubstr("reads 2 x the distance")) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos) << "one line: " << line;
}

TEST(HardwareMirror, DiameterMismatchFromAnOverrideIsWarnedAtTheOverride) {
  const Loaded l = Load("name: t\n", {"estimator.ball_diameter_m=0.038"});
  ASSERT_THAT(l.warnings, SizeIs(1));
  const std::string line = l.warnings[0].ToString();
  EXPECT_THAT(line, HasSubstr("--set estimator.ball_diameter_m=0.038")) << line;
  EXPECT_THAT(line, HasSubstr("sensors.trackball.ball_diameter_m = 0.019")) << line;
  EXPECT_THAT(line, HasSubstr("reads 2 x the distance")) << line;
}

TEST(HardwareMirror, AResolvedScenarioReadsBackWithoutWarning) {
  // a run folder's scenario.yaml writes every key out: followed values must not warn later
  const Loaded first = Load("name: t\nsensors:\n  trackball: {counts_per_rev: 850}\n");
  const Loaded again = Load(ScenarioToYaml(first.scenario));
  EXPECT_EQ(again.scenario.estimator.counts_per_rev, 850);
  EXPECT_THAT(again.warnings, IsEmpty());
}

TEST(HardwareMirror, InvalidSensorValueIsReportedOnceBySensorKey) {
  try {
    Load("name: t\nsensors:\n  trackball: {counts_per_rev: 0}\n");
    FAIL() << "counts_per_rev 0 loaded";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sensors.trackball.counts_per_rev"));
    EXPECT_THAT(std::string(e.what()), ::testing::Not(HasSubstr("estimator.counts_per_rev")))
        << "the invalid sensor value must not be echoed through the estimator key";
  }
}

}  // namespace
}  // namespace tacsim
