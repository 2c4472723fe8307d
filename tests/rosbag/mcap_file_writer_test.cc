// The MCAP file writer and the ros2msg definitions of a written bag: the file ends in a Footer
// whose summary holds every Schema and Channel again, the Chunk Indexes and the Statistics
// (message count, chunk count, time range, per-channel counts), located by Summary Offset records;
// the summary CRC is the CRC of the summary through the footer's offsets; a written MCAP bag's
// schemas carry the concatenated definitions ('=' x 80 lines, MSG: pkg/Type). The Foxglove judge
// (tests/foxglove) reads the same files with Foxglove's libraries.

#include "rosbag/mcap_file_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "mcap_test_file.h"
#include "rosbag/bag_writer.h"
#include "rosbag/mcap.h"
#include "rosbag/message_definitions.h"
#include "rosbag/message_encoders.h"
#include "rosbag/messages.h"

namespace tacsim::rosbag {
namespace {
namespace fs = std::filesystem;

using test::ReadBytes;
std::uint64_t Le(const std::vector<std::uint8_t>& b, std::size_t at, int size) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return v;
}

TEST(Ros2MessageDefinition, ConcatenatesTheDependenciesAsRosbag2Does) {
  const std::string separator = std::string(80, '=') + "\n";
  EXPECT_EQ(Ros2MessageDefinition("geometry_msgs/msg/PointStamped"),
            "std_msgs/Header header\nPoint point\n" + separator +
                "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n" +
                separator + "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n" +
                separator + "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n");
  EXPECT_EQ(Ros2MessageDefinition("std_msgs/msg/Bool"), "bool data\n");
  for (const char* type : {msg::PointStamped::kType, msg::JointState::kType, msg::Imu::kType,
                           msg::PoseStamped::kType, msg::Bool::kType}) {
    EXPECT_FALSE(Ros2MessageDefinition(type).empty()) << type;
  }
  EXPECT_EQ(Ros2MessageDefinition("pkg/msg/Unknown"), "");
}

TEST(McapFileWriter, SummaryHoldsSchemasChannelsAndStatistics) {
  const std::string path = (fs::temp_directory_path() / "tacsim_mcap_summary.mcap").string();
  {
    McapFileWriter file(path, "");
    const std::uint16_t schema = file.AddSchema("s", "jsonschema", "{}");
    const std::uint16_t a = file.AddChannel(schema, "/a", "json");
    const std::uint16_t b = file.AddChannel(schema, "/b", "json");
    const std::uint8_t data[] = {'{', '}'};
    file.Write(a, 2000, data, 2);
    file.Write(b, 1000, data, 2);
    file.Write(a, 3000, data, 2);
    file.Close();
  }
  const std::vector<std::uint8_t> bytes = ReadBytes(path);
  ASSERT_GT(bytes.size(), 8u + 29u + 8u);
  // footer: opcode, length 20, summary start, summary offset start, summary CRC; then the magic
  const std::size_t footer = bytes.size() - 8 - 29;
  ASSERT_EQ(bytes[footer], 0x02);
  const std::uint64_t summary = Le(bytes, footer + 9, 8);
  const std::uint64_t offsets = Le(bytes, footer + 17, 8);
  EXPECT_EQ(Le(bytes, footer + 25, 4), Crc32(bytes.data() + summary, footer + 25 - summary));
  // the summary: Schema, two Channels, the Chunk Index of the one chunk, Statistics; then four
  // Summary Offsets (the chunks themselves: mcap_index_test.cc)
  std::vector<std::uint8_t> ops;
  std::size_t stats = 0;
  for (std::size_t at = summary; at < footer;) {
    ops.push_back(bytes[at]);
    if (bytes[at] == 0x0B) stats = at + 9;
    at += 9 + Le(bytes, at + 1, 8);
    if (at == offsets) ops.push_back(0);
  }
  EXPECT_EQ(ops,
            (std::vector<std::uint8_t>{0x03, 0x04, 0x04, 0x08, 0x0B, 0, 0x0E, 0x0E, 0x0E, 0x0E}));
  ASSERT_NE(stats, 0u);
  EXPECT_EQ(Le(bytes, stats, 8), 3u);          // messages
  EXPECT_EQ(Le(bytes, stats + 8, 2), 1u);      // schemas
  EXPECT_EQ(Le(bytes, stats + 10, 4), 2u);     // channels
  EXPECT_EQ(Le(bytes, stats + 22, 4), 1u);     // chunks
  EXPECT_EQ(Le(bytes, stats + 26, 8), 1000u);  // start time
  EXPECT_EQ(Le(bytes, stats + 34, 8), 3000u);  // end time
  EXPECT_EQ(Le(bytes, stats + 42, 4), 20u);    // channel counts: (1, 2), (2, 1)
  EXPECT_EQ(Le(bytes, stats + 46, 2), 1u);
  EXPECT_EQ(Le(bytes, stats + 48, 8), 2u);
  EXPECT_EQ(Le(bytes, stats + 58, 8), 1u);
}

TEST(McapBagWriter, SchemasCarryTheMessageDefinitions) {
  const fs::path dir = fs::temp_directory_path() / "tacsim_mcap_definitions";
  fs::remove_all(dir);
  {
    const std::unique_ptr<BagWriter> bag = MakeBagWriter(dir.string(), "mcap");
    bag->AddTopic("/imu", msg::Imu::kType);
    bag->Write("/imu", 5, msg::EncodeImu(msg::Imu{}));
    bag->Close();
  }
  const std::vector<std::uint8_t> bytes =
      ReadBytes((dir / "tacsim_mcap_definitions_0.mcap").string());
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_NE(text.find(Ros2MessageDefinition(msg::Imu::kType)), std::string::npos);
}

}  // namespace
}  // namespace tacsim::rosbag
