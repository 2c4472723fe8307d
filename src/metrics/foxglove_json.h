#pragma once
// The JSON values of Foxglove's common types (foxglove_schemas.h): time, vectors, quaternions,
// poses and colors, as the messages of run.mcap spell them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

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

// The same values written straight as text, for the messages of every log row (no allocation
// per field): numbers as the shortest text that reads back to the same double.

/// Appends `value` (JSON null for nan and inf).
inline void AppendNumber(std::string* out, double value) {
  if (!std::isfinite(value)) {
    *out += "null";
    return;
  }
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof(text), value);
  out->append(text, end.ptr);
}
inline void AppendTime(std::string* out, std::int64_t ns) {
  if (ns < 0) ns = 0;
  *out += "{\"sec\":" + std::to_string(ns / 1000000000) +
          ",\"nsec\":" + std::to_string(ns % 1000000000) + "}";
}
inline void AppendXyz(std::string* out, const char* names, const double* values, int n) {
  *out += '{';
  for (int i = 0; i < n; ++i) {
    if (i > 0) *out += ',';
    *out += '"';
    *out += names[i];
    *out += "\":";
    AppendNumber(out, values[i]);
  }
  *out += '}';
}
inline void AppendVec3(std::string* out, const Eigen::Vector3d& v) {
  AppendXyz(out, "xyz", v.data(), 3);
}
inline void AppendQuat(std::string* out, const Eigen::Quaterniond& q) {
  const double xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
  AppendXyz(out, "xyzw", xyzw, 4);
}

}  // namespace tacsim::metrics::fox
