#include "rosbag/mcap_file_writer.h"

#include "rosbag/bag_error.h"
#include "rosbag/mcap.h"
#include "rosbag/mcap_record_builder.h"

namespace tacsim::rosbag {
namespace {

using mcap_record::Content;
namespace op = mcap_record;
const std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

}  // namespace

McapFileWriter::McapFileWriter(const std::string& path, const std::string& profile,
                               const McapWriterOptions& options)
    : path_(path), options_(options), chunk_(path, options.compression) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw BagError(path + ": cannot create");
  Bytes(kMagic, sizeof(kMagic));
  Record(op::kHeader, Content().Str(profile).Str("tacsim").bytes);
}

McapFileWriter::~McapFileWriter() {
  try {
    Close();
  } catch (const BagError&) {
    // a destructor cannot report it; Close() called explicitly does
  }
}

void McapFileWriter::Bytes(const std::uint8_t* data, std::size_t size) {
  out_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  crc_ = Crc32(data, size, crc_);
  offset_ += size;
}

void McapFileWriter::Record(std::uint8_t op, const std::vector<std::uint8_t>& content) {
  Content head;
  head.bytes.push_back(op);
  head.Le<std::uint64_t>(content.size());
  Bytes(head.bytes.data(), head.bytes.size());
  Bytes(content.data(), content.size());
}

std::uint16_t McapFileWriter::AddSchema(const std::string& name, const std::string& encoding,
                                        const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_.push_back(Content().Le(id).Str(name).Str(encoding).Str(data).bytes);
  Record(op::kSchema, schemas_.back());
  return id;
}

std::uint16_t McapFileWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                         const std::string& message_encoding) {
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  // id, schema id, topic, message encoding, metadata (an empty map)
  channels_.push_back(
      Content().Le(id).Le(schema_id).Str(topic).Str(message_encoding).Le<std::uint32_t>(0).bytes);
  Record(op::kChannel, channels_.back());
  channel_counts_[id] = 0;
  sequence_.push_back(0);
  return id;
}

void McapFileWriter::Write(std::uint16_t channel_id, std::int64_t log_time_ns,
                           const std::uint8_t* data, std::size_t size) {
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw BagError(path_ + ": message of an undeclared channel");
  }
  const auto time = static_cast<std::uint64_t>(log_time_ns < 0 ? 0 : log_time_ns);
  Content m;
  m.Le(channel_id).Le(sequence_[channel_id - 1]++).Le(time).Le(time).Raw(data, size);
  std::vector<std::uint8_t> record;
  mcap_record::AppendRecord(&record, op::kMessage, m.bytes);
  chunk_.AddMessage(channel_id, time, record);
  if (message_count_ == 0 || time < start_ns_) start_ns_ = time;
  if (message_count_ == 0 || time > end_ns_) end_ns_ = time;
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_bytes) FlushChunk();
}

// the open chunk, its Message Index records, and its Chunk Index for the summary
void McapFileWriter::FlushChunk() {
  if (chunk_.empty()) return;
  const FinishedChunk c = chunk_.Finish();
  const std::uint64_t chunk_start = offset_;
  Record(op::kChunk, c.chunk);
  const std::uint64_t chunk_length = offset_ - chunk_start;
  Content offsets;  // channel id -> offset of its Message Index record in the file
  for (const auto& [channel, index] : c.message_indexes) {
    offsets.Le(channel).Le(offset_);
    Record(op::kMessageIndex, index);
  }
  const std::uint64_t index_length = offset_ - chunk_start - chunk_length;
  Content ci;
  ci.Le(c.start_ns).Le(c.end_ns).Le(chunk_start).Le(chunk_length);
  ci.Le(static_cast<std::uint32_t>(offsets.bytes.size()))
      .Raw(offsets.bytes.data(), offsets.bytes.size());
  ci.Le(index_length).Str(chunk_.compression()).Le(c.compressed_size).Le(c.uncompressed_size);
  chunk_indexes_.push_back(std::move(ci.bytes));
}

void McapFileWriter::Close() {
  if (closed_) return;
  closed_ = true;
  FlushChunk();
  Record(op::kDataEnd, Content().Le(crc_).bytes);
  // the summary: schemas, channels, chunk indexes, statistics; each group located by a Summary
  // Offset record
  crc_ = 0;  // the summary CRC covers the summary, its offsets and the footer's first fields
  const std::uint64_t summary_start = offset_;
  struct Group {
    std::uint8_t op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](std::uint8_t op, const std::vector<std::vector<std::uint8_t>>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& content : records) Record(op, content);
    groups.push_back({op, start, offset_ - start});
  };
  group(op::kSchema, schemas_);
  group(op::kChannel, channels_);
  group(op::kChunkIndex, chunk_indexes_);
  Content stats;
  stats.Le(message_count_).Le(static_cast<std::uint16_t>(schemas_.size()));
  stats.Le(static_cast<std::uint32_t>(channels_.size())).Le<std::uint32_t>(0).Le<std::uint32_t>(0);
  stats.Le(static_cast<std::uint32_t>(chunk_indexes_.size()));  // no attachments or metadata
  stats.Le(start_ns_).Le(end_ns_);
  stats.Le(static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [id, count] : channel_counts_) stats.Le(id).Le(count);
  group(op::kStatistics, {stats.bytes});
  const std::uint64_t offsets_start = offset_;
  for (const Group& g : groups) {
    Record(op::kSummaryOffset, Content().Le(g.op).Le(g.start).Le(g.length).bytes);
  }
  // footer: opcode, length, summary start, summary offset start, then the CRC of all of it
  Content footer;
  footer.bytes.push_back(op::kFooter);
  footer.Le<std::uint64_t>(20).Le(summary_start).Le(offsets_start);
  Bytes(footer.bytes.data(), footer.bytes.size());
  const Content crc = Content().Le(crc_);
  Bytes(crc.bytes.data(), crc.bytes.size());
  Bytes(kMagic, sizeof(kMagic));
  out_.close();
  if (!out_) throw BagError(path_ + ": cannot write (disk full?)");
}

}  // namespace tacsim::rosbag
