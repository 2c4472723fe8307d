#pragma once
// rosbag2 bags read directly, without ROS: a bag folder (its metadata.yaml names the storage and
// the files; without it, every *.db3 / *.mcap file of the folder in natural name order, as a
// split bag left unindexed) or one storage file (.db3 sqlite3 or .mcap, recognised also by its
// first bytes). Messages come per file in storage order (sqlite3: timestamp order; MCAP: file
// order), the files in bag order, with the topic, type, serialization format, log time and raw
// payload. Every failure is a BagError of one line that names the file.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rosbag/bag_error.h"

namespace tacsim::rosbag {

/// A topic of the bag (topic names are unique across the bag's files; where metadata.yaml and a
/// storage file disagree on type or format, metadata.yaml's stands, as in rosbag2).
struct TopicInfo {
  std::string name;
  std::string type;                  ///< e.g. geometry_msgs/msg/PoseStamped
  std::string serialization_format;  ///< "cdr" for every ROS 2 middleware of today
  std::uint64_t message_count = 0;   ///< counted by Bag::Scan, else metadata.yaml's figure
};

/// One message: `file` is the storage file it came from, `topic` points into the Bag's topics.
struct BagMessage {
  const TopicInfo* topic = nullptr;
  const std::string* file = nullptr;
  std::int64_t log_time_ns = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

class Bag {
 public:
  /// Opens a bag folder or one storage file; reads metadata.yaml when there is one (never the
  /// messages). Throws BagError on a missing path, bad metadata, unknown storage id, compressed
  /// bag or a folder without storage files.
  /// A path to a bag's metadata.yaml stands for its folder.
  static Bag Open(const std::string& given);

  const std::string& Path() const { return path_; }
  const std::string& StorageId() const { return storage_id_; }      ///< "sqlite3" or "mcap"
  const std::vector<std::string>& Files() const { return files_; }  ///< full paths, bag order
  bool HasMetadata() const { return has_metadata_; }
  /// Topics: metadata.yaml's (with their stated counts) before a Scan, then all topics seen.
  const std::deque<TopicInfo>& Topics() const { return topics_; }
  const TopicInfo* FindTopic(const std::string& name) const;

  /// Calls fn for every message of every file in bag order; fn returns false to stop.
  void ForEachMessage(const std::function<bool(const BagMessage&)>& fn);

  /// Reads every message once: per-topic counts (replacing metadata's), the message count and
  /// the first and last log time. A truncated or corrupt file throws BagError.
  void Scan();
  std::uint64_t MessageCount() const { return message_count_; }
  std::optional<std::int64_t> StartTimeNs() const { return start_ns_; }
  std::optional<std::int64_t> EndTimeNs() const { return end_ns_; }

 private:
  TopicInfo* Intern(const std::string& name, const std::string& type, const std::string& format);
  /// The storage, files and topics a bag folder's metadata.yaml names.
  void ReadMetadata(const std::string& dir);
  /// A folder without metadata.yaml: every storage file in natural name order.
  void ListStorageFiles(const std::string& dir);

  std::string path_;
  std::string storage_id_;
  std::vector<std::string> files_;
  bool has_metadata_ = false;
  std::deque<TopicInfo> topics_;  // deque: BagMessage::topic stays valid as topics are added
  std::uint64_t message_count_ = 0;
  std::optional<std::int64_t> start_ns_;
  std::optional<std::int64_t> end_ns_;
};

/// Throws BagError naming the file and topic unless the message's serialization format is cdr
/// and, when `type` is given, its type is `type`; used by the decoders of messages.h.
void RequireCdr(const BagMessage& message, const std::string& type = "");

}  // namespace tacsim::rosbag
