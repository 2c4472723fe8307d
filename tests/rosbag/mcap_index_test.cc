// The chunks and indexes of McapFileWriter, read back byte by byte from the MCAP specification
// (not through the writer's code): the data section is Header, Schema, Channels, then Chunks
// each followed by one Message Index per channel it holds; each chunk's uncompressed records
// carry the declared size and CRC and hold the messages in write order, and every Message Index
// entry points at a Message record of its channel and log time; the summary's Chunk Indexes
// point at the chunks and their Message Indexes with the chunks' times, compression and sizes;
// the Statistics count the chunks; DataEnd holds the CRC of every byte before it. The project's
// reader (mcap.h) reads the same messages back in write order.

#include <gtest/gtest.h>
#include <unistd.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "mcap_test_file.h"
#include "rosbag/bag_error.h"
#include "rosbag/mcap.h"
#include "rosbag/mcap_file_writer.h"

namespace tacsim::rosbag {
namespace {
namespace fs = std::filesystem;

using test::ReadBytes;
std::uint64_t Le(const std::uint8_t* b, int size) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
  return v;
}

struct Written {
  std::uint16_t channel;
  std::uint64_t time;
  std::string text;
};

// 200 messages on three channels, times 1000 + 10 i (channel 3 every fifth message)
std::vector<Written> WriteFile(const std::string& path, const McapWriterOptions& options) {
  McapFileWriter file(path, "", options);
  const std::uint16_t schema = file.AddSchema("s", "jsonschema", "{}");
  const std::uint16_t a = file.AddChannel(schema, "/a", "json");
  const std::uint16_t b = file.AddChannel(schema, "/b", "json");
  const std::uint16_t c = file.AddChannel(schema, "/c", "json");
  std::vector<Written> written;
  for (int i = 0; i < 200; ++i) {
    const std::uint16_t channel = i % 5 == 4 ? c : (i % 2 == 0 ? a : b);
    const std::string text = "{\"i\":" + std::to_string(i) + "}";
    file.Write(channel, 1000 + 10 * i, reinterpret_cast<const std::uint8_t*>(text.data()),
               text.size());
    written.push_back({channel, static_cast<std::uint64_t>(1000 + 10 * i), text});
  }
  file.Close();
  return written;
}

std::string TempPath(const std::string& name) {
  return (fs::temp_directory_path() /
          ("tacsim_mcap_index_" + std::to_string(::getpid()) + "_" + name + ".mcap"))
      .string();
}

struct Record {
  std::uint8_t op;
  std::uint64_t at;  ///< offset of the opcode
  const std::uint8_t* content;
  std::uint64_t length;
};
std::vector<Record> Records(const std::uint8_t* p, std::uint64_t begin, std::uint64_t end) {
  std::vector<Record> out;
  for (std::uint64_t at = begin; at < end;) {
    const std::uint64_t length = Le(p + at + 1, 8);
    out.push_back({p[at], at, p + at + 9, length});
    at += 9 + length;
  }
  return out;
}

class ChunkedFile : public ::testing::TestWithParam<std::string> {};

TEST_P(ChunkedFile, ChunksAndIndexesFollowTheSpecification) {
  const std::string path = TempPath(GetParam().empty() ? "none" : GetParam());
  McapWriterOptions options;
  options.compression = GetParam();
  options.chunk_bytes = 1000;  // several chunks of the 200 messages
  const std::vector<Written> written = WriteFile(path, options);
  const std::vector<std::uint8_t> bytes = ReadBytes(path);
  const std::uint8_t* p = bytes.data();
  ASSERT_GT(bytes.size(), 8u + 29u + 8u);
  const std::uint64_t footer = bytes.size() - 8 - 29;
  ASSERT_EQ(p[footer], 0x02);
  const std::uint64_t summary = Le(p + footer + 9, 8);
  const std::uint64_t offsets = Le(p + footer + 17, 8);
  EXPECT_EQ(Le(p + footer + 25, 4), Crc32(p + summary, footer + 25 - summary));

  // the data section: Header, Schema, 3 Channels, then Chunk (Message Index)+ ..., DataEnd
  const std::vector<Record> data = Records(p, 8, summary);
  ASSERT_GE(data.size(), 7u);
  EXPECT_EQ(data[0].op, 0x01);
  EXPECT_EQ(data[1].op, 0x03);
  EXPECT_EQ(data[2].op, 0x04);
  EXPECT_EQ(data[4].op, 0x04);
  const Record& data_end = data.back();
  ASSERT_EQ(data_end.op, 0x0F);
  EXPECT_EQ(Le(data_end.content, 4), Crc32(p, data_end.at)) << "data section CRC";

  std::vector<Written> read;  // the messages of the chunks, in file order
  std::map<std::uint64_t, Record> chunks;
  std::map<std::uint64_t, Record> message_indexes;
  for (std::size_t i = 5; i + 1 < data.size(); ++i) {
    const Record& r = data[i];
    if (r.op == 0x07) {
      message_indexes.emplace(r.at, r);
      continue;
    }
    ASSERT_EQ(r.op, 0x06) << "only chunks and their message indexes after the channels";
    chunks.emplace(r.at, r);
    const std::uint8_t* c = r.content;
    const std::uint64_t start = Le(c, 8), end = Le(c + 8, 8), size = Le(c + 16, 8);
    const std::uint32_t crc = static_cast<std::uint32_t>(Le(c + 24, 4));
    const std::uint64_t name_length = Le(c + 28, 4);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(c + 32), name_length), GetParam());
    const std::uint64_t packed_size = Le(c + 32 + name_length, 8);
    const std::uint8_t* packed = c + 40 + name_length;
    EXPECT_EQ(40 + name_length + packed_size, r.length);
    std::vector<std::uint8_t> records(packed, packed + packed_size);
    if (GetParam() == "zstd") {
      records.assign(size, 0);
      ASSERT_EQ(ZSTD_decompress(records.data(), size, packed, packed_size), size);
    }
    ASSERT_EQ(records.size(), size);
    EXPECT_EQ(Crc32(records.data(), records.size()), crc) << "uncompressed_crc";
    // the chunk's messages; the Message Indexes right after it point at them
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> expected;
    std::uint64_t first = ~std::uint64_t{0}, last = 0;
    for (const Record& m : Records(records.data(), 0, records.size())) {
      ASSERT_EQ(m.op, 0x05);
      const auto channel = static_cast<std::uint16_t>(Le(m.content, 2));
      const std::uint64_t time = Le(m.content + 6, 8);
      EXPECT_EQ(Le(m.content + 14, 8), time) << "publish time = log time";
      expected[channel].emplace_back(time, m.at);
      read.push_back({channel, time, std::string(m.content + 22, m.content + m.length)});
      first = std::min(first, time);
      last = std::max(last, time);
    }
    EXPECT_EQ(start, first);
    EXPECT_EQ(end, last);
    std::size_t k = i + 1;
    for (const auto& [channel, entries] : expected) {
      ASSERT_LT(k, data.size());
      ASSERT_EQ(data[k].op, 0x07);
      EXPECT_EQ(Le(data[k].content, 2), channel);
      ASSERT_EQ(Le(data[k].content + 2, 4), entries.size() * 16);
      for (std::size_t e = 0; e < entries.size(); ++e) {
        EXPECT_EQ(Le(data[k].content + 6 + 16 * e, 8), entries[e].first);
        EXPECT_EQ(Le(data[k].content + 14 + 16 * e, 8), entries[e].second);
      }
      ++k;
    }
  }
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].channel, written[i].channel);
    EXPECT_EQ(read[i].time, written[i].time);
    EXPECT_EQ(read[i].text, written[i].text);
  }
  EXPECT_GE(chunks.size(), 3u);

  // the summary: Schema, Channels, one Chunk Index per chunk, Statistics; then the offsets
  std::vector<std::uint8_t> ops;
  std::size_t chunk_index_count = 0;
  for (const Record& r : Records(p, summary, footer)) {
    if (r.at == offsets) ops.push_back(0);
    if (ops.empty() || ops.back() != r.op) ops.push_back(r.op);
    if (r.op == 0x0B) {
      EXPECT_EQ(Le(r.content, 8), 200u);                   // messages
      EXPECT_EQ(Le(r.content + 22, 4), chunks.size());     // chunk count
      EXPECT_EQ(Le(r.content + 26, 8), 1000u);             // start time
      EXPECT_EQ(Le(r.content + 34, 8), 1000u + 10 * 199);  // end time
    }
    if (r.op != 0x08) continue;
    ++chunk_index_count;
    const std::uint8_t* c = r.content;
    const std::uint64_t chunk_at = Le(c + 16, 8), chunk_length = Le(c + 24, 8);
    ASSERT_EQ(chunks.count(chunk_at), 1u) << "chunk_start_offset " << chunk_at;
    const Record& chunk = chunks.at(chunk_at);
    EXPECT_EQ(chunk_length, 9 + chunk.length);
    EXPECT_EQ(Le(c, 8), Le(chunk.content, 8));
    EXPECT_EQ(Le(c + 8, 8), Le(chunk.content + 8, 8));
    const std::uint64_t map_length = Le(c + 32, 4);
    std::uint64_t index_bytes = 0;
    for (std::uint64_t e = 0; e < map_length; e += 10) {
      const std::uint64_t channel = Le(c + 36 + e, 2), at = Le(c + 38 + e, 8);
      ASSERT_EQ(message_indexes.count(at), 1u) << "message_index_offsets -> " << at;
      EXPECT_EQ(Le(message_indexes.at(at).content, 2), channel);
      EXPECT_GT(at, chunk_at);
      index_bytes += 9 + message_indexes.at(at).length;
    }
    const std::uint8_t* rest = c + 36 + map_length;
    EXPECT_EQ(Le(rest, 8), index_bytes) << "message_index_length";
    const std::uint64_t name_length = Le(rest + 8, 4);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(rest + 12), name_length), GetParam());
    const std::uint64_t chunk_name = Le(chunk.content + 28, 4);
    EXPECT_EQ(Le(rest + 12 + name_length, 8), Le(chunk.content + 32 + chunk_name, 8))
        << "compressed_size";
    EXPECT_EQ(Le(rest + 20 + name_length, 8), Le(chunk.content + 16, 8)) << "uncompressed_size";
  }
  EXPECT_EQ(chunk_index_count, chunks.size());
  EXPECT_EQ(ops, (std::vector<std::uint8_t>{0x03, 0x04, 0x08, 0x0B, 0, 0x0E}));

  // the project's reader: every message, in write order
  std::vector<Written> got;
  ReadMcapFile(
      path, [](const McapChannel&) {},
      [&](const McapMessage& m) {
        got.push_back(
            {0, m.log_time_ns, std::string(reinterpret_cast<const char*>(m.data), m.size)});
      });
  ASSERT_EQ(got.size(), written.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].time, written[i].time);
    EXPECT_EQ(got[i].text, written[i].text);
  }
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Compression, ChunkedFile, ::testing::Values("zstd", ""),
                         [](const auto& info) { return info.param.empty() ? "none" : "zstd"; });

TEST(McapFileWriter, DefaultsToZstdChunksOfAMebibyte) {
  const McapWriterOptions options;
  EXPECT_EQ(options.compression, "zstd");
  EXPECT_EQ(options.chunk_bytes, 1u << 20);
}

TEST(McapFileWriter, RefusesACompressionItCannotWrite) {
  const std::string path = TempPath("lz4");
  McapWriterOptions options;
  options.compression = "lz4";
  try {
    McapFileWriter file(path, "", options);
    ADD_FAILURE() << "lz4 accepted";
  } catch (const BagError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": MCAP chunk compression 'lz4' is not written (supported: zstd, none)");
  }
  fs::remove(path);
}

}  // namespace
}  // namespace tacsim::rosbag
