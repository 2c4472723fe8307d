// The generated key reference: every key path, its default and doc string.

#include "scenario/scenario_reference.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "scenario_test_util.h"

namespace tacsim {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

GTEST_TEST(ScenarioReferenceTest, IsAMarkdownTable) {
  const std::string table = ScenarioReference();
  EXPECT_THAT(table, StartsWith("| Key | Type | Default | Description |\n|---|---|---|---|\n"));
  EXPECT_THAT(table, HasSubstr("| `name` | string | (required) | scenario name (required) |"));
  EXPECT_THAT(table, HasSubstr("| `sensors.trackball.rate_hz` | number | `20.0` | "
                               "driver's cumulative-position publish rate [Hz] |"));
  EXPECT_THAT(table,
              HasSubstr("| `physics.contact_solimp` | 3 numbers | `[0.95, 0.99, 0.0001]` |"));
  EXPECT_THAT(table, HasSubstr("| `faults` | list | `[]` | fault list (empty = nominal) |"));
  EXPECT_THAT(table, HasSubstr("| `faults[].type` | string | `\"\"` |"));
  EXPECT_THAT(table, HasSubstr("| `expect.<name>.min` | number or null | `null` | lower bound |"));
  EXPECT_THAT(table, HasSubstr("| `sensors` | section |  | sensor models |"));
  // pipes inside doc strings are escaped so they do not split cells
  EXPECT_THAT(table, HasSubstr("| `mission.trajectory.type` | string | `line` | line \\| sine \\| "
                               "circle \\| rectangle |"));
}

GTEST_TEST(ScenarioReferenceTest, ListsEveryKeyOfTheScenario) {
  std::set<std::string> documented;
  for (const ScenarioKeyDoc& row : ScenarioKeyDocs()) {
    EXPECT_FALSE(row.doc.empty()) << row.key_path;
    EXPECT_TRUE(documented.insert(row.key_path).second) << "twice: " << row.key_path;
  }
  // every leaf field of a scenario with one fault and one band is documented
  Scenario s;
  s.faults.resize(1);
  s.expect["m"] = ExpectBand{};
  for (const auto& [path, value] : test::FieldList::Of(s)) {
    std::string key = path;
    const auto replace = [&key](const std::string& from, const std::string& to) {
      const size_t at = key.find(from);
      if (at != std::string::npos) key.replace(at, from.size(), to);
    };
    replace("faults[0]", "faults[]");
    replace("expect.m", "expect.<name>");
    if (key.back() == ']') key = key.substr(0, key.rfind('['));  // array elements
    EXPECT_EQ(documented.count(key), 1u) << key;
  }
}

}  // namespace
}  // namespace tacsim
