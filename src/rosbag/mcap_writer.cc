#include "rosbag/mcap_writer.h"

#include "rosbag/bag_error.h"
#include "rosbag/message_definitions.h"

namespace tacsim::rosbag {

McapBagWriter::McapBagWriter(const std::string& dir)
    : BagWriter(dir, BagStorage::kMcap), file_(std::make_unique<McapFileWriter>(File(), "ros2")) {}

McapBagWriter::~McapBagWriter() {
  try {
    Close();
  } catch (const BagError&) {
    // a destructor cannot report it; Close() called explicitly does
  }
}

void McapBagWriter::DoAddTopic(int id, const std::string& name, const std::string& type) {
  const std::uint16_t schema = file_->AddSchema(type, "ros2msg", Ros2MessageDefinition(type));
  if (channels_.size() < static_cast<std::size_t>(id)) channels_.resize(id);
  channels_[id - 1] = file_->AddChannel(schema, name, "cdr");
}

void McapBagWriter::DoWrite(int id, std::int64_t log_time_ns,
                            const std::vector<std::uint8_t>& cdr) {
  file_->Write(channels_.at(id - 1), log_time_ns, cdr.data(), cdr.size());
}

void McapBagWriter::DoClose() { file_->Close(); }

}  // namespace tacsim::rosbag
