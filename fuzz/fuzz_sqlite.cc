// libFuzzer target: the sqlite3 storage of the rosbag2 reader (src/rosbag/sqlite_storage.h) and
// its message path. Each input is written to a temporary .db3 file and opened through
// rosbag::Bag (as `tacsim bag info` and `tacsim replay` open one storage file): the header check,
// the topics and messages tables, every message's payload handed out and decoded as its topic's
// type (src/rosbag/messages.h). Bad input must come back as a BagError whose message starts with
// the file's name; any other exception, a crash, a hang, a leak or undefined behaviour is a
// finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rosbag/bag.h"
#include "rosbag/bag_error.h"
#include "rosbag/messages.h"

namespace {
namespace rb = tacsim::rosbag;
namespace msg = tacsim::rosbag::msg;

// one temporary folder per fuzzing process, removed at exit
const std::string& TempFile() {
  static const std::string path = [] {
    char dir[] = "/tmp/fuzz_sqlite.XXXXXX";
    if (mkdtemp(dir) == nullptr) std::abort();
    static const std::string folder = dir;
    std::atexit([] {
      std::remove((folder + "/fuzz_0.db3").c_str());
      rmdir(folder.c_str());
    });
    return folder + "/fuzz_0.db3";
  }();
  return path;
}

// decodes a payload as its topic's type; the decoders throw BagError naming file and topic
std::uint64_t Decode(const rb::BagMessage& m) {
  const std::string& type = m.topic->type;
  if (type == msg::String::kType) return msg::Decode<msg::String>(m).data.size();
  if (type == msg::Bool::kType) return msg::Decode<msg::Bool>(m).data ? 1 : 0;
  if (type == msg::PointStamped::kType)
    return msg::Decode<msg::PointStamped>(m).header.frame_id.size();
  if (type == msg::PoseStamped::kType)
    return msg::Decode<msg::PoseStamped>(m).header.frame_id.size();
  if (type == msg::JointState::kType) return msg::Decode<msg::JointState>(m).position.size();
  if (type == msg::Imu::kType) return msg::Decode<msg::Imu>(m).header.frame_id.size();
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < m.size; ++i) sum += m.data[i];
  return sum;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& file = TempFile();
  {
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (out == nullptr) std::abort();
    if (size > 0 && std::fwrite(data, 1, size, out) != size) std::abort();
    std::fclose(out);
  }
  std::uint64_t sum = 0;
  try {
    rb::Bag bag = rb::Bag::Open(file);
    bag.ForEachMessage([&](const rb::BagMessage& m) {
      sum += m.topic->name.size() + static_cast<std::uint64_t>(m.log_time_ns);
      sum += Decode(m);
      return true;
    });
    bag.Scan();
    sum += bag.MessageCount();
  } catch (const rb::BagError& e) {
    if (std::string(e.what()).rfind(file, 0) != 0) std::abort();
  }
  volatile std::uint64_t sink = sum;  // the payload bytes are really read
  (void)sink;
  return 0;
}
