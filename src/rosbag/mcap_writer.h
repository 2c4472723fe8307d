#pragma once
// The MCAP storage of a written bag (bag_writer.h): NAME_0.mcap (mcap_file_writer.h) with a Header
// of profile ros2, per topic a Schema (encoding ros2msg, named by the type, its data the
// message definition of message_definitions.h) and a Channel (encoding cdr), the Messages in
// write order and a summary with the statistics. No chunks: readers read it sequentially, as
// Bag::Open does.

#include <memory>
#include <string>

#include "rosbag/bag_writer.h"
#include "rosbag/mcap_file_writer.h"

namespace tacsim::rosbag {

class McapBagWriter : public BagWriter {
 public:
  /// Creates `dir` and its .mcap file; throws BagError naming the path when it cannot.
  explicit McapBagWriter(const std::string& dir);
  ~McapBagWriter() override;
  McapBagWriter(const McapBagWriter&) = delete;
  McapBagWriter& operator=(const McapBagWriter&) = delete;

 private:
  void DoAddTopic(int id, const std::string& name, const std::string& type) override;
  void DoWrite(int id, std::int64_t log_time_ns, const std::vector<std::uint8_t>& cdr) override;
  void DoClose() override;

  std::unique_ptr<McapFileWriter> file_;
  std::vector<std::uint16_t> channels_;  ///< by topic id - 1
};

}  // namespace tacsim::rosbag
