#include "sensors/sensor_suite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rotation.h"
#include "synthetic_truth.h"

namespace tacsim::sensors {
namespace {

using testing::kPhysicsRateHz;

SensorParams NoisyParams() {
  SensorParams p;
  p.trackball.travel_noise_m_per_sqrtm = 1e-3;
  p.encoders.rotary_noise_counts = 0.7;
  p.encoders.pot_noise_lsb = 0.7;
  for (ImuParams* imu : {&p.ee_imu, &p.body_imu}) {
    imu->gyro_noise_density = 2e-3;
    imu->gyro_random_walk = 1e-4;
    imu->gyro_turn_on_bias_sigma = 1e-3;
    imu->accel_noise_density = 2e-3;
    imu->accel_random_walk = 1e-3;
    imu->accel_turn_on_bias_sigma = 1e-2;
  }
  p.mocap.position_noise_m = 5e-4;
  p.mocap.angle_noise_deg = 0.1;
  p.mocap.latency_s = 0.004;
  return p;
}

// a moving truth: the plate rolls on a wall, the arm swings, the body drifts
class MovingTruth {
 public:
  MovingTruth()
      : R_WP_(testing::PlateOnWall(0.1, 0.05)), ball0_(R_WP_, 0.0095), ball1_(R_WP_, 0.0065) {}

  const Truth& At(Tick tick) {
    const double t_s = 1e-3 * static_cast<double>(tick);
    if (tick > 0) {
      const Eigen::Vector3d v_W = ball0_.WorldVelocity(0.1 * std::cos(t_s), 0.05 * std::sin(t_s));
      ball0_.Step(v_W);
      ball1_.Step(v_W);
    }
    testing::SetTime(tick, &truth_);
    truth_.ball[0].q_PBall = ball0_.q_PBall();
    truth_.ball[1].q_PBall = ball1_.q_PBall();
    truth_.theta_rad = 0.2 * std::sin(0.5 * t_s);
    truth_.d_m = -0.01 * (1.0 - std::cos(0.3 * t_s));
    truth_.q_W_ee_imu = Eigen::Quaterniond(R_WP_);
    truth_.ee_imu_accel_mps2 = R_WP_.transpose() * Eigen::Vector3d(0, 0, kGravity_mps2);
    truth_.body_imu_accel_mps2 = Eigen::Vector3d(0, 0, kGravity_mps2);
    truth_.p_WB = Eigen::Vector3d(0.1 * t_s, 1.5, 1.8);
    truth_.q_WB = Eigen::Quaterniond(Rz(kPi + 0.01 * t_s));
    truth_.p_W_wall = Eigen::Vector3d(0, 2, 0);
    truth_.q_W_wall = Eigen::Quaterniond(Rz(kPi + 0.1));
    return truth_;
  }
  const testing::RollingBall& ball0() const { return ball0_; }

 private:
  Eigen::Matrix3d R_WP_;
  testing::RollingBall ball0_;
  testing::RollingBall ball1_;
  Truth truth_;
};

struct Counts {
  int trackball[2] = {0, 0};
  int joints = 0, ee_imu = 0, ee_attitude = 0, body_imu = 0, body_attitude = 0;
  int mocap_body = 0, mocap_wall = 0;
};

TEST(SensorSuiteTest, EveryStreamPublishesAtItsRate) {
  SensorSuite suite(SensorParams{}, kPhysicsRateHz, 1);
  MovingTruth motion;
  Counts n;
  const Tick ticks = 2000;  // 2 s
  for (Tick tick = 0; tick < ticks; ++tick) {
    suite.Update(motion.At(tick), tick);
    const SensorFlags& f = suite.updated();
    for (int i = 0; i < 2; ++i) {
      if (f.trackball[i]) {
        ++n.trackball[i];
        EXPECT_EQ(tick % 50, 0) << "trackball " << i << " publish tick";
        EXPECT_EQ(suite.latest().trackball[i].t_us, tick * 1000);
      }
    }
    if (f.joints) {
      ++n.joints;
      EXPECT_EQ(tick % 40, 0) << "joint publish tick";
    }
    if (f.ee_imu) {
      ++n.ee_imu;
      EXPECT_EQ(tick % 4, 0) << "EE IMU tick";
    }
    n.ee_attitude += f.ee_attitude;
    n.body_imu += f.body_imu;
    n.body_attitude += f.body_attitude;
    if (f.mocap_body) {
      EXPECT_EQ(suite.latest().mocap_body.t_us,
                static_cast<int64_t>(std::floor(n.mocap_body * 1e6 / 120.0 + 0.5)))
          << "mocap stamp k / 120 s";
      ++n.mocap_body;
    }
    n.mocap_wall += f.mocap_wall;
  }
  EXPECT_EQ(n.trackball[0], 40) << "X19 samples in 2 s";
  EXPECT_EQ(n.trackball[1], 40) << "X13 samples in 2 s";
  EXPECT_EQ(n.joints, 50) << "joint samples in 2 s";
  EXPECT_EQ(n.ee_imu, 500) << "EE IMU samples in 2 s";
  EXPECT_EQ(n.ee_attitude, 500) << "EE attitude samples in 2 s";
  EXPECT_EQ(n.body_imu, 1000) << "body IMU samples in 2 s (500 Hz default)";
  EXPECT_EQ(n.body_attitude, 1000) << "body attitude samples in 2 s";
  EXPECT_EQ(n.mocap_body, 240) << "mocap body samples in 2 s";
  EXPECT_EQ(n.mocap_wall, 240) << "mocap wall samples in 2 s";
  EXPECT_TRUE(suite.received().joints);
}

TEST(SensorSuiteTest, NoiseFreeOutputsMatchTheTruth) {
  SensorSuite suite(SensorParams{}, kPhysicsRateHz, 1);
  MovingTruth motion;
  suite.ZeroRotary(motion.At(0));
  for (Tick tick = 0; tick <= 10000; ++tick) suite.Update(motion.At(tick), tick);
  const double k_m = suite.trackball_sensor(0).meters_per_count();
  EXPECT_LE(std::abs(suite.latest().trackball[0].counts_x * k_m - motion.ball0().travel_P().x()),
            k_m)
      << "suite trackball x travel";
  EXPECT_LE(std::abs(suite.latest().trackball[0].counts_z * k_m - motion.ball0().travel_P().z()),
            k_m)
      << "suite trackball z travel";
  EXPECT_NEAR(suite.latest().ee_attitude.phi_rad, 0.05, 1e-6) << "EE phi of the plate on the wall";
  EXPECT_NEAR(suite.latest().joints.theta_rad, 0.2 * std::sin(5.0), 0.5 * 2 * kPi / 4096 + 1e-12)
      << "theta reading";
}

TEST(SensorSuiteTest, FaultInputsReachTheModels) {
  SensorSuite suite(SensorParams{}, kPhysicsRateHz, 1);
  MovingTruth motion;
  suite.ZeroRotary(motion.At(0));
  SensorFaults faults;
  faults.joints.rotary_read_failure = true;
  faults.ee_imu.phi_bias_rad = 0.02;
  faults.trackball[0].increment_scale = 0.0;
  faults.trackball[1].drop_sample = true;
  for (Tick tick = 0; tick <= 200; ++tick) {
    suite.Update(motion.At(tick), tick, faults);
    EXPECT_FALSE(suite.updated().trackball[1]) << "X13 samples dropped";
  }
  EXPECT_NEAR(suite.latest().joints.theta_rad * kRadToDeg, 14.59, 0.005) << "failed rotary read";
  EXPECT_NEAR(suite.latest().ee_attitude.phi_rad, 0.05 + 0.02, 1e-6) << "phi with the bias fault";
  EXPECT_EQ(suite.latest().trackball[0].counts_x, 0) << "all increments lost";
  EXPECT_FALSE(suite.received().trackball[1]);
}

std::vector<double> Record(uint64_t seed, SensorSuite* reuse = nullptr) {
  SensorSuite own(NoisyParams(), kPhysicsRateHz, seed);
  SensorSuite& suite = reuse ? *reuse : own;
  MovingTruth motion;
  std::vector<double> out;
  for (Tick tick = 0; tick < 3000; ++tick) {
    suite.Update(motion.At(tick), tick);
    const SensorReadings& r = suite.latest();
    const SensorFlags& f = suite.updated();
    if (f.trackball[0]) out.push_back(static_cast<double>(r.trackball[0].counts_x));
    if (f.trackball[1]) out.push_back(static_cast<double>(r.trackball[1].counts_z));
    if (f.joints) out.insert(out.end(), {r.joints.theta_rad, r.joints.d_m});
    if (f.ee_imu) out.insert(out.end(), {r.ee_imu.gyro_radps.x(), r.ee_imu.accel_mps2.z()});
    if (f.ee_attitude) out.push_back(r.ee_attitude.phi_rad);
    if (f.body_imu) out.push_back(r.body_imu.gyro_radps.y());
    if (f.mocap_body) out.push_back(r.mocap_body.p_W.x());
    if (f.mocap_wall) out.push_back(r.mocap_wall.q_W.z());
  }
  return out;
}

TEST(SensorSuiteTest, DeterministicPerSeed) {
  const std::vector<double> a = Record(1);
  EXPECT_EQ(a, Record(1)) << "same seed must give bit-identical samples";
  EXPECT_NE(a, Record(2)) << "different seeds must differ";
  SensorSuite suite(NoisyParams(), kPhysicsRateHz, 1);
  Record(1, &suite);
  suite.Reset();
  EXPECT_EQ(a, Record(1, &suite)) << "Reset must replay the run";
}

TEST(SensorSuiteTest, RejectsRatesThatDoNotDivideThePhysicsRate) {
  SensorParams params;
  params.encoders.rate_hz = 30.0;
  EXPECT_THROW(SensorSuite(params, kPhysicsRateHz, 1), std::invalid_argument);
  EXPECT_THROW(SensorSuite(SensorParams{}, 999, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tacsim::sensors
