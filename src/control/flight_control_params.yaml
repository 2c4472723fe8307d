# The schema of "control/flight_control_params.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim::control
doc: "PX4-like cascaded flight controller gains (the scenario's `flight_control:` section)."
structs:
  - name: FlightControlParams
    fields:
      - key: position_rate_hz
        type: double
        default: 100.0
        doc: "position/velocity loop rate [Hz]"
      - key: attitude_rate_hz
        type: double
        default: 500.0
        doc: "attitude/rate loop rate [Hz]"
      - key: pos_p
        type: std::array<double, 3>
        default: [1.5, 1.5, 1.2]
        doc: "position P gains x, y, z [1/s]"
      - key: vel_p
        type: std::array<double, 3>
        default: [5.0, 5.0, 6.0]
        doc: "velocity P gains [1/s]"
      - key: vel_i
        type: std::array<double, 3>
        default: [4.0, 4.0, 2.0]
        doc: "velocity I gains [1/s^2]"
      - key: vel_d
        type: std::array<double, 3>
        default: [0.0, 0.0, 0.0]
        doc: "velocity D gains [-]"
      - key: vel_i_limit_mps2
        type: double
        default: 3.0
        doc: "velocity I-term anti-windup limit [m/s^2]"
      - key: max_speed_xy_mps
        type: double
        default: 1.0
        doc: "horizontal speed limit [m/s]"
      - key: max_speed_z_mps
        type: double
        default: 0.8
        doc: "vertical speed limit [m/s]"
      - key: max_tilt_deg
        type: double
        default: 25.0
        doc: "tilt limit [deg]"
      - key: att_p
        type: std::array<double, 3>
        default: [6.5, 6.5, 2.8]
        doc: "attitude P gains roll, pitch, yaw [1/s]"
      - key: rate_p
        type: std::array<double, 3>
        default: [20.0, 20.0, 8.0]
        doc: "rate P gains (angular acceleration per rate error) [1/s]"
      - key: rate_i
        type: std::array<double, 3>
        default: [5.0, 5.0, 2.0]
        doc: "rate I gains [1/s^2]"
      - key: rate_d
        type: std::array<double, 3>
        default: [0.2, 0.2, 0.0]
        doc: "rate D gains [-]"
      - key: max_rate_rp_dps
        type: double
        default: 220.0
        doc: "roll/pitch rate limit [deg/s]"
      - key: max_rate_yaw_dps
        type: double
        default: 60.0
        doc: "yaw rate limit [deg/s]"
      - key: velocity_filter_hz
        type: double
        default: 30.0
        doc: "low-pass of the mocap-differenced velocity estimate [Hz]"
      - key: mocap_timeout_s
        type: double
        default: 0.5
        doc: "motion capture silent this long in flight ends the run, \"position feedback lost\"
          (as PX4 leaves position control when its vision source times out) [s]"
