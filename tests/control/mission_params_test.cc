#include "control/mission_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <type_traits>

#include "control/mission_rules.h"

namespace tacsim::control {
namespace {

// walks Serialize like the YAML reader does, collecting keys and the docs of numeric fields
struct KeyCollector {
  std::set<std::string> keys;
  std::vector<std::string> undocumented_units;

  template <typename T>
  void Visit(const char* key, T* value, const char* doc) {
    keys.insert(key);
    if constexpr (std::is_same_v<T, double>) {
      if (std::string(doc).find('[') == std::string::npos) undocumented_units.push_back(key);
    } else if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string>) {
      value->Serialize(this);
    }
  }
};

TEST(MissionParamsTest, DefaultsAreValid) {
  EXPECT_EQ(CheckMissionParams(MissionParams{}), "");
  // k0 = pi D / N for the X19: 1.4045e-4 m per count
  EXPECT_NEAR(MissionParams{}.trackball_k_m_per_count, 1.40447e-4, 1e-9);
}

TEST(MissionParamsTest, EveryFieldIsVisitedAndEveryNumberHasAUnit) {
  MissionParams params;
  KeyCollector collector;
  params.Serialize(&collector);
  for (const char* key :
       {"takeoff_speed_mps", "approach_timeout_s", "trackball_k_m_per_count",
        "align_initial_yaw_compat", "align_timeout_s", "depart_speed_mps", "depart_hold_s",
        "land_speed_mps", "land_settle_s", "contact_regain_hold_s", "reapproach_speed_mps",
        "reapproach_max_m", "contact_lost_s", "pid_reference_compat_sign"}) {
    EXPECT_EQ(collector.keys.count(key), 1u) << "mission." << key << " is not visited";
  }
  for (const std::string& key : collector.undocumented_units) {
    ADD_FAILURE() << "mission." << key << ": doc without a [unit]";
  }
}

TEST(MissionParamsTest, TheStrokeBoundsTheDistanceSetpointFromBelowWhereItIsKnown) {
  MissionParams p;
  p.d_setpoint_m = -0.06;  // compression beyond a 5 cm stroke
  RuleCheck alone("mission.");
  CheckRules(p, &alone);
  EXPECT_TRUE(alone.violations().empty()) << "without a stroke the rule is d <= 0";
  RuleCheck with_stroke("mission.");
  CheckRules(p, &with_stroke, 0.05);
  ASSERT_EQ(with_stroke.violations().size(), 1u);
  EXPECT_EQ(with_stroke.violations()[0].key, "mission.d_setpoint_m");
  EXPECT_EQ(with_stroke.violations()[0].message,
            "must be in [-end_effector.stroke_m, 0] = [-0.05, 0] (d <= 0 in compression), got "
            "-0.06");
  p.d_setpoint_m = -0.05;  // the stroke's end is inside
  RuleCheck at_end("mission.");
  CheckRules(p, &at_end, 0.05);
  EXPECT_TRUE(at_end.violations().empty()) << "d_setpoint_m = -stroke_m";
}

TEST(MissionParamsTest, BadValuesNameTheirKey) {
  MissionParams p;
  p.planner_rate_hz = 0.0;
  EXPECT_EQ(CheckMissionParams(p).rfind("mission.planner_rate_hz:", 0), 0u)
      << CheckMissionParams(p);
  p = MissionParams{};
  p.d_setpoint_m = 0.002;
  EXPECT_EQ(CheckMissionParams(p).rfind("mission.d_setpoint_m:", 0), 0u) << CheckMissionParams(p);
  p = MissionParams{};
  p.trajectory.type = "zigzag";
  EXPECT_EQ(CheckMissionParams(p).rfind("mission.trajectory.type:", 0), 0u)
      << CheckMissionParams(p);
  p = MissionParams{};
  p.trajectory.type = "circle";
  p.trajectory.radius_m = -1.0;
  EXPECT_EQ(CheckMissionParams(p).rfind("mission.trajectory.radius_m:", 0), 0u)
      << CheckMissionParams(p);
}

// The views' computed fields (expr:) carry their own defaults in the schema; they must be the
// values the computation gives at the mission's defaults, or a component built alone would differ
// from one a mission builds. (A from: field takes its source's default text: equal by
// construction.)
TEST(MissionParamsTest, AComputedViewFieldDefaultsToItsValueAtTheMissionDefaults) {
  const MissionParams mission;
  const DistancePidParams pid = ToDistancePidParams(mission);
  EXPECT_EQ(pid.period_s, DistancePidParams{}.period_s) << "DistancePidParams.period_s";
  const YawAlignerParams aligner = ToYawAlignerParams(mission);
  EXPECT_EQ(aligner.band_rad, YawAlignerParams{}.band_rad) << "YawAlignerParams.band_rad";
  EXPECT_EQ(aligner.rate_radps, YawAlignerParams{}.rate_radps) << "YawAlignerParams.rate_radps";
  EXPECT_EQ(aligner.period_s, YawAlignerParams{}.period_s) << "YawAlignerParams.period_s";
}

TEST(MissionParamsTest, AViewFollowsTheMissionItIsCutFrom) {
  MissionParams mission;
  mission.pid_kp = 3.25;
  mission.planner_rate_hz = 40.0;
  mission.align_band_deg = 4.0;
  mission.contact_lost_s = 0.75;
  EXPECT_EQ(ToDistancePidParams(mission).kp, 3.25);
  EXPECT_EQ(ToDistancePidParams(mission).period_s, 1.0 / 40.0);
  EXPECT_EQ(ToYawAlignerParams(mission).band_rad, 4.0 * kDegToRad);
  EXPECT_EQ(ToYawAlignerParams(mission).period_s, 1.0 / 40.0);
  EXPECT_EQ(ToContactDetectorParams(mission).lost_s, 0.75);
}

}  // namespace
}  // namespace tacsim::control
