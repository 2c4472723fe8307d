#pragma once
// The bytes of MCAP records as the writer builds them (the MCAP specification, version 0):
// little-endian integers, uint32-length-prefixed strings, and a record as opcode, uint64 content
// length and content. Shared by the file writer and its chunk builder.

#include <cstdint>
#include <string>
#include <vector>

namespace tacsim::rosbag::mcap_record {

constexpr std::uint8_t kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04,
                       kMessage = 0x05, kChunk = 0x06, kMessageIndex = 0x07, kChunkIndex = 0x08,
                       kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F;

/// A record's content, field by field.
struct Content {
  std::vector<std::uint8_t> bytes;
  template <typename T>
  Content& Le(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      bytes.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * i)));
    }
    return *this;
  }
  Content& Str(const std::string& text) {
    Le<std::uint32_t>(static_cast<std::uint32_t>(text.size()));
    bytes.insert(bytes.end(), text.begin(), text.end());
    return *this;
  }
  Content& Raw(const std::uint8_t* data, std::size_t size) {
    bytes.insert(bytes.end(), data, data + size);
    return *this;
  }
};

/// Appends the record `op` with `content` (opcode, length, content) to `out`.
inline void AppendRecord(std::vector<std::uint8_t>* out, std::uint8_t op,
                         const std::vector<std::uint8_t>& content) {
  Content head;
  head.bytes.push_back(op);
  head.Le<std::uint64_t>(content.size());
  out->insert(out->end(), head.bytes.begin(), head.bytes.end());
  out->insert(out->end(), content.begin(), content.end());
}

}  // namespace tacsim::rosbag::mcap_record
