# The schema of "control/mission_params.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim::control
includes: [core/rotation.h]
enums:
  - name: TrajectoryType
    table: kTrajectoryTypes
    doc: "`mission.trajectory.type` names (the shapes are described at WallTrajectory,
      control/trajectory.h)."
    values:
      - name: line
        doc: "straight at direction_deg"
      - name: sine
        doc: "sine wave along +x_S"
      - name: circle
        doc: "one turn from the top of the circle"
      - name: rectangle
        doc: "length_m by height_m, corners 1-2-3-4"
  - name: FeedbackMode
    table: kFeedbackModes
    doc: "`mission.feedback`: the flight controller's position feedback."
    values:
      - name: mocap
        doc: "paper"
      - name: tactile
        doc: "mocap until the first contact, then the tactile-inertial estimator"
  - name: ApproachHeading
    table: kApproachHeadings
    doc: "`mission.approach_heading`: the body yaw the approach flies."
    values:
      - name: nominal
        doc: "the approach flies vehicle.start_yaw_deg; the take-off heading's jitter is flown out
          in the climb"
      - name: takeoff
        doc: "the heading the vehicle stood at"
doc: "Wall-following mission parameters (the scenario's `mission:` section). Defaults are the
  paper's and the authors' planner values (the authors' planner); fields the authors did not have
  (take-off, contact loss, departure, landing) are ours."
structs:
  - name: TrajectoryParams
    fields:
      - key: type
        type: std::string
        default: line
        choices: kTrajectoryTypes
        choice_docs: false
      - key: speed_mps
        type: double
        default: 0.1
        doc: "speed along the path [m/s]"
      - key: length_m
        type: double
        default: 1.0
        doc: "length along the wall (line, sine) or width (rectangle) [m]"
      - key: direction_deg
        type: double
        default: 0.0
        doc: "line direction, 0 = wall x (left), 90 = up [deg]"
      - key: amplitude_m
        type: double
        default: 0.2
        doc: "sine amplitude [m]"
      - key: wavelength_m
        type: double
        default: 1.0
        doc: "sine wavelength [m]"
      - key: radius_m
        type: double
        default: 0.25
        doc: "circle radius [m]"
      - key: height_m
        type: double
        default: 0.5
        doc: "rectangle height [m]"
  - name: MissionParams
    fields:
      - key: alignment
        type: bool
        default: true
        doc: "2-point yaw alignment (paper eqs 11-13)"
      - key: feedback
        type: std::string
        default: mocap
        doc: "position feedback: "
        choices: kFeedbackModes
      - key: distance_control
        type: bool
        default: true
        doc: "PID on the linear compliance d"
      - key: trajectory
        type: TrajectoryParams
        doc: "path in the wall frame S"
      - key: planner_rate_hz
        type: double
        default: 20.0
        doc: "planner rate [Hz]"
      - key: takeoff_altitude_m
        type: double
        default: 1.65
        doc: "hover altitude of body B above its take-off point [m]"
      - key: takeoff_speed_mps
        type: double
        default: 0.5
        doc: "climb rate of the take-off ramp [m/s]"
      - key: takeoff_hover_s
        type: double
        default: 3.0
        doc: "hover time before the approach [s]"
      - key: approach_speed_mps
        type: double
        default: 0.25
        doc: "approach speed [m/s]"
      - key: approach_depth_m
        type: double
        default: 0.02
        doc: "approach target behind the wall surface [m]"
      - key: approach_final_m
        type: double
        default: 0.0
        doc: "last part of the approach ramp flown at approach_final_speed_mps, less overshoot when
          the wall comes early (0 = none, the paper's approach) [m]"
      - key: approach_final_speed_mps
        type: double
        default: 0.05
        doc: "speed of the last approach_final_m of the approach [m/s]"
      - key: approach_heading
        type: std::string
        default: nominal
        doc: "the body yaw of the approach: "
        choices: kApproachHeadings
      - key: approach_turn_deg
        type: double
        default: 20.0
        doc: "|theta| above this in the approach (a wall at a large angle): stop and turn toward
          the wall before pressing; 0 = off (paper) [deg]"
      - key: approach_turn_rate_dps
        type: double
        default: 6.0
        doc: "yaw rate of the approach turn [deg/s]"
      - key: approach_turn_release_deg
        type: double
        default: 8.0
        doc: "|theta| below this ends the approach turn [deg]"
      - key: approach_turn_probe_s
        type: double
        default: 0.5
        doc: "hold before the approach turn, reading the wall's sideways push [s]"
      - key: approach_turn_push_m
        type: double
        default: 0.003
        doc: "push-off along x_B that sets the turn direction (else the sign of theta) [m]"
      - key: approach_turn_reverse_deg
        type: double
        default: 3.0
        doc: "|theta| growing this far above its smallest value (same sign) in the approach turn:
          the turn goes the wrong way; reverse once, give up (approach_timeout) the second time; 0
          = never [deg]"
      - key: approach_turn_clearance_m
        type: double
        default: 0.03
        doc: "clearance the approach turn keeps between the vehicle's outline (frame, rotor disks,
          legs) and the wall the plate lies on: a turn that makes |theta| grow past its angle gives
          up (approach_timeout) [m]"
      - key: approach_turn_max_deg
        type: double
        default: 0.0
        doc: "approach turn without release beyond this: give up (approach_timeout); 0 = the rotor
          reach (|theta| at which the outline touches the wall at d = 0) [deg]"
      - key: approach_timeout_s
        type: double
        default: 20.0
        doc: "abort (back off, land) when no stable contact this long after the approach ramp ends
          [s]"
      - key: contact_d_threshold_m
        type: double
        default: 0.001
        doc: "epsilon_JS on |d| [m]"
      - key: contact_tb_threshold_m
        type: double
        default: 0.03
        doc: "epsilon_TB trackball travel [m]"
      - key: contact_hold_s
        type: double
        default: 3.0
        doc: "t_e: contact condition hold time [s]"
      - key: trackball_k_m_per_count
        type: double
        default: 3.14159265358979323846 * 0.019 / 425.0
        doc: "trackball scale of the contact detector, k0 = pi * D / N of the X19 [m/count]"
      - key: align_band_deg
        type: double
        default: 2.0
        doc: "theta_band: yaw controller dead band [deg]"
      - key: align_rate_dps
        type: double
        default: 1.0
        doc: "gamma_dot_des: 2-point yaw rate [deg/s]"
      - key: align_gate_deg
        type: double
        default: 5.0
        doc: "|theta| below which the trajectory starts [deg]"
      - key: trajectory_delay_s
        type: double
        default: 1.0
        doc: "delay from alignment to trajectory [s]"
      - key: ik_use_tilt
        type: bool
        default: true
        doc: "planner IK (eq 5) with the measured body roll and pitch; false = the authors' code,
          Rz(gamma_des) only: the TCP sinks by ~0.47 m * sin(tilt) in contact"
      - key: ik_tilt_filter_s
        type: double
        default: 0.5
        doc: "low-pass time constant of that tilt [s]"
      - key: align_initial_yaw_compat
        type: bool
        default: false
        doc: "start the yaw law, gamma_des(t_c), at the approach yaw setpoint (authors' code)
          instead of the mocap body yaw at t_c (paper)"
      - key: align_timeout_s
        type: double
        default: 60.0
        doc: "abort (back off, land) when |theta| stays above the gate this long after contact [s]"
      - key: trajectory_end_hold_s
        type: double
        default: 1.0
        doc: "hold the path end point in contact this long before departing [s]"
      - key: d_setpoint_m
        type: double
        default: -0.003
        doc: "distance-control setpoint of d [m]"
      - key: pid_kp
        type: double
        default: 7.5
        doc: "distance PID P gain, the authors' flown branch (HEAD: 8.5) [m/m]"
      - key: pid_kd
        type: double
        default: 0.1
        doc: "distance PID D gain (HEAD's 2.0 limit-cycles here) [m/(m/s)]"
      - key: pid_ki
        type: double
        default: 0.3
        doc: "distance PID integral gain [m/(m s)]"
      - key: pid_integral_limit_m
        type: double
        default: 0.05
        doc: "anti-windup limit of the I term [m]"
      - key: pid_output_limit_m
        type: double
        default: 0.10
        doc: "limit of the PID offset [m]"
      - key: pid_reference_compat_sign
        type: bool
        default: false
        doc: "use the authors' code sign for P and I (destabilising; for A/B tests)"
      - key: depart_distance_m
        type: double
        default: 0.5
        doc: "back-off distance after the path [m]"
      - key: depart_speed_mps
        type: double
        default: 0.2
        doc: "back-off speed along +y_S [m/s]"
      - key: depart_hold_s
        type: double
        default: 1.0
        doc: "hover after the back-off, before landing [s]"
      - key: land_speed_mps
        type: double
        default: 0.3
        doc: "descent rate of the landing setpoint [m/s]"
      - key: land_settle_s
        type: double
        default: 2.0
        doc: "time with the setpoint on the ground before done [s]"
      - key: contact_lost_s
        type: double
        default: 0.5
        doc: "|d| below epsilon_JS and no trackball motion this long = contact lost [s]"
      - key: contact_regain_hold_s
        type: double
        default: 0.25
        doc: "|d| above epsilon_JS this long after a loss = contact regained [s]"
      - key: reapproach_speed_mps
        type: double
        default: 0.02
        doc: "re-approach speed along -y_S after a contact loss [m/s]"
      - key: reapproach_max_m
        type: double
        default: 0.15
        doc: "re-approach travel along -y_S past the last contact before giving up (back off, land)
          [m]"
      - key: reapproach_backoff_m
        type: double
        default: 0.02
        doc: "the re-approach starts at the TCP (never back into the wall), at least this far in
          front of the last contact [m]"
      - key: reapproach_fast_mps
        type: double
        default: 0.1
        doc: "re-approach speed while farther from the wall than reapproach_backoff_m [m/s]"
      - key: reapproach_face_wall
        type: bool
        default: true
        doc: "after a contact loss, turn about the TCP (approach turn rate) to face the wall frame
          of the first contact before closing in (an angled re-contact pushes the yaw off)"
views:
  - name: ContactDetectorParams
    of: MissionParams
    doc: "What the contact detector (control/contact_detector.h) takes of the mission."
    fields:
      - key: d_threshold_m
        from: contact_d_threshold_m
      - key: tb_threshold_m
        from: contact_tb_threshold_m
      - key: hold_s
        from: contact_hold_s
      - key: lost_s
        from: contact_lost_s
      - key: regain_hold_s
        from: contact_regain_hold_s
      - key: k_m_per_count
        from: trackball_k_m_per_count
  - name: DistancePidParams
    of: MissionParams
    doc: "What the spring's distance PID (control/distance_pid.h) takes of the mission."
    fields:
      - key: kp
        from: pid_kp
      - key: ki
        from: pid_ki
      - key: kd
        from: pid_kd
      - key: d_setpoint_m
        from: d_setpoint_m
      - key: integral_limit_m
        from: pid_integral_limit_m
      - key: output_limit_m
        from: pid_output_limit_m
      - key: compat_sign
        from: pid_reference_compat_sign
      - key: period_s
        expr: "1.0 / from.planner_rate_hz"
        type: double
        default: 1.0 / 20.0
        doc: "T_s, the planner period [s]"
  - name: YawAlignerParams
    of: MissionParams
    doc: "What the 2-point yaw controller (control/yaw_aligner.h) takes of the mission."
    fields:
      - key: band_rad
        expr: "from.align_band_deg * kDegToRad"
        type: double
        default: 2.0 * kDegToRad
        doc: "theta_band, 2 deg [rad]"
      - key: rate_radps
        expr: "from.align_rate_dps * kDegToRad"
        type: double
        default: 1.0 * kDegToRad
        doc: "gamma_dot_des, 1 deg/s [rad/s]"
      - key: period_s
        expr: "1.0 / from.planner_rate_hz"
        type: double
        default: 1.0 / 20.0
        doc: "T_s, the planner period [s]"
