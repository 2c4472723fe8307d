#include "metrics/flight_bag_export.h"

#include <cstdint>
#include <memory>
#include <vector>

#include "core/rotation.h"
#include "rosbag/bag_writer.h"
#include "rosbag/message_encoders.h"

namespace tacsim::metrics {
namespace {
namespace msg = rosbag::msg;

msg::Header HeaderAt(std::int64_t t_us, const char* frame) {
  return msg::Header{msg::TimeOfNanoseconds(t_us * 1000), frame};
}

msg::Quaternion QuaternionOf(const Eigen::Quaterniond& q) {
  return msg::Quaternion{q.x(), q.y(), q.z(), q.w()};
}

msg::PoseStamped PoseAt(std::int64_t t_us, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  msg::PoseStamped m;
  m.header = HeaderAt(t_us, "world");
  m.pose.position = msg::Vector3{p.x(), p.y(), p.z()};
  m.pose.orientation = QuaternionOf(q);
  return m;
}

// a trackball message: the driver's cumulative mouse axes, from the O axes back through the
// axis map, in metres
std::vector<std::uint8_t> TrackballMessage(std::int64_t t_us, std::int64_t counts_x,
                                           std::int64_t counts_z, const FlightCsvOptions& options,
                                           double m_per_count, const char* frame) {
  const TrackballAxisMap& map = options.axis_map;
  std::int64_t mouse[2] = {0, 0};
  mouse[map.x_source] = map.x_sign * counts_x;
  mouse[map.z_source] = map.z_sign * counts_z;
  msg::PointStamped tb;
  tb.header = HeaderAt(t_us, frame);
  tb.point = msg::Vector3{static_cast<double>(mouse[0]) * m_per_count,
                          static_cast<double>(mouse[1]) * m_per_count, 0.0};
  return msg::EncodePointStamped(tb);
}

void WriteRow(const LogRow& row, const LogRow* previous, const FlightCsvOptions& options,
              rosbag::BagWriter* bag) {
  const std::int64_t now_ns = row.t_us * 1000;
  if (previous == nullptr || previous->joint_t_us != row.joint_t_us) {
    msg::JointState js;
    js.header = HeaderAt(row.joint_t_us, "");
    js.name = {"linear", "revolute"};
    js.position = {row.joint_d_m, -row.joint_theta_rad};
    js.velocity = {row.joint_d_vel_mps, -row.joint_theta_vel_radps};
    bag->Write("/joint_state", now_ns, msg::EncodeJointState(js));
  }
  if (previous == nullptr || previous->imu_t_us != row.imu_t_us) {
    msg::Imu imu;
    imu.header = HeaderAt(row.imu_t_us, "imu");
    imu.orientation = QuaternionOf(Eigen::Quaterniond(Rx(row.theta_imu_rad) * Ry(row.phi_imu_rad)));
    bag->Write("/imu/data", now_ns, msg::EncodeImu(imu));
  }
  // the row's other samples at the trackball's stamp, so the replay pairs them with it
  bag->Write("/mocap_pose", now_ns,
             msg::EncodePoseStamped(PoseAt(row.tb_t_us, row.mocap_p_WB, row.mocap_q_WB)));
  // without an offset the logged quaternion as it is (a matrix round trip would round it)
  const Eigen::Quaterniond wall =
      options.wall_yaw_offset_deg == 0.0
          ? row.mocap_q_W_wall
          : Eigen::Quaterniond(row.mocap_q_W_wall.toRotationMatrix() *
                               Rz(-options.wall_yaw_offset_deg * kDegToRad));
  bag->Write("/wall_pose", now_ns,
             msg::EncodePoseStamped(PoseAt(row.tb_t_us, row.mocap_p_W_wall, wall)));
  bag->Write("/planner/in_contact", now_ns, msg::EncodeBool(msg::Bool{row.in_contact}));
  bag->Write("/trackballX13/position", now_ns,
             TrackballMessage(row.tb_t_us, row.tb2_counts_x, row.tb2_counts_z, options,
                              options.trackball_x13_m_per_count, "trackball_x13"));
  // last: the X19 trackball message makes the onboard node pair the latest of the others
  bag->Write("/trackballX19/position", now_ns,
             TrackballMessage(row.tb_t_us, row.tb_counts_x, row.tb_counts_z, options,
                              options.trackball_m_per_count, "trackball"));
}

// the simulation's truth of a row, on the topics of its own
void WriteTruth(const LogRow& row, rosbag::BagWriter* bag) {
  const std::int64_t now_ns = row.t_us * 1000;
  bag->Write("/tacsim/truth/body_pose", now_ns,
             msg::EncodePoseStamped(PoseAt(row.t_us, row.p_WB, row.q_WB)));
  msg::PointStamped tcp;
  tcp.header = HeaderAt(row.t_us, "world");
  tcp.point = msg::Vector3{row.p_WO.x(), row.p_WO.y(), row.p_WO.z()};
  bag->Write("/tacsim/truth/tcp", now_ns, msg::EncodePointStamped(tcp));
  bag->Write("/tacsim/truth/wall_pose", now_ns,
             msg::EncodePoseStamped(
                 PoseAt(row.t_us, row.p_W_wall, Eigen::Quaterniond(Rz(row.yaw_W_wall_rad)))));
  msg::JointState js;
  js.header = HeaderAt(row.t_us, "");
  js.name = {"linear", "revolute"};
  js.position = {row.d_m, row.theta_rad};
  bag->Write("/tacsim/truth/joint_state", now_ns, msg::EncodeJointState(js));
}

}  // namespace

void WriteFlightBag(const std::vector<LogRow>& rows, const std::string& dir,
                    const FlightCsvOptions& options, bool truth, const std::string& storage) {
  const std::unique_ptr<rosbag::BagWriter> writer = rosbag::MakeBagWriter(dir, storage);
  rosbag::BagWriter& bag = *writer;
  bag.AddTopic("/trackballX19/position", msg::PointStamped::kType);
  bag.AddTopic("/trackballX13/position", msg::PointStamped::kType);
  bag.AddTopic("/joint_state", msg::JointState::kType);
  bag.AddTopic("/imu/data", msg::Imu::kType);
  bag.AddTopic("/mocap_pose", msg::PoseStamped::kType);
  bag.AddTopic("/wall_pose", msg::PoseStamped::kType);
  bag.AddTopic("/planner/in_contact", msg::Bool::kType);
  if (truth) {
    bag.AddTopic("/tacsim/truth/body_pose", msg::PoseStamped::kType);
    bag.AddTopic("/tacsim/truth/tcp", msg::PointStamped::kType);
    bag.AddTopic("/tacsim/truth/wall_pose", msg::PoseStamped::kType);
    bag.AddTopic("/tacsim/truth/joint_state", msg::JointState::kType);
  }
  const LogRow* previous = nullptr;
  for (const LogRow& row : rows) {
    WriteRow(row, previous, options, &bag);
    if (truth) WriteTruth(row, &bag);
    previous = &row;
  }
  bag.Close();
}

}  // namespace tacsim::metrics
