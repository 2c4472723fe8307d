#include "sim/model_builder.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/airframe.h"
#include "core/rotation.h"
#include "core/vehicle_outline.h"
#include "scenario/model_choices.h"
#include "sim/share_dir.h"

namespace tacsim::sim {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// shortest text that round-trips the double, so the model reproduces the scenario exactly
std::string Num(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string Vec(double a, double b, double c) { return Num(a) + " " + Num(b) + " " + Num(c); }
std::string Vec(const Eigen::Vector3d& v) { return Vec(v.x(), v.y(), v.z()); }

std::string YawQuat(double yaw_rad) {
  return Num(std::cos(yaw_rad / 2)) + " 0 0 " + Num(std::sin(yaw_rad / 2));
}

double SphereMass(double radius_m, double density) {
  return density * 4.0 / 3.0 * kPi * radius_m * radius_m * radius_m;
}

}  // namespace

std::string FillTemplate(const std::string& text,
                         const std::vector<std::pair<std::string, std::string>>& values,
                         const std::string& source) {
  std::map<std::string, std::string> lookup(values.begin(), values.end());
  std::string out;
  out.reserve(text.size() + 1024);
  size_t pos = 0;
  while (true) {
    const size_t open = text.find("{{", pos);
    if (open == std::string::npos) break;
    const size_t close = text.find("}}", open);
    if (close == std::string::npos) throw std::runtime_error(source + ": unterminated {{ marker");
    const std::string key = text.substr(open + 2, close - open - 2);
    const auto it = lookup.find(key);
    if (it == lookup.end()) throw std::runtime_error(source + ": no value for {{" + key + "}}");
    out.append(text, pos, open - pos);
    out += it->second;
    pos = close + 2;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

// the vehicle's collision geoms: the outline the onboard approach turn measures too
static void AppendOutlineValues(const VehicleOutline& outline,
                                std::vector<std::pair<std::string, std::string>>* values) {
  values->push_back({"frame_half", Vec(outline.frame_half_m)});
  values->push_back({"rotor_z", Num(outline.rotor_z_m)});
  values->push_back(
      {"rotor_size", Num(outline.rotor_radius_m) + " " + Num(outline.rotor_half_thickness_m)});
  values->push_back({"leg_radius", Num(outline.leg_radius_m)});
  const double leg_signs[4][2] = {{+1, +1}, {-1, +1}, {+1, -1}, {-1, -1}};
  for (int i = 0; i < 4; ++i) {
    const double x_m = leg_signs[i][0] * outline.leg_offset_m;
    const double y_m = leg_signs[i][1] * outline.leg_offset_m;
    values->push_back({"leg" + std::to_string(i), Vec(x_m, y_m, outline.leg_top_z_m) + " " +
                                                      Vec(x_m, y_m, outline.leg_bottom_z_m)});
  }
}

std::string BuildModelXml(const ModelSpec& spec) {
  const VehicleParams& vehicle = spec.vehicle;
  const EndEffectorParams& ee = spec.end_effector;
  const WallParams& wall = spec.wall;
  const double dt_s = 1.0 / spec.physics.rate_hz;
  const std::string model_dir = spec.model_dir.empty() ? DefaultModelDir() : spec.model_dir;

  // wall frame: the surface orientation of S, Rz(pi + yaw) (y_S = -y_W at yaw 0)
  const double wall_yaw_rad = kPi + wall.yaw_deg * kDegToRad;
  const double wall_thickness_m = 0.04;
  std::vector<std::pair<std::string, std::string>> wall_values = {
      {"wall_pos", Vec(wall.position_m[0], wall.position_m[1], 0.0)},
      {"wall_quat", YawQuat(wall_yaw_rad)},
      {"wall_center_y", Num(-wall_thickness_m / 2)},
      {"wall_center_z", Num(wall.height_m / 2)},
      {"wall_half_size", Vec(wall.width_m / 2, wall_thickness_m / 2, wall.height_m / 2)},
      {"mu", Num(wall.friction)},
  };
  const std::string wall_path = model_dir + "/wall.xml";
  const std::string wall_xml = FillTemplate(ReadFile(wall_path), wall_values, wall_path);

  // end-effector points in B (d = 0, theta = 0) for the centre-of-mass balance
  const double r0 = spec.sensing_ball_diameter_m / 2;
  const double r1 = spec.second_ball_diameter_m / 2;
  const Eigen::Vector3d p_EO = spec.geometry.p_EO_m;
  // both ball tips lie in the plate's contact plane y = p_EO.y; the second ball mirrors the first
  // about the pivot axis so that the two contacts bracket it (the authors' CAD values)
  const Eigen::Vector3d ball0_center(p_EO.x(), p_EO.y() + r0, p_EO.z());
  const Eigen::Vector3d ball1_center(-p_EO.x(), p_EO.y() + r1, p_EO.z());
  const double ball0_mass = SphereMass(r0, ee.ball_density_kgpm3);
  const double ball1_mass = SphereMass(r1, ee.ball_density_kgpm3);
  const Eigen::Vector3d p_BE0 = spec.geometry.p_BE0_m;
  const Eigen::Vector3d plate_com_E(0.0, -0.03, -0.017);
  const Eigen::Vector3d ee_moment =
      ee.carriage_mass_kg * p_BE0 + ee.plate_mass_kg * (p_BE0 + plate_com_E) +
      ball0_mass * (p_BE0 + ball0_center) + ball1_mass * (p_BE0 + ball1_center);
  const Eigen::Vector3d body_com = -ee_moment / vehicle.mass_kg;

  const auto rotors = XRotorLayout(vehicle.rotor_arm_m);
  const double start_yaw_rad = vehicle.start_yaw_deg * kDegToRad;
  const VehicleOutline outline = MakeVehicleOutline(vehicle.rotor_arm_m, vehicle.leg_height_m);
  const double foot_clearance_m = outline.leg_radius_m;  // the feet's capsules rest on the floor
  std::vector<std::pair<std::string, std::string>> values = {
      {"timestep_s", Num(dt_s)},
      {"wall", wall_xml},
      {"start_pos", Vec(vehicle.start_position_m[0], vehicle.start_position_m[1],
                        vehicle.start_position_m[2] + vehicle.leg_height_m + foot_clearance_m)},
      {"start_quat", YawQuat(start_yaw_rad)},
      {"body_com", Vec(body_com)},
      {"body_mass", Num(vehicle.mass_kg)},
      {"body_inertia",
       Vec(vehicle.inertia_kgm2[0], vehicle.inertia_kgm2[1], vehicle.inertia_kgm2[2])},
      {"arm_z", Num(p_BE0.z())},
      {"arm_end_y", Num(p_BE0.y() + 0.03)},
      {"p_BE0", Vec(p_BE0)},
      {"d_min", Num(-ee.stroke_m)},
      {"spring_k", Num(ee.spring_stiffness_npm)},
      // preload: the spring pushes toward +d (extension) with F0 at d = 0, held by the limit
      {"spring_ref",
       Num(ee.spring_stiffness_npm > 0 ? ee.spring_preload_n / ee.spring_stiffness_npm : 0.0)},
      {"spring_c", Num(ee.spring_damping_nspm)},
      {"carriage_mass", Num(ee.carriage_mass_kg)},
      {"hinge_min", Num(-ee.hinge_range_deg * kDegToRad)},
      {"hinge_max", Num(ee.hinge_range_deg * kDegToRad)},
      {"hinge_c", Num(ee.hinge_damping_nmspr)},
      {"plate_mass", Num(ee.plate_mass_kg)},
      {"p_EO", Vec(p_EO)},
      {"ball0_center", Vec(ball0_center)},
      {"ball1_center", Vec(ball1_center)},
      {"ball0_radius", Num(r0)},
      {"ball1_radius", Num(r1)},
      {"ball_density", Num(ee.ball_density_kgpm3)},
      // the isotropic bearing's friction is applied by the plant (sim/bearing_friction.h)
      {"ball_friction",
       Num(IsotropicBearing(ee.ball_bearing_model) ? 0.0 : ee.ball_bearing_friction_nm)},
      {"ball_damping", Num(ee.ball_bearing_damping_nmspr)},
      {"mu", Num(wall.friction)},
      {"solref_s", Num(spec.physics.contact_solref_steps * dt_s)},
      {"solimp", Vec(spec.physics.contact_solimp[0], spec.physics.contact_solimp[1],
                     spec.physics.contact_solimp[2])},
      {"f_max", Num(vehicle.rotor_max_thrust_n)},
  };
  for (int i = 0; i < 4; ++i) {
    const std::string id = "r" + std::to_string(i);
    values.push_back({id + "x", Num(rotors[i].x_m)});
    values.push_back({id + "y", Num(rotors[i].y_m)});
    values.push_back({id + "k", Num(rotors[i].yaw_sign * vehicle.rotor_torque_coeff_m)});
  }
  AppendOutlineValues(outline, &values);
  const std::string quad_path = model_dir + "/tactile_quad.xml";
  return FillTemplate(ReadFile(quad_path), values, quad_path);
}

}  // namespace tacsim::sim
