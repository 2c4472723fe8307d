#pragma once
// Sensor model parameters (the scenario's `sensors:` section). Defaults are the paper's and the
// authors' hardware values. The fields are documented by their Visit strings (`tacsim keys`).

namespace tacsim::sensors {

struct TrackballParams {
  double rate_hz = 20.0;
  int counts_per_rev = 425;
  double ball_diameter_m = 0.019;
  double max_speed_mps = 0.0;
  bool packet_clamp = false;
  double packet_rate_hz = 125.0;
  int second_counts_per_rev = 300;
  double second_ball_diameter_m = 0.013;
  double scale_factor = 1.0;
  double travel_noise_m_per_sqrtm = 0.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("rate_hz", &rate_hz, "driver's cumulative-position publish rate [Hz]");
    a->Visit("counts_per_rev", &counts_per_rev, "sensing-ball (ATEG X19) counts per revolution");
    a->Visit("ball_diameter_m", &ball_diameter_m, "sensing-ball (X19) diameter [m]");
    a->Visit("max_speed_mps", &max_speed_mps, "optical tracking speed limit, 0 = unlimited [m/s]");
    a->Visit("packet_clamp", &packet_clamp, "clamp each mouse packet to +-127 counts (no carry)");
    a->Visit("packet_rate_hz", &packet_rate_hz, "USB mouse packet rate for the clamp [Hz]");
    a->Visit("second_counts_per_rev", &second_counts_per_rev, "second (X13) ball counts per rev");
    a->Visit("second_ball_diameter_m", &second_ball_diameter_m,
             "second (X13) ball diameter [m] (sensor and simulated ball)");
    a->Visit("scale_factor", &scale_factor,
             "sensor gain: reported / true surface travel (1 = ideal; 1/1.04 ~ the paper's "
             "calibrated k) [-]");
    a->Visit("travel_noise_m_per_sqrtm", &travel_noise_m_per_sqrtm,
             "random-walk travel error per axis, 1 sigma after 1 m of travel [m/sqrt(m)]");
  }
};

struct EncoderParams {
  double rate_hz = 25.0;
  int rotary_counts_per_rev = 4096;
  int rotary_zero_offset_counts = 3930;
  int pot_bits = 10;
  double pot_full_scale_m = 0.06;
  int pot_zero_counts = 32;
  double rotary_noise_counts = 0.0;
  double pot_noise_lsb = 0.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("rate_hz", &rate_hz, "Teensy joint-state publish rate [Hz] (the paper says 20 Hz)");
    a->Visit("rotary_counts_per_rev", &rotary_counts_per_rev,
             "absolute (12-bit) rotary encoder counts per rev");
    a->Visit("rotary_zero_offset_counts", &rotary_zero_offset_counts,
             "raw rotary count at theta = 0 (flight firmware)");
    a->Visit("pot_bits", &pot_bits, "potentiometer ADC resolution [bit]");
    a->Visit("pot_full_scale_m", &pot_full_scale_m, "potentiometer full scale [m]");
    a->Visit("pot_zero_counts", &pot_zero_counts,
             "potentiometer ADC reading at d = 0 (headroom for extension); readings clamp to "
             "[0, 2^bits - 1] [LSB]");
    a->Visit("rotary_noise_counts", &rotary_noise_counts,
             "rotary encoder read noise, 1 sigma [count]");
    a->Visit("pot_noise_lsb", &pot_noise_lsb, "potentiometer ADC noise, 1 sigma [LSB]");
  }
};

/// Kalibr-style IMU noise: white-noise densities and bias random walks.
struct ImuParams {
  double rate_hz = 250.0;
  double gyro_noise_density = 0.0;
  double gyro_random_walk = 0.0;
  double gyro_turn_on_bias_sigma = 0.0;
  double accel_noise_density = 0.0;
  double accel_random_walk = 0.0;
  double accel_turn_on_bias_sigma = 0.0;
  double filter_gain = 0.02;
  double filter_bias_gain = 0.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("rate_hz", &rate_hz, "sample rate [Hz]");
    a->Visit("gyro_noise_density", &gyro_noise_density, "gyro white noise [rad/s/sqrt(Hz)]");
    a->Visit("gyro_random_walk", &gyro_random_walk, "gyro bias random walk [rad/s^2/sqrt(Hz)]");
    a->Visit("gyro_turn_on_bias_sigma", &gyro_turn_on_bias_sigma,
             "gyro turn-on bias, 1 sigma [rad/s]");
    a->Visit("accel_noise_density", &accel_noise_density, "accel white noise [m/s^2/sqrt(Hz)]");
    a->Visit("accel_random_walk", &accel_random_walk, "accel bias random walk [m/s^3/sqrt(Hz)]");
    a->Visit("accel_turn_on_bias_sigma", &accel_turn_on_bias_sigma,
             "accel turn-on bias, 1 sigma [m/s^2]");
    a->Visit("filter_gain", &filter_gain,
             "attitude filter (Mahony) accelerometer gain Kp, 1/time constant [1/s]");
    a->Visit("filter_bias_gain", &filter_bias_gain,
             "attitude filter (Mahony) gyro-bias integral gain Ki, 0 = off [1/s^2]");
  }
};

struct MocapParams {
  double rate_hz = 120.0;
  double latency_s = 0.0;
  double position_noise_m = 0.0;
  double angle_noise_deg = 0.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("rate_hz", &rate_hz,
             "motion-capture rate [Hz] (asynchronous: need not divide the physics rate)");
    a->Visit("latency_s", &latency_s, "delivery latency [s]");
    a->Visit("position_noise_m", &position_noise_m, "position noise per axis (1 sigma) [m]");
    a->Visit("angle_noise_deg", &angle_noise_deg, "orientation noise per axis (1 sigma) [deg]");
  }
};

/// The flight controller's IMU feeds the 500 Hz rate loop.
inline ImuParams FlightControllerImu() {
  ImuParams params;
  params.rate_hz = 500.0;
  return params;
}

struct SensorParams {
  TrackballParams trackball;
  EncoderParams encoders;
  ImuParams ee_imu;
  ImuParams body_imu = FlightControllerImu();
  MocapParams mocap;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("trackball", &trackball, "trackball (ATEG X19 + X13)");
    a->Visit("encoders", &encoders, "Teensy joint encoders (rotary + linear potentiometer)");
    a->Visit("ee_imu", &ee_imu, "IMU on the EE mounting plate");
    a->Visit("body_imu", &body_imu, "flight-controller IMU");
    a->Visit("mocap", &mocap, "motion capture of body and wall");
  }
};

}  // namespace tacsim::sensors
