// Every failure mode of the bag reader (bad_bags.h) gives its exact one-line message: opening
// and scanning the bag, or decoding the named topic with the decoder of its type.
#include <gtest/gtest.h>
#include <unistd.h>

#include "rosbag/bad_bags.h"
#include "rosbag/bag.h"

namespace tacsim::rosbag {
namespace {
namespace fs = std::filesystem;

// what the reader throws for `bad`, "" when it reads without error
std::string Refusal(const test::BadBag& bad) {
  try {
    Bag bag = Bag::Open(bad.path);
    bag.Scan();
    bag.ForEachMessage([&](const BagMessage& m) {
      if (m.topic->name != bad.topic) return true;
      if (bad.type == msg::String::kType) {
        msg::Decode<msg::String>(m);
      } else if (bad.type == msg::PointStamped::kType) {
        msg::Decode<msg::PointStamped>(m);
      } else {
        RequireCdr(m);
      }
      return false;
    });
  } catch (const BagError& e) {
    return e.what();
  }
  return "";
}

TEST(FailureModes, EachGivesItsExactMessage) {
  const fs::path dir =
      fs::temp_directory_path() / ("tacsim_failure_modes_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<test::BadBag> bags = test::MakeBadBags(dir.string());
  EXPECT_EQ(bags.size(), 14u);
  for (const test::BadBag& bad : bags) {
    EXPECT_EQ(Refusal(bad), bad.message) << bad.mode;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tacsim::rosbag
