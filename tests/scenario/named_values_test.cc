// Name tables (core/named_values.h): every table's names round-trip through its parser and
// ToString, the validation of a bad value lists exactly the table's names and suggests the
// closest, and the `tacsim keys` descriptions of the enum-like keys match the tables.

#include "core/named_values.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "control/mission_params.h"
#include "control/trajectory.h"
#include "estimator/estimator_params.h"
#include "faults/fault_type.h"
#include "metrics/expect_check.h"
#include "scenario/did_you_mean.h"
#include "scenario/scenario_io.h"
#include "scenario/scenario_keys.h"
#include "scenario/scenario_reference.h"
#include "scenario_test_util.h"

namespace tacsim {
namespace {

using ::testing::HasSubstr;

// problems of the minimal scenario with `overrides`, as messages ("" when it loads)
std::string WithSet(const std::vector<std::string>& overrides) {
  try {
    LoadScenarioString("name: t\n", test::kFile, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

template <typename Row, std::size_t N>
void ExpectUniqueNames(const std::array<Row, N>& table, const char* what) {
  std::set<std::string> seen;
  for (const Row& row : table) {
    EXPECT_TRUE(seen.insert(row.name).second) << what << ": '" << row.name << "' twice";
    EXPECT_STRNE(row.name, "") << what;
  }
}

// Parse(ToString(value)) == value and ToString(Parse(name)) == name for every row
template <typename Row, std::size_t N, typename Parse>
void ExpectRoundTrip(const std::array<Row, N>& table, Parse parse, const char* what) {
  ExpectUniqueNames(table, what);
  for (const Row& row : table) {
    EXPECT_EQ(parse(row.name), row.value) << what << " " << row.name;
    EXPECT_STREQ(ToString(row.value), row.name) << what;
    EXPECT_STREQ(NameOf(table, row.value), row.name) << what;
    EXPECT_EQ(ValueOf(table, row.name), row.value) << what;
  }
  EXPECT_FALSE(ValueOf(table, "no_such_name").has_value()) << what;
}

GTEST_TEST(NamedValuesTest, HelpersReadTheTable) {
  constexpr std::array<NamedChoice, 3> kTable = {{{"a", "first"}, {"b", ""}, {"c", "third"}}};
  EXPECT_EQ(JoinNames(kTable), "a | b | c");
  EXPECT_EQ(JoinNames(kTable, ", "), "a, b, c");
  EXPECT_EQ(JoinNamesWithDocs(kTable), "a (first) | b | c (third)");
  EXPECT_EQ(NamesOf(kTable), (std::vector<std::string>{"a", "b", "c"}));
  static_assert(IsNameOf(kTable, "b") && !IsNameOf(kTable, "d"));
  EXPECT_EQ(FindByName(kTable, "c"), &kTable[2]);
  EXPECT_EQ(FindByName(kTable, "C"), nullptr) << "names are exact";
}

GTEST_TEST(NamedValuesTest, FaultTablesRoundTrip) {
  ExpectRoundTrip(faults::kFaultTypes, faults::ParseFaultType, "fault type");
  ExpectRoundTrip(faults::kFaultAnchors, faults::ParseFaultAnchor, "fault anchor");
  ExpectRoundTrip(faults::kFaultBalls, faults::ParseFaultBall, "fault ball");
  EXPECT_THROW(faults::ParseFaultType("slipp"), std::invalid_argument);
  EXPECT_THROW(faults::ParseFaultAnchor("start"), std::invalid_argument);
  EXPECT_THROW(faults::ParseFaultBall("x31"), std::invalid_argument);
  // the per-sample flag of the rows is IsPerSample
  std::vector<std::string> per_sample;
  for (const faults::FaultTypeInfo& row : faults::kFaultTypes) {
    EXPECT_EQ(faults::IsPerSample(row.value), row.per_sample) << row.name;
    if (row.per_sample) per_sample.push_back(row.name);
  }
  EXPECT_EQ(JoinWords(per_sample), "tick_loss, sample_drop, encoder_read_failure");
}

GTEST_TEST(NamedValuesTest, ControlAndEstimatorTablesRoundTrip) {
  ExpectRoundTrip(
      control::kTrajectoryTypes,
      [](const std::string& name) { return *control::ParseTrajectoryType(name); },
      "trajectory type");
  ExpectUniqueNames(control::kFeedbackModes, "feedback");
  ExpectUniqueNames(control::kApproachHeadings, "approach heading");
  EXPECT_FALSE(control::ParseTrajectoryType("spiral").has_value());
  ExpectUniqueNames(estimator::kTiltSources, "tilt source");
  ExpectUniqueNames(estimator::kAttitudePairings, "attitude pairing");
  ExpectUniqueNames(estimator::kFusionModes, "fusion");
  ExpectUniqueNames(sim::kBearingModels, "bearing model");
  ExpectUniqueNames(kPaperSets, "paper set");
  ExpectUniqueNames(metrics::kMissionOutcomes, "mission outcome");
  EXPECT_EQ(metrics::MissionOutcomeNames(), NamesOf(metrics::kMissionOutcomes));
}

// the defaults of the parameter structs are names of their tables
GTEST_TEST(NamedValuesTest, DefaultsAreNamesOfTheTables) {
  const Scenario s;
  EXPECT_TRUE(IsNameOf(estimator::kTiltSources, s.estimator.tilt_source));
  EXPECT_TRUE(IsNameOf(estimator::kAttitudePairings, s.estimator.attitude_pairing));
  EXPECT_TRUE(IsNameOf(estimator::kFusionModes, s.estimator.fusion));
  EXPECT_TRUE(IsNameOf(control::kFeedbackModes, s.mission.feedback));
  EXPECT_TRUE(IsNameOf(control::kApproachHeadings, s.mission.approach_heading));
  EXPECT_TRUE(IsNameOf(control::kTrajectoryTypes, s.mission.trajectory.type));
  EXPECT_TRUE(IsNameOf(sim::kBearingModels, s.end_effector.ball_bearing_model));
  const faults::FaultSpec fault;
  EXPECT_TRUE(IsNameOf(faults::kFaultAnchors, fault.anchor));
  EXPECT_TRUE(IsNameOf(faults::kFaultBalls, fault.ball));
}

// the `--set` override that puts `value` at the ChoiceKey's path, and that path in messages
std::pair<std::string, std::string> Override(const std::string& key_path,
                                             const std::string& value) {
  const std::string fault_prefix = "faults[].";
  if (key_path.rfind(fault_prefix, 0) == 0) {
    const std::string field = key_path.substr(fault_prefix.size());
    const std::string type = field == "type" ? value : "slip";
    std::string fault = "{type: " + type;
    if (field != "type") fault += ", " + field + ": " + value;
    return {"faults=[" + fault + "}]", "faults[0]." + field};
  }
  return {key_path + "=" + value, key_path};
}

GTEST_TEST(NamedValuesTest, EveryNameOfEveryChoiceKeyIsValid) {
  for (const ChoiceKey& key : ChoiceKeys()) {
    for (const std::string& name : key.names) {
      EXPECT_EQ(WithSet({Override(key.key_path, name).first}), "") << key.key_path << " " << name;
    }
  }
}

GTEST_TEST(NamedValuesTest, BadValueListsTheTableAndSuggestsTheClosest) {
  for (const ChoiceKey& key : ChoiceKeys()) {
    for (const std::string& name : key.names) {
      const std::string typo = name + "z";
      const auto [set, path] = Override(key.key_path, typo);
      EXPECT_THAT(WithSet({set}), HasSubstr(path + ": unknown " + key.what + " '" + typo +
                                            "'; valid values: " + JoinWords(key.names) +
                                            " (did you mean '" + name + "'?)"))
          << set;
    }
  }
}

// the descriptions `tacsim keys` prints (docs/scenario-keys.md) name the table's values, in
// table order; the keys whose Serialize is not generated from the table are pinned here
GTEST_TEST(NamedValuesTest, KeysDescriptionsMatchTheTables) {
  std::map<std::string, std::string> docs;
  for (const ScenarioKeyDoc& row : ScenarioKeyDocs()) docs[row.key_path] = row.doc;
  const std::map<std::string, std::string> expected = {
      {"paper_set", "Table II set this scenario reproduces (" +
                        std::string(kPaperSets.front().name) + ".." + kPaperSets.back().name + ")"},
      {"end_effector.ball_bearing_model",
       "trackball bearing friction: " + JoinNamesWithDocs(sim::kBearingModels)},
      {"estimator.tilt_source", "attitude source of phi and theta_IMU in eq 1: " +
                                    JoinNamesWithDocs(estimator::kTiltSources)},
      {"estimator.attitude_pairing", "EE attitude paired with a trackball increment in eqs 3-4: " +
                                         JoinNamesWithDocs(estimator::kAttitudePairings)},
      {"estimator.fusion", "odometry source: " + JoinNamesWithDocs(estimator::kFusionModes)},
      {"mission.feedback", "position feedback: " + JoinNamesWithDocs(control::kFeedbackModes)},
      {"mission.approach_heading",
       "the body yaw of the approach: " + JoinNamesWithDocs(control::kApproachHeadings)},
      {"mission.trajectory.type", JoinNames(control::kTrajectoryTypes)},
      {"faults[].type", JoinNames(faults::kFaultTypes)},
      {"faults[].anchor",
       "what start_s and end_s count from: " + JoinNamesWithDocs(faults::kFaultAnchors)},
      {"faults[].ball", "slip: which trackball slides: " + JoinNamesWithDocs(faults::kFaultBalls)},
  };
  for (const ChoiceKey& key : ChoiceKeys()) {
    ASSERT_EQ(docs.count(key.key_path), 1u) << key.key_path << " is not a scenario key";
    ASSERT_EQ(expected.count(key.key_path), 1u) << key.key_path << ": add its description here";
    EXPECT_EQ(docs[key.key_path], expected.at(key.key_path)) << key.key_path;
  }
  EXPECT_EQ(expected.size(), ChoiceKeys().size());
}

}  // namespace
}  // namespace tacsim
