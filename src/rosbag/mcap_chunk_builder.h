#pragma once
// One MCAP Chunk being filled: Message records gathered uncompressed with, per channel, the
// (log time, offset in the chunk) pairs of its Message Index record; Finish() compresses them
// (zstd or none) into the Chunk record's content and gives the Message Index records that follow
// it in the file. The file writer (mcap_file_writer.h) places them and indexes the chunk.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tacsim::rosbag {

/// A finished chunk: its record's content and the Message Index records' contents per channel.
struct FinishedChunk {
  std::vector<std::uint8_t> chunk;
  std::vector<std::pair<std::uint16_t, std::vector<std::uint8_t>>> message_indexes;
  std::uint64_t start_ns = 0, end_ns = 0;  ///< earliest and latest log time of its messages
  std::uint64_t uncompressed_size = 0, compressed_size = 0;
};

class McapChunkBuilder {
 public:
  /// `compression`: "zstd" or "" (none); anything else throws BagError naming `path`.
  McapChunkBuilder(const std::string& path, const std::string& compression);

  /// Adds one Message record (its whole bytes: opcode, length, content).
  void AddMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                  const std::vector<std::uint8_t>& record);
  bool empty() const { return records_.empty(); }
  std::uint64_t size() const { return records_.size(); }  ///< uncompressed bytes so far
  const std::string& compression() const { return compression_; }

  /// The chunk of everything added since the last Finish; the builder is empty afterwards.
  FinishedChunk Finish();

 private:
  std::string path_, compression_;
  std::vector<std::uint8_t> records_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index_;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;
};

}  // namespace tacsim::rosbag
