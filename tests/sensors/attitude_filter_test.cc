#include "sensors/attitude_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "sensors/imu_sensor.h"
#include "synthetic_truth.h"

namespace tacsim::sensors {
namespace {

using testing::kPhysicsRateHz;

ImuSample RestingSample(const Eigen::Matrix3d& R_WI, int64_t t_us,
                        const Eigen::Vector3d& gyro = Eigen::Vector3d::Zero()) {
  ImuSample s;
  s.t_us = t_us;
  s.gyro_radps = gyro;
  s.accel_mps2 = R_WI.transpose() * Eigen::Vector3d(0, 0, kGravity_mps2);
  return s;
}

TEST(GravityAnglesTest, PureRotationsAndSigns) {
  for (const double deg : {10.0, -10.0, 45.0, -80.0, 135.0}) {
    const double a = deg * kDegToRad;
    const GravityAngles about_y = GravityAnglesOf(Eigen::Quaterniond(Ry(a)));
    EXPECT_NEAR(about_y.phi_rad, a, 1e-12) << "phi of R_WI = Ry(" << deg << " deg)";
    EXPECT_NEAR(about_y.theta_rad, 0.0, 1e-12) << "theta of R_WI = Ry(" << deg << " deg)";
    if (std::abs(deg) < 90.0) {
      const GravityAngles about_x = GravityAnglesOf(Eigen::Quaterniond(Rx(a)));
      EXPECT_NEAR(about_x.theta_rad, a, 1e-12) << "theta of R_WI = Rx(" << deg << " deg)";
      EXPECT_NEAR(about_x.phi_rad, 0.0, 1e-12) << "phi of R_WI = Rx(" << deg << " deg)";
    }
  }
}

TEST(GravityAnglesTest, ExactForYawTiltRollAndIndependentOfHeading) {
  for (const double psi_deg : {0.0, 170.0, -100.0, 33.0}) {
    for (const double theta_deg : {-20.0, 0.0, 7.0}) {
      for (const double phi_deg : {-150.0, -10.0, 0.0, 10.0, 60.0}) {
        const Eigen::Matrix3d R_WI =
            Rz(psi_deg * kDegToRad) * Rx(theta_deg * kDegToRad) * Ry(phi_deg * kDegToRad);
        const GravityAngles g = GravityAnglesOf(Eigen::Quaterniond(R_WI));
        EXPECT_NEAR(g.phi_rad * kRadToDeg, phi_deg, 1e-9)
            << "phi for psi " << psi_deg << ", theta " << theta_deg;
        EXPECT_NEAR(g.theta_rad * kRadToDeg, theta_deg, 1e-9)
            << "theta for psi " << psi_deg << ", phi " << phi_deg;
      }
    }
  }
}

TEST(GravityAnglesTest, PhiBiasRotatesAboutTheSensorY) {
  AttitudeSample s;
  s.q_WI = Eigen::Quaterniond(Rz(2.0) * Rx(0.05) * Ry(0.1));
  ApplyPhiBias(0.02, &s);
  EXPECT_NEAR(s.phi_rad, 0.12, 1e-12) << "phi after a +0.02 rad bias";
  EXPECT_NEAR(s.theta_rad, 0.05, 1e-12) << "theta must not change";
}

TEST(AttitudeFilterTest, InitialisesFromTheFirstAccelerometerSample) {
  AttitudeFilter filter(0.02, 0.0);
  AttitudeSample out;
  ImuSample zero;  // no gravity yet: no output
  EXPECT_FALSE(filter.Update(zero, &out));
  const Eigen::Matrix3d R_WI = testing::PlateOnWall(0.2, 10.0 * kDegToRad);
  ASSERT_TRUE(filter.Update(RestingSample(R_WI, 4000), &out));
  EXPECT_EQ(out.t_us, 4000);
  EXPECT_NEAR(out.phi_rad * kRadToDeg, 10.0, 1e-9) << "phi right after initialisation";
  EXPECT_NEAR(out.theta_rad, 0.0, 1e-9) << "theta right after initialisation";
  const Eigen::Vector3d up_I = out.q_WI.conjugate() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((up_I - R_WI.transpose().col(2)).norm(), 0.0, 1e-12) << "initial up direction";
}

TEST(AttitudeFilterTest, IgnoresFreeFallSamplesWhenInitialising) {
  // at t = 0 the vehicle settles onto its feet: the accelerometer reads only noise
  AttitudeFilter filter(0.02, 0.0);
  AttitudeSample out;
  ImuSample free_fall;
  free_fall.accel_mps2 = Eigen::Vector3d(0.03, -0.02, 0.01);
  EXPECT_FALSE(filter.Update(free_fall, &out)) << "initialised from a free-fall sample";
  const Eigen::Matrix3d R_WI = testing::PlateOnWall(0.2, 10.0 * kDegToRad);
  ASSERT_TRUE(filter.Update(RestingSample(R_WI, 4000), &out));
  EXPECT_NEAR(out.phi_rad * kRadToDeg, 10.0, 1e-9) << "phi after a free-fall start";
}

TEST(AttitudeFilterTest, TracksARotationThroughTheGyro) {
  AttitudeFilter filter(0.02, 0.0);
  AttitudeSample out;
  const Eigen::Matrix3d R_WS = testing::PlateOnWall(0.26, 0.0);
  // plate rotates about its own y axis from +10 deg to -10 deg in 2 s, then holds
  const double rate_radps = -20.0 * kDegToRad / 2.0;
  double worst_deg = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t_s = k * 0.004;
    const double phi = 10.0 * kDegToRad + rate_radps * std::min(t_s, 2.0);
    // the gyro sample covers the interval that ends at it
    const Eigen::Vector3d gyro(0, k <= 500 ? rate_radps : 0.0, 0);
    ASSERT_TRUE(filter.Update(RestingSample(R_WS * Ry(phi), k * 4000, gyro), &out));
    worst_deg = std::max(worst_deg, std::abs(out.phi_rad - phi) * kRadToDeg);
  }
  EXPECT_LT(worst_deg, 0.05) << "phi tracking error [deg]";
  EXPECT_NEAR(out.phi_rad * kRadToDeg, -10.0, 0.05) << "final phi [deg]";
}

TEST(AttitudeFilterTest, ConvergesToTheAccelerometerTilt) {
  // started level, then the sensor sits at Ry(10 deg) without the gyro seeing the rotation
  AttitudeFilter filter(0.5, 0.0);
  AttitudeSample out;
  ASSERT_TRUE(filter.Update(RestingSample(Eigen::Matrix3d::Identity(), 0), &out));
  const Eigen::Matrix3d R_WI = Ry(10.0 * kDegToRad);
  for (int k = 1; k <= 250 * 20; ++k) filter.Update(RestingSample(R_WI, k * 4000), &out);
  // 20 s = 10 time constants: 10 deg * e^-10
  EXPECT_NEAR(out.phi_rad * kRadToDeg, 10.0, 0.01) << "phi after 10 filter time constants";
}

TEST(AttitudeFilterTest, IntegralGainRemovesAGyroBias) {
  const double bias_radps = 0.01;
  const double kp = 0.5;
  for (const double ki : {0.0, kp * kp / 4.0}) {
    AttitudeFilter filter(kp, ki);
    AttitudeSample out;
    const Eigen::Matrix3d R_WI = testing::PlateOnWall(0.0, -10.0 * kDegToRad);
    for (int k = 0; k <= 250 * 120; ++k) {
      filter.Update(RestingSample(R_WI, k * 4000, Eigen::Vector3d(0, bias_radps, 0)), &out);
    }
    const double error_rad = out.phi_rad - (-10.0 * kDegToRad);
    if (ki == 0.0) {
      // proportional only: steady-state error b / Kp
      EXPECT_NEAR(error_rad / (bias_radps / kp), 1.0, 0.1) << "steady-state phi error / (b/Kp)";
    } else {
      EXPECT_NEAR(error_rad * kRadToDeg, 0.0, 0.01) << "phi error with the bias integrator [deg]";
      EXPECT_NEAR(filter.gyro_bias_estimate_radps().y(), bias_radps, 1e-4) << "gyro-bias estimate";
    }
  }
}

TEST(AttitudeFilterTest, PhiSignOfThePlateRotatedAboutItsY) {
  for (const double wall_yaw_deg : {0.0, 15.0, -10.0}) {
    for (const double phi_deg : {10.0, -10.0}) {
      const Eigen::Matrix3d R_WI =
          testing::PlateOnWall(wall_yaw_deg * kDegToRad, phi_deg * kDegToRad);
      Truth truth = testing::RestingTruth(R_WI);
      ImuParams params;
      params.gyro_noise_density = 2e-4;
      params.accel_noise_density = 5e-4;
      ImuSensor imu(params, ImuSite::kEndEffector, kPhysicsRateHz, 4);
      AttitudeFilter filter(params);
      ImuSample sample;
      AttitudeSample attitude;
      for (Tick tick = 0; tick < 10000; ++tick) {
        testing::SetTime(tick, &truth);
        if (imu.Update(truth, tick, &sample)) filter.Update(sample, &attitude);
      }
      EXPECT_NEAR(attitude.phi_rad * kRadToDeg, phi_deg, 0.3)
          << "phi of the plate rotated about its y axis, wall yaw " << wall_yaw_deg;
      EXPECT_NEAR(attitude.theta_rad * kRadToDeg, 0.0, 0.3) << "theta on a vertical wall";
      const Eigen::Vector3d up_est_I = attitude.q_WI.conjugate() * Eigen::Vector3d::UnitZ();
      EXPECT_LT(std::acos(std::min(1.0, up_est_I.dot(R_WI.transpose().col(2)))) * kRadToDeg, 0.3)
          << "estimated up direction error [deg]";
    }
  }
}

}  // namespace
}  // namespace tacsim::sensors
