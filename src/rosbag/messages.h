#pragma once
// The ROS 2 message types a tactile-odometry flight records, decoded from their CDR payload
// (field order as in their .msg definitions). Each Decode* throws CdrError on a malformed
// payload; the BagMessage overloads first check the serialization format and type (BagError
// naming file and topic) and turn a CdrError into a BagError that names them as well.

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
struct PointStamped {  ///< geometry_msgs/msg/PointStamped
  Header header;
  Vector3 point;
};
struct PoseStamped {  ///< geometry_msgs/msg/PoseStamped
  Header header;
  Pose pose;
};
struct Vector3Stamped {  ///< geometry_msgs/msg/Vector3Stamped
  Header header;
  Vector3 vector;
};
struct JointState {  ///< sensor_msgs/msg/JointState
  Header header;
  std::vector<std::string> name;
  std::vector<double> position, velocity, effort;
};
struct Imu {  ///< sensor_msgs/msg/Imu
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};
struct Bool {  ///< std_msgs/msg/Bool
  bool data = false;
};
struct String {  ///< std_msgs/msg/String
  std::string data;
};

// the ROS 2 type names the BagMessage overloads require
inline constexpr const char* kPointStampedType = "geometry_msgs/msg/PointStamped";
inline constexpr const char* kPoseStampedType = "geometry_msgs/msg/PoseStamped";
inline constexpr const char* kVector3StampedType = "geometry_msgs/msg/Vector3Stamped";
inline constexpr const char* kJointStateType = "sensor_msgs/msg/JointState";
inline constexpr const char* kImuType = "sensor_msgs/msg/Imu";
inline constexpr const char* kBoolType = "std_msgs/msg/Bool";
inline constexpr const char* kStringType = "std_msgs/msg/String";

// field readers, for composing further types
Time ReadTime(CdrReader& r);
Header ReadHeader(CdrReader& r);
Vector3 ReadVector3(CdrReader& r);
Quaternion ReadQuaternion(CdrReader& r);

PointStamped DecodePointStamped(const std::uint8_t* data, std::size_t size);
PoseStamped DecodePoseStamped(const std::uint8_t* data, std::size_t size);
Vector3Stamped DecodeVector3Stamped(const std::uint8_t* data, std::size_t size);
JointState DecodeJointState(const std::uint8_t* data, std::size_t size);
Imu DecodeImu(const std::uint8_t* data, std::size_t size);
Bool DecodeBool(const std::uint8_t* data, std::size_t size);
String DecodeString(const std::uint8_t* data, std::size_t size);

PointStamped DecodePointStamped(const BagMessage& m);
PoseStamped DecodePoseStamped(const BagMessage& m);
Vector3Stamped DecodeVector3Stamped(const BagMessage& m);
JointState DecodeJointState(const BagMessage& m);
Imu DecodeImu(const BagMessage& m);
Bool DecodeBool(const BagMessage& m);
String DecodeString(const BagMessage& m);

}  // namespace tacsim::rosbag::msg
