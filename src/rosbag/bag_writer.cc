#include "rosbag/bag_writer.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "rosbag/bag_error.h"
#include "rosbag/mcap_writer.h"
#include "rosbag/sqlite_writer.h"

namespace tacsim::rosbag {
namespace fs = std::filesystem;

BagWriter::BagWriter(const std::string& dir, BagStorage storage)
    : dir_(dir), storage_id_(ToString(storage)) {
  const char* extension = FindByValue(kBagStorages, storage)->extension;
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_empty(dir, error)) {
    throw BagError(dir + ": exists and is not empty: will not write a bag into it");
  }
  fs::create_directories(dir, error);
  if (error) throw BagError(dir + ": cannot create the bag folder: " + error.message());
  file_ = (fs::path(dir) / (fs::path(dir).filename().string() + "_0" + extension)).string();
}

void BagWriter::AddTopic(const std::string& name, const std::string& type) {
  if (topics_.count(name) > 0) throw BagError(file_ + ": topic " + name + " declared twice");
  TopicRow row;
  row.id = static_cast<int>(topics_.size()) + 1;
  row.type = type;
  DoAddTopic(row.id, name, type);
  topics_[name] = row;
  topic_order_.push_back(name);
}

void BagWriter::Write(const std::string& topic, std::int64_t log_time_ns,
                      const std::vector<std::uint8_t>& cdr) {
  const auto it = topics_.find(topic);
  if (it == topics_.end()) throw BagError(file_ + ": topic " + topic + " not declared");
  DoWrite(it->second.id, log_time_ns, cdr);
  ++it->second.count;
  if (count_ == 0 || log_time_ns < start_ns_) start_ns_ = log_time_ns;
  if (count_ == 0 || log_time_ns > end_ns_) end_ns_ = log_time_ns;
  ++count_;
}

void BagWriter::Close() {
  if (closed_) return;
  closed_ = true;
  DoClose();
  WriteMetadata();
}

// metadata.yaml as rosbag2 writes it (the keys Bag::Open and `ros2 bag info` read)
void BagWriter::WriteMetadata() const {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "rosbag2_bagfile_information" << YAML::Value
      << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << 5;
  out << YAML::Key << "storage_identifier" << YAML::Value << storage_id_;
  out << YAML::Key << "duration" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds"
      << YAML::Value << (end_ns_ - start_ns_) << YAML::EndMap;
  out << YAML::Key << "starting_time" << YAML::Value << YAML::BeginMap << YAML::Key
      << "nanoseconds_since_epoch" << YAML::Value << start_ns_ << YAML::EndMap;
  out << YAML::Key << "message_count" << YAML::Value << count_;
  out << YAML::Key << "topics_with_message_count" << YAML::Value << YAML::BeginSeq;
  for (const std::string& name : topic_order_) {
    const TopicRow& row = topics_.at(name);
    out << YAML::BeginMap << YAML::Key << "topic_metadata" << YAML::Value << YAML::BeginMap
        << YAML::Key << "name" << YAML::Value << name << YAML::Key << "type" << YAML::Value
        << row.type << YAML::Key << "serialization_format" << YAML::Value << "cdr" << YAML::Key
        << "offered_qos_profiles" << YAML::Value << "" << YAML::EndMap << YAML::Key
        << "message_count" << YAML::Value << row.count << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "compression_format" << YAML::Value << "" << YAML::Key << "compression_mode"
      << YAML::Value << "";
  out << YAML::Key << "relative_file_paths" << YAML::Value << YAML::BeginSeq
      << fs::path(file_).filename().string() << YAML::EndSeq;
  out << YAML::EndMap << YAML::EndMap;
  const std::string path = (fs::path(dir_) / "metadata.yaml").string();
  std::ofstream file(path);
  file << out.c_str() << "\n";
  if (!file.flush()) throw BagError(path + ": cannot write");
}

std::unique_ptr<BagWriter> MakeBagWriter(const std::string& dir, const std::string& storage) {
  const std::optional<BagStorage> known = ValueOf(kBagStorages, storage);
  if (known == BagStorage::kSqlite3) return std::make_unique<SqliteBagWriter>(dir);
  if (known == BagStorage::kMcap) return std::make_unique<McapBagWriter>(dir);
  throw BagError(dir + ": storage '" + storage + "' cannot be written (" +
                 JoinNamesOr(kBagStorages) + ")");
}

}  // namespace tacsim::rosbag
