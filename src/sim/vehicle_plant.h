#pragma once
// The physical plant of one run: the compiled MuJoCo world, the motor lags and the ground truth
// of each tick. Each tick is mj_step1 (positions and velocities of the current state) -> truth ->
// (onboard software runs outside) -> rotor thrusts -> mj_step2 (integration).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/time.h"
#include "core/truth.h"
#include "sim/bearing_friction.h"
#include "sim/model_builder.h"
#include "sim/motor_model.h"
#include "sim/mujoco_world.h"

namespace tacsim::sim {

/// Why a run stopped early.
struct Divergence {
  bool diverged = false;
  std::string reason;
  int64_t t_us = 0;
};

class VehiclePlant {
 public:
  explicit VehiclePlant(const ModelSpec& spec);

  /// First half of a tick: kinematics of the current state and the tick's truth.
  bool BeginTick(Tick tick);
  const Truth& truth() const { return truth_; }
  /// Second half: apply rotor thrust commands through the motor lag, integrate.
  bool EndTick(const std::array<double, 4>& thrust_command_n);

  /// Teleports the body to a pose at rest (test set-up; joints keep their values).
  void SetBodyPose(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB);
  /// Sets the revolute joint angle at rest (before the first tick).
  void SetHingeAngle(double theta_rad);
  /// Welds the body to the kinematic driver (mocap-driven tests) or releases it.
  void SetDriverWeld(bool active);
  /// Pose of the kinematic driver body.
  void SetDriverPose(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_W);
  /// Applies a world-frame force at the body's centre of mass (e.g. gravity compensation).
  void SetBodyForce(const Eigen::Vector3d& f_W);
  /// The schedules of whatever reads MuJoCo's sensors (the IMUs' gyro and accelerometer, through
  /// the truth): MuJoCo then evaluates them only for the ticks that read them, the gyro in that
  /// tick's mj_step1 and the accelerometer in the mj_step2 before it. Sensors are outputs, so the
  /// dynamics and the values read at those ticks stay bit for bit the same; between them the
  /// truth's IMU fields hold the last evaluated values. Empty (the default): every tick.
  void SetSensorReads(std::vector<Rate> reads) { sensor_reads_ = std::move(reads); }

  const MujocoWorld& world() const { return *world_; }
  MujocoWorld& world() { return *world_; }
  const std::string& xml() const { return xml_; }
  const TickClock& clock() const { return clock_; }
  const Divergence& divergence() const { return divergence_; }

 private:
  /// MuJoCo's fatal warnings, and with `integrated` (after mj_step2) a finite qpos and qvel
  bool CheckState(bool integrated);
  bool SensorsReadAt(Tick tick) const;

  std::string xml_;
  std::unique_ptr<MujocoWorld> world_;
  TickClock clock_;
  std::array<MotorModel, 4> motors_;
  IsotropicBearingFriction bearing_friction_;  ///< inactive unless ball_bearing_model: isotropic
  Truth truth_;
  Divergence divergence_;
  Tick tick_ = 0;
  std::vector<Rate> sensor_reads_;
};

}  // namespace tacsim::sim
