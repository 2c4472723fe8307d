#pragma once
// The ros2msg message definitions of the types a written bag holds, in the concatenated form
// rosbag2 stores in an MCAP Schema record: the type's .msg text, then each type it uses after a
// line of 80 '=' and a line `MSG: pkg/Type`, so Foxglove and other readers that decode by the
// definition can read the bag without the ROS 2 packages.

#include <string>

namespace tacsim::rosbag {

/// The definition of `type` (e.g. geometry_msgs/msg/PointStamped); empty for a type not listed
/// (std_msgs/msg/Header, String, Bool, geometry_msgs/msg/PointStamped, PoseStamped,
/// Vector3Stamped, sensor_msgs/msg/JointState, Imu).
std::string Ros2MessageDefinition(const std::string& type);

}  // namespace tacsim::rosbag
