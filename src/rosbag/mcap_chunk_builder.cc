#include "rosbag/mcap_chunk_builder.h"

#include <zstd.h>

#include "rosbag/bag_error.h"
#include "rosbag/mcap.h"
#include "rosbag/mcap_record_builder.h"

namespace tacsim::rosbag {

McapChunkBuilder::McapChunkBuilder(const std::string& path, const std::string& compression)
    : path_(path), compression_(compression) {
  if (compression != "" && compression != "zstd") {
    throw BagError(path + ": MCAP chunk compression '" + compression +
                   "' is not written (supported: zstd, none)");
  }
}

void McapChunkBuilder::AddMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                                  const std::vector<std::uint8_t>& record) {
  if (records_.empty() || log_time_ns < start_ns_) start_ns_ = log_time_ns;
  if (records_.empty() || log_time_ns > end_ns_) end_ns_ = log_time_ns;
  index_[channel_id].emplace_back(log_time_ns, records_.size());
  records_.insert(records_.end(), record.begin(), record.end());
}

FinishedChunk McapChunkBuilder::Finish() {
  FinishedChunk out;
  out.start_ns = start_ns_;
  out.end_ns = end_ns_;
  out.uncompressed_size = records_.size();
  std::vector<std::uint8_t> packed;
  if (compression_ == "zstd") {
    packed.resize(ZSTD_compressBound(records_.size()));
    // level 1: a run.mcap is written after every `run --mcap`, and the default level 3 took
    // twice the time for a file of about the same size
    const std::size_t n =
        ZSTD_compress(packed.data(), packed.size(), records_.data(), records_.size(), 1);
    if (ZSTD_isError(n)) {
      throw BagError(path_ + ": zstd compression failed: " + ZSTD_getErrorName(n));
    }
    packed.resize(n);
  } else {
    packed.swap(records_);
  }
  out.compressed_size = packed.size();
  // the CRC of the uncompressed records, which Crc32 of `packed` is when there is no compression
  const std::uint32_t crc = compression_.empty() ? Crc32(packed.data(), packed.size())
                                                 : Crc32(records_.data(), records_.size());
  mcap_record::Content chunk;
  chunk.Le(out.start_ns).Le(out.end_ns).Le(out.uncompressed_size).Le(crc).Str(compression_);
  chunk.Le<std::uint64_t>(packed.size()).Raw(packed.data(), packed.size());
  out.chunk = std::move(chunk.bytes);
  for (const auto& [channel, entries] : index_) {
    mcap_record::Content index;
    index.Le(channel).Le(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) index.Le(time).Le(offset);
    out.message_indexes.emplace_back(channel, std::move(index.bytes));
  }
  records_.clear();
  index_.clear();
  return out;
}

}  // namespace tacsim::rosbag
