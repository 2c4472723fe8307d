// The declared operating envelope: its draws are valid and inside it, a scenario outside it
// gets one warning naming the key, and the duration estimate flags a too-short run.
#include "scenario/envelope.h"

#include <gtest/gtest.h>

#include "scenario/envelope_draw.h"
#include "scenario/scenario_io.h"
#include "scenario/scenario_validate.h"

namespace tacsim {
namespace {

TEST(EnvelopeTest, DrawsAreValidInsideTheEnvelopeAndLongEnough) {
  for (EnvelopeFault fault : {EnvelopeFault::kNone, EnvelopeFault::kContactLoss}) {
    for (int i = 0; i < 60; ++i) {
      const Scenario drawn = DrawEnvelopeScenario(7, i, fault);
      // the file a user gets reads back to the same draw
      const Scenario s = LoadScenarioString(EnvelopeScenarioYaml(drawn), "draw.yaml", {});
      const std::vector<Diagnostic> errors = ValidateScenario(s);
      EXPECT_TRUE(errors.empty()) << s.name << ": " << (errors.empty() ? "" : errors[0].message);
      const std::vector<std::string> warnings = EnvelopeWarnings(s);
      EXPECT_TRUE(warnings.empty()) << s.name << ": " << (warnings.empty() ? "" : warnings[0]);
      EXPECT_TRUE(DurationWarning(s).empty()) << s.name << ": " << DurationWarning(s);
      EXPECT_EQ(s.faults.size(), fault == EnvelopeFault::kContactLoss ? 1u : 0u) << s.name;
      EXPECT_DOUBLE_EQ(s.wall.yaw_deg, drawn.wall.yaw_deg) << s.name << " wall.yaw_deg read back";
    }
  }
}

TEST(EnvelopeTest, DrawsAreReproducibleAndCoverTheRanges) {
  EXPECT_EQ(EnvelopeScenarioYaml(DrawEnvelopeScenario(3, 5, EnvelopeFault::kNone)),
            EnvelopeScenarioYaml(DrawEnvelopeScenario(3, 5, EnvelopeFault::kNone)))
      << "draw 5 of seed 3 twice";
  double yaw_min = 1e9, yaw_max = -1e9;
  int types[4] = {0, 0, 0, 0};
  for (int i = 0; i < 200; ++i) {
    const Scenario s = DrawEnvelopeScenario(11, i, EnvelopeFault::kNone);
    yaw_min = std::min(yaw_min, s.wall.yaw_deg);
    yaw_max = std::max(yaw_max, s.wall.yaw_deg);
    const std::string& t = s.mission.trajectory.type;
    ++types[t == "line" ? 0 : t == "sine" ? 1 : t == "circle" ? 2 : 3];
  }
  const Range& limit = DeclaredEnvelope().wall_yaw_rel_deg;
  EXPECT_LT(yaw_min, limit.min + 2.0) << "wall.yaw_deg draws reach the lower limit";
  EXPECT_GT(yaw_max, limit.max - 2.0) << "wall.yaw_deg draws reach the upper limit";
  for (int count : types) EXPECT_GT(count, 25) << "every path type is drawn";
}

TEST(EnvelopeTest, OutsideTheEnvelopeWarnsOncePerKeyWithTheLimit) {
  Scenario s;
  s.name = "steep";
  EXPECT_TRUE(EnvelopeWarnings(s).empty()) << "the default scenario is inside the envelope";
  s.wall.yaw_deg = 40.0;
  s.wall.friction = 0.1;
  const std::vector<std::string> warnings = EnvelopeWarnings(s);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0].rfind("wall.yaw_deg = 40 is 40 deg from the take-off heading", 0), 0u)
      << warnings[0];
  EXPECT_NE(warnings[0].find("[-25, 25]"), std::string::npos) << warnings[0];
  EXPECT_EQ(warnings[1],
            "wall.friction = 0.1 is outside the operating envelope [0.2, 1.5] (below it the balls "
            "slide: the slip regime)");
  // the angle counts from the take-off heading: a turned start brings it back inside
  s.wall.friction = 0.8;
  s.vehicle.start_yaw_deg = 180.0 + 30.0;
  EXPECT_TRUE(EnvelopeWarnings(s).empty()) << "wall 40 deg, heading 210 deg: 10 deg relative";
  // a stiff spring at the default -3 mm presses 4.5 N: the force leaves the envelope too
  s.end_effector.spring_stiffness_npm = 1500.0;
  const std::vector<std::string> stiff = EnvelopeWarnings(s);
  ASSERT_EQ(stiff.size(), 2u);
  EXPECT_EQ(stiff[0].rfind("end_effector.spring_stiffness_npm = 1500 is outside", 0), 0u)
      << stiff[0];
  EXPECT_EQ(stiff[1].rfind("mission.d_setpoint_m = -0.003 presses 4.5 N", 0), 0u) << stiff[1];
}

TEST(EnvelopeTest, DurationTooShortForTheMissionIsFlagged) {
  Scenario s;
  s.name = "short";
  s.mission.trajectory.length_m = 1.0;
  s.mission.trajectory.speed_mps = 0.05;  // 20 s of path
  const double needed_s = EstimateMissionDuration_s(s);
  EXPECT_GT(needed_s, 20.0 + 6.3 + 3.0) << "path + take-off + contact hold [s]";
  s.duration_s = needed_s - 1.0;
  EXPECT_NE(DurationWarning(s).find("duration_s = "), std::string::npos) << DurationWarning(s);
  s.duration_s = needed_s + 1.0;
  EXPECT_TRUE(DurationWarning(s).empty()) << DurationWarning(s);
}

}  // namespace
}  // namespace tacsim
