#pragma once
// Writes a rosbag2 bag in the sqlite3 storage: a folder with one `<name>_0.db3` (rosbag2's schema:
// tables schema, metadata, topics and messages) and its metadata.yaml (version 5, the topics with
// their counts, the time range), so `ros2 bag info` and Bag::Open read it. Messages are CDR
// payloads (message_encoders.h) added in any order; sqlite3 returns them by timestamp.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tacsim::rosbag {

class SqliteBagWriter {
 public:
  /// Creates `dir` (it must not exist, or be an empty folder) and its .db3 file; throws BagError
  /// naming the path when it cannot.
  explicit SqliteBagWriter(const std::string& dir);
  ~SqliteBagWriter();
  SqliteBagWriter(const SqliteBagWriter&) = delete;
  SqliteBagWriter& operator=(const SqliteBagWriter&) = delete;

  /// Declares a topic (once per name; `type` e.g. geometry_msgs/msg/PointStamped, format cdr).
  void AddTopic(const std::string& name, const std::string& type);
  /// Adds one message of a declared topic received at `log_time_ns`.
  void Write(const std::string& topic, std::int64_t log_time_ns,
             const std::vector<std::uint8_t>& cdr);
  /// Commits the messages and writes metadata.yaml; the destructor does it when not called.
  void Close();

 private:
  struct TopicRow {
    std::int64_t id = 0;
    std::string type;
    std::uint64_t count = 0;
  };
  void Exec(const std::string& sql);
  void WriteMetadata() const;

  std::string dir_;
  std::string file_;
  struct Db;
  std::unique_ptr<Db> db_;
  std::map<std::string, TopicRow> topics_;
  std::vector<std::string> topic_order_;
  std::uint64_t count_ = 0;
  std::int64_t start_ns_ = 0, end_ns_ = 0;
};

}  // namespace tacsim::rosbag
