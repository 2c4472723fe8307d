#include "rosbag/sqlite_storage.h"

#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>

#include "rosbag/bag_error.h"

namespace tacsim::rosbag {
namespace {

// an SQLite URI of the file, opened immutable: no lock, journal or -shm file is created beside it
std::string ImmutableUri(const std::string& path) {
  std::string uri = "file:";
  const char* hex = "0123456789ABCDEF";
  for (unsigned char ch : path) {
    if (ch == '?' || ch == '#' || ch == '%' || ch < 0x20 || ch >= 0x7F) {
      uri += '%';
      uri += hex[ch >> 4];
      uri += hex[ch & 15];
    } else {
      uri += static_cast<char>(ch);
    }
  }
  return uri + "?immutable=1";
}

// the 100-byte database header: magic, page size and page count; a file shorter than the pages
// its header counts is a truncated copy (SQLite itself would read the missing pages as empty)
void CheckHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw BagError(path + ": cannot open the file");
  const std::streamoff size = in.tellg();
  unsigned char h[100];
  in.seekg(0);
  if (size < 100 || !in.read(reinterpret_cast<char*>(h), 100)) {
    throw BagError(path + ": not an SQLite 3 database (shorter than its 100-byte header)");
  }
  if (std::string(reinterpret_cast<const char*>(h), 16) != std::string("SQLite format 3\0", 16)) {
    throw BagError(path + ": not an SQLite 3 database (no 'SQLite format 3' header)");
  }
  std::uint64_t page_size = (std::uint64_t{h[16]} << 8) | h[17];
  if (page_size == 1) page_size = 65536;
  const std::uint64_t pages = (std::uint64_t{h[28]} << 24) | (std::uint64_t{h[29]} << 16) |
                              (std::uint64_t{h[30]} << 8) | h[31];
  if (page_size < 512 || (page_size & (page_size - 1)) != 0) {
    throw BagError(path + ": SQLite header gives an invalid page size " +
                   std::to_string(page_size) + " (corrupt)");
  }
  // the page count is valid when the change counter (24..27) equals the version-valid-for (92..95)
  const bool count_valid = std::equal(h + 24, h + 28, h + 92);
  if (count_valid && pages > 0 && static_cast<std::uint64_t>(size) < pages * page_size) {
    throw BagError(path + ": SQLite database of " + std::to_string(size) + " bytes, its header " +
                   "counts " + std::to_string(pages) + " pages of " + std::to_string(page_size) +
                   " bytes (truncated)");
  }
}

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StmtFinalizer {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalizer>;

std::string Text(sqlite3_stmt* s, int col) {
  const unsigned char* t = sqlite3_column_text(s, col);
  return t ? std::string(reinterpret_cast<const char*>(t),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, col)))
           : std::string();
}

}  // namespace

void ReadSqliteFile(const std::string& path,
                    const std::function<void(const SqliteTopic&)>& on_topic,
                    const std::function<void(const SqliteMessage&)>& on_message) {
  CheckHeader(path);
  sqlite3* raw = nullptr;
  const int open_rc = sqlite3_open_v2(ImmutableUri(path).c_str(), &raw,
                                      SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  std::unique_ptr<sqlite3, DbCloser> db(raw);
  auto fail = [&](const std::string& what) {
    throw BagError(path + ": " + what + ": " + (db ? sqlite3_errmsg(db.get()) : "out of memory"));
  };
  if (open_rc != SQLITE_OK) fail("cannot open the SQLite database");

  auto prepare = [&](const char* sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db.get(), sql, -1, &s, nullptr) != SQLITE_OK) {
      fail(std::string("not a rosbag2 sqlite3 file (") + sql + ")");
    }
    return Stmt(s);
  };

  std::map<std::int64_t, SqliteTopic> topics;
  {
    Stmt s = prepare("SELECT id, name, type, serialization_format FROM topics ORDER BY id");
    int rc;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
      SqliteTopic t;
      t.id = sqlite3_column_int64(s.get(), 0);
      t.name = Text(s.get(), 1);
      t.type = Text(s.get(), 2);
      t.serialization_format = Text(s.get(), 3);
      auto [it, added] = topics.emplace(t.id, t);
      if (added) on_topic(it->second);
    }
    if (rc != SQLITE_DONE) fail("reading the topics table");
  }
  Stmt s = prepare("SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id");
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
    const std::int64_t topic_id = sqlite3_column_int64(s.get(), 0);
    auto t = topics.find(topic_id);
    if (t == topics.end()) {
      throw BagError(path + ": message of topic id " + std::to_string(topic_id) +
                     ", which the topics table lacks");
    }
    SqliteMessage m;
    m.topic = &t->second;
    m.timestamp_ns = sqlite3_column_int64(s.get(), 1);
    m.data = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.get(), 2));
    m.size = static_cast<std::size_t>(sqlite3_column_bytes(s.get(), 2));
    on_message(m);
  }
  if (rc != SQLITE_DONE) fail("reading the messages table");
}

}  // namespace tacsim::rosbag
