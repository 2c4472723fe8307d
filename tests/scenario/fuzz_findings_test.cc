// Regressions of fuzz/fuzz_scenario.cc findings: the loader must answer any text with a
// ScenarioError and nothing else.
// - Deeply nested YAML: yaml-cpp's parser recurses once per level, and 0.7.0 guards its stack by
//   giving up at about 500 levels with the bare message "bad file". The loader must turn that into
//   one clear file:line:col error, for the file and for a --set value, at any depth (no stack
//   overflow), while ordinary nesting still gets ordinary errors.
// - A --set list index too large for std::stoull threw std::out_of_range out of the loader.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario_io.h"
#include "scenario_test_util.h"

namespace tacsim {
namespace {

using test::LoadError;
using test::Named;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Nested(int levels) { return std::string(levels, '[') + "0" + std::string(levels, ']'); }

TEST(DeepNestingTest, FileNestedTooDeeplyIsOneClearError) {
  for (const int levels : {600, 100000}) {
    SCOPED_TRACE(levels);
    const std::string error = LoadError(Named("wall:\n  position_m: " + Nested(levels) + "\n"));
    EXPECT_THAT(error, HasSubstr("bad.yaml:3:"));
    EXPECT_THAT(error, HasSubstr("malformed YAML: collections nested too deeply"));
    EXPECT_THAT(error, Not(HasSubstr("bad file")));
  }
  // block nesting (one level per indentation step) is guarded the same way
  std::string block = "name: t\n";
  for (int i = 0; i < 1000; ++i) block += std::string(i, ' ') + "k:\n";
  EXPECT_THAT(LoadError(block), HasSubstr("malformed YAML: collections nested too deeply"));
}

TEST(DeepNestingTest, OverrideValueNestedTooDeeplyIsOneClearError) {
  const std::string error = LoadError(Named(""), {"wall.position_m=" + Nested(100000)});
  EXPECT_THAT(error, HasSubstr("--set wall.position_m="));
  EXPECT_THAT(error, HasSubstr("malformed YAML value: collections nested too deeply"));
}

TEST(OverrideIndexTest, HugeListIndexIsAnInvalidPathNotAnException) {
  const std::string index(100, '2');
  const std::string error = LoadError(Named(""), {"faults[" + index + "].type=slip"});
  EXPECT_THAT(error, HasSubstr("--set faults[" + index + "].type=slip: invalid key path"));
}

TEST(DeepNestingTest, ModerateNestingGetsTheUsualTypeError) {
  const std::string error = LoadError(Named("wall:\n  position_m: " + Nested(50) + "\n"));
  EXPECT_THAT(error, HasSubstr("wall.position_m: expected a sequence of 2 numbers"));
  EXPECT_THAT(error, Not(HasSubstr("nested too deeply")));
}

}  // namespace
}  // namespace tacsim
