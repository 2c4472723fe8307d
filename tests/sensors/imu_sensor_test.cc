#include "sensors/imu_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "synthetic_truth.h"

namespace tacsim::sensors {
namespace {

using testing::kPhysicsRateHz;

// collects (measured - true) for `samples` IMU samples of a resting truth
struct ImuErrors {
  std::vector<double> gyro[3];
  std::vector<double> accel[3];
};

ImuErrors Collect(const ImuParams& params, ImuSite site, uint64_t seed, int samples) {
  ImuSensor sensor(params, site, kPhysicsRateHz, seed);
  const Truth truth = testing::RestingTruth();
  const Eigen::Vector3d& accel_true =
      site == ImuSite::kEndEffector ? truth.ee_imu_accel_mps2 : truth.body_imu_accel_mps2;
  ImuErrors errors;
  ImuSample sample;
  for (Tick tick = 0; static_cast<int>(errors.gyro[0].size()) < samples; ++tick) {
    if (!sensor.Update(truth, tick, &sample)) continue;
    for (int i = 0; i < 3; ++i) {
      errors.gyro[i].push_back(sample.gyro_radps[i]);
      errors.accel[i].push_back(sample.accel_mps2[i] - accel_true[i]);
    }
  }
  return errors;
}

TEST(ImuSensorTest, PublishesAtTheImuRate) {
  ImuSensor sensor(ImuParams{}, ImuSite::kEndEffector, kPhysicsRateHz, 1);
  EXPECT_EQ(sensor.rate().period_ticks, 4) << "250 Hz at 1 kHz";
  const Truth truth = testing::RestingTruth();
  ImuSample sample;
  int count = 0;
  for (Tick tick = 0; tick < 4 * 1000; ++tick) {
    if (sensor.Update(truth, tick, &sample)) {
      EXPECT_EQ(tick % 4, 0) << "IMU sample tick";
      EXPECT_EQ(sample.t_us, tick * 1000) << "IMU sample stamp";
      ++count;
    }
  }
  EXPECT_EQ(count, 1000) << "IMU samples in N periods";
}

TEST(ImuSensorTest, NoiseFreeSamplesAreTheTruth) {
  const Truth truth = testing::RestingTruth(Ry(0.3));
  for (const ImuSite site : {ImuSite::kEndEffector, ImuSite::kBody}) {
    ImuSensor sensor(ImuParams{}, site, kPhysicsRateHz, 1);
    ImuSample sample;
    ASSERT_TRUE(sensor.Update(truth, 0, &sample));
    EXPECT_EQ(sample.accel_mps2,
              site == ImuSite::kEndEffector ? truth.ee_imu_accel_mps2 : truth.body_imu_accel_mps2);
    EXPECT_EQ(sample.gyro_radps, Eigen::Vector3d::Zero());
  }
}

TEST(ImuSensorTest, WhiteNoiseStdMatchesTheDensity) {
  ImuParams params;
  params.gyro_noise_density = 0.004;  // rad/s/sqrt(Hz)
  params.accel_noise_density = 0.02;  // m/s^2/sqrt(Hz)
  const double gyro_sigma = params.gyro_noise_density * std::sqrt(params.rate_hz);
  const double accel_sigma = params.accel_noise_density * std::sqrt(params.rate_hz);
  const ImuErrors e = Collect(params, ImuSite::kEndEffector, 11, 100000);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(testing::StdDev(e.gyro[i]) / gyro_sigma, 1.0, 0.1)
        << "gyro white-noise std / (density sqrt(f)), axis " << i;
    EXPECT_NEAR(testing::StdDev(e.accel[i]) / accel_sigma, 1.0, 0.1)
        << "accel white-noise std / (density sqrt(f)), axis " << i;
    EXPECT_NEAR(testing::Mean(e.gyro[i]), 0.0, 5.0 * gyro_sigma / std::sqrt(1e5))
        << "gyro white-noise mean, axis " << i;
  }
}

TEST(ImuSensorTest, BiasRandomWalkGrowsAsTheParameterSays) {
  ImuParams params;
  params.gyro_random_walk = 2e-4;   // rad/s^2/sqrt(Hz)
  params.accel_random_walk = 3e-3;  // m/s^3/sqrt(Hz)
  const double gyro_step = params.gyro_random_walk / std::sqrt(params.rate_hz);
  const double accel_step = params.accel_random_walk / std::sqrt(params.rate_hz);

  // one long run: the increments of the bias have std sigma_b
  {
    const ImuErrors e = Collect(params, ImuSite::kBody, 3, 50000);
    for (int i = 0; i < 3; ++i) {
      std::vector<double> steps;
      for (size_t k = 1; k < e.gyro[i].size(); ++k)
        steps.push_back(e.gyro[i][k] - e.gyro[i][k - 1]);
      EXPECT_NEAR(testing::StdDev(steps) / gyro_step, 1.0, 0.1)
          << "gyro bias step std / (random_walk / sqrt(f)), axis " << i;
    }
  }
  // many runs: the bias spread after K samples is sqrt(K) sigma_b (t = K / f)
  const int k_samples = 1000;
  std::vector<double> gyro_end, accel_end;
  for (uint64_t seed = 1; seed <= 1000; ++seed) {
    const ImuErrors e = Collect(params, ImuSite::kEndEffector, seed, k_samples + 1);
    for (int i = 0; i < 3; ++i) {
      gyro_end.push_back(e.gyro[i][k_samples]);
      accel_end.push_back(e.accel[i][k_samples]);
    }
  }
  const double t_s = k_samples / params.rate_hz;
  EXPECT_NEAR(testing::Rms(gyro_end) / (params.gyro_random_walk * std::sqrt(t_s)), 1.0, 0.1)
      << "gyro bias spread after " << t_s << " s vs random_walk sqrt(t)";
  EXPECT_NEAR(testing::Rms(accel_end) / (accel_step * std::sqrt(k_samples)), 1.0, 0.1)
      << "accel bias spread after " << k_samples << " samples vs sigma_b sqrt(K)";
}

TEST(ImuSensorTest, TurnOnBiasIsDrawnOncePerRun) {
  ImuParams params;
  params.gyro_turn_on_bias_sigma = 0.01;
  params.accel_turn_on_bias_sigma = 0.05;
  std::vector<double> gyro0, accel0;
  for (uint64_t seed = 1; seed <= 1000; ++seed) {
    const ImuErrors e = Collect(params, ImuSite::kEndEffector, seed, 50);
    for (int i = 0; i < 3; ++i) {
      gyro0.push_back(e.gyro[i][0]);
      accel0.push_back(e.accel[i][0]);
      EXPECT_EQ(e.gyro[i][0], e.gyro[i][49]) << "turn-on bias must stay constant";
    }
  }
  EXPECT_NEAR(testing::Rms(gyro0) / 0.01, 1.0, 0.1) << "gyro turn-on bias spread";
  EXPECT_NEAR(testing::Rms(accel0) / 0.05, 1.0, 0.1) << "accel turn-on bias spread";
}

TEST(ImuSensorTest, StreamsAreSeededAndSeparatePerSite) {
  ImuParams params;
  params.gyro_noise_density = 0.004;
  params.gyro_turn_on_bias_sigma = 0.01;
  const ImuErrors a = Collect(params, ImuSite::kEndEffector, 9, 200);
  const ImuErrors b = Collect(params, ImuSite::kEndEffector, 9, 200);
  const ImuErrors c = Collect(params, ImuSite::kEndEffector, 10, 200);
  const ImuErrors d = Collect(params, ImuSite::kBody, 9, 200);
  EXPECT_EQ(a.gyro[0], b.gyro[0]) << "same seed must give the same noise";
  EXPECT_NE(a.gyro[0], c.gyro[0]) << "different seeds must differ";
  EXPECT_NE(a.gyro[0], d.gyro[0]) << "EE and body IMU must use different streams";
}

}  // namespace
}  // namespace tacsim::sensors
