#pragma once
// CDR payloads of the flight's message types (the inverse of messages.h's Decode), field order
// as in their .msg definitions, little-endian as every ROS 2 middleware on x86 and ARM writes.

#include <cstdint>
#include <vector>

#include "rosbag/messages.h"

namespace tacsim::rosbag::msg {

std::vector<std::uint8_t> EncodePointStamped(const PointStamped& m);
std::vector<std::uint8_t> EncodePoseStamped(const PoseStamped& m);
std::vector<std::uint8_t> EncodeJointState(const JointState& m);
std::vector<std::uint8_t> EncodeImu(const Imu& m);
std::vector<std::uint8_t> EncodeBool(const Bool& m);

/// builtin_interfaces/Time of a time in nanoseconds (sec may be negative, nanosec in [0, 1e9)).
Time TimeOfNanoseconds(std::int64_t ns);

}  // namespace tacsim::rosbag::msg
