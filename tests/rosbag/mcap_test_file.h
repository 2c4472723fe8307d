#pragma once
// A one-chunk MCAP file written here from the MCAP specification, independently of the project's
// writer: magic, Header, one Chunk (a Schema, a Channel /chatter of std_msgs/msg/String and
// `messages` String messages at log times 1000, 1001, ...; compressed with "", "zstd", "lz4" or
// stored as is under any other name), DataEnd, Footer, magic. The reader's tests corrupt it.

#include <lz4frame.h>
#include <zstd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "rosbag/cdr_writer.h"
#include "rosbag/mcap.h"

namespace tacsim::rosbag::test {

/// A whole file's bytes (empty when it cannot be read).
inline std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void PutLe(std::vector<std::uint8_t>& b, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
inline void PutStr(std::vector<std::uint8_t>& b, const std::string& s) {
  PutLe(b, s.size(), 4);
  b.insert(b.end(), s.begin(), s.end());
}
inline std::vector<std::uint8_t> Record(std::uint8_t op, const std::vector<std::uint8_t>& content) {
  std::vector<std::uint8_t> r{op};
  PutLe(r, content.size(), 8);
  r.insert(r.end(), content.begin(), content.end());
  return r;
}

// claimed: the chunk's uncompressed size as written (0: the true one)
inline std::vector<std::uint8_t> McapWithChunk(const std::string& compression, bool with_crc,
                                               int messages, std::uint64_t claimed = 0) {
  std::vector<std::uint8_t> records, c;
  PutLe(c, 1, 2);
  PutStr(c, "std_msgs/msg/String");
  PutStr(c, "ros2msg");
  PutStr(c, "string data");
  auto schema = Record(0x03, c);
  records.insert(records.end(), schema.begin(), schema.end());
  c.clear();
  PutLe(c, 7, 2);
  PutLe(c, 1, 2);
  PutStr(c, "/chatter");
  PutStr(c, "cdr");
  PutLe(c, 0, 4);  // empty metadata map
  auto channel = Record(0x04, c);
  records.insert(records.end(), channel.begin(), channel.end());
  for (int i = 0; i < messages; ++i) {
    CdrWriter w(true);
    w.Str("Hello World: " + std::to_string(i));
    c.clear();
    PutLe(c, 7, 2);
    PutLe(c, static_cast<std::uint64_t>(i), 4);
    PutLe(c, 1000 + static_cast<std::uint64_t>(i), 8);
    PutLe(c, 1000 + static_cast<std::uint64_t>(i), 8);
    c.insert(c.end(), w.Bytes().begin(), w.Bytes().end());
    auto m = Record(0x05, c);
    records.insert(records.end(), m.begin(), m.end());
  }
  std::vector<std::uint8_t> packed = records;
  if (compression == "zstd") {
    packed.resize(ZSTD_compressBound(records.size()));
    packed.resize(ZSTD_compress(packed.data(), packed.size(), records.data(), records.size(), 3));
  } else if (compression == "lz4") {
    packed.resize(LZ4F_compressFrameBound(records.size(), nullptr));
    packed.resize(
        LZ4F_compressFrame(packed.data(), packed.size(), records.data(), records.size(), nullptr));
  }
  c.clear();
  PutLe(c, 1000, 8);
  PutLe(c, 1000 + static_cast<std::uint64_t>(messages), 8);
  PutLe(c, claimed != 0 ? claimed : records.size(), 8);
  PutLe(c, with_crc ? Crc32(records.data(), records.size()) : 0, 4);
  PutStr(c, compression);
  PutLe(c, packed.size(), 8);
  c.insert(c.end(), packed.begin(), packed.end());
  const std::uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  std::vector<std::uint8_t> file(magic, magic + 8), h;
  PutStr(h, "ros2");
  PutStr(h, "tacsim test");
  for (const auto& r : {Record(0x01, h), Record(0x06, c), Record(0x0F, {0, 0, 0, 0}),
                        Record(0x02, std::vector<std::uint8_t>(20, 0))}) {
    file.insert(file.end(), r.begin(), r.end());
  }
  file.insert(file.end(), magic, magic + 8);
  return file;
}

/// The byte offset of the file's Chunk record (after the magic and the Header).
inline std::uint64_t ChunkOffset(const std::vector<std::uint8_t>& file) {
  std::uint64_t header = 0;
  for (int i = 0; i < 8; ++i) header |= static_cast<std::uint64_t>(file[9 + i]) << (8 * i);
  return 8 + 9 + header;
}

}  // namespace tacsim::rosbag::test
