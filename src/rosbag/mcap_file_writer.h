#pragma once
// An MCAP file written record by record (the MCAP specification, version 0): the leading magic, a
// Header, Schema and Channel records (outside the chunks, each before the messages that use it),
// the Messages in write order in Chunks (zstd-compressed by default, each closed at about
// chunk_bytes of records and followed by its Message Index records), DataEnd with the data
// section's CRC, a summary (every Schema and Channel again, a Chunk Index per chunk and the
// Statistics), its Summary Offsets, the Footer with the summary CRC and the closing magic. A
// reader may read it sequentially or, through the indexes, by time range and topic.

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "rosbag/mcap_chunk_builder.h"

namespace tacsim::rosbag {

struct McapWriterOptions {
  /// a chunk is closed once its uncompressed records reach this many bytes (rosbag2 and the
  /// MCAP libraries use about a megabyte: small enough to seek, large enough to compress well)
  std::uint64_t chunk_bytes = std::uint64_t{1} << 20;
  std::string compression = "zstd";  ///< "zstd" or "" (uncompressed chunks)
};

class McapFileWriter {
 public:
  /// Creates `path` and writes the magic and the Header (`profile`, e.g. ros2 or "");
  /// throws BagError naming the path when it cannot, or for an unsupported compression.
  McapFileWriter(const std::string& path, const std::string& profile,
                 const McapWriterOptions& options = {});
  ~McapFileWriter();
  McapFileWriter(const McapFileWriter&) = delete;
  McapFileWriter& operator=(const McapFileWriter&) = delete;

  /// A Schema record (`encoding` e.g. ros2msg or jsonschema); returns its id (1, 2, ...).
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);
  /// A Channel record of a schema; returns its id (1, 2, ...).
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding);
  /// A Message record, published and logged at `log_time_ns` (>= 0), into the open chunk.
  void Write(std::uint16_t channel_id, std::int64_t log_time_ns, const std::uint8_t* data,
             std::size_t size);
  /// The last chunk, DataEnd, summary, Footer and magic; throws BagError naming the path when
  /// writing failed.
  void Close();
  const std::string& path() const { return path_; }

 private:
  void Record(std::uint8_t op, const std::vector<std::uint8_t>& content);
  void Bytes(const std::uint8_t* data, std::size_t size);
  void FlushChunk();

  std::string path_;
  McapWriterOptions options_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;  ///< bytes written so far
  std::uint32_t crc_ = 0;     ///< CRC of the bytes since it was last reset
  bool closed_ = false;
  McapChunkBuilder chunk_;
  std::vector<std::vector<std::uint8_t>> schemas_, channels_,
      chunk_indexes_;  ///< records' content, for the summary
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;
  std::vector<std::uint32_t> sequence_;
};

}  // namespace tacsim::rosbag
