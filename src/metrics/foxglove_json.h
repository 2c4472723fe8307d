#pragma once
// The JSON values of Foxglove's common types (foxglove_schemas.h): time, vectors, quaternions,
// poses and colors, as the messages of run.mcap spell them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace tacsim::metrics::fox {

using Json = nlohmann::json;

/// {sec, nsec} of a time in nanoseconds (>= 0).
inline Json Time(std::int64_t ns) {
  if (ns < 0) ns = 0;
  return {{"sec", ns / 1000000000}, {"nsec", ns % 1000000000}};
}
inline Json Vec3(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
inline Json Quat(const Eigen::Quaterniond& q) {
  return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
}
inline Json Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  return {{"position", Vec3(p)}, {"orientation", Quat(q)}};
}
inline Json Color(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

}  // namespace tacsim::metrics::fox
