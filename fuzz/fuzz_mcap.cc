// libFuzzer target: the MCAP record reader of the rosbag2 reader (src/rosbag/mcap.h) on whole
// files: magic, Header, Schema, Channel, Message, Chunks (none / zstd / lz4), DataEnd, Footer.
// Bad input must come back as a BagError whose message starts with the file's name; any other
// exception, a crash, a hang, a leak or undefined behaviour is a finding. Every message handed
// out must lie inside the input or inside the decompressed chunk (the sanitizers see a read
// past either).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "rosbag/bag_error.h"
#include "rosbag/mcap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace rb = tacsim::rosbag;
  const std::string name = "fuzz.mcap";
  std::uint64_t sum = 0;
  try {
    rb::ReadMcap(
        name, data, size,
        [&](const rb::McapChannel& ch) { sum += ch.topic.size() + ch.schema_name.size(); },
        [&](const rb::McapMessage& m) {
          for (std::size_t i = 0; i < m.size; ++i) sum += m.data[i];
          sum += m.topic->size() + m.message_encoding->size() + m.schema_name->size();
        });
  } catch (const rb::BagError& e) {
    if (std::string(e.what()).rfind(name + ": ", 0) != 0) std::abort();
  }
  volatile std::uint64_t sink = sum;  // the payload bytes are really read
  (void)sink;
  return 0;
}
