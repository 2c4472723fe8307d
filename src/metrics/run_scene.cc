#include "metrics/run_scene.h"

#include <string>

#include "metrics/foxglove_json.h"

namespace tacsim::metrics {
namespace {
using fox::Json;

const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();

Json Shape(const Eigen::Vector3d& center, const Eigen::Vector3d& size, const Json& color) {
  return {{"pose", fox::Pose(center, kIdentity)}, {"size", fox::Vec3(size)}, {"color", color}};
}
Json Cylinder(const Eigen::Vector3d& center, double radius_m, double height_m, const Json& color) {
  Json c = Shape(center, Eigen::Vector3d(2 * radius_m, 2 * radius_m, height_m), color);
  c["bottom_scale"] = 1.0;
  c["top_scale"] = 1.0;
  return c;
}

// an entity of `frame_id` locked to that frame, shown for ever (lifetime 0)
Json Entity(const std::string& id, const std::string& frame_id, std::int64_t t_ns) {
  Json e = {
      {"timestamp", fox::Time(t_ns)},          {"frame_id", frame_id}, {"id", id},
      {"lifetime", {{"sec", 0}, {"nsec", 0}}}, {"frame_locked", true}, {"metadata", Json::array()}};
  for (const char* kind :
       {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    e[kind] = Json::array();
  }
  return e;
}

Json Vehicle(const RunSceneGeometry& g, std::int64_t t_ns) {
  const VehicleOutline& o = g.outline;
  const Json frame = fox::Color(0.15, 0.15, 0.17, 1.0), rotor = fox::Color(0.1, 0.1, 0.1, 0.45);
  Json e = Entity("vehicle", "body", t_ns);
  e["cubes"].push_back(Shape(Eigen::Vector3d::Zero(), 2 * o.frame_half_m, frame));
  // the arm from the frame to the end-effector pivot at d = 0, along -y_B
  const Eigen::Vector3d pivot = g.ee.p_BE0_m;
  e["cubes"].push_back(Shape(Eigen::Vector3d(0, pivot.y() / 2, pivot.z()),
                             Eigen::Vector3d(0.016, std::abs(pivot.y()), 0.016), frame));
  for (const double sx : {1.0, -1.0}) {
    for (const double sy : {1.0, -1.0}) {
      e["cylinders"].push_back(
          Cylinder(Eigen::Vector3d(sx * o.rotor_arm_m, sy * o.rotor_arm_m, o.rotor_z_m),
                   o.rotor_radius_m, 2 * o.rotor_half_thickness_m, rotor));
      const double height = o.leg_top_z_m - o.leg_bottom_z_m;
      e["cylinders"].push_back(Cylinder(
          Eigen::Vector3d(sx * o.leg_offset_m, sy * o.leg_offset_m, o.leg_bottom_z_m + height / 2),
          o.leg_radius_m, height, frame));
    }
  }
  return e;
}

// the plate and the balls in E as the model draws them (models/tactile_quad.xml): the balls'
// tips in the plate's contact plane, the X13 mirrored about the pivot axis
Json EndEffector(const RunSceneGeometry& g, std::int64_t t_ns) {
  const Json ee = fox::Color(0.85, 0.45, 0.1, 1.0), ball = fox::Color(0.9, 0.9, 0.95, 1.0);
  Json e = Entity("end_effector", "plate", t_ns);
  e["cubes"].push_back(
      Shape(Eigen::Vector3d(0, -0.028, -0.017), Eigen::Vector3d(0.072, 0.008, 0.028), ee));
  e["cylinders"].push_back(Cylinder(Eigen::Vector3d(0, 0, -0.003), 0.006, 0.014, ee));
  const Eigen::Vector3d tip = g.ee.p_EO_m;
  for (int b = 0; b < 2; ++b) {
    const double r = g.ball_radius_m[b];
    const Eigen::Vector3d center(b == 0 ? tip.x() : -tip.x(), tip.y() + r, tip.z());
    e["spheres"].push_back(Shape(center, Eigen::Vector3d::Constant(2 * r), ball));
  }
  return e;
}

// the wall plate behind its surface (y <= 0 in the wall frame), standing on the ground
Json Wall(const RunSceneGeometry& g, std::int64_t t_ns) {
  const double thickness_m = 0.04;
  Json e = Entity("wall", "wall", t_ns);
  e["cubes"].push_back(Shape(Eigen::Vector3d(0, -thickness_m / 2, g.wall_height_m / 2),
                             Eigen::Vector3d(g.wall_width_m, thickness_m, g.wall_height_m),
                             fox::Color(0.72, 0.62, 0.48, 0.6)));
  return e;
}

}  // namespace

nlohmann::json SceneUpdateJson(const RunSceneGeometry& geometry, std::int64_t t_ns) {
  return {
      {"deletions", Json::array()},
      {"entities", {Vehicle(geometry, t_ns), EndEffector(geometry, t_ns), Wall(geometry, t_ns)}}};
}

}  // namespace tacsim::metrics
