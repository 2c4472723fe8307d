#pragma once
// Physical parameters of the simulated vehicle, end-effector, wall and physics (the `vehicle:`,
// `end_effector:`, `wall:` and `physics:` sections of a scenario). Plain data in the scenario's
// header-only types (tacsim_scenario_types), so that the scenario never includes src/sim; the
// namespace names the layer that builds the model from them (sim/model_builder.h). The fields are
// documented by their Visit strings (`tacsim keys`).

#include <array>
#include <optional>
#include <string>

#include "core/named_values.h"

namespace tacsim::sim {

/// `end_effector.ball_bearing_model`: how the trackballs' bearing friction acts.
enum class BearingModel { kIsotropic, kPerDof };
inline constexpr std::array<NamedValue<BearingModel>, 2> kBearingModels = {{
    {BearingModel::kIsotropic, "isotropic", "opposite the ball's rotation relative to the plate"},
    {BearingModel::kPerDof, "per_dof",
     "a frictionloss on each ball joint axis, turning with the ball: spins the ball on turning "
     "paths; the default until 2026-12-20"},
}};
static_assert(RowsAreIndexed(kBearingModels), "kBearingModels: one row per BearingModel");

struct PhysicsParams {
  int rate_hz = 1000;
  double contact_solref_steps = 2.0;
  std::array<double, 3> contact_solimp{0.95, 0.99, 0.0001};
  std::string model_dir;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("rate_hz", &rate_hz, "physics step rate [Hz]; must divide 1000000");
    a->Visit("contact_solref_steps", &contact_solref_steps,
             "ball-wall contact time constant in physics steps (2 = MuJoCo's safe minimum)");
    a->Visit("contact_solimp", &contact_solimp, "ball-wall contact solimp (dmin, dmax, width [m])");
    a->Visit("model_dir", &model_dir,
             "folder with tactile_quad.xml and wall.xml; empty = $TACSIM_MODEL_DIR, else "
             "share/tacsim/models next to the tacsim binary");
  }
};

struct VehicleParams {
  double mass_kg = 2.0;
  std::array<double, 3> inertia_kgm2{0.0217, 0.0217, 0.040};
  double rotor_arm_m = 0.174;
  double rotor_max_thrust_n = 8.5;
  double rotor_torque_coeff_m = 0.016;
  double motor_tau_up_s = 0.0125;
  double motor_tau_down_s = 0.025;
  double leg_height_m = 0.16;
  std::array<double, 3> start_position_m{0.0, 0.0, 0.0};
  double start_yaw_deg = 180.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("mass_kg", &mass_kg,
             "body mass (frame, battery, arm) without the end-effector's moving parts [kg]");
    a->Visit("inertia_kgm2", &inertia_kgm2, "body principal inertia [kg m^2]");
    a->Visit("rotor_arm_m", &rotor_arm_m,
             "rotor offset along x_B and y_B: rotors at (+-arm, +-arm) [m]");
    a->Visit("rotor_max_thrust_n", &rotor_max_thrust_n, "maximum thrust per rotor [N]");
    a->Visit("rotor_torque_coeff_m", &rotor_torque_coeff_m,
             "rotor drag torque per thrust [N m / N]");
    a->Visit("motor_tau_up_s", &motor_tau_up_s, "motor lag time constant, spinning up [s]");
    a->Visit("motor_tau_down_s", &motor_tau_down_s, "motor lag time constant, spinning down [s]");
    a->Visit("leg_height_m", &leg_height_m, "height of the body origin above the feet [m]");
    a->Visit("start_position_m", &start_position_m,
             "take-off point on the ground, the feet at this x, y [m]");
    a->Visit("start_yaw_deg", &start_yaw_deg,
             "heading of x_B at take-off; 180 = the EE (-y_B) toward +y_W [deg]");
  }
};

struct EndEffectorParams {
  double spring_stiffness_npm = 500.0;
  double spring_preload_n = 0.0;
  double spring_damping_nspm = 10.0;
  double stroke_m = 0.05;
  double hinge_range_deg = 45.0;
  double hinge_damping_nmspr = 0.002;
  double carriage_mass_kg = 0.08;
  double plate_mass_kg = 0.06;
  double ball_density_kgpm3 = 1200.0;
  double ball_bearing_friction_nm = 1e-4;
  double ball_bearing_damping_nmspr = 1e-6;
  std::string ball_bearing_model = "isotropic";
  double ball_bearing_smoothing_radps = 0.5;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("spring_stiffness_npm", &spring_stiffness_npm, "linear spring stiffness [N/m]");
    a->Visit("spring_preload_n", &spring_preload_n, "spring force at d = 0 [N]");
    a->Visit("spring_damping_nspm", &spring_damping_nspm, "linear joint damping [N s/m]");
    a->Visit("stroke_m", &stroke_m, "linear joint stroke, d in [-stroke, 0] [m]");
    a->Visit("hinge_range_deg", &hinge_range_deg, "revolute joint range +- [deg]");
    a->Visit("hinge_damping_nmspr", &hinge_damping_nmspr, "revolute joint damping [N m s/rad]");
    a->Visit("carriage_mass_kg", &carriage_mass_kg, "slider carriage mass (moves with d) [kg]");
    a->Visit("plate_mass_kg", &plate_mass_kg,
             "mounting plate mass, with the IMU (moves with d and theta) [kg]");
    a->Visit("ball_density_kgpm3", &ball_density_kgpm3, "trackball density (epoxy) [kg/m^3]");
    a->Visit("ball_bearing_friction_nm", &ball_bearing_friction_nm,
             "trackball bearing dry friction torque [N m] (per_dof: the joint frictionloss)");
    a->Visit("ball_bearing_damping_nmspr", &ball_bearing_damping_nmspr,
             "trackball bearing viscous damping [N m s/rad]");
    static const std::string kBearingModelDoc =
        "trackball bearing friction: " + JoinNamesWithDocs(kBearingModels);
    a->Visit("ball_bearing_model", &ball_bearing_model, kBearingModelDoc.c_str());
    a->Visit("ball_bearing_smoothing_radps", &ball_bearing_smoothing_radps,
             "isotropic bearing: relative rate below which the dry friction fades linearly to zero "
             "(a regularised Coulomb law), at least "
             "friction * dt / the ball's inertia [rad/s]");
  }
};

/// The isotropic bearing model: the dry friction is applied as a generalized force
/// (sim/bearing_friction.h), and the ball joints carry no frictionloss.
inline bool IsotropicBearing(const EndEffectorParams& ee) {
  return ValueOf(kBearingModels, ee.ball_bearing_model) == BearingModel::kIsotropic;
}

struct WallParams {
  double yaw_deg = 0.0;
  std::array<double, 2> position_m{0.0, 2.0};
  double friction = 0.8;
  double width_m = 6.0;
  double height_m = 4.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit(
        "yaw_deg", &yaw_deg,
        "wall angle about z through position_m, CCW seen from above, 0 = facing the UAV [deg]");
    a->Visit("position_m", &position_m, "a point (x, y) of the wall surface [m]");
    a->Visit("friction", &friction, "ball-wall sliding friction coefficient");
    a->Visit("width_m", &width_m, "wall width [m]");
    a->Visit("height_m", &height_m, "wall height [m]");
  }
};

}  // namespace tacsim::sim
