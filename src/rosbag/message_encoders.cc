#include "rosbag/message_encoders.h"

#include "rosbag/cdr_encoder.h"

namespace tacsim::rosbag::msg {
namespace {

void PutHeader(CdrEncoder& w, const Header& h) {
  w.Put(h.stamp.sec).Put(h.stamp.nanosec).String(h.frame_id);
}
void PutVector3(CdrEncoder& w, const Vector3& v) { w.Put(v.x).Put(v.y).Put(v.z); }
void PutQuaternion(CdrEncoder& w, const Quaternion& q) { w.Put(q.x).Put(q.y).Put(q.z).Put(q.w); }
void PutCovariance(CdrEncoder& w, const std::array<double, 9>& c) {
  for (double v : c) w.Put(v);
}

}  // namespace

Time TimeOfNanoseconds(std::int64_t ns) {
  std::int64_t sec = ns / 1000000000;
  std::int64_t rest = ns % 1000000000;
  if (rest < 0) {
    rest += 1000000000;
    --sec;
  }
  Time t;
  t.sec = static_cast<std::int32_t>(sec);
  t.nanosec = static_cast<std::uint32_t>(rest);
  return t;
}

std::vector<std::uint8_t> EncodePointStamped(const PointStamped& m) {
  CdrEncoder w;
  PutHeader(w, m.header);
  PutVector3(w, m.point);
  return w.Bytes();
}

std::vector<std::uint8_t> EncodePoseStamped(const PoseStamped& m) {
  CdrEncoder w;
  PutHeader(w, m.header);
  PutVector3(w, m.pose.position);
  PutQuaternion(w, m.pose.orientation);
  return w.Bytes();
}

std::vector<std::uint8_t> EncodeJointState(const JointState& m) {
  CdrEncoder w;
  PutHeader(w, m.header);
  w.StringSequence(m.name).F64Sequence(m.position).F64Sequence(m.velocity).F64Sequence(m.effort);
  return w.Bytes();
}

std::vector<std::uint8_t> EncodeImu(const Imu& m) {
  CdrEncoder w;
  PutHeader(w, m.header);
  PutQuaternion(w, m.orientation);
  PutCovariance(w, m.orientation_covariance);
  PutVector3(w, m.angular_velocity);
  PutCovariance(w, m.angular_velocity_covariance);
  PutVector3(w, m.linear_acceleration);
  PutCovariance(w, m.linear_acceleration_covariance);
  return w.Bytes();
}

std::vector<std::uint8_t> EncodeBool(const Bool& m) {
  CdrEncoder w;
  w.Put<std::uint8_t>(m.data ? 1 : 0);
  return w.Bytes();
}

}  // namespace tacsim::rosbag::msg
