#include "sensors/joint_encoder_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rotation.h"
#include "synthetic_truth.h"

namespace tacsim::sensors {
namespace {

using testing::kPhysicsRateHz;

constexpr double kRotaryLsbRad = 2.0 * kPi / 4096.0;
constexpr double kPotLsbM = 0.06 / 1024.0;

// nearest multiple of `lsb` (the quantiser the firmware applies, computed independently)
double Quantise(double x, double lsb) { return std::floor(x / lsb + 0.5) * lsb; }

TEST(JointEncoderSensorTest, ResolutionsAreTheHardwareValues) {
  JointEncoderSensor sensor(EncoderParams{}, kPhysicsRateHz, 1);
  EXPECT_NEAR(sensor.rotary_resolution_rad() * kRadToDeg, 0.0879, 5e-5) << "rotary LSB [deg]";
  EXPECT_NEAR(sensor.pot_resolution_m() * 1e3, 0.0586, 5e-5) << "potentiometer LSB [mm]";
  EXPECT_EQ(sensor.rate().period_ticks, 40) << "25 Hz at 1 kHz";
}

TEST(JointEncoderSensorTest, ReadingsAreTheTrueJointValuesQuantised) {
  JointEncoderSensor sensor(EncoderParams{}, kPhysicsRateHz, 1);
  Truth truth;  // boot and take-off at theta = 0, d = 0
  JointSample sample;
  sensor.ZeroRotary(truth);
  int checked = 0;
  for (Tick tick = 0; tick < 20000; ++tick) {
    const double t_s = 1e-3 * static_cast<double>(tick);
    truth.theta_rad = 0.6 * std::sin(0.37 * t_s) + 1e-4 * t_s;
    truth.d_m = -0.025 * (1.0 - std::cos(0.23 * t_s));
    if (!sensor.Update(truth, tick, &sample)) continue;
    ++checked;
    EXPECT_NEAR(sample.theta_rad, Quantise(truth.theta_rad, kRotaryLsbRad), 1e-12)
        << "theta reading vs true theta quantised to 0.0879 deg, t = " << t_s;
    EXPECT_LE(std::abs(sample.theta_rad - truth.theta_rad), 0.5 * kRotaryLsbRad + 1e-12)
        << "theta error beyond half an LSB";
    EXPECT_NEAR(sample.d_m, -Quantise(-truth.d_m, kPotLsbM), 1e-12)
        << "d reading vs true d quantised to 0.0586 mm, t = " << t_s;
    EXPECT_LE(std::abs(sample.d_m - truth.d_m), 0.5 * kPotLsbM + 1e-12)
        << "d error beyond half an LSB";
  }
  EXPECT_EQ(checked, 500) << "joint samples in 20 s at 25 Hz";
}

TEST(JointEncoderSensorTest, PotentiometerZeroIsTheBootReading) {
  JointEncoderSensor sensor(EncoderParams{}, kPhysicsRateHz, 1);
  Truth truth;
  truth.d_m = -0.0123;  // already compressed at boot
  JointSample sample;
  ASSERT_TRUE(sensor.Update(truth, 0, &sample));
  EXPECT_EQ(sample.d_m, 0.0) << "d at boot must read zero";
  truth.d_m = -0.0323;
  ASSERT_TRUE(sensor.Update(truth, 40, &sample));
  const double expected = -(Quantise(0.0323, kPotLsbM) - Quantise(0.0123, kPotLsbM));
  EXPECT_NEAR(sample.d_m, expected, 1e-12) << "d relative to the boot reading";

  sensor.Reset();  // reboot at a new position
  truth.d_m = -0.001;
  ASSERT_TRUE(sensor.Update(truth, 0, &sample));
  EXPECT_EQ(sample.d_m, 0.0) << "d after reboot must read zero";
}

TEST(JointEncoderSensorTest, RotaryZeroAtTakeOff) {
  JointEncoderSensor sensor(EncoderParams{}, kPhysicsRateHz, 1);
  Truth truth;
  JointSample sample;
  // before the take-off zero the firmware offset 3930 applies: theta = 0 reads 0
  truth.theta_rad = 0.0;
  ASSERT_TRUE(sensor.Update(truth, 0, &sample));
  EXPECT_NEAR(sample.theta_rad, 0.0, 1e-12) << "firmware zero";
  EXPECT_EQ(sensor.rotary_zero_counts(), 3930);
  // take-off with the arm at 0.3 rad: that becomes the zero
  truth.theta_rad = 0.3;
  sensor.ZeroRotary(truth);
  ASSERT_TRUE(sensor.Update(truth, 40, &sample));
  EXPECT_NEAR(sample.theta_rad, 0.0, 1e-12) << "theta right after the take-off zero";
  truth.theta_rad = 0.1;
  ASSERT_TRUE(sensor.Update(truth, 80, &sample));
  EXPECT_LE(std::abs(sample.theta_rad - (-0.2)), kRotaryLsbRad + 1e-12)
      << "theta relative to the take-off zero";
  // wrap-around of the raw count is transparent
  truth.theta_rad = 0.3 + 3.0;
  ASSERT_TRUE(sensor.Update(truth, 120, &sample));
  EXPECT_LE(std::abs(sample.theta_rad - 3.0), kRotaryLsbRad) << "theta across the raw wrap";
  truth.theta_rad = 0.3 - 3.0;
  ASSERT_TRUE(sensor.Update(truth, 160, &sample));
  EXPECT_LE(std::abs(sample.theta_rad + 3.0), kRotaryLsbRad) << "theta across the raw wrap";
}

TEST(JointEncoderSensorTest, ReadFailureReadsPlus14_59Degrees) {
  JointEncoderSensor sensor(EncoderParams{}, kPhysicsRateHz, 1);
  Truth truth;
  JointSample sample;
  sensor.ZeroRotary(truth);  // zero = 3930 at theta = 0
  ASSERT_TRUE(sensor.Update(truth, 0, &sample));
  JointFaults faults;
  faults.rotary_read_failure = true;
  ASSERT_TRUE(sensor.Update(truth, 40, &sample, faults));
  EXPECT_NEAR(sample.theta_rad * kRadToDeg, 14.59, 0.005) << "failed read (raw 0) angle";
  EXPECT_NEAR(sample.theta_vel_radps, sample.theta_rad / 0.04, 1e-9)
      << "velocity spike of the failed read";
  ASSERT_TRUE(sensor.Update(truth, 80, &sample));
  EXPECT_NEAR(sample.theta_rad, 0.0, 1e-12) << "the next good read is back to the truth";
}

TEST(JointEncoderSensorTest, VelocitiesAreFiniteDifferencesBetweenPublishes) {
  JointEncoderSensor sensor(EncoderParams{}, kPhysicsRateHz, 1);
  Truth truth;
  JointSample sample;
  sensor.ZeroRotary(truth);
  std::vector<JointSample> samples;
  for (Tick tick = 0; tick <= 2000; ++tick) {
    const double t_s = 1e-3 * static_cast<double>(tick);
    truth.theta_rad = 0.2 * t_s;
    truth.d_m = -0.01 * t_s;
    if (sensor.Update(truth, tick, &sample)) samples.push_back(sample);
  }
  ASSERT_EQ(samples.size(), 51u);
  EXPECT_EQ(samples[0].theta_vel_radps, 0.0) << "first velocity sample";
  EXPECT_EQ(samples[0].d_vel_mps, 0.0) << "first velocity sample";
  for (size_t k = 1; k < samples.size(); ++k) {
    EXPECT_NEAR(samples[k].theta_vel_radps,
                (samples[k].theta_rad - samples[k - 1].theta_rad) / 0.04, 1e-9)
        << "theta velocity = difference of consecutive readings / period";
    EXPECT_NEAR(samples[k].theta_vel_radps, 0.2, kRotaryLsbRad / 0.04) << "theta velocity";
    EXPECT_NEAR(samples[k].d_vel_mps, -0.01, kPotLsbM / 0.04) << "d velocity";
  }
}

TEST(JointEncoderSensorTest, NoiseIsSeeded) {
  EncoderParams params;
  params.rotary_noise_counts = 2.0;
  params.pot_noise_lsb = 2.0;
  auto run = [&](uint64_t seed) {
    JointEncoderSensor sensor(params, kPhysicsRateHz, seed);
    Truth truth;
    JointSample sample;
    std::vector<double> out;
    for (Tick tick = 0; tick < 4000; ++tick) {
      if (sensor.Update(truth, tick, &sample)) {
        out.push_back(sample.theta_rad);
        out.push_back(sample.d_m);
      }
    }
    return out;
  };
  EXPECT_EQ(run(5), run(5)) << "same seed must give the same readings";
  EXPECT_NE(run(5), run(6)) << "different seeds must differ";
}

}  // namespace
}  // namespace tacsim::sensors
