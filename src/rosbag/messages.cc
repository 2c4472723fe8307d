#include "rosbag/messages.h"

namespace tacsim::rosbag::msg {

Time ReadTime(CdrReader& r) {
  Time t;
  t.sec = r.I32();
  t.nanosec = r.U32();
  return t;
}
Header ReadHeader(CdrReader& r) {
  Header h;
  h.stamp = ReadTime(r);
  h.frame_id = r.String();
  return h;
}
Vector3 ReadVector3(CdrReader& r) {
  Vector3 v;
  v.x = r.F64();
  v.y = r.F64();
  v.z = r.F64();
  return v;
}
Quaternion ReadQuaternion(CdrReader& r) {
  Quaternion q;
  q.x = r.F64();
  q.y = r.F64();
  q.z = r.F64();
  q.w = r.F64();
  return q;
}

namespace {
void ReadCovariance(CdrReader& r, std::array<double, 9>& c) {
  for (double& v : c) v = r.F64();
}

// `decode` on a CDR message of the ROS 2 type `type`, its errors naming the message
template <typename Message>
Message DecodeChecked(const BagMessage& m, const char* type,
                      Message (*decode)(const std::uint8_t*, std::size_t)) {
  RequireCdr(m, type);
  try {
    return decode(m.data, m.size);
  } catch (const CdrError& e) {
    throw BagError(*m.file + ": topic " + m.topic->name + ": message at log time " +
                   std::to_string(m.log_time_ns) + " ns: " + e.what());
  }
}
}  // namespace

PointStamped DecodePointStamped(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  PointStamped m;
  m.header = ReadHeader(r);
  m.point = ReadVector3(r);
  return m;
}
PoseStamped DecodePoseStamped(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  PoseStamped m;
  m.header = ReadHeader(r);
  m.pose.position = ReadVector3(r);
  m.pose.orientation = ReadQuaternion(r);
  return m;
}
Vector3Stamped DecodeVector3Stamped(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  Vector3Stamped m;
  m.header = ReadHeader(r);
  m.vector = ReadVector3(r);
  return m;
}
JointState DecodeJointState(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  JointState m;
  m.header = ReadHeader(r);
  m.name = r.StringSequence();
  m.position = r.F64Sequence();
  m.velocity = r.F64Sequence();
  m.effort = r.F64Sequence();
  return m;
}
Imu DecodeImu(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  Imu m;
  m.header = ReadHeader(r);
  m.orientation = ReadQuaternion(r);
  ReadCovariance(r, m.orientation_covariance);
  m.angular_velocity = ReadVector3(r);
  ReadCovariance(r, m.angular_velocity_covariance);
  m.linear_acceleration = ReadVector3(r);
  ReadCovariance(r, m.linear_acceleration_covariance);
  return m;
}
Bool DecodeBool(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  return Bool{r.Bool()};
}
String DecodeString(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  return String{r.String()};
}

PointStamped DecodePointStamped(const BagMessage& m) {
  return DecodeChecked(m, kPointStampedType, DecodePointStamped);
}
PoseStamped DecodePoseStamped(const BagMessage& m) {
  return DecodeChecked(m, kPoseStampedType, DecodePoseStamped);
}
Vector3Stamped DecodeVector3Stamped(const BagMessage& m) {
  return DecodeChecked(m, kVector3StampedType, DecodeVector3Stamped);
}
JointState DecodeJointState(const BagMessage& m) {
  return DecodeChecked(m, kJointStateType, DecodeJointState);
}
Imu DecodeImu(const BagMessage& m) { return DecodeChecked(m, kImuType, DecodeImu); }
Bool DecodeBool(const BagMessage& m) { return DecodeChecked(m, kBoolType, DecodeBool); }
String DecodeString(const BagMessage& m) { return DecodeChecked(m, kStringType, DecodeString); }

}  // namespace tacsim::rosbag::msg
