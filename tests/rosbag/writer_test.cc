// The bag writer (sqlite3 and MCAP) and the CDR encoders: a bag written with every flight message
// type reads back through Bag::Open (folder with metadata.yaml, and the bare storage file) with
// its topics, types, counts and time range, and every message decodes to what was written; the
// encoder's bytes are those of the independent test encoder; a non-empty folder is refused.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "cdr_writer.h"
#include "rosbag/bag.h"
#include "rosbag/bag_writer.h"
#include "rosbag/message_encoders.h"
#include "rosbag/messages.h"

namespace tacsim::rosbag {
namespace {
namespace fs = std::filesystem;

std::string TempBag(const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("tacsim_writer_" + name);
  fs::remove_all(path);
  return path.string();
}

class BagWriterTest : public ::testing::TestWithParam<const char*> {};

TEST_P(BagWriterTest, WrittenBagReadsBackWithItsTopicsCountsAndMessages) {
  const std::string storage = GetParam();
  const std::string dir = TempBag("flight_" + storage);
  {
    const std::unique_ptr<BagWriter> writer = MakeBagWriter(dir, storage);
    BagWriter& bag = *writer;
    bag.AddTopic("/tb", msg::PointStamped::kType);
    bag.AddTopic("/js", msg::JointState::kType);
    bag.AddTopic("/imu", msg::Imu::kType);
    bag.AddTopic("/pose", msg::PoseStamped::kType);
    bag.AddTopic("/flag", msg::Bool::kType);
    for (int i = 0; i < 5; ++i) {
      const std::int64_t t = 1700000000123456789LL + i * 50000000LL;
      msg::PointStamped p{{msg::TimeOfNanoseconds(t), "tb"}, {0.001 * i, -0.002 * i, 0.0}};
      bag.Write("/tb", t, msg::EncodePointStamped(p));
      msg::JointState js;
      js.header.stamp = msg::TimeOfNanoseconds(t - 1);
      js.name = {"linear", "revolute"};
      js.position = {-0.003, 0.01 * i};
      js.velocity = {0.0, 0.1};
      bag.Write("/js", t, msg::EncodeJointState(js));
      msg::Imu imu;
      imu.orientation = {0.1, 0.2, 0.3, 0.9};
      imu.linear_acceleration = {0, 0, 9.81};
      if (i < 3) bag.Write("/imu", t, msg::EncodeImu(imu));
      msg::PoseStamped pose;
      pose.pose.position = {1, 2, 3};
      pose.pose.orientation = {0, 0, 1, 0};
      bag.Write("/pose", t, msg::EncodePoseStamped(pose));
      bag.Write("/flag", t, msg::EncodeBool(msg::Bool{i % 2 == 1}));
    }
    bag.Close();
  }
  const std::string file =
      dir + "/" + fs::path(dir).filename().string() + "_0." + (storage == "mcap" ? "mcap" : "db3");
  for (const std::string& path : {dir, file}) {
    SCOPED_TRACE(path);
    Bag bag = Bag::Open(path);
    EXPECT_EQ(bag.StorageId(), storage);
    bag.Scan();
    EXPECT_EQ(bag.MessageCount(), 23u);
    EXPECT_EQ(*bag.StartTimeNs(), 1700000000123456789LL);
    EXPECT_EQ(*bag.EndTimeNs(), 1700000000123456789LL + 4 * 50000000LL);
    ASSERT_NE(bag.FindTopic("/imu"), nullptr);
    EXPECT_EQ(bag.FindTopic("/imu")->message_count, 3u);
    EXPECT_EQ(bag.FindTopic("/js")->type, msg::JointState::kType);
    int tb = 0, flags = 0;
    bag.ForEachMessage([&](const BagMessage& m) {
      if (m.topic->name == "/tb") {
        const msg::PointStamped p = msg::Decode<msg::PointStamped>(m);
        EXPECT_EQ(p.header.stamp.Nanoseconds(), m.log_time_ns);
        EXPECT_EQ(p.header.frame_id, "tb");
        EXPECT_DOUBLE_EQ(p.point.y, -0.002 * tb++);
      } else if (m.topic->name == "/js") {
        const msg::JointState js = msg::Decode<msg::JointState>(m);
        EXPECT_EQ(js.name, (std::vector<std::string>{"linear", "revolute"}));
        EXPECT_EQ(js.position.size(), 2u);
        EXPECT_EQ(js.header.stamp.Nanoseconds(), m.log_time_ns - 1);
      } else if (m.topic->name == "/imu") {
        const msg::Imu imu = msg::Decode<msg::Imu>(m);
        EXPECT_DOUBLE_EQ(imu.orientation.w, 0.9);
        EXPECT_DOUBLE_EQ(imu.linear_acceleration.z, 9.81);
      } else if (m.topic->name == "/pose") {
        EXPECT_DOUBLE_EQ(msg::Decode<msg::PoseStamped>(m).pose.orientation.z, 1.0);
      } else {
        EXPECT_EQ(msg::Decode<msg::Bool>(m).data, flags++ % 2 == 1);
      }
      return true;
    });
    EXPECT_EQ(tb, 5);
  }
}

INSTANTIATE_TEST_SUITE_P(BothStorages, BagWriterTest, ::testing::Values("sqlite3", "mcap"));

TEST(BagWriterEncoding, EncoderBytesAreTheIndependentEncodersAndNegativeTimesNormalise) {
  msg::PointStamped p{{{-2, 5}, "f"}, {1.5, -2.5, 3.5}};
  test::CdrWriter expected(true);
  expected.Header(-2, 5, "f").Put(1.5).Put(-2.5).Put(3.5);
  EXPECT_EQ(msg::EncodePointStamped(p), expected.Bytes());
  const msg::Time t = msg::TimeOfNanoseconds(-1);
  EXPECT_EQ(t.sec, -1);
  EXPECT_EQ(t.nanosec, 999999999u);
  EXPECT_EQ(t.Nanoseconds(), -1);
}

TEST(BagWriterFolder, RefusesANonEmptyFolderAndAnUnknownStorage) {
  const std::string dir = TempBag("taken");
  MakeBagWriter(dir, "sqlite3")->Close();
  for (const char* storage : {"sqlite3", "mcap"}) {
    try {
      MakeBagWriter(dir, storage);
      FAIL() << "wrote into a bag folder";
    } catch (const BagError& e) {
      EXPECT_NE(std::string(e.what()).find(dir + ": exists and is not empty"), std::string::npos);
    }
  }
  try {
    MakeBagWriter(TempBag("zip"), "zip");
    FAIL() << "unknown storage written";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("storage 'zip' cannot be written"), std::string::npos);
  }
}

}  // namespace
}  // namespace tacsim::rosbag
