// The rosbag2 reader against bags that ROS 2's own recorder wrote (tests/data/rosbag2, see its
// ORIGIN.md): counts and topics as each bag's metadata.yaml states them, payloads decoded, both
// storages giving the same messages, and truncated or corrupted copies refused with one clear
// error that names the file.
#include "rosbag/bag.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "mcap_test_file.h"
#include "rosbag/cdr_writer.h"
#include "rosbag/mcap.h"
#include "rosbag/mcap_test_file.h"
#include "rosbag/messages.h"

namespace tacsim::rosbag {
namespace {
namespace fs = std::filesystem;

const std::string kData = std::string(TACSIM_SOURCE_DIR) + "/tests/data/rosbag2";

std::string BagPath(const std::string& storage, const std::string& name) {
  return kData + "/" + storage + "/" + name;
}

using test::ReadBytes;

// a fresh folder under the test's temporary directory
std::string TempDir(const std::string& name) {
  // the process id too: two test trees (a plain and a sanitizer build) may run at once
  const fs::path dir =
      fs::temp_directory_path() / ("tacsim_rosbag_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void WriteBytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

std::map<std::string, std::uint64_t> Counts(const Bag& bag) {
  std::map<std::string, std::uint64_t> c;
  for (const TopicInfo& t : bag.Topics()) c[t.name] = t.message_count;
  return c;
}

// every message as (topic, type, format, log time, payload), sorted: a storage-neutral view
using Row =
    std::tuple<std::string, std::string, std::string, std::int64_t, std::vector<std::uint8_t>>;
std::vector<Row> Rows(const std::string& path) {
  Bag bag = Bag::Open(path);
  std::vector<Row> rows;
  bag.ForEachMessage([&](const BagMessage& m) {
    rows.emplace_back(m.topic->name, m.topic->type, m.topic->serialization_format, m.log_time_ns,
                      std::vector<std::uint8_t>(m.data, m.data + m.size));
    return true;
  });
  std::sort(rows.begin(), rows.end());
  return rows;
}

// --- the bags with metadata.yaml: what the files hold is what the metadata states ------------

struct MetaCase {
  std::string storage, name;
};
class WithMetadata : public ::testing::TestWithParam<MetaCase> {};

TEST_P(WithMetadata, CountsAndTopicsEqualTheMetadata) {
  Bag bag = Bag::Open(BagPath(GetParam().storage, GetParam().name));
  ASSERT_TRUE(bag.HasMetadata());
  EXPECT_EQ(bag.StorageId(), GetParam().storage);
  const auto stated = Counts(bag);
  const std::uint64_t stated_total = bag.MessageCount();
  bag.Scan();
  EXPECT_EQ(Counts(bag), stated);
  EXPECT_EQ(bag.MessageCount(), stated_total);
}

INSTANTIATE_TEST_SUITE_P(
    Rosbag2, WithMetadata,
    ::testing::Values(MetaCase{"sqlite3", "talker"}, MetaCase{"mcap", "talker"},
                      MetaCase{"sqlite3", "convert_a"}, MetaCase{"mcap", "convert_a"},
                      MetaCase{"sqlite3", "cdr_test"}, MetaCase{"mcap", "cdr_test"},
                      MetaCase{"sqlite3", "wrong_rmw_test"}, MetaCase{"mcap", "wrong_rmw_test"},
                      MetaCase{"sqlite3", "empty_bag"}),
    [](const auto& info) { return info.param.storage + "_" + info.param.name; });

class Storage : public ::testing::TestWithParam<std::string> {};

TEST_P(Storage, TalkerHoldsTenStringsAndTenLogs) {
  Bag bag = Bag::Open(BagPath(GetParam(), "talker"));
  bag.Scan();
  EXPECT_EQ(bag.MessageCount(), 20u);
  const TopicInfo* topic = bag.FindTopic("/topic");
  ASSERT_NE(topic, nullptr);
  EXPECT_EQ(topic->type, "std_msgs/msg/String");
  EXPECT_EQ(topic->serialization_format, "cdr");
  EXPECT_EQ(topic->message_count, 10u);
  ASSERT_NE(bag.FindTopic("/rosout"), nullptr);
  EXPECT_EQ(bag.FindTopic("/rosout")->type, "rcl_interfaces/msg/Log");
  EXPECT_EQ(bag.FindTopic("/rosout")->message_count, 10u);
  // metadata.yaml: starting time 1585866235112411371 ns, duration 4531096768 ns
  EXPECT_EQ(*bag.StartTimeNs(), 1585866235112411371LL);
  EXPECT_EQ(*bag.EndTimeNs() - *bag.StartTimeNs(), 4531096768LL);

  std::vector<std::string> said;
  bag.ForEachMessage([&](const BagMessage& m) {
    if (m.topic->name == "/topic") said.push_back(msg::Decode<msg::String>(m).data);
    return true;
  });
  ASSERT_EQ(said.size(), 10u);
  for (std::size_t i = 0; i < said.size(); ++i) {
    EXPECT_EQ(said[i], "Hello, world! " + std::to_string(i));
  }
}

TEST_P(Storage, SplitBagWithoutMetadataReadsEveryFileInNameOrder) {
  Bag bag = Bag::Open(BagPath(GetParam(), "multiple_files"));
  EXPECT_FALSE(bag.HasMetadata());
  EXPECT_EQ(bag.StorageId(), GetParam());
  ASSERT_EQ(bag.Files().size(), 3u);
  const std::string ext = GetParam() == "mcap" ? ".mcap" : ".db3";
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(fs::path(bag.Files()[i]).filename().string(),
              "multiple_files_" + std::to_string(i) + ext);
  }
  bag.Scan();
  EXPECT_EQ(bag.MessageCount(), 3177u);
  ASSERT_EQ(bag.Topics().size(), 1u);
  EXPECT_EQ(bag.Topics()[0].name, "/chatter");
  EXPECT_EQ(bag.Topics()[0].type, "std_msgs/msg/String");
  EXPECT_EQ(bag.Topics()[0].message_count, 3177u);
  std::size_t decoded = 0;
  std::int64_t last = 0;
  bag.ForEachMessage([&](const BagMessage& m) {
    EXPECT_EQ(msg::Decode<msg::String>(m).data, "test");  // what the rosbag2 tests published
    EXPECT_GE(m.log_time_ns, last) << "files out of order";
    last = m.log_time_ns;
    ++decoded;
    return true;
  });
  EXPECT_EQ(decoded, 3177u);
}

TEST_P(Storage, ConvertAHoldsEmptiesAndBasicTypes) {
  Bag bag = Bag::Open(BagPath(GetParam(), "convert_a"));
  bag.Scan();
  EXPECT_EQ(bag.MessageCount(), 150u);
  ASSERT_NE(bag.FindTopic("a_empty"), nullptr);
  EXPECT_EQ(bag.FindTopic("a_empty")->type, "test_msgs/msg/Empty");
  EXPECT_EQ(bag.FindTopic("a_empty")->message_count, 100u);
  ASSERT_NE(bag.FindTopic("b_basictypes"), nullptr);
  EXPECT_EQ(bag.FindTopic("b_basictypes")->type, "test_msgs/msg/BasicTypes");
  EXPECT_EQ(bag.FindTopic("b_basictypes")->message_count, 50u);
}

// test_msgs/msg/BasicTypes: bool, byte, char, float32, float64, int8, uint8, int16, uint16,
// int32, uint32, int64, uint64; rosbag2's own end-to-end test expects int32_value 123 and the
// rest zero in cdr_test
TEST_P(Storage, CdrTestBasicTypesDecode) {
  Bag bag = Bag::Open(BagPath(GetParam(), "cdr_test"));
  bag.Scan();
  EXPECT_EQ(bag.FindTopic("/test_topic")->message_count, 3u);
  EXPECT_EQ(bag.FindTopic("/array_topic")->message_count, 4u);
  std::size_t n = 0;
  bag.ForEachMessage([&](const BagMessage& m) {
    if (m.topic->name != "/test_topic") return true;
    RequireCdr(m, "test_msgs/msg/BasicTypes");
    CdrReader r(m.data, m.size);
    EXPECT_FALSE(r.Bool());
    EXPECT_EQ(r.U8(), 0);
    EXPECT_EQ(r.Char(), 0);
    EXPECT_EQ(r.F32(), 0.0f);
    EXPECT_EQ(r.F64(), 0.0);
    EXPECT_EQ(r.I8(), 0);
    EXPECT_EQ(r.U8(), 0);
    EXPECT_EQ(r.I16(), 0);
    EXPECT_EQ(r.U16(), 0);
    EXPECT_EQ(r.I32(), 123);
    EXPECT_EQ(r.U32(), 0u);
    EXPECT_EQ(r.I64(), 0);
    EXPECT_EQ(r.U64(), 0u);
    EXPECT_EQ(r.Remaining(), 0u) << "BasicTypes is 48 bytes of CDR";
    ++n;
    return true;
  });
  EXPECT_EQ(n, 3u);
}

TEST_P(Storage, WrongFormatIsListedButNotDecoded) {
  Bag bag = Bag::Open(BagPath(GetParam(), "wrong_rmw_test"));
  bag.Scan();
  ASSERT_NE(bag.FindTopic("/test_topic"), nullptr);
  EXPECT_EQ(bag.FindTopic("/test_topic")->serialization_format, "wrong_format");
  bool refused = false;
  bag.ForEachMessage([&](const BagMessage& m) {
    try {
      RequireCdr(m);
    } catch (const BagError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(*m.file), std::string::npos) << what;
      EXPECT_NE(what.find("topic " + m.topic->name), std::string::npos) << what;
      EXPECT_NE(what.find("'wrong_format'"), std::string::npos) << what;
      refused = true;
    }
    return false;
  });
  EXPECT_TRUE(refused);
}

TEST_P(Storage, OneStorageFileOpensOnItsOwn) {
  const std::string file = GetParam() == "mcap" ? BagPath("mcap", "talker") + "/talker.mcap"
                                                : BagPath("sqlite3", "talker") + "/talker.db3";
  Bag bag = Bag::Open(file);
  EXPECT_FALSE(bag.HasMetadata());
  EXPECT_EQ(bag.StorageId(), GetParam());
  bag.Scan();
  EXPECT_EQ(bag.MessageCount(), 20u);
}

INSTANTIATE_TEST_SUITE_P(Rosbag2, Storage, ::testing::Values("sqlite3", "mcap"));

TEST(Bag, EmptyBagHasNoMessages) {
  Bag bag = Bag::Open(BagPath("sqlite3", "empty_bag"));
  bag.Scan();
  EXPECT_EQ(bag.MessageCount(), 0u);
  EXPECT_FALSE(bag.StartTimeNs().has_value());
  EXPECT_EQ(bag.Topics().size(), 2u);  // /parameter_events and /rosout, as metadata.yaml lists
}

TEST(Bag, BothStoragesGiveTheSameMessages) {
  for (const char* name : {"talker", "multiple_files", "convert_a", "cdr_test", "wrong_rmw_test"}) {
    const auto sqlite = Rows(BagPath("sqlite3", name));
    const auto mcap = Rows(BagPath("mcap", name));
    EXPECT_FALSE(sqlite.empty()) << name;
    EXPECT_TRUE(sqlite == mcap) << name << ": " << sqlite.size() << " vs " << mcap.size();
  }
}

// --- bad input: one BagError naming the file, never a crash or a hang ------------------------

// the error names `named` (the path itself unless given)
void ExpectRefused(const std::string& path, const std::string& needle = "",
                   std::string named = "") {
  if (named.empty()) named = path;
  try {
    Bag bag = Bag::Open(path);
    bag.Scan();
    ADD_FAILURE() << path << " was read without error";
  } catch (const BagError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(named), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    if (!needle.empty()) {
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  }
}

TEST(Bag, TruncatedCopiesAreRefused) {
  const std::string dir = TempDir("truncated");
  for (const std::string& src : {BagPath("mcap", "talker") + "/talker.mcap",
                                 BagPath("mcap", "cdr_test") + "/cdr_test_0.mcap",
                                 BagPath("mcap", "multiple_files") + "/multiple_files_2.mcap",
                                 BagPath("sqlite3", "talker") + "/talker.db3",
                                 BagPath("sqlite3", "cdr_test") + "/cdr_test_0.db3"}) {
    const auto bytes = ReadBytes(src);
    ASSERT_GT(bytes.size(), 4096u) << src;
    const std::size_t n = bytes.size();
    for (std::size_t cut :
         {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{20},
          std::size_t{99}, std::size_t{4096}, n / 3, n / 2, n - 4096, n - 100, n - 9, n - 1}) {
      const std::string path =
          dir + "/cut_" + std::to_string(cut) + "_" + fs::path(src).filename().string();
      WriteBytes(path, bytes.data(), cut);
      SCOPED_TRACE(path);
      ExpectRefused(path);
    }
  }
  fs::remove_all(dir);
}

TEST(Bag, FlippedCompressionIsRefused) {
  auto bytes = ReadBytes(BagPath("mcap", "talker") + "/talker.mcap");
  const std::string zstd = "zstd";
  auto at = std::search(bytes.begin(), bytes.end(), zstd.begin(), zstd.end());
  ASSERT_NE(at, bytes.end()) << "talker.mcap has zstd chunks";
  at[3] = 'x';
  const std::string dir = TempDir("compression");
  const std::string path = dir + "/flipped.mcap";
  WriteBytes(path, bytes.data(), bytes.size());
  ExpectRefused(path, "unsupported compression 'zstx'");
  fs::remove_all(dir);
}

// every single flipped byte of a zstd-chunked MCAP file: read or refused, nothing else
TEST(Bag, EveryFlippedByteIsReadOrRefused) {
  const auto original = ReadBytes(BagPath("mcap", "talker") + "/talker.mcap");
  std::size_t refused = 0;
  for (std::size_t i = 0; i < original.size(); ++i) {
    auto bytes = original;
    bytes[i] ^= 0x5A;
    try {
      ReadMcap(
          "flipped.mcap", bytes.data(), bytes.size(), [](const McapChannel&) {},
          [](const McapMessage&) {});
    } catch (const BagError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("flipped.mcap: ", 0), 0u) << e.what();
      ++refused;
    }
  }
  EXPECT_GT(refused, 0u);
}

TEST(Bag, BadMetadataAndFoldersAreRefused) {
  const std::string dir = TempDir("metadata");
  fs::copy(BagPath("sqlite3", "talker"), dir + "/unknown_storage");
  {
    std::ifstream in(dir + "/unknown_storage/metadata.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("storage_identifier: sqlite3"), 27, "storage_identifier: rosbag_v1");
    std::ofstream(dir + "/unknown_storage/metadata.yaml") << text;
  }
  ExpectRefused(dir + "/unknown_storage", "unknown storage id 'rosbag_v1'",
                dir + "/unknown_storage/metadata.yaml");
  ExpectRefused(dir + "/unknown_storage/metadata.yaml", "unknown storage id 'rosbag_v1'");
  fs::create_directories(dir + "/nothing");
  ExpectRefused(dir + "/nothing", "neither metadata.yaml nor");
  ExpectRefused(dir + "/missing", "no such file");
  std::ofstream(dir + "/text.txt") << "hello";
  ExpectRefused(dir + "/text.txt", "neither a rosbag2 bag folder");
  fs::remove_all(dir);
}

// --- MCAP chunks with each compression, written here from the MCAP specification ------------
// (test::McapWithChunk, mcap_test_file.h)

TEST(Mcap, ChunksOfEveryCompressionRead) {
  EXPECT_EQ(Crc32(reinterpret_cast<const std::uint8_t*>("123456789"), 9), 0xCBF43926u);
  for (const char* compression : {"", "zstd", "lz4"}) {
    for (bool crc : {false, true}) {
      const auto file = test::McapWithChunk(compression, crc, 50);
      std::vector<std::string> said;
      std::vector<std::uint64_t> times;
      ReadMcap(
          "test.mcap", file.data(), file.size(),
          [](const McapChannel& ch) {
            EXPECT_EQ(ch.topic, "/chatter");
            EXPECT_EQ(ch.schema_name, "std_msgs/msg/String");
            EXPECT_EQ(ch.message_encoding, "cdr");
          },
          [&](const McapMessage& m) {
            said.push_back(msg::Decode<msg::String>(m.data, m.size).data);
            times.push_back(m.log_time_ns);
          });
      ASSERT_EQ(said.size(), 50u) << "'" << compression << "'";
      EXPECT_EQ(said[49], "Hello World: 49");
      EXPECT_EQ(times[0], 1000u);
    }
  }
}

// a chunk claiming far more than its codec can expand to is refused before any allocation
TEST(Mcap, ChunkSizeClaimsAreBounded) {
  for (const char* compression : {"", "zstd", "lz4"}) {
    for (std::uint64_t claimed :
         {std::uint64_t{1} << 27, std::uint64_t{1} << 40, ~std::uint64_t{0}}) {
      const auto file = test::McapWithChunk(compression, false, 3, claimed);
      EXPECT_THROW(ReadMcap(
                       "claim.mcap", file.data(), file.size(), [](const McapChannel&) {},
                       [](const McapMessage&) {}),
                   BagError)
          << "'" << compression << "' claiming " << claimed;
    }
  }
}

TEST(Mcap, CorruptChunksAreRefused) {
  for (const char* compression : {"", "zstd", "lz4"}) {
    const auto good = test::McapWithChunk(compression, true, 20);
    // every byte of the file flipped in turn (the CRC catches what the codecs let through)
    for (std::size_t i = 0; i < good.size(); ++i) {
      auto bytes = good;
      bytes[i] ^= 0xFF;
      try {
        ReadMcap(
            "corrupt.mcap", bytes.data(), bytes.size(), [](const McapChannel&) {},
            [](const McapMessage&) {});
      } catch (const BagError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("corrupt.mcap: ", 0), 0u) << e.what();
      }
    }
    // and cut at every length
    for (std::size_t n = 0; n < good.size(); ++n) {
      std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<long>(n));
      EXPECT_THROW(ReadMcap(
                       "cut.mcap", cut.data(), cut.size(), [](const McapChannel&) {},
                       [](const McapMessage&) {}),
                   BagError)
          << "'" << compression << "' cut at " << n;
    }
  }
}

}  // namespace
}  // namespace tacsim::rosbag
