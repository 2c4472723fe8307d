// RuleCheck (core/param_rules.h): each rule's message word for word, the key prefix, every broken
// rule kept in order, and a value outside a name table carried with the table's names.
#include "core/param_rules.h"

#include <gtest/gtest.h>

#include <limits>

namespace tacsim {
namespace {

constexpr std::array<NamedChoice, 2> kColours = {{{"red", ""}, {"green", ""}}};

TEST(ParamRulesTest, EachRuleSaysWhatIsWrong) {
  const double inf = std::numeric_limits<double>::infinity();
  RuleCheck r("s.");
  r.Positive("a", 0.0);
  r.Positive("b", inf);
  r.NonNegative("c", -0.5);
  r.Finite("d", std::numeric_limits<double>::quiet_NaN());
  r.InHalfOpenRange("e", 1.0, 0.0, 1.0);
  r.OddInRange("f", 4, 1, 9, "(1 = off)");
  r.UnitSign("g", 0);
  r.Require(false, "h", "its own words");
  const std::vector<RuleViolation>& v = r.violations();
  ASSERT_EQ(v.size(), 8u) << "every broken rule is kept";
  EXPECT_EQ(v[0].key, "s.a") << "the prefix";
  EXPECT_EQ(v[0].message, "must be > 0, got 0");
  EXPECT_EQ(v[1].message, "must be a finite number > 0, got .inf");
  EXPECT_EQ(v[2].message, "must be >= 0, got -0.5");
  EXPECT_EQ(v[3].message, "must be finite, got .nan");
  EXPECT_EQ(v[4].message, "must be in [0, 1), got 1");
  EXPECT_EQ(v[5].message, "must be an odd number in 1..9 (1 = off), got 4");
  EXPECT_EQ(v[6].message, "must be 1 or -1, got 0");
  EXPECT_EQ(v[7].message, "its own words");
  EXPECT_EQ(r.FirstMessage(), "s.a: must be > 0, got 0");
}

TEST(ParamRulesTest, KeptRulesLeaveNoTrace) {
  RuleCheck r;
  r.Positive("a", 1e-9);
  r.NonNegative("b", 0.0);
  r.InHalfOpenRange("c", 0.0, 0.0, 1.0);
  r.OddInRange("d", 9, 1, 9, "");
  r.UnitSign("e", -1);
  r.OneOf("f", "green", kColours);
  r.Require(true, "g", "never");
  EXPECT_TRUE(r.violations().empty());
  EXPECT_EQ(r.FirstMessage(), "");
}

TEST(ParamRulesTest, AValueOutsideItsTableCarriesTheNames) {
  RuleCheck r;
  r.OneOf("colour", "gren", kColours);
  ASSERT_EQ(r.violations().size(), 1u);
  const RuleViolation& v = r.violations()[0];
  EXPECT_EQ(v.message, "unknown value 'gren'; valid values: red, green");
  EXPECT_EQ(v.value, "gren");
  EXPECT_EQ(v.choices, (std::vector<std::string>{"red", "green"}))
      << "the names, for the validation's did-you-mean";
}

}  // namespace
}  // namespace tacsim
