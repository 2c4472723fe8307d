#include "sensors/mocap_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rotation.h"
#include "sensors/so3.h"
#include "synthetic_truth.h"

namespace tacsim::sensors {
namespace {

using testing::kPhysicsRateHz;

// body moving along a straight line at constant velocity and yawing at a constant rate, so the
// truth at any instant (not only at ticks) is known in closed form
constexpr double kVx = 0.3, kVy = -0.2, kVz = 0.1, kYawRate = 0.5;

Eigen::Vector3d PositionAt(double t_s) {
  return Eigen::Vector3d(1 + kVx * t_s, kVy * t_s, kVz * t_s);
}
Eigen::Quaterniond OrientationAt(double t_s) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(kYawRate * t_s, Eigen::Vector3d::UnitZ()));
}

Truth TruthAt(Tick tick) {
  Truth truth;
  testing::SetTime(tick, &truth);
  const double t_s = 1e-3 * static_cast<double>(tick);
  truth.p_WB = PositionAt(t_s);
  truth.q_WB = OrientationAt(t_s);
  truth.p_W_wall = Eigen::Vector3d(0, 2, 0);
  truth.q_W_wall = Eigen::Quaterniond(Rz(kPi + 0.2));
  return truth;
}

struct Delivery {
  Tick tick;
  MocapSample sample;
};

std::vector<Delivery> RunMocap(const MocapParams& params, MocapTarget target, uint64_t seed,
                               Tick ticks, int64_t physics_rate_hz = kPhysicsRateHz) {
  MocapSensor sensor(params, target, physics_rate_hz, seed);
  std::vector<Delivery> out;
  MocapSample sample;
  const int64_t dt_us = 1000000 / physics_rate_hz;
  for (Tick tick = 0; tick < ticks; ++tick) {
    Truth truth = TruthAt(0);
    const double t_s = 1e-6 * static_cast<double>(tick * dt_us);
    truth.t_us = tick * dt_us;
    truth.p_WB = PositionAt(t_s);
    truth.q_WB = OrientationAt(t_s);
    if (sensor.Update(truth, tick, &sample)) out.push_back({tick, sample});
  }
  return out;
}

TEST(MocapSensorTest, OneHundredTwentyHzAtOneKilohertz) {
  const MocapParams params;  // 120 Hz, no latency, no noise
  const std::vector<Delivery> d = RunMocap(params, MocapTarget::kBody, 1, 1000);
  ASSERT_EQ(d.size(), 120u) << "mocap samples in one second";
  for (size_t k = 0; k < d.size(); ++k) {
    const int64_t stamp_us = static_cast<int64_t>(std::floor(k * 1e6 / 120.0 + 0.5));
    EXPECT_EQ(d[k].sample.t_us, stamp_us) << "stamp of sample " << k << " = k / 120 s";
    EXPECT_EQ(d[k].tick, (stamp_us + 999) / 1000) << "visible at the first tick at/after stamp";
    const double t_s = 1e-6 * static_cast<double>(stamp_us);
    EXPECT_NEAR((d[k].sample.p_W - PositionAt(t_s)).norm(), 0.0, 1e-12)
        << "position at the stamp (interpolated between ticks)";
    EXPECT_NEAR(d[k].sample.q_W.angularDistance(OrientationAt(t_s)), 0.0, 1e-9)
        << "orientation at the stamp";
  }
  // long run: exactly 120 per second
  EXPECT_EQ(RunMocap(params, MocapTarget::kBody, 1, 100000).size(), 12000u)
      << "mocap samples in 100 s";
}

TEST(MocapSensorTest, LatencyDelaysVisibilityNotTheStamp) {
  MocapParams params;
  params.latency_s = 0.0255;
  const std::vector<Delivery> d = RunMocap(params, MocapTarget::kBody, 1, 2000);
  ASSERT_FALSE(d.empty());
  for (size_t k = 0; k < d.size(); ++k) {
    const int64_t stamp_us = static_cast<int64_t>(std::floor(k * 1e6 / 120.0 + 0.5));
    EXPECT_EQ(d[k].sample.t_us, stamp_us) << "stamp with latency";
    EXPECT_EQ(d[k].tick, (stamp_us + 25500 + 999) / 1000) << "visible at stamp + latency";
    EXPECT_NEAR((d[k].sample.p_W - PositionAt(1e-6 * stamp_us)).norm(), 0.0, 1e-12)
        << "position is the one at the stamp";
  }
  // frames stamped before 2 s - latency are delivered
  EXPECT_EQ(d.size(), 237u) << "deliveries within 2 s";
}

TEST(MocapSensorTest, WorksAtOtherPhysicsRates) {
  const MocapParams params;
  const std::vector<Delivery> d =
      RunMocap(params, MocapTarget::kBody, 1, 500, 500);  // 1 s at 500 Hz
  EXPECT_EQ(d.size(), 120u) << "mocap samples in one second at 500 Hz physics";
}

TEST(MocapSensorTest, WallPoseIsTheTruthWithoutNoise) {
  const std::vector<Delivery> d = RunMocap(MocapParams{}, MocapTarget::kWall, 1, 100);
  ASSERT_EQ(d.size(), 12u);
  const Truth truth = TruthAt(0);
  EXPECT_NEAR((d.back().sample.p_W - truth.p_W_wall).norm(), 0.0, 1e-15) << "wall position";
  EXPECT_NEAR(d.back().sample.q_W.angularDistance(truth.q_W_wall), 0.0, 1e-9) << "wall orientation";
}

TEST(MocapSensorTest, NoiseHasTheConfiguredSpread) {
  MocapParams params;
  params.position_noise_m = 0.002;
  params.angle_noise_deg = 0.5;
  const std::vector<Delivery> d = RunMocap(params, MocapTarget::kWall, 3, 50000);
  const Truth truth = TruthAt(0);
  std::vector<double> dp[3], dr[3];
  for (const Delivery& x : d) {
    const Eigen::Vector3d e_p = x.sample.p_W - truth.p_W_wall;
    const Eigen::Vector3d e_r = RotationVector(x.sample.q_W * truth.q_W_wall.conjugate());
    for (int i = 0; i < 3; ++i) {
      dp[i].push_back(e_p[i]);
      dr[i].push_back(e_r[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(testing::StdDev(dp[i]) / 0.002, 1.0, 0.1) << "position noise std, axis " << i;
    EXPECT_NEAR(testing::StdDev(dr[i]) / (0.5 * kDegToRad), 1.0, 0.1)
        << "angle noise std, axis " << i;
  }
}

TEST(MocapSensorTest, SeededAndSeparatePerBody) {
  MocapParams params;
  params.position_noise_m = 0.002;
  const auto a = RunMocap(params, MocapTarget::kBody, 5, 300);
  const auto b = RunMocap(params, MocapTarget::kBody, 5, 300);
  const auto c = RunMocap(params, MocapTarget::kBody, 6, 300);
  const auto w = RunMocap(params, MocapTarget::kWall, 5, 300);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.back().sample.p_W, b.back().sample.p_W) << "same seed must give the same noise";
  EXPECT_NE(a.back().sample.p_W, c.back().sample.p_W) << "different seeds must differ";
  const Eigen::Vector3d noise_a = a.back().sample.p_W - PositionAt(1e-6 * a.back().sample.t_us);
  const Eigen::Vector3d noise_w = w.back().sample.p_W - TruthAt(0).p_W_wall;
  EXPECT_GT((noise_a - noise_w).norm(), 1e-6) << "body and wall noise must be independent streams";
}

TEST(MocapSensorTest, DropLosesTheFrame) {
  MocapSensor sensor(MocapParams{}, MocapTarget::kBody, kPhysicsRateHz, 1);
  MocapSample sample;
  MocapFaults faults;
  faults.drop_sample = true;
  EXPECT_FALSE(sensor.Update(TruthAt(0), 0, &sample, faults)) << "dropped frame";
  for (Tick tick = 1; tick < 9; ++tick) EXPECT_FALSE(sensor.Update(TruthAt(tick), tick, &sample));
  ASSERT_TRUE(sensor.Update(TruthAt(9), 9, &sample));
  EXPECT_EQ(sample.t_us, 8333) << "next frame after the dropped one";
}

}  // namespace
}  // namespace tacsim::sensors
