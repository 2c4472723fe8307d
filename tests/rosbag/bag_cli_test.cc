// Integration: every failure mode of the bag reader (bad_bags.h) through the tacsim binary: exit
// status 2 and exactly one line on stderr, the command's name and the reader's message (`bag
// info` for a bag that cannot be opened or read, `bag echo BAG TOPIC` for a payload or format it
// refuses to decode, `tacsim replay` with a mapping for a topic of another type), nothing on
// stdout.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "rosbag/bad_bags.h"

namespace tacsim::rosbag {
namespace {
namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out, err;
};

Result Tacsim(const std::string& args, const std::string& dir) {
  const std::string err_file = dir + "/stderr.txt";
  const std::string command = std::string(TACSIM_BINARY) + " " + args + " 2>" + err_file;
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const auto err = test::FileBytes(err_file);
  result.err.assign(err.begin(), err.end());
  return result;
}

TEST(BagCli, EveryFailureModeExitsTwoWithItsMessage) {
  const std::string dir = std::string(TACSIM_TEST_OUT) + "/failure_modes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/as_trackball.yaml") << "trackball: {topic: /topic}\n";
  for (const test::BadBag& bad : test::MakeBadBags(dir)) {
    SCOPED_TRACE(bad.mode);
    std::string command, who;
    if (bad.topic.empty()) {
      command = "bag info '" + bad.path + "'";
      who = "tacsim bag info";
    } else if (bad.type == msg::PointStamped::kType) {  // the replay's trackball type
      command = "replay '" + bad.path + "' --out '" + dir + "/replayed' --mapping '" + dir +
                "/as_trackball.yaml'";
      who = "tacsim replay";
    } else {
      command = "bag echo '" + bad.path + "' " + bad.topic;
      who = "tacsim bag echo";
    }
    const Result r = Tacsim(command, dir);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.err, who + ": " + bad.message + "\n") << command;
    EXPECT_EQ(r.out, "") << command;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tacsim::rosbag
