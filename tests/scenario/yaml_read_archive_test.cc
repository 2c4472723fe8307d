// YamlReadArchive and YamlWriteArchive on a struct with every supported field type, independent
// of the Scenario layout (so fields added by other folders are covered by construction).

#include "scenario/yaml_read_archive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenario/yaml_write_archive.h"
#include "scenario_test_util.h"

namespace tacsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

struct Inner {
  double x = 1.0;
  int n = 2;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("x", &x, "x value");
    a->Visit("n", &n, "n value");
  }
};

struct Everything {
  bool flag = false;
  int count = 3;
  int64_t big = 4;
  double value = 0.5;
  std::string text = "t";
  std::array<double, 3> triple{1.0, 2.0, 3.0};
  std::optional<double> maybe;
  Inner inner;
  std::vector<Inner> list;
  std::map<std::string, Inner> table;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("flag", &flag, "a bool");
    a->Visit("count", &count, "an int");
    a->Visit("big", &big, "an int64");
    a->Visit("value", &value, "a double");
    a->Visit("text", &text, "a string");
    a->Visit("triple", &triple, "three numbers");
    a->Visit("maybe", &maybe, "an optional number");
    a->Visit("inner", &inner, "a struct");
    a->Visit("list", &list, "a list of structs");
    a->Visit("table", &table, "a map of structs");
  }
};

struct ReadResult {
  Everything value;
  std::vector<Diagnostic> errors;
  KeyLocations locations{"t.yaml"};
  std::vector<std::string> messages;
};

ReadResult Read(const std::string& yaml) {
  ReadResult result;
  YamlReadContext context("t.yaml", nullptr, &result.locations, &result.errors);
  ReadYamlDocument(YAML::Load(yaml), &context, &result.value);
  for (const Diagnostic& d : result.errors) result.messages.push_back(d.ToString());
  return result;
}

// the single error message of reading `yaml`
std::string ErrorOf(const std::string& yaml) {
  const ReadResult result = Read(yaml);
  EXPECT_EQ(result.errors.size(), 1u) << yaml;
  return result.messages.empty() ? std::string() : result.messages.front();
}

GTEST_TEST(YamlArchiveTest, ReadsEveryFieldType) {
  const ReadResult r = Read(R"(flag: true
count: -7
big: 12345678901234
value: 2.5e-3
text: hello world
triple: [4, 5.5, -6]
maybe: 0.25
inner: {x: 9, n: 10}
list:
  - {x: 1.5}
  - x: 2.5
    n: 20
table:
  first: {n: 1}
  second: {x: 7}
)");
  ASSERT_TRUE(r.errors.empty()) << r.messages.front();
  EXPECT_TRUE(r.value.flag);
  EXPECT_EQ(r.value.count, -7);
  EXPECT_EQ(r.value.big, 12345678901234);
  EXPECT_EQ(r.value.value, 2.5e-3);
  EXPECT_EQ(r.value.text, "hello world");
  EXPECT_THAT(r.value.triple, ElementsAre(4.0, 5.5, -6.0));
  EXPECT_EQ(r.value.maybe, 0.25);
  EXPECT_EQ(r.value.inner.x, 9.0);
  EXPECT_EQ(r.value.inner.n, 10);
  ASSERT_EQ(r.value.list.size(), 2u);
  EXPECT_EQ(r.value.list[0].x, 1.5);
  EXPECT_EQ(r.value.list[0].n, 2);  // default
  EXPECT_EQ(r.value.list[1].n, 20);
  ASSERT_EQ(r.value.table.size(), 2u);
  EXPECT_EQ(r.value.table.at("first").n, 1);
  EXPECT_EQ(r.value.table.at("first").x, 1.0);  // default
  EXPECT_EQ(r.value.table.at("second").x, 7.0);
}

GTEST_TEST(YamlArchiveTest, RecordsOneBasedLocationsOfEveryKeyPath) {
  const ReadResult r = Read(R"(count: 1
triple: [4, 5, 6]
list:
  - {x: 1.5}
  - x: 2.5
table:
  first: {n: 1}
)");
  ASSERT_TRUE(r.errors.empty());
  const auto at = [&r](const std::string& path) {
    const SourceLocation* where = r.locations.Find(path);
    return where == nullptr ? std::string("none") : where->ToString();
  };
  EXPECT_EQ(at("count"), "t.yaml:1:8");
  EXPECT_EQ(at("triple"), "t.yaml:2:9");
  EXPECT_EQ(at("triple[1]"), "t.yaml:2:13");
  EXPECT_EQ(at("list[0]"), "t.yaml:4:5");
  EXPECT_EQ(at("list[0].x"), "t.yaml:4:9");
  EXPECT_EQ(at("list[1].x"), "t.yaml:5:8");
  EXPECT_EQ(at("table.first.n"), "t.yaml:7:14");
  EXPECT_EQ(at("value"), "none");  // not in the file
}

GTEST_TEST(YamlArchiveTest, MissingKeysKeepDefaults) {
  const ReadResult r = Read("count: 5\n");
  ASSERT_TRUE(r.errors.empty());
  EXPECT_EQ(r.value.count, 5);
  EXPECT_EQ(r.value.value, 0.5);
  EXPECT_EQ(r.value.text, "t");
  EXPECT_FALSE(r.value.maybe.has_value());
  EXPECT_EQ(r.value.inner.n, 2);
}

GTEST_TEST(YamlArchiveTest, EmptyValuesKeepDefaultsAndClearContainers) {
  const ReadResult r = Read("inner:\nlist:\ntable:\nmaybe: null\n");
  ASSERT_TRUE(r.errors.empty()) << r.messages.front();
  EXPECT_EQ(r.value.inner.x, 1.0);
  EXPECT_TRUE(r.value.list.empty());
  EXPECT_TRUE(r.value.table.empty());
  EXPECT_FALSE(r.value.maybe.has_value());
}

GTEST_TEST(YamlArchiveTest, WrongTypes) {
  EXPECT_EQ(ErrorOf("flag: maybe\n"), "t.yaml:1:7: flag: expected true or false, got 'maybe'");
  EXPECT_EQ(ErrorOf("count: 1.5\n"), "t.yaml:1:8: count: expected an integer, got '1.5'");
  EXPECT_EQ(ErrorOf("count: 3000000000\n"),
            "t.yaml:1:8: count: integer 3000000000 is out of range [-2147483648, 2147483647]");
  EXPECT_EQ(ErrorOf("big: [1]\n"), "t.yaml:1:6: big: expected an integer, got a sequence");
  EXPECT_EQ(ErrorOf("value: fast\n"), "t.yaml:1:8: value: expected a number, got 'fast'");
  EXPECT_EQ(ErrorOf("value: 20 Hz\n"), "t.yaml:1:8: value: expected a number, got '20 Hz'");
  EXPECT_EQ(ErrorOf("value: .inf\n"), "t.yaml:1:8: value: expected a finite number, got '.inf'");
  EXPECT_EQ(ErrorOf("value:\n"), "t.yaml:1:1: value: expected a number, got an empty value");
  EXPECT_EQ(ErrorOf("text: {a: 1}\n"), "t.yaml:1:7: text: expected a string, got a map");
  EXPECT_EQ(ErrorOf("maybe: low\n"), "t.yaml:1:8: maybe: expected a number, got 'low'");
  EXPECT_EQ(ErrorOf("inner: 5\n"), "t.yaml:1:8: inner: expected a map of keys, got '5'");
  EXPECT_EQ(ErrorOf("list: {x: 1}\n"), "t.yaml:1:7: list: expected a list, got a map");
  EXPECT_EQ(ErrorOf("table: [1]\n"), "t.yaml:1:8: table: expected a map, got a sequence");
  EXPECT_EQ(ErrorOf("list: [{x: a}]\n"), "t.yaml:1:12: list[0].x: expected a number, got 'a'");
}

GTEST_TEST(YamlArchiveTest, WrongSequenceLength) {
  EXPECT_EQ(ErrorOf("triple: [1, 2]\n"),
            "t.yaml:1:9: triple: expected a sequence of 3 numbers, got 2 elements");
  EXPECT_EQ(ErrorOf("triple: 7\n"),
            "t.yaml:1:9: triple: expected a sequence of 3 numbers, got '7'");
  EXPECT_EQ(ErrorOf("triple: [1, x, 3]\n"), "t.yaml:1:13: triple[1]: expected a number, got 'x'");
}

GTEST_TEST(YamlArchiveTest, UnknownKeys) {
  EXPECT_EQ(ErrorOf("inner: {x: 1, nn: 2}\n"),
            "t.yaml:1:15: inner.nn: unknown key 'nn'; did you mean 'n'?");
  EXPECT_EQ(ErrorOf("tripel: [1, 2, 3]\n"),
            "t.yaml:1:1: tripel: unknown key 'tripel'; did you mean 'triple'?");
  EXPECT_EQ(ErrorOf("list:\n  - {x: 1, zzz: 2}\n"),
            "t.yaml:2:12: list[0].zzz: unknown key 'zzz'; valid keys: x, n");
}

GTEST_TEST(YamlArchiveTest, DuplicateKeys) {
  EXPECT_EQ(ErrorOf("count: 1\nvalue: 2\ncount: 3\n"),
            "t.yaml:3:1: count: duplicate key 'count' (first given at line 1)");
}

GTEST_TEST(YamlArchiveTest, CollectsEveryError) {
  const ReadResult r = Read("flag: 2\ncount: x\ninner: {y: 1}\n");
  EXPECT_THAT(r.messages, ElementsAre("t.yaml:1:7: flag: expected true or false, got '2'",
                                      "t.yaml:2:8: count: expected an integer, got 'x'",
                                      "t.yaml:3:9: inner.y: unknown key 'y'; did you mean 'x'?"));
}

GTEST_TEST(YamlArchiveTest, WriteThenReadGivesIdenticalValues) {
  Everything original;
  original.flag = true;
  original.count = -3;
  original.big = -9007199254740993;
  original.value = 0.1 + 0.2;
  original.text = "a: b # not a comment";
  original.triple = {1e-300, -0.0, 123456.789};
  original.maybe = 1.0 / 3.0;
  original.inner.x = 5e20;
  original.list = {Inner{0.7, 1}, Inner{}};
  original.table = {{"with space", Inner{2.0, 3}}, {"true", Inner{}}};
  const std::string yaml = WriteYamlDocument(original);
  const ReadResult r = Read(yaml);
  ASSERT_TRUE(r.errors.empty()) << r.messages.front() << "\n" << yaml;
  EXPECT_EQ(test::FieldList::Of(r.value), test::FieldList::Of(original)) << yaml;
}

GTEST_TEST(YamlArchiveTest, WritesDocsAsComments) {
  Everything value;
  value.list = {Inner{}};
  const std::string yaml = WriteYamlDocument(value);
  EXPECT_THAT(yaml, HasSubstr("triple: [1.0, 2.0, 3.0]"));
  EXPECT_THAT(yaml, HasSubstr("# three numbers"));
  EXPECT_THAT(yaml, HasSubstr("maybe: null"));
  EXPECT_THAT(yaml, HasSubstr("list:"));
  EXPECT_THAT(yaml, HasSubstr("  - x: 1.0"));
  EXPECT_THAT(yaml, HasSubstr("    \"n\": 2"));  // a YAML 1.1 boolean unless quoted
  EXPECT_THAT(yaml, HasSubstr("table: {}"));
}

}  // namespace
}  // namespace tacsim
