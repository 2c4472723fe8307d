#include "rosbag/mcap_writer.h"

#include "rosbag/bag_error.h"
#include "rosbag/mcap.h"

namespace tacsim::rosbag {
namespace {

const std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::uint8_t kOpHeader = 0x01, kOpFooter = 0x02, kOpSchema = 0x03, kOpChannel = 0x04,
                       kOpMessage = 0x05, kOpDataEnd = 0x0F;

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

McapBagWriter::McapBagWriter(const std::string& dir) : BagWriter(dir, "mcap", ".mcap") {
  out_.open(File(), std::ios::binary);
  if (!out_) throw BagError(File() + ": cannot create");
  Bytes(kMagic, sizeof(kMagic));
  Record(kOpHeader, Content().Str("ros2").Str("tacsim").bytes);
}

McapBagWriter::~McapBagWriter() {
  try {
    Close();
  } catch (const BagError&) {
    // a destructor cannot report it; Close() called explicitly does
  }
}

void McapBagWriter::Bytes(const std::uint8_t* data, std::size_t size) {
  out_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  crc_ = Crc32(data, size, crc_);
}

void McapBagWriter::Record(std::uint8_t op, const std::vector<std::uint8_t>& content) {
  Content head;
  head.bytes.push_back(op);
  head.Le<std::uint64_t>(content.size());
  Bytes(head.bytes.data(), head.bytes.size());
  Bytes(content.data(), content.size());
}

void McapBagWriter::DoAddTopic(int id, const std::string& name, const std::string& type) {
  const auto key = static_cast<std::uint16_t>(id);
  Record(kOpSchema, Content().Le(key).Str(type).Str("ros2msg").Le<std::uint32_t>(0).bytes);
  // channel: id, schema id, topic, message encoding, metadata (an empty map)
  Record(kOpChannel, Content().Le(key).Le(key).Str(name).Str("cdr").Le<std::uint32_t>(0).bytes);
}

void McapBagWriter::DoWrite(int id, std::int64_t log_time_ns,
                            const std::vector<std::uint8_t>& cdr) {
  Content m;
  m.Le(static_cast<std::uint16_t>(id)).Le(sequence_++);
  m.Le(static_cast<std::uint64_t>(log_time_ns)).Le(static_cast<std::uint64_t>(log_time_ns));
  m.bytes.insert(m.bytes.end(), cdr.begin(), cdr.end());
  Record(kOpMessage, m.bytes);
}

void McapBagWriter::DoClose() {
  Record(kOpDataEnd, Content().Le(crc_).bytes);
  // no summary section: summary start, summary offset start and summary CRC are 0
  Record(kOpFooter, Content().Le<std::uint64_t>(0).Le<std::uint64_t>(0).Le<std::uint32_t>(0).bytes);
  out_.write(reinterpret_cast<const char*>(kMagic), sizeof(kMagic));
  out_.close();
  if (!out_) throw BagError(File() + ": cannot write (disk full?)");
}

}  // namespace tacsim::rosbag
