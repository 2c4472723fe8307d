#pragma once
// The sqlite3 storage of rosbag2: tables topics(id, name, type, serialization_format, ...) and
// messages(id, topic_id, timestamp, data), read in timestamp order.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tacsim::rosbag {

struct SqliteTopic {
  std::int64_t id = 0;
  std::string name;
  std::string type;
  std::string serialization_format;
};

struct SqliteMessage {
  const SqliteTopic* topic = nullptr;
  std::int64_t timestamp_ns = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// Opens `path` read-only (never writes beside it), checks that the file is as long as its
/// header says, calls on_topic for each row of topics and on_message for each message in
/// timestamp order. Throws BagError naming the file on any failure.
void ReadSqliteFile(const std::string& path,
                    const std::function<void(const SqliteTopic&)>& on_topic,
                    const std::function<void(const SqliteMessage&)>& on_message);

}  // namespace tacsim::rosbag
