// tacsim bag: rosbag2 bags read directly (src/rosbag). `bag info` lists what a bag holds, so a
// user sees at once whether it has the topics a replay needs; `bag echo` prints the decoded
// messages of one topic of a type the reader knows.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "app/commands.h"
#include "rosbag/bag.h"
#include "rosbag/messages.h"

namespace tacsim::app {
namespace {

std::string Seconds(std::int64_t ns) {
  char buf[48];
  const std::int64_t s = ns / 1000000000, rem = ns % 1000000000;
  std::snprintf(buf, sizeof(buf), "%s%lld.%09lld", ns < 0 && s == 0 ? "-" : "",
                static_cast<long long>(s), static_cast<long long>(rem < 0 ? -rem : rem));
  return buf;
}

void PrintInfo(rosbag::Bag& bag, std::ostream& out) {
  std::map<std::string, std::uint64_t> stated;  // metadata.yaml's counts, checked after the scan
  for (const rosbag::TopicInfo& t : bag.Topics()) stated[t.name] = t.message_count;
  const std::uint64_t stated_total = bag.MessageCount();
  bag.Scan();

  const std::filesystem::path root(bag.Path());
  out << "Bag:          " << bag.Path() << "\n";
  out << "Storage id:   " << bag.StorageId() << "\n";
  out << "Metadata:     "
      << (bag.HasMetadata() ? "metadata.yaml" : "none (the storage files in name order)") << "\n";
  for (std::size_t i = 0; i < bag.Files().size(); ++i) {
    std::filesystem::path f(bag.Files()[i]);
    out << (i == 0 ? "Files:        " : "              ")
        << (f.parent_path() == root ? f.filename().string() : f.string()) << "\n";
  }
  if (bag.StartTimeNs()) {
    out << "Duration:     " << Seconds(*bag.EndTimeNs() - *bag.StartTimeNs()) << " s\n";
    out << "Start:        " << Seconds(*bag.StartTimeNs()) << " s\n";
    out << "End:          " << Seconds(*bag.EndTimeNs()) << " s\n";
  } else {
    out << "Duration:     0 s (no messages)\n";
  }
  out << "Messages:     " << bag.MessageCount() << "\n";
  out << "Topics:       " << bag.Topics().size() << "\n";
  std::size_t wn = 5, wt = 4, wf = 6;
  for (const rosbag::TopicInfo& t : bag.Topics()) {
    wn = std::max(wn, t.name.size());
    wt = std::max(wt, t.type.size());
    wf = std::max(wf, t.serialization_format.size());
  }
  auto row = [&](const std::string& a, const std::string& b, const std::string& c,
                 const std::string& d) {
    out << "  " << a << std::string(wn - a.size() + 2, ' ') << b
        << std::string(wt - b.size() + 2, ' ') << c << std::string(wf - c.size() + 2, ' ') << d
        << "\n";
  };
  row("topic", "type", "format", "messages");
  for (const rosbag::TopicInfo& t : bag.Topics()) {
    row(t.name, t.type, t.serialization_format, std::to_string(t.message_count));
  }
  if (bag.HasMetadata()) {
    for (const rosbag::TopicInfo& t : bag.Topics()) {
      auto s = stated.find(t.name);
      if (s != stated.end() && s->second != t.message_count) {
        out << "warning: metadata.yaml states " << s->second << " messages on " << t.name
            << ", the files hold " << t.message_count << "\n";
      }
    }
    if (stated_total != bag.MessageCount()) {
      out << "warning: metadata.yaml states " << stated_total << " messages, the files hold "
          << bag.MessageCount() << "\n";
    }
  }
}

std::string Vec(const rosbag::msg::Vector3& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x << " " << v.y << " " << v.z;
  return s.str();
}

std::string Stamp(const rosbag::msg::Header& h) {
  return Seconds(h.stamp.Nanoseconds()) + " '" + h.frame_id + "'";
}

// one line per message: log time, then the decoded fields
std::string Echo(const rosbag::BagMessage& m) {
  namespace msg = rosbag::msg;
  const std::string& type = m.topic->type;
  std::ostringstream s;
  s.precision(17);
  if (type == msg::String::kType) {
    s << msg::Decode<msg::String>(m).data;
  } else if (type == msg::Bool::kType) {
    s << (msg::Decode<msg::Bool>(m).data ? "true" : "false");
  } else if (type == msg::PointStamped::kType) {
    const auto p = msg::Decode<msg::PointStamped>(m);
    s << Stamp(p.header) << " point " << Vec(p.point);
  } else if (type == msg::Vector3Stamped::kType) {
    const auto v = msg::Decode<msg::Vector3Stamped>(m);
    s << Stamp(v.header) << " vector " << Vec(v.vector);
  } else if (type == msg::PoseStamped::kType) {
    const auto p = msg::Decode<msg::PoseStamped>(m);
    const auto& q = p.pose.orientation;
    s << Stamp(p.header) << " position " << Vec(p.pose.position) << " orientation " << q.x << " "
      << q.y << " " << q.z << " " << q.w;
  } else if (type == msg::Imu::kType) {
    const auto i = msg::Decode<msg::Imu>(m);
    s << Stamp(i.header) << " angular_velocity " << Vec(i.angular_velocity)
      << " linear_acceleration " << Vec(i.linear_acceleration);
  } else if (type == msg::JointState::kType) {
    const auto j = msg::Decode<msg::JointState>(m);
    s << Stamp(j.header);
    for (std::size_t k = 0; k < j.name.size(); ++k) {
      s << " " << j.name[k] << "=" << (k < j.position.size() ? j.position[k] : 0.0);
    }
  } else {
    rosbag::RequireCdr(m);
    s << m.size << " bytes";
  }
  return s.str();
}

}  // namespace

void RegisterBagCommand(CLI::App* app) {
  CLI::App* bag = app->add_subcommand("bag", "read rosbag2 bags (sqlite3 .db3 or MCAP)");
  bag->require_subcommand(1);

  CLI::App* info = bag->add_subcommand(
      "info", "storage, files, time range and per topic its type, format and message count");
  static std::string info_path;
  info->add_option("BAG", info_path, "bag folder, or one .db3 / .mcap file")->required();
  info->callback([]() {
    try {
      rosbag::Bag b = rosbag::Bag::Open(info_path);
      std::ostringstream out;
      PrintInfo(b, out);
      std::cout << out.str();
      SetExitCode(0);
    } catch (const rosbag::BagError& e) {
      std::cerr << "tacsim bag info: " << e.what() << "\n";
      SetExitCode(2);
    }
  });

  CLI::App* echo =
      bag->add_subcommand("echo",
                          "print the messages of one topic, decoded (String, Bool, PointStamped, "
                          "PoseStamped, Vector3Stamped, Imu, JointState; other types: their size)");
  static std::string echo_path, echo_topic;
  static std::size_t echo_limit = 0;
  echo->add_option("BAG", echo_path, "bag folder, or one .db3 / .mcap file")->required();
  echo->add_option("TOPIC", echo_topic, "topic name, e.g. /imu")->required();
  echo->add_option("--limit", echo_limit, "at most this many messages (0: all)");
  echo->callback([]() {
    try {
      rosbag::Bag b = rosbag::Bag::Open(echo_path);
      std::size_t n = 0;
      bool seen = false;
      b.ForEachMessage([&](const rosbag::BagMessage& m) {
        if (m.topic->name != echo_topic) return true;
        seen = true;
        const std::string line = Echo(m);  // decoded first: a refusal prints no partial line
        std::cout << Seconds(m.log_time_ns) << " " << line << "\n";
        return echo_limit == 0 || ++n < echo_limit;
      });
      if (!seen && b.FindTopic(echo_topic) == nullptr) {
        throw rosbag::BagError(b.Path() + ": no topic " + echo_topic);
      }
      SetExitCode(0);
    } catch (const rosbag::BagError& e) {
      std::cerr << "tacsim bag echo: " << e.what() << "\n";
      SetExitCode(2);
    }
  });
}

}  // namespace tacsim::app
