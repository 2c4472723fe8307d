#include "rosbag/sqlite_writer.h"

#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "rosbag/bag_error.h"

namespace tacsim::rosbag {
namespace fs = std::filesystem;

struct SqliteBagWriter::Db {
  sqlite3* handle = nullptr;
  sqlite3_stmt* insert_message = nullptr;
  bool closed = false;
};

SqliteBagWriter::SqliteBagWriter(const std::string& dir) : dir_(dir), db_(std::make_unique<Db>()) {
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_empty(dir, error)) {
    throw BagError(dir + ": exists and is not empty: will not write a bag into it");
  }
  fs::create_directories(dir, error);
  if (error) throw BagError(dir + ": cannot create the bag folder: " + error.message());
  file_ = (fs::path(dir) / (fs::path(dir).filename().string() + "_0.db3")).string();
  if (sqlite3_open_v2(file_.c_str(), &db_->handle, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string what = db_->handle ? sqlite3_errmsg(db_->handle) : "out of memory";
    sqlite3_close(db_->handle);
    db_->handle = nullptr;
    throw BagError(file_ + ": cannot create: " + what);
  }
  // rosbag2's schema (version 3, as Humble and later write it)
  Exec("PRAGMA journal_mode=MEMORY; PRAGMA synchronous=OFF; BEGIN;");
  Exec("CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);");
  Exec("INSERT INTO schema VALUES (3, 'humble');");
  Exec(
      "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, "
      "metadata TEXT NOT NULL);");
  Exec(
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
      "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);");
  Exec(
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
      "timestamp INTEGER NOT NULL, data BLOB NOT NULL);");
  Exec("CREATE INDEX timestamp_idx ON messages (timestamp ASC);");
  if (sqlite3_prepare_v2(db_->handle,
                         "INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)", -1,
                         &db_->insert_message, nullptr) != SQLITE_OK) {
    throw BagError(file_ + ": " + sqlite3_errmsg(db_->handle));
  }
}

SqliteBagWriter::~SqliteBagWriter() {
  try {
    Close();
  } catch (const BagError&) {
    // a destructor cannot report it; Close() called explicitly does
  }
}

void SqliteBagWriter::Exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_->handle, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string what = message ? message : "unknown error";
    sqlite3_free(message);
    throw BagError(file_ + ": " + what);
  }
}

void SqliteBagWriter::AddTopic(const std::string& name, const std::string& type) {
  if (topics_.count(name) > 0) throw BagError(file_ + ": topic " + name + " declared twice");
  TopicRow row;
  row.id = static_cast<std::int64_t>(topics_.size()) + 1;
  row.type = type;
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_->handle, "INSERT INTO topics VALUES (?, ?, ?, 'cdr', '')", -1, &s,
                     nullptr);
  sqlite3_bind_int64(s, 1, row.id);
  sqlite3_bind_text(s, 2, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 3, type.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(s);
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) throw BagError(file_ + ": " + sqlite3_errmsg(db_->handle));
  topics_[name] = row;
  topic_order_.push_back(name);
}

void SqliteBagWriter::Write(const std::string& topic, std::int64_t log_time_ns,
                            const std::vector<std::uint8_t>& cdr) {
  const auto it = topics_.find(topic);
  if (it == topics_.end()) throw BagError(file_ + ": topic " + topic + " not declared");
  sqlite3_stmt* s = db_->insert_message;
  sqlite3_reset(s);
  sqlite3_bind_int64(s, 1, it->second.id);
  sqlite3_bind_int64(s, 2, log_time_ns);
  sqlite3_bind_blob(s, 3, cdr.data(), static_cast<int>(cdr.size()), SQLITE_TRANSIENT);
  if (sqlite3_step(s) != SQLITE_DONE) throw BagError(file_ + ": " + sqlite3_errmsg(db_->handle));
  ++it->second.count;
  if (count_ == 0 || log_time_ns < start_ns_) start_ns_ = log_time_ns;
  if (count_ == 0 || log_time_ns > end_ns_) end_ns_ = log_time_ns;
  ++count_;
}

void SqliteBagWriter::Close() {
  if (db_->closed || db_->handle == nullptr) return;
  db_->closed = true;
  sqlite3_finalize(db_->insert_message);
  char* message = nullptr;
  const int rc = sqlite3_exec(db_->handle, "COMMIT;", nullptr, nullptr, &message);
  sqlite3_free(message);
  const int close_rc = sqlite3_close(db_->handle);
  db_->handle = nullptr;
  if (rc != SQLITE_OK || close_rc != SQLITE_OK)
    throw BagError(file_ + ": cannot write (disk full?)");
  WriteMetadata();
}

// metadata.yaml as rosbag2 writes it (the keys Bag::Open and `ros2 bag info` read)
void SqliteBagWriter::WriteMetadata() const {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "rosbag2_bagfile_information" << YAML::Value
      << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << 5;
  out << YAML::Key << "storage_identifier" << YAML::Value << "sqlite3";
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

}  // namespace tacsim::rosbag
