#pragma once
// Which topics of a rosbag2 bag feed which role of a flight replay, and in which units and
// conventions. The defaults are the authors' topics (docs/rosbag.md "Default mapping"); a mapping
// file (scenario/bag_mapping_file.h) overrides them for other layouts.

#include <string>
#include <vector>

namespace tacsim::metrics {

/// Which time a message stands at.
enum class BagStamp {
  kHeader,   ///< its header.stamp (the driver's time; std_msgs/Bool has none: its log time)
  kReceive,  ///< its log time (when the recorder received it)
};

/// Field order of a geometry_msgs/Quaternion as the publisher filled it.
enum class QuaternionOrder {
  kXyzw,  ///< the fields mean what they are named (ROS)
  kWxyz,  ///< x holds w, y holds x, z holds y, w holds z (a publisher that wrote w first)
};

struct BagPoseRole {
  std::string topic;
  QuaternionOrder quaternion_order = QuaternionOrder::kXyzw;
  double position_scale = 1.0;  ///< metres per unit of the position (mm: 0.001)
};

struct BagMapping {
  std::string source = "default";  ///< "default" or the mapping file's name
  BagStamp stamp = BagStamp::kHeader;

  /// geometry_msgs/PointStamped: the driver's cumulative mouse X, Y in point.x, point.y
  std::string trackball_topic = "/trackballX19/position";
  bool trackball_in_counts = false;  ///< point.x/y are counts, else metres (counts * pi D / N)
  std::string trackball_axes = "x=+Y,z=+X";  ///< mouse axes -> O axes, as --tb-map
  /// optional: the second (X13) trackball, same type, units and axes; empty = none. Without its
  /// topic in the bag (or before its first message) the X13 counts are 0.
  std::string trackball_x13_topic = "/trackballX13/position";

  /// sensor_msgs/JointState: the linear joint d and the revolute joint theta
  std::string joints_topic = "/joint_state";
  std::string linear_joint = "linear";      ///< a joint name, else the index of position[]
  std::string revolute_joint = "revolute";  ///< (the authors' names; without names: 0 and 1)
  int linear_index = 0;
  int revolute_index = 1;
  double linear_scale = 1.0;         ///< metres per unit of d (mm: 0.001)
  double revolute_scale = 1.0;       ///< radians per unit of theta (deg: pi / 180)
  bool revolute_paper_sign = false;  ///< theta is the paper's sign, else the authors' (-paper)
  bool linear_compression_positive = false;  ///< d > 0 in compression (negated to d <= 0)

  /// sensor_msgs/Imu: the EE IMU orientation
  std::string imu_topic = "/imu/data";
  QuaternionOrder imu_quaternion_order = QuaternionOrder::kXyzw;

  /// geometry_msgs/PoseStamped: motion capture of the body B and the wall rigid body
  BagPoseRole body{"/mocap_pose"};
  BagPoseRole wall{"/wall_pose"};

  /// std_msgs/Bool: stable contact; empty = none (then --t-contact gives it)
  std::string in_contact_topic = "/planner/in_contact";
};

/// The role names as the mapping file and the error messages use them.
inline const std::vector<std::string>& BagRoleNames() {
  static const std::vector<std::string> names = {
      "trackball", "trackball_x13", "joints", "ee_imu", "body_pose", "wall_pose", "in_contact"};
  return names;
}

}  // namespace tacsim::metrics
