#include "rosbag/mcap_file_writer.h"

#include "rosbag/bag_error.h"
#include "rosbag/mcap.h"

namespace tacsim::rosbag {
namespace {

const std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::uint8_t kOpHeader = 0x01, kOpFooter = 0x02, kOpSchema = 0x03, kOpChannel = 0x04,
                       kOpMessage = 0x05, kOpStatistics = 0x0B, kOpSummaryOffset = 0x0E,
                       kOpDataEnd = 0x0F;

// little-endian fields of a record's content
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
};

}  // namespace

McapFileWriter::McapFileWriter(const std::string& path, const std::string& profile) : path_(path) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw BagError(path + ": cannot create");
  Bytes(kMagic, sizeof(kMagic));
  Record(kOpHeader, Content().Str(profile).Str("tacsim").bytes);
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
  Record(kOpSchema, schemas_.back());
  return id;
}

std::uint16_t McapFileWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                         const std::string& message_encoding) {
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  // id, schema id, topic, message encoding, metadata (an empty map)
  channels_.push_back(
      Content().Le(id).Le(schema_id).Str(topic).Str(message_encoding).Le<std::uint32_t>(0).bytes);
  Record(kOpChannel, channels_.back());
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
  m.Le(channel_id).Le(sequence_[channel_id - 1]++).Le(time).Le(time);
  m.bytes.insert(m.bytes.end(), data, data + size);
  Record(kOpMessage, m.bytes);
  if (message_count_ == 0 || time < start_ns_) start_ns_ = time;
  if (message_count_ == 0 || time > end_ns_) end_ns_ = time;
  ++message_count_;
  ++channel_counts_[channel_id];
}

void McapFileWriter::Close() {
  if (closed_) return;
  closed_ = true;
  Record(kOpDataEnd, Content().Le(crc_).bytes);
  // the summary: schemas, channels, statistics; each group located by a Summary Offset record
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
  group(kOpSchema, schemas_);
  group(kOpChannel, channels_);
  Content stats;
  stats.Le(message_count_).Le(static_cast<std::uint16_t>(schemas_.size()));
  stats.Le(static_cast<std::uint32_t>(channels_.size())).Le<std::uint32_t>(0).Le<std::uint32_t>(0);
  stats.Le<std::uint32_t>(0).Le(start_ns_).Le(end_ns_);  // no attachments, metadata or chunks
  stats.Le(static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [id, count] : channel_counts_) stats.Le(id).Le(count);
  group(kOpStatistics, {stats.bytes});
  const std::uint64_t offsets_start = offset_;
  for (const Group& g : groups) {
    Record(kOpSummaryOffset, Content().Le(g.op).Le(g.start).Le(g.length).bytes);
  }
  // footer: opcode, length, summary start, summary offset start, then the CRC of all of it
  Content footer;
  footer.bytes.push_back(kOpFooter);
  footer.Le<std::uint64_t>(20).Le(summary_start).Le(offsets_start);
  Bytes(footer.bytes.data(), footer.bytes.size());
  const Content crc = Content().Le(crc_);
  Bytes(crc.bytes.data(), crc.bytes.size());
  Bytes(kMagic, sizeof(kMagic));
  out_.close();
  if (!out_) throw BagError(path_ + ": cannot write (disk full?)");
}

}  // namespace tacsim::rosbag
