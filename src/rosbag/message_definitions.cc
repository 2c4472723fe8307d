#include "rosbag/message_definitions.h"

#include <map>
#include <vector>

namespace tacsim::rosbag {
namespace {

// the .msg texts of the ROS 2 packages (comments left out), by pkg/Type
const std::map<std::string, std::string>& MsgTexts() {
  static const std::map<std::string, std::string> texts = {
      {"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
      {"std_msgs/String", "string data\n"},
      {"std_msgs/Bool", "bool data\n"},
      {"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
      {"geometry_msgs/Pose", "Point position\nQuaternion orientation\n"},
      {"geometry_msgs/PointStamped", "std_msgs/Header header\nPoint point\n"},
      {"geometry_msgs/PoseStamped", "std_msgs/Header header\nPose pose\n"},
      {"geometry_msgs/Vector3Stamped", "std_msgs/Header header\nVector3 vector\n"},
      {"sensor_msgs/JointState",
       "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n"
       "float64[] effort\n"},
      {"sensor_msgs/Imu",
       "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\n"
       "float64[9] orientation_covariance\ngeometry_msgs/Vector3 angular_velocity\n"
       "float64[9] angular_velocity_covariance\ngeometry_msgs/Vector3 linear_acceleration\n"
       "float64[9] linear_acceleration_covariance\n"},
  };
  return texts;
}

// the types each type uses, depth first in field order (as rosbag2 appends them)
const std::map<std::string, std::vector<std::string>>& Dependencies() {
  static const std::map<std::string, std::vector<std::string>> deps = {
      {"std_msgs/Header", {"builtin_interfaces/Time"}},
      {"geometry_msgs/Pose", {"geometry_msgs/Point", "geometry_msgs/Quaternion"}},
      {"geometry_msgs/PointStamped",
       {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Point"}},
      {"geometry_msgs/PoseStamped",
       {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Pose", "geometry_msgs/Point",
        "geometry_msgs/Quaternion"}},
      {"geometry_msgs/Vector3Stamped",
       {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Vector3"}},
      {"sensor_msgs/JointState", {"std_msgs/Header", "builtin_interfaces/Time"}},
      {"sensor_msgs/Imu",
       {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Quaternion",
        "geometry_msgs/Vector3"}},
  };
  return deps;
}

}  // namespace

std::string Ros2MessageDefinition(const std::string& type) {
  // pkg/msg/Type -> pkg/Type
  std::string key = type;
  if (const auto at = key.find("/msg/"); at != std::string::npos) key.erase(at, 4);
  const auto text = MsgTexts().find(key);
  if (text == MsgTexts().end()) return "";
  std::string definition = text->second;
  const auto deps = Dependencies().find(key);
  if (deps == Dependencies().end()) return definition;
  for (const std::string& dep : deps->second) {
    definition += std::string(80, '=') + "\nMSG: " + dep + "\n" + MsgTexts().at(dep);
  }
  return definition;
}

}  // namespace tacsim::rosbag
