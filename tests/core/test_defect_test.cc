// The mutation check's defect catalogue: names that scripts/mutation-check can pass through the
// environment, one entry per defect, each with the test that must kill it.

#include "core/test_defect.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <set>
#include <string>

namespace tacsim::core {
namespace {

TEST(TestDefectCatalogue, NamesAreUniqueShellWordsAndEachNamesItsKiller) {
  const std::regex word("[a-z0-9_]+");
  const std::regex ctest_name("[A-Za-z0-9_./]+");
  std::set<std::string> names;
  for (const TestDefectInfo& info : TestDefectCatalogue()) {
    EXPECT_TRUE(std::regex_match(info.name, word)) << "defect name '" << info.name << "'";
    EXPECT_TRUE(names.insert(info.name).second) << "defect name '" << info.name << "' twice";
    EXPECT_TRUE(std::regex_match(info.killer, ctest_name))
        << "killer test of " << info.name << ": '" << info.killer << "'";
    EXPECT_NE(std::string(info.effect), "") << "effect of " << info.name;
    EXPECT_EQ(TestDefectName(info.defect), info.name) << "TestDefectName round trip";
  }
  EXPECT_GE(TestDefectCatalogue().size(), 15u) << "catalogue size";
  EXPECT_EQ(TestDefectName(TestDefect::kNone), "none");
}

TEST(TestDefectCatalogue, TheActiveDefectIsTheEnvironmentsOne) {
  const char* value = std::getenv("TACSIM_TEST_DEFECT");
  const std::string expected = value == nullptr || *value == '\0' ? "none" : value;
  EXPECT_EQ(TestDefectName(ActiveTestDefect()), expected) << "TACSIM_TEST_DEFECT";
}

}  // namespace
}  // namespace tacsim::core
