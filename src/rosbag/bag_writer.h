#pragma once
// Writing a rosbag2 bag: a new folder with one storage file (sqlite3 `NAME_0.db3` or MCAP
// `NAME_0.mcap`) and its metadata.yaml (version 5: storage id, file, topics with their message
// counts, start and duration), so `ros2 bag info` and Bag::Open read it. Topics are declared
// before their messages; payloads are CDR (message_encoders.h), added in any order.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rosbag/bag_storage.h"

namespace tacsim::rosbag {

class BagWriter {
 public:
  virtual ~BagWriter() = default;
  /// Declares a topic (once per name; `type` e.g. geometry_msgs/msg/PointStamped, format cdr).
  void AddTopic(const std::string& name, const std::string& type);
  /// Adds one message of a declared topic received at `log_time_ns`.
  void Write(const std::string& topic, std::int64_t log_time_ns,
             const std::vector<std::uint8_t>& cdr);
  /// Finishes the storage file and writes metadata.yaml; throws BagError naming the file.
  void Close();

 protected:
  /// Makes `dir` (it must not exist, or be empty) and names its storage file NAME_0 with the
  /// extension of `storage`.
  BagWriter(const std::string& dir, BagStorage storage);
  const std::string& File() const { return file_; }
  virtual void DoAddTopic(int id, const std::string& name, const std::string& type) = 0;
  virtual void DoWrite(int id, std::int64_t log_time_ns, const std::vector<std::uint8_t>& cdr) = 0;
  virtual void DoClose() = 0;
  bool closed_ = false;

 private:
  struct TopicRow {
    int id = 0;
    std::string type;
    std::uint64_t count = 0;
  };
  void WriteMetadata() const;

  std::string dir_;
  std::string storage_id_;
  std::string file_;
  std::map<std::string, TopicRow> topics_;
  std::vector<std::string> topic_order_;
  std::uint64_t count_ = 0;
  std::int64_t start_ns_ = 0, end_ns_ = 0;
};

/// A writer of `storage` ("sqlite3" or "mcap") into the new folder `dir`; throws BagError for
/// another storage or a folder it cannot make.
std::unique_ptr<BagWriter> MakeBagWriter(const std::string& dir, const std::string& storage);

}  // namespace tacsim::rosbag
