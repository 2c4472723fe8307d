# The schema of "estimator/estimator_params.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim::estimator
doc: "Tactile odometry parameters (the scenario's `estimator:` section)."
includes: [core/kinematics.h, estimator/tactile_inertial_params.h]
enums:
  - name: TiltSourceMode
    table: kTiltSources
    doc: "`estimator.tilt_source`: the attitude of phi and theta_IMU in eq 1."
    values:
      - name: ee_imu
        doc: "paper, the plate IMU; eq 4 always uses it"
      - name: body_imu
        doc: "the flight controller's attitude"
  - name: AttitudePairing
    table: kAttitudePairings
    doc: "`estimator.attitude_pairing`: the EE attitude paired with a trackball increment in eqs
      3-4."
    values:
      - name: held
        doc: "paper, the latest sample: the increment's end; eq 1 always"
      - name: window_mean
        doc: "the mean since the previous trackball sample: the increment's middle; the held
          heading lags the 20 Hz roll, 0.5-0.7 mm/m of drift, docs/results/dual-ball-and-tilt.md"
  - name: FusionMode
    table: kFusionModes
    doc: "`estimator.fusion`: the odometry source."
    values:
      - name: none
        doc: "paper, X19 only"
      - name: dual_ball
        doc: "X19 and X13 with slip detection, the increment of the ball that did not slip"
structs:
  - name: EstimatorParams
    fields:
      - key: k_scale
        type: double
        default: 1.0
        doc: "trackball constant scale, k = k_scale * pi * D / N (the paper calibrated 1.04)"
      - key: phi_offset_deg
        type: double
        default: 0.0
        doc: "EE-IMU heading offset correction added to phi_IMU (the paper calibrated 1) [deg]"
      - key: median_window
        type: int
        default: 1
        doc: "median filter window on the increments (1 = off, 3 = the paper's 3-sample median)"
      # a scenario file without ball_diameter_m and counts_per_rev takes the sensor's
      # (src/scenario/hardware_mirror.h)
      - key: ball_diameter_m
        type: double
        default: 0.019
        doc: "trackball diameter D assumed onboard [m] (unset: sensors.trackball.ball_diameter_m)"
      - key: counts_per_rev
        type: int
        default: 425
        doc: "trackball counts per revolution N onboard (unset: sensors.trackball.counts_per_rev)"
      - key: median_spike_counts
        type: int
        default: 0
        doc: "median_window > 1: keep an increment within this many counts of its window's median
          as measured (a spike gate that does not bias count quantisation; the pure median of 20 Hz
          increments misreads a smooth path by up to ~1 %); 0 = the pure median (paper)"
      - key: ik_use_tilt
        type: bool
        default: true
        doc: "eq 5 rotates the arm by the full R_SB of eq 1, IMU pitch and roll included (true,
          paper), or by the yaw Rz(-theta) only, arm level in S (false)"
      - key: tilt_source
        type: std::string
        default: ee_imu
        doc: "attitude source of phi and theta_IMU in eq 1: "
        choices: kTiltSources
      - key: tilt_compensation
        type: bool
        default: false
        doc: "eqs 3-4 with the plate's tilt: solve the ball's rolling axis in the wall plane from
          the EE IMU roll and pitch (true; pushing pitches the plate a few degrees) or take the
          sensor axes as the wall's, p_SO += Ry(phi) k m (false, paper)"
      - key: attitude_pairing
        type: std::string
        default: held
        doc: "EE attitude paired with a trackball increment in eqs 3-4: "
        choices: kAttitudePairings
      - key: fusion
        type: std::string
        default: none
        doc: "odometry source: "
        choices: kFusionModes
      # second ball (X13), used with fusion = dual_ball; unset: sensors.trackball.second_*
      - key: second_ball_diameter_m
        type: double
        default: 0.013
        doc: "X13 diameter assumed onboard [m] (unset: sensors.trackball.second_ball_diameter_m)"
      - key: second_counts_per_rev
        type: int
        default: 300
        doc: "X13 counts per revolution onboard (unset: sensors.trackball.second_counts_per_rev)"
      - key: second_sign_x
        type: int
        default: 1
        doc: "X13 count axis sign against x_O (mounting): 1 | -1"
      - key: second_sign_z
        type: int
        default: 1
        doc: "X13 count axis sign against z_O: 1 | -1"
      - key: slip_margin_counts
        type: double
        default: 3.0
        doc: "dual_ball slip detector: absolute tolerance [counts of the coarser ball]"
      - key: slip_ratio
        type: double
        default: 0.02
        doc: "dual_ball slip detector: relative tolerance (share of the longer travel, 0..1)"
      - key: slip_noise_m_per_sqrtm
        type: double
        default: 0.003
        doc: "dual_ball slip detector: travel-noise tolerance, times sqrt(2 x travel); 0.003 = 1.5
          sigma of the paper sets' noise (2 sigma missed 0.75-0.9 mm slides) [m/sqrt(m)]"
      - key: inertial
        type: TactileInertialParams
        doc: "tactile-inertial state estimator of mission.feedback: tactile"
      - key: geometry
        type: EeGeometry
        visit: false
        doc: "the end effector's geometry (eqs 1 and 5), not a scenario key: the authors' hardware"
