# The schema of "sensors/sensor_params.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim::sensors
doc: "Sensor model parameters (the scenario's `sensors:` section). Defaults are the paper's and the
  authors' hardware values."
structs:
  - name: TrackballParams
    fields:
      - key: rate_hz
        type: double
        default: 20.0
        doc: "driver's cumulative-position publish rate [Hz]"
      - key: counts_per_rev
        type: int
        default: 425
        doc: "sensing-ball (ATEG X19) counts per revolution"
      - key: ball_diameter_m
        type: double
        default: 0.019
        doc: "sensing-ball (X19) diameter [m]"
      - key: max_speed_mps
        type: double
        default: 0.0
        doc: "optical tracking speed limit, 0 = unlimited [m/s]"
      - key: packet_clamp
        type: bool
        default: false
        doc: "clamp each mouse packet to +-127 counts (no carry)"
      - key: packet_rate_hz
        type: double
        default: 125.0
        doc: "USB mouse packet rate for the clamp [Hz]"
      - key: second_counts_per_rev
        type: int
        default: 300
        doc: "second (X13) ball counts per rev"
      - key: second_ball_diameter_m
        type: double
        default: 0.013
        doc: "second (X13) ball diameter [m] (sensor and simulated ball)"
      - key: scale_factor
        type: double
        default: 1.0
        doc: "sensor gain: reported / true surface travel (1 = ideal; 1/1.04 ~ the paper's
          calibrated k) [-]"
      - key: travel_noise_m_per_sqrtm
        type: double
        default: 0.0
        doc: "random-walk travel error per axis, 1 sigma after 1 m of travel [m/sqrt(m)]"
  - name: EncoderParams
    fields:
      - key: rate_hz
        type: double
        default: 25.0
        doc: "Teensy joint-state publish rate [Hz] (the paper says 20 Hz)"
      - key: rotary_counts_per_rev
        type: int
        default: 4096
        doc: "absolute (12-bit) rotary encoder counts per rev"
      - key: rotary_zero_offset_counts
        type: int
        default: 3930
        doc: "raw rotary count at theta = 0 (flight firmware)"
      - key: pot_bits
        type: int
        default: 10
        doc: "potentiometer ADC resolution [bit]"
      - key: pot_full_scale_m
        type: double
        default: 0.06
        doc: "potentiometer full scale [m]"
      - key: pot_zero_counts
        type: int
        default: 32
        doc: "potentiometer ADC reading at d = 0 (headroom for extension); readings clamp to [0,
          2^bits - 1] [LSB]"
      - key: rotary_noise_counts
        type: double
        default: 0.0
        doc: "rotary encoder read noise, 1 sigma [count]"
      - key: pot_noise_lsb
        type: double
        default: 0.0
        doc: "potentiometer ADC noise, 1 sigma [LSB]"
  - name: ImuParams
    doc: "Kalibr-style IMU noise: white-noise densities and bias random walks."
    fields:
      - key: rate_hz
        type: double
        default: 250.0
        doc: "sample rate [Hz]"
      - key: gyro_noise_density
        type: double
        default: 0.0
        doc: "gyro white noise [rad/s/sqrt(Hz)]"
      - key: gyro_random_walk
        type: double
        default: 0.0
        doc: "gyro bias random walk [rad/s^2/sqrt(Hz)]"
      - key: gyro_turn_on_bias_sigma
        type: double
        default: 0.0
        doc: "gyro turn-on bias, 1 sigma [rad/s]"
      - key: accel_noise_density
        type: double
        default: 0.0
        doc: "accel white noise [m/s^2/sqrt(Hz)]"
      - key: accel_random_walk
        type: double
        default: 0.0
        doc: "accel bias random walk [m/s^3/sqrt(Hz)]"
      - key: accel_turn_on_bias_sigma
        type: double
        default: 0.0
        doc: "accel turn-on bias, 1 sigma [m/s^2]"
      - key: filter_gain
        type: double
        default: 0.02
        doc: "attitude filter (Mahony) accelerometer gain Kp, 1/time constant [1/s]"
      - key: filter_bias_gain
        type: double
        default: 0.0
        doc: "attitude filter (Mahony) gyro-bias integral gain Ki, 0 = off [1/s^2]"
  - name: MocapParams
    fields:
      - key: rate_hz
        type: double
        default: 120.0
        doc: "motion-capture rate [Hz] (asynchronous: need not divide the physics rate)"
      - key: latency_s
        type: double
        default: 0.0
        doc: "delivery latency [s]"
      - key: position_noise_m
        type: double
        default: 0.0
        doc: "position noise per axis (1 sigma) [m]"
      - key: angle_noise_deg
        type: double
        default: 0.0
        doc: "orientation noise per axis (1 sigma) [deg]"
  - name: SensorParams
    fields:
      - key: trackball
        type: TrackballParams
        doc: "trackball (ATEG X19 + X13)"
      - key: encoders
        type: EncoderParams
        doc: "Teensy joint encoders (rotary + linear potentiometer)"
      - key: ee_imu
        type: ImuParams
        doc: "IMU on the EE mounting plate"
      # the flight controller's IMU feeds the 500 Hz rate loop
      - key: body_imu
        type: ImuParams
        default:
          rate_hz: 500.0
        doc: "flight-controller IMU"
      - key: mocap
        type: MocapParams
        doc: "motion capture of body and wall"
