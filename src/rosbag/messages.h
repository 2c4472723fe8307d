#pragma once
// The ROS 2 message types a tactile-odometry flight records, decoded from their CDR payload
// (field order as in their .msg definitions). Each type carries its ROS 2 name (kType) and has a
// Read of its fields; Decode<Type> throws CdrError on a malformed payload, and its BagMessage
// overload first checks the serialization format and type (BagError naming file and topic) and
// turns a CdrError into a BagError that names them as well.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rosbag/bag.h"
#include "rosbag/cdr.h"

namespace tacsim::rosbag::msg {

struct Time {  ///< builtin_interfaces/msg/Time
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::int64_t Nanoseconds() const { return std::int64_t{sec} * 1000000000 + nanosec; }
};
struct Header {  ///< std_msgs/msg/Header
  Time stamp;
  std::string frame_id;
};
struct Vector3 {  ///< geometry_msgs/msg/Vector3 (and Point: the same three float64)
  double x = 0, y = 0, z = 0;
};
struct Quaternion {  ///< geometry_msgs/msg/Quaternion
  double x = 0, y = 0, z = 0, w = 1;
};
struct Pose {  ///< geometry_msgs/msg/Pose
  Vector3 position;
  Quaternion orientation;
};
struct PointStamped {
  static constexpr const char* kType = "geometry_msgs/msg/PointStamped";
  Header header;
  Vector3 point;
};
struct PoseStamped {
  static constexpr const char* kType = "geometry_msgs/msg/PoseStamped";
  Header header;
  Pose pose;
};
struct Vector3Stamped {
  static constexpr const char* kType = "geometry_msgs/msg/Vector3Stamped";
  Header header;
  Vector3 vector;
};
struct JointState {
  static constexpr const char* kType = "sensor_msgs/msg/JointState";
  Header header;
  std::vector<std::string> name;
  std::vector<double> position, velocity, effort;
};
struct Imu {
  static constexpr const char* kType = "sensor_msgs/msg/Imu";
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};
struct Bool {
  static constexpr const char* kType = "std_msgs/msg/Bool";
  bool data = false;
};
struct String {
  static constexpr const char* kType = "std_msgs/msg/String";
  std::string data;
};

// field readers, for composing further types
Time ReadTime(CdrReader& r);
Header ReadHeader(CdrReader& r);
Vector3 ReadVector3(CdrReader& r);
Quaternion ReadQuaternion(CdrReader& r);

/// A whole message, fields in their .msg order.
void Read(CdrReader& r, PointStamped* m);
void Read(CdrReader& r, PoseStamped* m);
void Read(CdrReader& r, Vector3Stamped* m);
void Read(CdrReader& r, JointState* m);
void Read(CdrReader& r, Imu* m);
void Read(CdrReader& r, Bool* m);
void Read(CdrReader& r, String* m);

/// Throws the BagError of a malformed payload: file, topic, log time and what CdrError found.
[[noreturn]] void ThrowMalformed(const BagMessage& m, const CdrError& e);

template <typename Message>
Message Decode(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  Message m;
  Read(r, &m);
  return m;
}

/// Decode<Message> of a bag message, which must be CDR of the type Message::kType.
template <typename Message>
Message Decode(const BagMessage& m) {
  RequireCdr(m, Message::kType);
  try {
    return Decode<Message>(m.data, m.size);
  } catch (const CdrError& e) {
    ThrowMalformed(m, e);
  }
}

}  // namespace tacsim::rosbag::msg
