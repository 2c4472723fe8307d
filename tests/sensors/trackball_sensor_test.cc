#include "sensors/trackball_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "core/rotation.h"
#include "synthetic_truth.h"

namespace tacsim::sensors {
namespace {

using testing::kDt_s;
using testing::kPhysicsRateHz;
using testing::RollingBall;

struct RollResult {
  TrackballSample last;
  Eigen::Vector3d travel_P_m = Eigen::Vector3d::Zero();
  int samples = 0;
};

// rolls ball `index` for `steps` ticks at plate velocity (vx_P, vz_P), then returns the newest
// sample and the true travel
RollResult Roll(TrackballSensor* sensor, const Eigen::Matrix3d& R_WP, double radius_m, double vx_P,
                double vz_P, int steps, double spin_radps = 0.0) {
  RollingBall ball(R_WP, radius_m);
  Truth truth;
  RollResult result;
  const int index = sensor->ball_index();
  for (Tick tick = 0; tick <= steps; ++tick) {
    if (tick > 0) ball.Step(ball.WorldVelocity(vx_P, vz_P), spin_radps);
    testing::SetTime(tick, &truth);
    truth.ball[index].q_PBall = ball.q_PBall();
    if (sensor->Update(truth, tick, &result.last)) ++result.samples;
  }
  result.travel_P_m = ball.travel_P();
  return result;
}

TEST(TrackballSensorTest, CountsMatchRolledDistanceInEveryDirectionAndWallAngle) {
  const TrackballParams params;
  const double k_m = kPi * params.ball_diameter_m / params.counts_per_rev;
  const double speed_mps = 0.1;
  const int steps = 10000;  // 1 m at 0.1 m/s
  const double directions_deg[] = {0.0, 90.0, 45.0, 180.0, -90.0, -135.0, 30.0};
  const double wall_yaws_deg[] = {0.0, 15.0, -10.0, 73.0};
  const double rolls_deg[] = {0.0, 20.0, -35.0, 90.0};
  for (double direction_deg : directions_deg) {
    for (double yaw_deg : wall_yaws_deg) {
      for (double roll_deg : rolls_deg) {
        TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
        const double a = direction_deg * kDegToRad;
        const Eigen::Matrix3d R_WP =
            testing::PlateOnWall(yaw_deg * kDegToRad, roll_deg * kDegToRad);
        // a spin about the wall normal must not be counted
        const RollResult r = Roll(&sensor, R_WP, 0.5 * params.ball_diameter_m,
                                  speed_mps * std::cos(a), speed_mps * std::sin(a), steps, 0.7);
        const double true_x_m = speed_mps * std::cos(a) * steps * kDt_s;
        const double true_z_m = speed_mps * std::sin(a) * steps * kDt_s;
        ASSERT_NEAR(r.travel_P_m.x(), true_x_m, 1e-9) << "synthetic truth is inconsistent";
        EXPECT_LE(std::abs(r.last.counts_x * k_m - true_x_m), k_m)
            << "trackball x error over 1 m > 1 count: direction " << direction_deg
            << " deg, wall yaw " << yaw_deg << " deg, plate roll " << roll_deg << " deg";
        EXPECT_LE(std::abs(r.last.counts_z * k_m - true_z_m), k_m)
            << "trackball z error over 1 m > 1 count: direction " << direction_deg
            << " deg, wall yaw " << yaw_deg << " deg, plate roll " << roll_deg << " deg";
      }
    }
  }
}

TEST(TrackballSensorTest, RandomPlateOrientationsDoNotMatter) {
  const TrackballParams params;
  const double k_m = kPi * params.ball_diameter_m / params.counts_per_rev;
  RandomStream rng(3, 0);
  for (int i = 0; i < 10; ++i) {
    // any plate attitude
    const Eigen::Quaterniond q(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
    const Eigen::Matrix3d R_WP = q.normalized().toRotationMatrix();
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, 0.5 * params.ball_diameter_m, 0.06, -0.08, 10000);
    EXPECT_LE(std::abs(r.last.counts_x * k_m - 0.6), k_m) << "trackball x error, orientation " << i;
    EXPECT_LE(std::abs(r.last.counts_z * k_m + 0.8), k_m) << "trackball z error, orientation " << i;
  }
}

TEST(TrackballSensorTest, SignsFollowTheOdometryAxes) {
  const TrackballParams params;
  const double r_m = 0.5 * params.ball_diameter_m;
  const Eigen::Matrix3d R_WP = testing::PlateOnWall(0.0, 0.0);
  {
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, r_m, 0.1, 0.0, 1000);
    EXPECT_GT(r.last.counts_x, 700) << "rolling along +x_O must give positive counts_x";
    EXPECT_EQ(r.last.counts_z, 0) << "rolling along +x_O must not count z";
  }
  {
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, r_m, 0.0, 0.1, 1000);
    EXPECT_GT(r.last.counts_z, 700) << "rolling along +z_O must give positive counts_z";
    EXPECT_EQ(r.last.counts_x, 0) << "rolling along +z_O must not count x";
  }
  {
    // the raw ball rotation: w_z < 0 means +x travel at the back of the ball
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    Truth truth;
    TrackballSample sample;
    sensor.Update(truth, 0, &sample);
    truth.ball[0].q_PBall = Eigen::Quaterniond(Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitZ()));
    sensor.Update(truth, 1, &sample);
    EXPECT_EQ(sensor.driver_counts_x(),
              std::llround(0.1 * r_m * params.counts_per_rev / (kPi * params.ball_diameter_m)))
        << "travel_x = -r dtheta_z";
  }
}

TEST(TrackballSensorTest, QuantisationDoesNotDriftOverSubCountMotion) {
  TrackballParams params;
  const double r_m = 0.5 * params.ball_diameter_m;
  const double counts_per_m = params.counts_per_rev / (kPi * params.ball_diameter_m);
  // sub-count motion per step, chosen off any simple fraction
  const double step_counts_x = 0.0137123;
  const double step_counts_z = -0.0071517;
  const Eigen::Vector3d w_P(step_counts_z / counts_per_m / r_m / kDt_s, 0.0,
                            -step_counts_x / counts_per_m / r_m / kDt_s);
  TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
  Truth truth;
  TrackballSample sample;
  double worst = 0.0;
  const int steps = 100000;
  for (Tick tick = 0; tick <= steps; ++tick) {
    // orientation from the closed form exp(w t), not from a product of steps
    const double angle = w_P.norm() * kDt_s * static_cast<double>(tick);
    truth.ball[0].q_PBall = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_P.normalized()));
    if (sensor.Update(truth, tick, &sample)) {
      const double expected_x = step_counts_x * static_cast<double>(tick);
      const double expected_z = step_counts_z * static_cast<double>(tick);
      worst = std::max(worst, std::abs(sample.counts_x - expected_x));
      worst = std::max(worst, std::abs(sample.counts_z - expected_z));
    }
  }
  EXPECT_LE(worst, 0.5 + 1e-6) << "quantisation error (counts) drifted beyond half a count over "
                               << steps << " steps";
  EXPECT_EQ(sample.counts_x, std::llround(step_counts_x * steps)) << "final counts_x";
  EXPECT_EQ(sample.counts_z, std::llround(step_counts_z * steps)) << "final counts_z";
}

TEST(TrackballSensorTest, PublishesCumulativeCountsAtTheDriverRate) {
  const TrackballParams params;  // 20 Hz at 1 kHz: every 50 ticks
  TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
  EXPECT_EQ(sensor.rate().period_ticks, 50);
  Truth truth;
  TrackballSample sample;
  std::vector<Tick> ticks;
  const int periods = 37;
  for (Tick tick = 0; tick < periods * 50; ++tick) {
    if (sensor.Update(truth, tick, &sample)) {
      ticks.push_back(tick);
      EXPECT_EQ(sample.t_us, tick * 1000) << "trackball sample stamp";
    }
  }
  ASSERT_EQ(ticks.size(), static_cast<size_t>(periods)) << "trackball samples in N periods";
  for (int k = 0; k < periods; ++k) EXPECT_EQ(ticks[k], 50 * k) << "trackball publish tick";
}

TEST(TrackballSensorTest, SecondBallUsesItsOwnDiameterAndResolution) {
  const TrackballParams params;  // X13: 13 mm, 300 counts/rev
  const double k_m = kPi * params.second_ball_diameter_m / params.second_counts_per_rev;
  TrackballSensor sensor(params, 1, kPhysicsRateHz, 1);
  const RollResult r = Roll(&sensor, testing::PlateOnWall(0.2, 0.1),
                            0.5 * params.second_ball_diameter_m, -0.08, 0.06, 10000);
  EXPECT_LE(std::abs(r.last.counts_x * k_m + 0.8), k_m) << "second ball x error > 1 count";
  EXPECT_LE(std::abs(r.last.counts_z * k_m - 0.6), k_m) << "second ball z error > 1 count";
  EXPECT_NEAR(sensor.meters_per_count(), k_m, 1e-15) << "second ball scale";
}

TEST(TrackballSensorTest, MaxSpeedSaturatesTheCounts) {
  TrackballParams params;
  params.max_speed_mps = 0.5;
  const double k_m = kPi * params.ball_diameter_m / params.counts_per_rev;
  const double r_m = 0.5 * params.ball_diameter_m;
  const Eigen::Matrix3d R_WP = testing::PlateOnWall(0.0, 0.0);
  {
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, r_m, 0.6, 0.8, 1000);  // 1 m/s for 1 s
    // scaled to the limit along the true direction
    EXPECT_LE(std::abs(r.last.counts_x * k_m - 0.3), k_m) << "saturated x travel";
    EXPECT_LE(std::abs(r.last.counts_z * k_m - 0.4), k_m) << "saturated z travel";
  }
  {
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, r_m, 0.4, 0.0, 1000);  // below the limit
    EXPECT_LE(std::abs(r.last.counts_x * k_m - 0.4), k_m) << "unsaturated travel must be exact";
  }
}

TEST(TrackballSensorTest, PacketClampLosesCountsBeyond127PerPacket) {
  TrackballParams params;
  params.packet_clamp = true;  // 125 Hz packets: every 8 ticks
  const double counts_per_m = params.counts_per_rev / (kPi * params.ball_diameter_m);
  const double r_m = 0.5 * params.ball_diameter_m;
  const Eigen::Matrix3d R_WP = testing::PlateOnWall(0.0, 0.0);
  // 25 counts per tick = 200 per packet: each packet is clamped to 127
  const double speed_mps = 25.0 / counts_per_m / kDt_s;
  for (const double sign : {1.0, -1.0}) {
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, r_m, sign * speed_mps, 0.0, 1000);
    // packets at ticks 8, 16, ..., 1000 each carry 200 counts
    EXPECT_EQ(r.last.counts_x, static_cast<int64_t>(sign * 125 * 127))
        << "clamped cumulative counts (sign " << sign << ")";
    EXPECT_NEAR(static_cast<double>(sensor.clamp_lost_counts()), 125 * (200 - 127), 1.0)
        << "counts lost to the clamp";
  }
  {
    // the same motion without the clamp is counted in full
    params.packet_clamp = false;
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, r_m, speed_mps, 0.0, 1000);
    EXPECT_NEAR(static_cast<double>(r.last.counts_x), 25000.0, 1.0) << "unclamped counts";
  }
  {
    // below the clamp nothing is lost
    params.packet_clamp = true;
    TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
    const RollResult r = Roll(&sensor, R_WP, r_m, 0.5 * speed_mps, 0.0, 1000);
    EXPECT_NEAR(static_cast<double>(r.last.counts_x), 12500.0, 1.0) << "counts below the clamp";
    EXPECT_EQ(sensor.clamp_lost_counts(), 0) << "no counts may be lost below the clamp";
  }
}

TEST(TrackballSensorTest, FaultHookScalesIncrementsAndDropsSamples) {
  const TrackballParams params;
  const double counts_per_m = params.counts_per_rev / (kPi * params.ball_diameter_m);
  RollingBall ball(testing::PlateOnWall(0.0, 0.0), 0.5 * params.ball_diameter_m);
  TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
  Truth truth;
  TrackballSample sample;
  int published = 0;
  bool dropped_one = false;
  for (Tick tick = 0; tick <= 1000; ++tick) {
    if (tick > 0) ball.Step(ball.WorldVelocity(0.1, 0.0));
    truth.ball[0].q_PBall = ball.q_PBall();
    TrackballFaults faults;
    faults.increment_scale = (tick % 2 == 0) ? 0.0 : 1.0;  // every other increment lost
    faults.drop_sample = tick == 500;
    if (sensor.Update(truth, tick, &sample, faults)) {
      ++published;
      EXPECT_NE(tick, 500) << "a dropped sample must not be published";
    } else if (tick == 500) {
      dropped_one = true;
    }
  }
  EXPECT_TRUE(dropped_one);
  EXPECT_EQ(published, 20) << "21 publish ticks minus one dropped";
  EXPECT_NEAR(static_cast<double>(sample.counts_x), 0.5 * 0.1 * counts_per_m, 1.0)
      << "half of the increments lost (not carried)";
}

TEST(TrackballSensorTest, ZeroCountsRestartsTheCumulativeCounts) {
  const TrackballParams params;
  RollingBall ball(testing::PlateOnWall(0.0, 0.0), 0.5 * params.ball_diameter_m);
  TrackballSensor sensor(params, 0, kPhysicsRateHz, 1);
  Truth truth;
  TrackballSample sample;
  for (Tick tick = 0; tick <= 2000; ++tick) {
    if (tick > 0) ball.Step(ball.WorldVelocity(0.05, 0.0));
    if (tick == 1000) sensor.ZeroCounts();
    truth.ball[0].q_PBall = ball.q_PBall();
    sensor.Update(truth, tick, &sample);
  }
  const double expected = 0.05 * params.counts_per_rev / (kPi * params.ball_diameter_m);
  EXPECT_NEAR(static_cast<double>(sample.counts_x), expected, 1.0) << "counts after setZero";
}

TEST(TrackballSensorTest, TravelNoiseIsSeededAndHasTheConfiguredSpread) {
  TrackballParams params;
  params.travel_noise_m_per_sqrtm = 1e-3;
  const double k_m = kPi * params.ball_diameter_m / params.counts_per_rev;
  const Eigen::Matrix3d R_WP = testing::PlateOnWall(0.0, 0.0);
  const double r_m = 0.5 * params.ball_diameter_m;
  std::vector<double> errors_m;
  for (uint64_t seed = 1; seed <= 400; ++seed) {
    TrackballSensor sensor(params, 0, kPhysicsRateHz, seed);
    const RollResult r = Roll(&sensor, R_WP, r_m, 0.1, 0.0, 10000);  // 1 m
    errors_m.push_back(r.last.counts_x * k_m - 1.0);
    errors_m.push_back(r.last.counts_z * k_m);
  }
  const double spread_m = testing::Rms(errors_m);
  EXPECT_NEAR(spread_m / 1e-3, 1.0, 0.1) << "travel noise after 1 m (1 sigma) vs parameter";

  TrackballSensor a(params, 0, kPhysicsRateHz, 7);
  TrackballSensor b(params, 0, kPhysicsRateHz, 7);
  TrackballSensor c(params, 0, kPhysicsRateHz, 8);
  const RollResult ra = Roll(&a, R_WP, r_m, 0.1, 0.0, 3000);
  const RollResult rb = Roll(&b, R_WP, r_m, 0.1, 0.0, 3000);
  const RollResult rc = Roll(&c, R_WP, r_m, 0.1, 0.0, 3000);
  EXPECT_EQ(ra.last.counts_x, rb.last.counts_x) << "same seed must give the same counts";
  EXPECT_EQ(ra.last.counts_z, rb.last.counts_z) << "same seed must give the same counts";
  EXPECT_TRUE(ra.last.counts_x != rc.last.counts_x || ra.last.counts_z != rc.last.counts_z)
      << "different seeds must differ";
  // Reset replays the same stream
  a.Reset();
  const RollResult ra2 = Roll(&a, R_WP, r_m, 0.1, 0.0, 3000);
  EXPECT_EQ(ra.last.counts_x, ra2.last.counts_x) << "Reset must replay the stream";
}

TEST(TrackballSensorTest, RejectsRatesThatDoNotDivideThePhysicsRate) {
  TrackballParams params;
  params.rate_hz = 30.0;
  EXPECT_THROW(TrackballSensor(params, 0, kPhysicsRateHz, 1), std::invalid_argument);
  params.rate_hz = 20.0;
  EXPECT_THROW(TrackballSensor(params, 2, kPhysicsRateHz, 1), std::invalid_argument);
  params.packet_clamp = true;
  params.packet_rate_hz = 300.0;
  EXPECT_THROW(TrackballSensor(params, 0, kPhysicsRateHz, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tacsim::sensors
