// Integration: the generated model matches its parameters, hover thrust equals weight, and
// position steps settle within documented bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "flight_rig.h"

namespace tacsim::sim {
namespace {

using testing::DefaultSpec;
using testing::FlightRig;

TEST(PlantModel, MassInertiaAndRotorGeometryMatchParameters) {
  const ModelSpec spec = DefaultSpec();
  VehiclePlant plant(spec);
  const mjModel* m = plant.world().model();
  const mjData* d = plant.world().data();
  const ModelIds& ids = plant.world().ids();

  const double r0 = 0.0095, r1 = 0.0065;
  const double balls =
      spec.end_effector.ball_density_kgpm3 * 4.0 / 3.0 * kPi * (r0 * r0 * r0 + r1 * r1 * r1);
  const double expected_mass = spec.vehicle.mass_kg + spec.end_effector.carriage_mass_kg +
                               spec.end_effector.plate_mass_kg + balls;
  EXPECT_NEAR(m->body_subtreemass[ids.body], expected_mass, 1e-9) << "vehicle subtree mass";
  EXPECT_NEAR(m->body_mass[ids.body], spec.vehicle.mass_kg, 1e-12) << "body mass";
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m->body_inertia[3 * ids.body + i], spec.vehicle.inertia_kgm2[i], 1e-12)
        << "body principal inertia " << i;
  }
  // the end-effector is balanced: total centre of mass at the body origin
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d->subtree_com[3 * ids.body + i], d->xpos[3 * ids.body + i], 1e-9)
        << "vehicle centre of mass axis " << i;
  }
  // rotor sites at (+-0.174, +-0.174) in B
  for (int i = 0; i < 4; ++i) {
    const int site = m->actuator_trnid[2 * ids.rotor_actuator[i]];
    EXPECT_NEAR(std::abs(m->site_pos[3 * site]), spec.vehicle.rotor_arm_m, 1e-12) << "rotor x";
    EXPECT_NEAR(std::abs(m->site_pos[3 * site + 1]), spec.vehicle.rotor_arm_m, 1e-12) << "rotor y";
    EXPECT_NEAR(m->actuator_ctrlrange[2 * ids.rotor_actuator[i] + 1],
                spec.vehicle.rotor_max_thrust_n, 1e-12)
        << "rotor max thrust";
  }
  // pivot and TCP where the paper's eq 15 puts them
  const Truth& truth = (plant.BeginTick(0), plant.truth());
  const Eigen::Matrix3d R_WB = truth.q_WB.toRotationMatrix();
  const Eigen::Vector3d p_BE = R_WB.transpose() * (truth.p_WE - truth.p_WB);
  const Eigen::Vector3d p_BO = R_WB.transpose() * (truth.p_WO - truth.p_WB);
  EXPECT_LT((p_BE - spec.geometry.p_BE0_m).norm(), 1e-9) << "pivot p_BE0";
  EXPECT_LT((p_BO - (spec.geometry.p_BE0_m + spec.geometry.p_EO_m)).norm(), 1e-9) << "TCP p_BO";
}

TEST(PlantModel, StartsFacingTheWallOnTheGround) {
  VehiclePlant plant(DefaultSpec());
  ASSERT_TRUE(plant.BeginTick(0));
  const Truth& truth = plant.truth();
  // -y_B points to +y_W (the wall)
  const Eigen::Vector3d minus_y_B = truth.q_WB * Eigen::Vector3d(0, -1, 0);
  EXPECT_NEAR(minus_y_B.y(), 1.0, 1e-9) << "end-effector direction at take-off";
  // resting on the feet: stays on the ground with motors off
  std::array<double, 4> off{0, 0, 0, 0};
  for (Tick t = 0; t < 500; ++t) {
    ASSERT_TRUE(plant.BeginTick(t));
    ASSERT_TRUE(plant.EndTick(off));
  }
  EXPECT_LT(plant.truth().v_WB_W.norm(), 1e-3) << "speed at rest on the ground";
  EXPECT_NEAR(plant.truth().p_WB.z(), 0.168, 0.01) << "body height on the feet";
}

TEST(PlantModel, SensorsEvaluatedOnlyWhereReadGiveTheSameValuesAndDynamics) {
  // two plants under the same thrusts; one lets MuJoCo evaluate its sensors only every 4th tick
  // (the EE IMU's 250 Hz at 1 kHz): the state must stay bit for bit the same, and so must the
  // IMU truth at the ticks that read it
  VehiclePlant every_tick(DefaultSpec());
  VehiclePlant scheduled(DefaultSpec());
  scheduled.SetSensorReads({Rate{4, 0}});
  int skipped_differently = 0;
  for (Tick t = 0; t < 400; ++t) {
    ASSERT_TRUE(every_tick.BeginTick(t));
    ASSERT_TRUE(scheduled.BeginTick(t));
    const Truth& a = every_tick.truth();
    const Truth& b = scheduled.truth();
    ASSERT_EQ(a.p_WB, b.p_WB) << "body position at tick " << t;
    ASSERT_EQ(a.q_WB.coeffs(), b.q_WB.coeffs()) << "body attitude at tick " << t;
    ASSERT_EQ(a.v_WB_W, b.v_WB_W) << "body velocity at tick " << t;
    if (t % 4 == 0) {
      ASSERT_EQ(a.ee_imu_gyro_radps, b.ee_imu_gyro_radps) << "EE gyro at read tick " << t;
      ASSERT_EQ(a.ee_imu_accel_mps2, b.ee_imu_accel_mps2) << "EE accelerometer at read tick " << t;
      ASSERT_EQ(a.body_imu_accel_mps2, b.body_imu_accel_mps2) << "body accelerometer, tick " << t;
    } else {
      skipped_differently += a.ee_imu_accel_mps2 != b.ee_imu_accel_mps2;
    }
    // a take-off thrust that changes every tick, so the accelerations do too
    const double f_n = 6.0 + 2.0 * std::sin(0.05 * static_cast<double>(t));
    ASSERT_TRUE(every_tick.EndTick({f_n, f_n, f_n, f_n}));
    ASSERT_TRUE(scheduled.EndTick({f_n, f_n, f_n, f_n}));
  }
  EXPECT_GT(skipped_differently, 200)
      << "between read ticks the scheduled plant's accelerometer holds its last value";
}

TEST(FlightControl, HoverThrustEqualsWeight) {
  const ModelSpec spec = DefaultSpec();
  FlightRig rig(spec);
  control::PositionSetpoint hover;
  hover.p_WB = Eigen::Vector3d(0, 0, 1.5);
  hover.yaw_rad = kPi;
  ASSERT_TRUE(rig.Fly(hover, 8.0)) << rig.plant().divergence().reason;
  double thrust_sum = 0.0;
  int samples = 0;
  ASSERT_TRUE(rig.Fly(hover, 4.0, [&](const Truth& truth) {
    for (double f : truth.rotor_thrust_n) thrust_sum += f;
    ++samples;
  }));
  const double weight_n = rig.plant().world().VehicleMass() * 9.81;
  EXPECT_NEAR(thrust_sum / samples, weight_n, 0.01 * weight_n) << "mean hover thrust vs weight";
  EXPECT_LT((rig.plant().truth().p_WB - hover.p_WB).norm(), 0.02) << "hover position error";
}

TEST(FlightControl, PositionStepsSettleWithBoundedOvershoot) {
  const ModelSpec spec = DefaultSpec();
  FlightRig rig(spec);
  control::PositionSetpoint setpoint;
  setpoint.p_WB = Eigen::Vector3d(0, 0, 1.5);
  setpoint.yaw_rad = kPi;
  ASSERT_TRUE(rig.Fly(setpoint, 8.0));
  // documented bounds (docs/simulation.md, flight controller): overshoot < 15 % of a 1 m step,
  // settled to 2 cm within 6 s, for steps along x, y and z
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d start = setpoint.p_WB;
    setpoint.p_WB[axis] += 1.0;
    double overshoot = 0.0;
    ASSERT_TRUE(rig.Fly(setpoint, 6.0, [&](const Truth& truth) {
      overshoot = std::max(overshoot, truth.p_WB[axis] - setpoint.p_WB[axis]);
    }));
    EXPECT_LT(overshoot, 0.15) << "overshoot of a 1 m step along axis " << axis;
    EXPECT_LT((rig.plant().truth().p_WB - setpoint.p_WB).norm(), 0.02)
        << "settling error 6 s after a step along axis " << axis << " from " << start.transpose();
  }
  // yaw step of 90 degrees
  setpoint.yaw_rad = kPi / 2;
  ASSERT_TRUE(rig.Fly(setpoint, 6.0));
  const double yaw = YawOf(rig.plant().truth().q_WB.toRotationMatrix());
  EXPECT_NEAR(WrapAngle(yaw - setpoint.yaw_rad), 0.0, 1.0 * kDegToRad) << "yaw after a 90 deg step";
}

}  // namespace
}  // namespace tacsim::sim
