// The tactile-inertial filter on synthetic inputs with known answers: a known trajectory in the
// wall frame, the body IMU's specific force computed from it exactly (plus a chosen bias), the
// attitude filter's output with a chosen heading offset, and position fixes at their own rates,
// delays and jitter.

#include "estimator/tactile_inertial_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>

#include "core/rotation.h"

namespace tacsim::estimator {
namespace {

constexpr double kG = 9.81;
constexpr int64_t kImuPeriodUs = 2000;  // 500 Hz

// A body trajectory in S with its acceleration (S = W up to the wall yaw).
struct Trajectory {
  std::function<Eigen::Vector3d(double)> p_SB;
  std::function<Eigen::Vector3d(double)> v_SB;
  std::function<Eigen::Vector3d(double)> a_SB;
};

Trajectory ConstantVelocity(const Eigen::Vector3d& p0, const Eigen::Vector3d& v) {
  return {[=](double t) { return Eigen::Vector3d(p0 + v * t); }, [=](double) { return v; },
          [](double) { return Eigen::Vector3d::Zero(); }};
}

// p = p0 + A sin(w t) on x and z
Trajectory Sine(const Eigen::Vector3d& p0, double amplitude_m, double omega) {
  const Eigen::Vector3d axes(1.0, 0.0, 1.0);
  return {
      [=](double t) { return Eigen::Vector3d(p0 + axes * amplitude_m * std::sin(omega * t)); },
      [=](double t) { return Eigen::Vector3d(axes * amplitude_m * omega * std::cos(omega * t)); },
      [=](double t) {
        return Eigen::Vector3d(-axes * amplitude_m * omega * omega * std::sin(omega * t));
      }};
}

// Drives a filter with exact IMU samples of a trajectory; the body is level, its yaw yaw_WB
// (= the wall frame's yaw R_WS when it faces the wall: gamma_SB = 0).
class FilterRig {
 public:
  FilterRig(const TactileInertialParams& params, const Trajectory& trajectory,
            double wall_yaw_rad = 0.3, double yaw_WB_rad = 0.3)
      : filter_(params, EeGeometry{}),
        trajectory_(trajectory),
        wall_yaw_rad_(wall_yaw_rad),
        yaw_WB_rad_(yaw_WB_rad) {
    wall_.yaw_WS_rad = wall_yaw_rad;
    wall_.p_WO_c = Eigen::Vector3d(1.0, 2.0, 1.5);
  }

  Eigen::Matrix3d R_WS() const { return Rz(wall_yaw_rad_); }
  Eigen::Vector3d p_WB_true(double t) const { return wall_.p_WO_c + R_WS() * trajectory_.p_SB(t); }
  // what the attitude filter reports: the true attitude with its own heading
  AttitudeSample Attitude(int64_t t_us) const {
    AttitudeSample a;
    a.t_us = t_us;
    const double t = 1e-6 * static_cast<double>(t_us);
    a.q_WI = Eigen::Quaterniond(
        Rz(yaw_WB_rad_ - attitude_heading_offset_rad_ - attitude_heading_drift_radps_ * t));
    return a;
  }

  void Start() {
    InitialBodyState body;
    body.p_WB = p_WB_true(0.0);
    body.v_WB_W = R_WS() * trajectory_.v_SB(0.0);
    body.q_WB = Eigen::Quaterniond(Rz(yaw_WB_rad_));
    filter_.Start(wall_, body, Attitude(0));
  }

  // one IMU step to t_us (+ a bias in the body's axes)
  void Imu(int64_t t_us) {
    const double t = 1e-6 * static_cast<double>(t_us);
    const Eigen::Vector3d a_W = R_WS() * trajectory_.a_SB(t);
    ImuSample imu;
    imu.t_us = t_us;
    imu.accel_mps2 =
        Rz(yaw_WB_rad_).transpose() * (a_W + kG * Eigen::Vector3d::UnitZ()) + accel_bias_B_mps2_;
    filter_.OnImu(imu, Attitude(t_us));
  }

  TactileInertialFilter filter_;
  Trajectory trajectory_;
  WallFrameInW wall_;
  double wall_yaw_rad_;
  double yaw_WB_rad_;
  double attitude_heading_offset_rad_ = 0.0;
  double attitude_heading_drift_radps_ = 0.0;
  Eigen::Vector3d accel_bias_B_mps2_ = Eigen::Vector3d::Zero();
};

struct Fix {
  int64_t t_meas_us;
  int64_t t_deliver_us;
};

// Runs duration_s with wall fixes every fix_period_us measured at t and delivered delay_us
// later (stamped `stamp_with_delivery` ? delivery time : measurement time); returns the RMS
// position error over the second half.
double RunWithDelayedFixes(FilterRig* rig, double duration_s, int64_t fix_period_us,
                           int64_t delay_us, bool stamp_with_delivery,
                           const std::function<int64_t(int)>& jitter_us = nullptr) {
  rig->Start();
  std::deque<Fix> pending;
  int64_t next_fix_us = fix_period_us;
  int fix_index = 0;
  double squares = 0.0;
  int n = 0;
  const int64_t end_us = static_cast<int64_t>(duration_s * 1e6);
  for (int64_t t = kImuPeriodUs; t <= end_us; t += kImuPeriodUs) {
    rig->Imu(t);
    if (t >= next_fix_us) {
      pending.push_back({t, t + delay_us});
      next_fix_us += fix_period_us + (jitter_us ? jitter_us(fix_index) : 0);
      ++fix_index;
    }
    while (!pending.empty() && pending.front().t_deliver_us <= t) {
      const Fix fix = pending.front();
      pending.pop_front();
      const double t_meas = 1e-6 * static_cast<double>(fix.t_meas_us);
      rig->filter_.OnWallFix(stamp_with_delivery ? fix.t_deliver_us : fix.t_meas_us,
                             rig->trajectory_.p_SB(t_meas));
    }
    if (t > end_us / 2) {
      const Eigen::Vector3d error =
          rig->filter_.estimate().p_WB - rig->p_WB_true(1e-6 * static_cast<double>(t));
      // y is not fixed here: only the wall-plane axes
      const Eigen::Vector3d error_S = rig->R_WS().transpose() * error;
      squares += error_S.x() * error_S.x() + error_S.z() * error_S.z();
      ++n;
    }
  }
  return std::sqrt(squares / n);
}

TEST(TactileInertialFilterTest, StartsAtTheMocapStateInTheWallFrame) {
  TactileInertialParams params;
  FilterRig rig(params, ConstantVelocity({0.1, 0.46, -0.1}, {0.1, 0.0, 0.0}));
  rig.attitude_heading_offset_rad_ = 0.5;  // the attitude filter's heading is its own
  rig.Start();
  const InertialEstimate& e = rig.filter_.estimate();
  EXPECT_TRUE(e.valid);
  EXPECT_LT((e.p_SB - Eigen::Vector3d(0.1, 0.46, -0.1)).norm(), 1e-12) << "p_SB at t_c";
  EXPECT_LT((e.p_WB - rig.p_WB_true(0.0)).norm(), 1e-12) << "p_WB at t_c";
  EXPECT_LT((e.v_SB_S - Eigen::Vector3d(0.1, 0.0, 0.0)).norm(), 1e-12) << "v_SB at t_c";
  EXPECT_NEAR(e.psi_offset_rad, 0.5, 1e-12) << "heading offset latched from mocap";
  EXPECT_NEAR(YawOf(e.q_WB.toRotationMatrix()), 0.3, 1e-12) << "yaw_WB at t_c";
}

TEST(TactileInertialFilterTest, ExactImuAloneFollowsTheTrajectory) {
  TactileInertialParams params;
  FilterRig rig(params, Sine({0.0, 0.46, 0.0}, 0.05, 2.0));
  rig.Start();
  for (int64_t t = kImuPeriodUs; t <= 3'000'000; t += kImuPeriodUs) rig.Imu(t);
  // the prediction integrates the interval's acceleration at its start: O(dt) per step
  EXPECT_LT((rig.filter_.estimate().p_WB - rig.p_WB_true(3.0)).norm(), 2e-3)
      << "dead reckoning of an exact IMU over 3 s [m]";
}

TEST(TactileInertialFilterTest, DelayedFixesStampedWithTheirMeasurementTimeBiasNothing) {
  TactileInertialParams params;
  const Trajectory line = ConstantVelocity({0.0, 0.46, 0.0}, {0.1, 0.0, 0.05});
  FilterRig stamped(params, line);
  const double rms_stamped = RunWithDelayedFixes(&stamped, 10.0, 50'000, 80'000, false);
  EXPECT_LT(rms_stamped, 0.3e-3) << "wall-plane RMS error with 80 ms delayed fixes [m]";
  // the same fixes taken as current lag the truth by delay x speed (~9 mm): the test can tell
  FilterRig late(params, line);
  const double rms_late = RunWithDelayedFixes(&late, 10.0, 50'000, 80'000, true);
  EXPECT_GT(rms_late, 5e-3) << "fixes stamped with the delivery time must show the lag [m]";
}

TEST(TactileInertialFilterTest, IrregularFixRateAgainstTheImuRateStillTracks) {
  TactileInertialParams params;
  FilterRig rig(params, Sine({0.0, 0.46, 0.0}, 0.05, 1.5));
  // 20 Hz with +-12 ms jitter (not a multiple of the IMU period) and 30 ms delay
  const auto jitter = [](int k) { return static_cast<int64_t>(((k * 7919) % 25 - 12) * 1000); };
  const double rms = RunWithDelayedFixes(&rig, 12.0, 50'000, 30'000, false, jitter);
  EXPECT_LT(rms, 0.5e-3) << "wall-plane RMS error of a 5 cm sine, jittered 20 Hz fixes [m]";
}

TEST(TactileInertialFilterTest, EstimatesAConstantAccelerometerBiasAndHoldsWithIt) {
  TactileInertialParams params;
  FilterRig rig(params, ConstantVelocity({0.0, 0.46, 0.0}, Eigen::Vector3d::Zero()), 0.0, 0.0);
  rig.accel_bias_B_mps2_ = Eigen::Vector3d(0.0, 0.0, 0.08);  // body z = S z (level)
  RunWithDelayedFixes(&rig, 20.0, 50'000, 0, false);
  const double bias_z = rig.filter_.estimate().accel_bias_S.z();
  EXPECT_NEAR(bias_z, 0.08, 0.008) << "estimated accelerometer bias along z_S [m/s^2]";
  // then 2 s on the IMU alone: the drift of the residual bias, not of 0.08 (16 cm)
  for (int64_t t = 20'000'000 + kImuPeriodUs; t <= 22'000'000; t += kImuPeriodUs) rig.Imu(t);
  const double drift_m = std::abs(rig.filter_.estimate().p_SB.z() - 0.0);
  EXPECT_LT(drift_m, 0.02) << "z drift after 2 s without fixes, bias estimated [m]";
  EXPECT_EQ(rig.filter_.FixAgeMicros(22'000'000), 2'000'000) << "fix age after the hold [us]";
}

TEST(TactileInertialFilterTest, JointsFixTheNormalAndTheHeadingAndRejectAFailedServoRead) {
  TactileInertialParams params;
  params.yaw_time_constant_s = 0.5;
  const EeGeometry geometry;
  const double d_m = -0.003, theta_rad = 3.0 * kDegToRad;
  // body yaw = wall-frame yaw - theta (the plate flat on the wall); the TCP at y_S = 0
  const double wall_yaw = 0.2;
  const double yaw_WB = wall_yaw - theta_rad;
  const Eigen::Matrix3d R_SB = Rz(yaw_WB - wall_yaw);
  const double y_SB = -(R_SB * TcpInBody(geometry, d_m, theta_rad)).y();
  // the filter starts 5 mm off the normal position the joints give: they must pull it there
  FilterRig rig(params, ConstantVelocity({0.0, y_SB + 0.005, 0.0}, Eigen::Vector3d::Zero()),
                wall_yaw, yaw_WB);
  rig.attitude_heading_drift_radps_ = 0.2 * kDegToRad;  // the attitude filter's heading drifts
  rig.Start();
  JointSample joints;
  joints.d_m = d_m;
  joints.theta_rad = theta_rad;
  for (int64_t t = kImuPeriodUs; t <= 10'000'000; t += kImuPeriodUs) {
    rig.Imu(t);
    if (t % 40'000 == 0) {  // 25 Hz
      joints.t_us = t;
      // one failed servo read (raw 0 -> theta + 14.59 deg) at 5 s
      joints.theta_rad = t == 5'000'000 ? theta_rad + 14.59 * kDegToRad : theta_rad;
      rig.filter_.OnJointsInContact(joints);
    }
  }
  const InertialEstimate& e = rig.filter_.estimate();
  EXPECT_NEAR(e.p_SB.y(), y_SB, 0.5e-3) << "y_SB from d and theta [m]";
  // the drift of 0.2 deg/s is corrected with a 0.5 s time constant: lag ~0.1 deg
  EXPECT_NEAR(WrapAngle(YawOf(e.q_WB.toRotationMatrix()) - yaw_WB), 0.0, 0.2 * kDegToRad)
      << "yaw_WB held to wall yaw - theta under a drifting attitude heading";
  EXPECT_EQ(e.joint_fixes_gated, 1) << "the failed servo read is not used";
  EXPECT_EQ(e.yaw_fixes, 249) << "every joint sample but the gated one corrects the heading";
}

TEST(TactileInertialFilterTest, AFixOlderThanThePredictionBufferIsNotUsed) {
  TactileInertialParams params;
  FilterRig rig(params, ConstantVelocity({0.0, 0.46, 0.0}, Eigen::Vector3d::Zero()));
  rig.Start();
  for (int64_t t = kImuPeriodUs; t <= 2'000'000; t += kImuPeriodUs) rig.Imu(t);
  const Eigen::Vector3d before = rig.filter_.estimate().p_SB;
  rig.filter_.OnWallFix(500'000, Eigen::Vector3d(0.5, 0.46, 0.5));  // 1.5 s old: buffer is 1 s
  EXPECT_EQ(rig.filter_.estimate().fixes_too_old, 2) << "x and z of the stale fix rejected";
  EXPECT_EQ(rig.filter_.estimate().wall_fixes, 0);
  EXPECT_LT((rig.filter_.estimate().p_SB - before).norm(), 1e-15) << "state unchanged";
  EXPECT_EQ(rig.filter_.FixAgeMicros(2'000'000), -1) << "no fix yet";
}

TEST(TactileInertialFilterTest, AfterAContactLossTheOdometryIsReanchoredToTheImuPrediction) {
  TactileInertialParams params;
  // the body moves along x_S at 0.1 m/s all the time; the odometry stops counting for 2 s
  // (contact lost: the ball is off the wall) and then counts on from where it stopped
  FilterRig rig(params, ConstantVelocity({0.0, 0.46, 0.0}, {0.1, 0.0, 0.0}));
  rig.Start();
  double odometry_x = 0.0;
  for (int64_t t = kImuPeriodUs; t <= 8'000'000; t += kImuPeriodUs) {
    rig.Imu(t);
    const bool lost = t > 3'000'000 && t <= 5'000'000;
    if (t == 3'000'000 + kImuPeriodUs) rig.filter_.RebaseWallFixes();
    if (!lost) odometry_x += 0.1 * 1e-6 * kImuPeriodUs;
    if (t % 50'000 == 0 && !lost) {
      rig.filter_.OnWallFix(t, Eigen::Vector3d(odometry_x, 0.46, 0.0));
    }
  }
  const InertialEstimate& e = rig.filter_.estimate();
  EXPECT_EQ(e.wall_rebases, 1);
  EXPECT_NEAR(e.wall_fix_offset_xz.x(), 0.2, 2e-3) << "the 0.2 m the odometry did not see [m]";
  EXPECT_NEAR(e.p_SB.x(), 0.8, 2e-3) << "x_S after the loss: the IMU bridged the gap [m]";
}

TEST(TactileInertialFilterTest, NothingHappensBeforeStart) {
  TactileInertialParams params;
  TactileInertialFilter filter(params, EeGeometry{});
  ImuSample imu;
  imu.t_us = 1000;
  filter.OnImu(imu, AttitudeSample{});
  filter.OnWallFix(1000, Eigen::Vector3d::Ones());
  EXPECT_FALSE(filter.started());
  EXPECT_FALSE(filter.estimate().valid);
  EXPECT_EQ(filter.estimate().wall_fixes, 0);
}

}  // namespace
}  // namespace tacsim::estimator
