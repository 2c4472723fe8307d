#include "sim/vehicle_plant.h"

#include <cmath>

#include "scenario/model_choices.h"
#include "sim/truth_extractor.h"

namespace tacsim::sim {
namespace {

std::array<MotorModel, 4> MakeMotors(const ModelSpec& spec) {
  const double dt_s = 1.0 / spec.physics.rate_hz;
  const VehicleParams& v = spec.vehicle;
  const MotorModel motor(v.motor_tau_up_s, v.motor_tau_down_s, v.rotor_max_thrust_n, dt_s);
  return {motor, motor, motor, motor};
}

// one half-step with MuJoCo's sensors off unless `sensors`; the model's own flags come back after
template <typename HalfStep>
bool StepWithSensors(mjModel* m, mjData* d, bool sensors, HalfStep half_step) {
  const int flags = m->opt.disableflags;
  if (!sensors) m->opt.disableflags |= mjDSBL_SENSOR;
  const bool ok = half_step(m, d);
  m->opt.disableflags = flags;
  return ok;
}

}  // namespace

VehiclePlant::VehiclePlant(const ModelSpec& spec)
    : xml_(BuildModelXml(spec)),
      world_(std::make_unique<MujocoWorld>(xml_, "generated model")),
      motors_(MakeMotors(spec)) {
  clock_.dt_us = 1000000 / spec.physics.rate_hz;
  const EndEffectorParams& ee = spec.end_effector;
  if (IsotropicBearing(ee.ball_bearing_model)) {
    const ModelIds& ids = world_->ids();
    bearing_friction_ =
        IsotropicBearingFriction(world_->model(), {ids.ball_qvel[0], ids.ball_qvel[1]},
                                 ee.ball_bearing_friction_nm, ee.ball_bearing_smoothing_radps);
  }
}

bool VehiclePlant::BeginTick(Tick tick) {
  tick_ = tick;
  mjData* d = world_->data();
  d->time = clock_.ToSeconds(tick);
  if (!StepWithSensors(world_->model(), d, SensorsReadAt(tick), GuardedStep1)) {
    divergence_ = {true, LastMujocoMessage(), clock_.ToMicros(tick)};
    return false;
  }
  truth_.tick = tick;
  truth_.t_us = clock_.ToMicros(tick);
  ExtractTruth(*world_, &truth_);
  // mj_step1 leaves qpos and qvel as they were (its checks reset them only with a warning)
  return CheckState(false);
}

bool VehiclePlant::EndTick(const std::array<double, 4>& thrust_command_n) {
  mjData* d = world_->data();
  const ModelIds& ids = world_->ids();
  for (int i = 0; i < 4; ++i) d->ctrl[ids.rotor_actuator[i]] = motors_[i].Step(thrust_command_n[i]);
  bearing_friction_.Apply(d);
  // the accelerometer read at the next tick is evaluated in this step's acceleration stage
  if (!StepWithSensors(world_->model(), d, SensorsReadAt(tick_ + 1), GuardedStep2)) {
    divergence_ = {true, LastMujocoMessage(), clock_.ToMicros(tick_)};
    return false;
  }
  return CheckState(true);
}

bool VehiclePlant::SensorsReadAt(Tick tick) const {
  if (sensor_reads_.empty()) return true;
  for (const Rate& rate : sensor_reads_) {
    if (rate.Due(tick)) return true;
  }
  return false;
}

bool VehiclePlant::CheckState(bool integrated) {
  if (divergence_.diverged) return false;
  const mjModel* m = world_->model();
  const mjData* d = world_->data();
  const int64_t t_us = clock_.ToMicros(tick_);
  // MuJoCo resets the state itself on these warnings: treat them as divergence
  const mjtWarning fatal[] = {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS, mjWARN_BADCTRL};
  const char* names[] = {"bad qacc", "bad qvel", "bad qpos", "bad ctrl"};
  for (int i = 0; i < 4; ++i) {
    if (d->warning[fatal[i]].number > 0) {
      divergence_ = {true, std::string("MuJoCo instability (") + names[i] + ")", t_us};
      return false;
    }
  }
  if (!integrated) return true;
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) {
      divergence_ = {true, "non-finite state (qpos)", t_us};
      return false;
    }
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) {
      divergence_ = {true, "non-finite state (qvel)", t_us};
      return false;
    }
  }
  return true;
}

void VehiclePlant::SetBodyPose(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB) {
  mjData* d = world_->data();
  const ModelIds& ids = world_->ids();
  mjtNum* qpos = d->qpos + ids.root_qpos;
  for (int i = 0; i < 3; ++i) qpos[i] = p_WB[i];
  qpos[3] = q_WB.w();
  qpos[4] = q_WB.x();
  qpos[5] = q_WB.y();
  qpos[6] = q_WB.z();
  for (int i = 0; i < world_->model()->nv; ++i) d->qvel[i] = 0.0;
  mj_forward(world_->model(), d);
}

void VehiclePlant::SetHingeAngle(double theta_rad) {
  mjData* d = world_->data();
  d->qpos[world_->ids().revolute_qpos] = theta_rad;
  d->qvel[world_->ids().revolute_qvel] = 0.0;
  mj_forward(world_->model(), d);
}

void VehiclePlant::SetDriverWeld(bool active) {
  world_->model()->eq_active[world_->ids().driver_weld] = active ? 1 : 0;
}

void VehiclePlant::SetDriverPose(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_W) {
  mjData* d = world_->data();
  const int mocap = world_->model()->body_mocapid[world_->ids().driver];
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = p_W[i];
  d->mocap_quat[4 * mocap + 0] = q_W.w();
  d->mocap_quat[4 * mocap + 1] = q_W.x();
  d->mocap_quat[4 * mocap + 2] = q_W.y();
  d->mocap_quat[4 * mocap + 3] = q_W.z();
}

void VehiclePlant::SetBodyForce(const Eigen::Vector3d& f_W) {
  mjData* d = world_->data();
  const int body = world_->ids().body;
  for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * body + i] = f_W[i];
}

}  // namespace tacsim::sim
