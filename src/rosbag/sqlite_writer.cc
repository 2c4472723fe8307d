#include "rosbag/sqlite_writer.h"

#include <sqlite3.h>

#include "rosbag/bag_error.h"

namespace tacsim::rosbag {

struct SqliteBagWriter::Db {
  sqlite3* handle = nullptr;
  sqlite3_stmt* insert_message = nullptr;
};

SqliteBagWriter::SqliteBagWriter(const std::string& dir)
    : BagWriter(dir, BagStorage::kSqlite3), db_(std::make_unique<Db>()) {
  if (sqlite3_open_v2(File().c_str(), &db_->handle, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string what = db_->handle ? sqlite3_errmsg(db_->handle) : "out of memory";
    sqlite3_close(db_->handle);
    db_->handle = nullptr;
    throw BagError(File() + ": cannot create: " + what);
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
    throw BagError(File() + ": " + sqlite3_errmsg(db_->handle));
  }
}

SqliteBagWriter::~SqliteBagWriter() {
  try {
    Close();
  } catch (const BagError&) {
    // a destructor cannot report it; Close() called explicitly does
  }
  if (db_->handle != nullptr) sqlite3_close(db_->handle);
}

void SqliteBagWriter::Exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_->handle, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string what = message ? message : "unknown error";
    sqlite3_free(message);
    throw BagError(File() + ": " + what);
  }
}

void SqliteBagWriter::DoAddTopic(int id, const std::string& name, const std::string& type) {
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_->handle, "INSERT INTO topics VALUES (?, ?, ?, 'cdr', '')", -1, &s,
                     nullptr);
  sqlite3_bind_int64(s, 1, id);
  sqlite3_bind_text(s, 2, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 3, type.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(s);
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) throw BagError(File() + ": " + sqlite3_errmsg(db_->handle));
}

void SqliteBagWriter::DoWrite(int id, std::int64_t log_time_ns,
                              const std::vector<std::uint8_t>& cdr) {
  sqlite3_stmt* s = db_->insert_message;
  sqlite3_reset(s);
  sqlite3_bind_int64(s, 1, id);
  sqlite3_bind_int64(s, 2, log_time_ns);
  sqlite3_bind_blob(s, 3, cdr.data(), static_cast<int>(cdr.size()), SQLITE_TRANSIENT);
  if (sqlite3_step(s) != SQLITE_DONE) throw BagError(File() + ": " + sqlite3_errmsg(db_->handle));
}

void SqliteBagWriter::DoClose() {
  if (db_->handle == nullptr) return;
  sqlite3_finalize(db_->insert_message);
  char* message = nullptr;
  const int rc = sqlite3_exec(db_->handle, "COMMIT;", nullptr, nullptr, &message);
  sqlite3_free(message);
  const int close_rc = sqlite3_close(db_->handle);
  db_->handle = nullptr;
  if (rc != SQLITE_OK || close_rc != SQLITE_OK) {
    throw BagError(File() + ": cannot write (disk full?)");
  }
}

}  // namespace tacsim::rosbag
