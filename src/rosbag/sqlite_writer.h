#pragma once
// The sqlite3 storage of a written bag (bag_writer.h): NAME_0.db3 with rosbag2's schema (tables
// schema, metadata, topics, messages); sqlite3 returns the messages by timestamp.

#include <memory>
#include <string>

#include "rosbag/bag_writer.h"

namespace tacsim::rosbag {

class SqliteBagWriter : public BagWriter {
 public:
  /// Creates `dir` and its .db3 file; throws BagError naming the path when it cannot.
  explicit SqliteBagWriter(const std::string& dir);
  ~SqliteBagWriter() override;
  SqliteBagWriter(const SqliteBagWriter&) = delete;
  SqliteBagWriter& operator=(const SqliteBagWriter&) = delete;

 private:
  void DoAddTopic(int id, const std::string& name, const std::string& type) override;
  void DoWrite(int id, std::int64_t log_time_ns, const std::vector<std::uint8_t>& cdr) override;
  void DoClose() override;
  void Exec(const std::string& sql);

  struct Db;
  std::unique_ptr<Db> db_;
};

}  // namespace tacsim::rosbag
