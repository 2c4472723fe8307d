#pragma once
// MCAP record reader (major version 0): the leading magic, Header, the data section's Schema,
// Channel and Message records, Chunks compressed with "" / "zstd" / "lz4" (LZ4 frame format),
// DataEnd, the summary section (skipped), Footer and the trailing magic. Reads sequentially;
// every length read from the file is checked against what is left of its record.

#include <cstdint>
#include <functional>
#include <string>

namespace tacsim::rosbag {

/// One message of an MCAP file: its channel's topic and message encoding, its schema's name
/// (the ROS 2 type, e.g. std_msgs/msg/String), the log time and the raw payload.
struct McapMessage {
  const std::string* topic = nullptr;
  const std::string* message_encoding = nullptr;
  const std::string* schema_name = nullptr;
  std::uint64_t log_time_ns = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// A channel as declared by its Channel record (with its schema's name), in declaration order.
struct McapChannel {
  std::uint16_t id = 0;
  std::string topic;
  std::string message_encoding;
  std::string schema_name;
};

/// Reads `bytes` (a whole MCAP file held in memory) and calls on_channel for each channel when it
/// is first declared and on_message for each message in file order. Throws BagError whose
/// message starts with `name` on any malformed, truncated or unsupported content.
void ReadMcap(const std::string& name, const std::uint8_t* bytes, std::size_t size,
              const std::function<void(const McapChannel&)>& on_channel,
              const std::function<void(const McapMessage&)>& on_message);

/// The same for a file on disk (read whole; a missing or unreadable file is a BagError).
void ReadMcapFile(const std::string& path,
                  const std::function<void(const McapChannel&)>& on_channel,
                  const std::function<void(const McapMessage&)>& on_message);

/// CRC-32 (ISO-HDLC, as zlib) that MCAP uses for chunk and data-section checksums.
std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace tacsim::rosbag
