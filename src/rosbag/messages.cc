#include "rosbag/messages.h"

namespace tacsim::rosbag::msg {

// A braced list is evaluated left to right, so each reads its fields in their .msg order.
Time ReadTime(CdrReader& r) { return {r.I32(), r.U32()}; }
Header ReadHeader(CdrReader& r) { return {ReadTime(r), r.String()}; }
Vector3 ReadVector3(CdrReader& r) { return {r.F64(), r.F64(), r.F64()}; }
Quaternion ReadQuaternion(CdrReader& r) { return {r.F64(), r.F64(), r.F64(), r.F64()}; }

namespace {
void ReadCovariance(CdrReader& r, std::array<double, 9>& c) {
  for (double& v : c) v = r.F64();
}
}  // namespace

[[noreturn]] void ThrowMalformed(const BagMessage& m, const CdrError& e) {
  throw BagError(*m.file + ": topic " + m.topic->name + ": message at log time " +
                 std::to_string(m.log_time_ns) + " ns: " + e.what());
}

void Read(CdrReader& r, PointStamped* m) { *m = {ReadHeader(r), ReadVector3(r)}; }
void Read(CdrReader& r, PoseStamped* m) {
  *m = {ReadHeader(r), {ReadVector3(r), ReadQuaternion(r)}};
}
void Read(CdrReader& r, Vector3Stamped* m) { *m = {ReadHeader(r), ReadVector3(r)}; }
void Read(CdrReader& r, JointState* m) {
  *m = {ReadHeader(r), r.StringSequence(), r.F64Sequence(), r.F64Sequence(), r.F64Sequence()};
}
void Read(CdrReader& r, Imu* m) {
  m->header = ReadHeader(r);
  m->orientation = ReadQuaternion(r);
  ReadCovariance(r, m->orientation_covariance);
  m->angular_velocity = ReadVector3(r);
  ReadCovariance(r, m->angular_velocity_covariance);
  m->linear_acceleration = ReadVector3(r);
  ReadCovariance(r, m->linear_acceleration_covariance);
}
void Read(CdrReader& r, Bool* m) { m->data = r.Bool(); }
void Read(CdrReader& r, String* m) { m->data = r.String(); }

}  // namespace tacsim::rosbag::msg
