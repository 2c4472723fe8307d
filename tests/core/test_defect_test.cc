// The mutation check's defect catalogue: names that scripts/mutation-check can pass through the
// environment, one entry per defect, each with the test that must kill it (a TACSIM_TEST_DEFECTS
// build); without the option every hook must be a compile-time no-op.

#include "core/test_defect.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <set>
#include <string>

namespace tacsim::core {
namespace {

#if TACSIM_TEST_DEFECT_HOOKS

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

#else

// the default build: the hooks are constant expressions the compiler folds away
static_assert(!kTestDefectHooks);
static_assert(ActiveTestDefect() == TestDefect::kNone);
static_assert(!TestDefectActive(TestDefect::kThetaSign));
static_assert(!TestDefectActive(TestDefect::kSeedIgnored));

TEST(TestDefectHooks, AreCompileTimeNoOpsWithoutTheOption) {
  EXPECT_FALSE(kTestDefectHooks) << "TACSIM_TEST_DEFECTS is off in this build";
}

#endif

}  // namespace
}  // namespace tacsim::core
