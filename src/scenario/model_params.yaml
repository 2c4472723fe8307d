# The schema of "scenario/model_params.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim::sim
doc: "Physical parameters of the simulated vehicle, end-effector, wall and physics (the `vehicle:`,
  `end_effector:`, `wall:` and `physics:` sections of a scenario). Plain data in the scenario's
  header-only types (tacsim_scenario_types), so that the scenario never includes src/sim; the
  namespace names the layer that builds the model from them (sim/model_builder.h)."
enums:
  - name: BearingModel
    table: kBearingModels
    doc: "`end_effector.ball_bearing_model`: how the trackballs' bearing friction acts."
    values:
      - name: isotropic
        doc: "opposite the ball's rotation relative to the plate"
      - name: per_dof
        doc: "a frictionloss on each ball joint axis, turning with the ball: spins the ball on
          turning paths; the default until 2026-12-20"
structs:
  - name: PhysicsParams
    fields:
      - key: rate_hz
        type: int
        default: 1000
        doc: "physics step rate [Hz]; must divide 1000000"
      - key: contact_solref_steps
        type: double
        default: 2.0
        doc: "ball-wall contact time constant in physics steps (2 = MuJoCo's safe minimum)"
      - key: contact_solimp
        type: std::array<double, 3>
        default: [0.95, 0.99, 0.0001]
        doc: "ball-wall contact solimp (dmin, dmax, width [m])"
      - key: model_dir
        type: std::string
        doc: "folder with tactile_quad.xml and wall.xml; empty = $TACSIM_MODEL_DIR, else
          share/tacsim/models next to the tacsim binary"
  - name: VehicleParams
    fields:
      - key: mass_kg
        type: double
        default: 2.0
        doc: "body mass (frame, battery, arm) without the end-effector's moving parts [kg]"
      - key: inertia_kgm2
        type: std::array<double, 3>
        default: [0.0217, 0.0217, 0.040]
        doc: "body principal inertia [kg m^2]"
      - key: rotor_arm_m
        type: double
        default: 0.174
        doc: "rotor offset along x_B and y_B: rotors at (+-arm, +-arm) [m]"
      - key: rotor_max_thrust_n
        type: double
        default: 8.5
        doc: "maximum thrust per rotor [N]"
      - key: rotor_torque_coeff_m
        type: double
        default: 0.016
        doc: "rotor drag torque per thrust [N m / N]"
      - key: motor_tau_up_s
        type: double
        default: 0.0125
        doc: "motor lag time constant, spinning up [s]"
      - key: motor_tau_down_s
        type: double
        default: 0.025
        doc: "motor lag time constant, spinning down [s]"
      - key: leg_height_m
        type: double
        default: 0.16
        doc: "height of the body origin above the feet [m]"
      - key: start_position_m
        type: std::array<double, 3>
        default: [0.0, 0.0, 0.0]
        doc: "take-off point on the ground, the feet at this x, y [m]"
      - key: start_yaw_deg
        type: double
        default: 180.0
        doc: "heading of x_B at take-off; 180 = the EE (-y_B) toward +y_W [deg]"
  - name: EndEffectorParams
    fields:
      - key: spring_stiffness_npm
        type: double
        default: 500.0
        doc: "linear spring stiffness [N/m]"
      - key: spring_preload_n
        type: double
        default: 0.0
        doc: "spring force at d = 0 [N]"
      - key: spring_damping_nspm
        type: double
        default: 10.0
        doc: "linear joint damping [N s/m]"
      - key: stroke_m
        type: double
        default: 0.05
        doc: "linear joint stroke, d in [-stroke, 0] [m]"
      - key: hinge_range_deg
        type: double
        default: 45.0
        doc: "revolute joint range +- [deg]"
      - key: hinge_damping_nmspr
        type: double
        default: 0.002
        doc: "revolute joint damping [N m s/rad]"
      - key: carriage_mass_kg
        type: double
        default: 0.08
        doc: "slider carriage mass (moves with d) [kg]"
      - key: plate_mass_kg
        type: double
        default: 0.06
        doc: "mounting plate mass, with the IMU (moves with d and theta) [kg]"
      - key: ball_density_kgpm3
        type: double
        default: 1200.0
        doc: "trackball density (epoxy) [kg/m^3]"
      - key: ball_bearing_friction_nm
        type: double
        default: 1e-4
        doc: "trackball bearing dry friction torque [N m] (per_dof: the joint frictionloss)"
      - key: ball_bearing_damping_nmspr
        type: double
        default: 1e-6
        doc: "trackball bearing viscous damping [N m s/rad]"
      - key: ball_bearing_model
        type: std::string
        default: isotropic
        doc: "trackball bearing friction: "
        choices: kBearingModels
      - key: ball_bearing_smoothing_radps
        type: double
        default: 0.5
        doc: "isotropic bearing: relative rate below which the dry friction fades linearly to zero
          (a regularised Coulomb law), at least friction * dt / the ball's inertia [rad/s]"
  - name: WallParams
    fields:
      - key: yaw_deg
        type: double
        default: 0.0
        doc: "wall angle about z through position_m, CCW seen from above, 0 = facing the UAV [deg]"
      - key: position_m
        type: std::array<double, 2>
        default: [0.0, 2.0]
        doc: "a point (x, y) of the wall surface [m]"
      - key: friction
        type: double
        default: 0.8
        doc: "ball-wall sliding friction coefficient"
      - key: width_m
        type: double
        default: 6.0
        doc: "wall width [m]"
      - key: height_m
        type: double
        default: 4.0
        doc: "wall height [m]"
