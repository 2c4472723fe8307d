#pragma once
// The MCAP storage of a written bag (bag_writer.h): NAME_0.mcap with the leading magic, a Header
// (profile ros2), per topic a Schema (encoding ros2msg, named by the type; its data, the message
// definition, is left empty) and a Channel (encoding cdr), the Messages in write order, DataEnd
// with the data section's CRC, an empty summary, the Footer and the closing magic. No chunks or
// indexes: readers read it sequentially, as Bag::Open does.

#include <fstream>
#include <string>

#include "rosbag/bag_writer.h"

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
  /// One record: opcode, uint64 length, content; the data section's CRC follows every byte.
  void Record(std::uint8_t op, const std::vector<std::uint8_t>& content);
  void Bytes(const std::uint8_t* data, std::size_t size);

  std::ofstream out_;
  std::uint32_t crc_ = 0;
  std::uint32_t sequence_ = 0;
};

}  // namespace tacsim::rosbag
