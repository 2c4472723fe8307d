#include "metrics/flight_bag.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "metrics/flight_samples.h"
#include "rosbag/bag.h"
#include "rosbag/messages.h"

namespace tacsim::metrics {
namespace {
namespace fs = std::filesystem;
namespace msg = rosbag::msg;

template <typename T>
struct Stamped {
  std::int64_t t_ns = 0;
  T value;
};

struct Pose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

// every stream of the flight, each in time order after Sort()
struct Streams {
  std::vector<Stamped<std::array<std::int64_t, 2>>> trackball;
  std::vector<Stamped<std::array<std::int64_t, 2>>> trackball_x13;  // optional
  std::vector<Stamped<std::array<double, 2>>> joints;               // d [m], theta_code [rad]
  std::vector<Stamped<Eigen::Quaterniond>> imu;
  std::vector<Stamped<Pose>> body, wall;
  std::vector<Stamped<bool>> contact;
};

std::string Where(const rosbag::BagMessage& m) {
  return *m.file + ": topic " + m.topic->name + ": message at log time " +
         std::to_string(m.log_time_ns) + " ns: ";
}

std::int64_t StampOf(const rosbag::BagMessage& m, const msg::Header& header, BagStamp stamp) {
  return stamp == BagStamp::kHeader ? header.stamp.Nanoseconds() : m.log_time_ns;
}

Eigen::Quaterniond RotationOf(const msg::Quaternion& f, QuaternionOrder order,
                              const rosbag::BagMessage& m) {
  const Eigen::Quaterniond q = order == QuaternionOrder::kXyzw
                                   ? Eigen::Quaterniond(f.w, f.x, f.y, f.z)
                                   : Eigen::Quaterniond(f.x, f.y, f.z, f.w);
  if (!(q.norm() > 0.5)) {
    throw std::runtime_error(Where(m) + "orientation is not a rotation (norm " +
                             std::to_string(q.norm()) + ")");
  }
  return q.normalized();
}

// the index of a joint: by name when the message names its joints, else the mapping's index
std::size_t JointIndex(const msg::JointState& js, const std::string& name, int index,
                       const rosbag::BagMessage& m) {
  std::size_t i = static_cast<std::size_t>(index);
  if (!js.name.empty()) {
    const auto it = std::find(js.name.begin(), js.name.end(), name);
    if (it != js.name.end()) i = static_cast<std::size_t>(it - js.name.begin());
  }
  if (i >= js.position.size()) {
    throw std::runtime_error(Where(m) + "joint '" + name + "' (index " + std::to_string(i) +
                             ") not among its " + std::to_string(js.position.size()) +
                             " positions");
  }
  return i;
}

std::int64_t CountsOf(double value, double m_per_count, const rosbag::BagMessage& m) {
  const double counts = value / m_per_count;
  if (!(std::abs(counts) <= kMaxLogInteger)) {
    throw std::runtime_error(Where(m) + "trackball position out of range");
  }
  return std::llround(counts);
}

// a trackball message (either ball: same units) into `stream`
void AddTrackball(const rosbag::BagMessage& m, const BagMapping& map, double m_per_count,
                  std::vector<Stamped<std::array<std::int64_t, 2>>>* stream) {
  const msg::PointStamped p = msg::Decode<msg::PointStamped>(m);
  const double scale = map.trackball_in_counts ? 1.0 : m_per_count;
  stream->push_back({StampOf(m, p.header, map.stamp),
                     {CountsOf(p.point.x, scale, m), CountsOf(p.point.y, scale, m)}});
}

void AddJoints(const rosbag::BagMessage& m, const BagMapping& map, Streams* s) {
  const msg::JointState js = msg::Decode<msg::JointState>(m);
  double d = js.position[JointIndex(js, map.linear_joint, map.linear_index, m)] * map.linear_scale;
  double theta =
      js.position[JointIndex(js, map.revolute_joint, map.revolute_index, m)] * map.revolute_scale;
  if (map.linear_compression_positive) d = -d;
  if (map.revolute_paper_sign) theta = -theta;  // to the authors' sign the samples hold
  if (!std::isfinite(d) || !std::isfinite(theta)) {
    throw std::runtime_error(Where(m) + "joint position is not finite");
  }
  s->joints.push_back({StampOf(m, js.header, map.stamp), {d, theta}});
}

Pose PoseOf(const rosbag::BagMessage& m, const BagPoseRole& role, BagStamp stamp,
            std::int64_t* t_ns) {
  const msg::PoseStamped ps = msg::Decode<msg::PoseStamped>(m);
  *t_ns = StampOf(m, ps.header, stamp);
  Pose pose;
  const msg::Vector3& p = ps.pose.position;
  pose.p = Eigen::Vector3d(p.x, p.y, p.z) * role.position_scale;
  if (!pose.p.allFinite()) throw std::runtime_error(Where(m) + "position is not finite");
  pose.q = RotationOf(ps.pose.orientation, role.quaternion_order, m);
  return pose;
}

// one message of a mapped topic into its stream (others are ignored)
void AddMessage(const rosbag::BagMessage& m, const BagMapping& map, const FlightCsvOptions& options,
                Streams* s) {
  const std::string& topic = m.topic->name;
  std::int64_t t_ns = 0;
  if (topic == map.trackball_topic) {
    AddTrackball(m, map, options.trackball_m_per_count, &s->trackball);
  } else if (!map.trackball_x13_topic.empty() && topic == map.trackball_x13_topic) {
    AddTrackball(m, map, options.trackball_x13_m_per_count, &s->trackball_x13);
  } else if (topic == map.joints_topic) {
    AddJoints(m, map, s);
  } else if (topic == map.imu_topic) {
    const msg::Imu imu = msg::Decode<msg::Imu>(m);
    s->imu.push_back({StampOf(m, imu.header, map.stamp),
                      RotationOf(imu.orientation, map.imu_quaternion_order, m)});
  } else if (topic == map.body.topic) {
    const Pose pose = PoseOf(m, map.body, map.stamp, &t_ns);
    s->body.push_back({t_ns, pose});
  } else if (topic == map.wall.topic) {
    const Pose pose = PoseOf(m, map.wall, map.stamp, &t_ns);
    s->wall.push_back({t_ns, pose});
  } else if (!map.in_contact_topic.empty() && topic == map.in_contact_topic) {
    s->contact.push_back({m.log_time_ns, msg::Decode<msg::Bool>(m).data});
  }
}

std::string TopicList(const rosbag::Bag& bag) {
  std::string list;
  for (const rosbag::TopicInfo& t : bag.Topics()) {
    if (!list.empty()) list += ", ";
    list += t.name + " (" + t.type + ", " + std::to_string(t.message_count) + ")";
  }
  return list.empty() ? "none" : list;
}

// a required role's topic is in the bag and has messages; else the error that says what is there
void RequireRole(rosbag::Bag& bag, const std::string& role, const std::string& topic,
                 const char* type, std::size_t count, const std::string& hint = "") {
  const rosbag::TopicInfo* info = bag.FindTopic(topic);
  if (info != nullptr && count > 0) return;
  bag.Scan();  // every topic's count, for the message
  const std::string what =
      info == nullptr ? "no topic '" + topic + "'" : "topic '" + topic + "' has no messages";
  throw std::runtime_error(bag.Path() + ": " + what + " for the role " + role + " (" + type + ")" +
                           hint + "; the bag has: " + TopicList(bag) +
                           "; map other topics with --mapping FILE (docs/rosbag.md)");
}

template <typename T>
void SortByTime(std::vector<Stamped<T>>* v) {
  std::stable_sort(v->begin(), v->end(),
                   [](const Stamped<T>& a, const Stamped<T>& b) { return a.t_ns < b.t_ns; });
}

// index of the latest element at or before t_ns, advancing *next; false when there is none yet
template <typename T>
bool Latest(const std::vector<Stamped<T>>& v, std::int64_t t_ns, std::size_t* next) {
  while (*next < v.size() && v[*next].t_ns <= t_ns) ++*next;
  return *next > 0;
}

// nanoseconds to the nearest microsecond (halves up, negative stamps too), within the log's
// integer range
std::int64_t Micros(std::int64_t t_ns, const rosbag::Bag& bag) {
  const std::int64_t us =
      t_ns / 1000 + ((t_ns % 1000 + 1000) % 1000 >= 500 ? 1 : 0) - (t_ns % 1000 < 0 ? 1 : 0);
  if (!(std::abs(static_cast<double>(us)) <= kMaxLogInteger)) {
    throw std::runtime_error(bag.Path() + ": a stamp of " + std::to_string(t_ns) +
                             " ns is beyond the log's time range");
  }
  return us;
}

// one sample per trackball message from the latest sample of each stream at its time
FlightBag AssembleFlight(const rosbag::Bag& bag, Streams s, const FlightCsvOptions& options) {
  SortByTime(&s.trackball);
  SortByTime(&s.trackball_x13);
  SortByTime(&s.joints);
  SortByTime(&s.imu);
  SortByTime(&s.body);
  SortByTime(&s.wall);
  SortByTime(&s.contact);
  FlightBag flight;
  flight.storage_id = bag.StorageId();
  const bool has_contact = !s.contact.empty();
  std::size_t joint = 0, imu = 0, body = 0, wall = 0, contact = 0, x13 = 0;
  std::vector<FlightSample> samples;
  for (const auto& tb : s.trackball) {
    // every stream advances to the trackball's time, so no short-circuit here
    const bool have_joint = Latest(s.joints, tb.t_ns, &joint);
    const bool have_imu = Latest(s.imu, tb.t_ns, &imu);
    const bool have_body = Latest(s.body, tb.t_ns, &body);
    const bool have_wall = Latest(s.wall, tb.t_ns, &wall);
    const bool ready = have_joint && have_imu && have_body && have_wall;
    const bool contact_known = Latest(s.contact, tb.t_ns, &contact);
    const bool have_x13 = Latest(s.trackball_x13, tb.t_ns, &x13);
    if (!ready) {
      ++flight.rows_skipped;
      continue;
    }
    FlightSample sample;
    sample.t_us = Micros(tb.t_ns, bag);
    sample.mouse_counts[0] = tb.value[0];
    sample.mouse_counts[1] = tb.value[1];
    if (have_x13) {
      sample.mouse2_counts[0] = s.trackball_x13[x13 - 1].value[0];
      sample.mouse2_counts[1] = s.trackball_x13[x13 - 1].value[1];
    }
    sample.joint_t_us = Micros(s.joints[joint - 1].t_ns, bag);
    sample.joint_d_m = s.joints[joint - 1].value[0];
    sample.joint_theta_code_rad = s.joints[joint - 1].value[1];
    sample.imu_t_us = Micros(s.imu[imu - 1].t_ns, bag);
    sample.imu_q_WI = s.imu[imu - 1].value;
    sample.body_p = s.body[body - 1].value.p;
    sample.body_q = s.body[body - 1].value.q;
    sample.wall_p = s.wall[wall - 1].value.p;
    sample.wall_q = s.wall[wall - 1].value.q;
    if (has_contact) sample.in_contact = contact_known && s.contact[contact - 1].value;
    samples.push_back(sample);
  }
  if (samples.empty()) {
    throw std::runtime_error(bag.Path() +
                             ": no trackball message after the first joint, EE-IMU, body and "
                             "wall messages: nothing to replay");
  }
  flight.rows = FlightSamplesToLogRows(samples, options);
  return flight;
}

}  // namespace

bool IsBagPath(const std::string& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(path, error)) {
      const std::string ext = entry.path().extension().string();
      if (entry.path().filename() == "metadata.yaml" || ext == ".db3" || ext == ".mcap") {
        return true;
      }
    }
    return false;
  }
  const fs::path p(path);
  if (p.filename() == "metadata.yaml" || p.extension() == ".db3" || p.extension() == ".mcap") {
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof(head));
  const std::string start(head, static_cast<std::size_t>(in.gcount()));
  return start.rfind("SQLite format 3", 0) == 0 || start.rfind("\x89MCAP0\r\n", 0) == 0;
}

FlightBag ReadFlightBag(const std::string& path, const BagMapping& mapping,
                        FlightCsvOptions options) {
  options.axis_map = ParseTrackballAxisMap(mapping.trackball_axes);
  rosbag::Bag bag = rosbag::Bag::Open(path);
  Streams s;
  bag.ForEachMessage([&](const rosbag::BagMessage& m) {
    AddMessage(m, mapping, options, &s);
    return true;
  });
  RequireRole(bag, "trackball", mapping.trackball_topic, msg::PointStamped::kType,
              s.trackball.size());
  RequireRole(bag, "joints", mapping.joints_topic, msg::JointState::kType, s.joints.size());
  RequireRole(bag, "ee_imu", mapping.imu_topic, msg::Imu::kType, s.imu.size());
  RequireRole(bag, "body_pose", mapping.body.topic, msg::PoseStamped::kType, s.body.size());
  RequireRole(bag, "wall_pose", mapping.wall.topic, msg::PoseStamped::kType, s.wall.size());
  if (options.t_contact_s < 0.0) {
    RequireRole(bag, "in_contact", mapping.in_contact_topic, msg::Bool::kType, s.contact.size(),
                ", or give the contact time with --t-contact");
  }
  return AssembleFlight(bag, std::move(s), options);
}

}  // namespace tacsim::metrics
