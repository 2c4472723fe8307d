#include "sim/truth_extractor.h"

#include <Eigen/Geometry>
#include <cmath>

#include "sim/wall_clearance.h"

namespace tacsim::sim {
namespace {

using Vec3Map = Eigen::Map<const Eigen::Vector3d>;
using Mat3Map = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

Eigen::Quaterniond QuatAt(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

// 6-D velocity (world-aligned, at the body frame origin): angular then linear
void BodyVelocity(const mjModel* m, const mjData* d, int body, Eigen::Vector3d* w_W,
                  Eigen::Vector3d* v_W) {
  mjtNum velocity[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, body, velocity, 0);
  *w_W = Eigen::Vector3d(velocity[0], velocity[1], velocity[2]);
  *v_W = Eigen::Vector3d(velocity[3], velocity[4], velocity[5]);
}

void ExtractBall(const MujocoWorld& world, int index, const Eigen::Matrix3d& R_WP,
                 const Eigen::Vector3d& w_WP_W, BallTruth* ball) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const ModelIds& ids = world.ids();
  const int body = ids.ball_body[index];
  ball->q_PBall = QuatAt(d->qpos + ids.ball_qpos[index]);
  Eigen::Vector3d w_WBall_W, v_WBall_W;
  BodyVelocity(m, d, body, &w_WBall_W, &v_WBall_W);
  ball->w_PBall_P = R_WP.transpose() * (w_WBall_W - w_WP_W);

  ball->in_contact = false;
  ball->normal_force_n = 0.0;
  ball->friction_force_n = 0.0;
  ball->v_slip_W.setZero();
  const int geom = ids.ball_geom[index];
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    const bool ball_wall = (contact.geom1 == geom && contact.geom2 == ids.wall_geom) ||
                           (contact.geom2 == geom && contact.geom1 == ids.wall_geom);
    if (!ball_wall) continue;
    mjtNum force_C[6];
    mj_contactForce(m, d, i, force_C);
    const Eigen::Vector3d p_WC(contact.pos[0], contact.pos[1], contact.pos[2]);
    ball->in_contact = force_C[0] > 0.0;
    ball->normal_force_n += force_C[0];
    ball->friction_force_n += std::hypot(force_C[1], force_C[2]);
    ball->p_WC = p_WC;
    // ball material at the contact point, relative to the static wall
    const Eigen::Vector3d p_WBall(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    ball->v_slip_W = v_WBall_W + w_WBall_W.cross(p_WC - p_WBall);
  }
}

}  // namespace

void ExtractTruth(const MujocoWorld& world, Truth* truth) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const ModelIds& ids = world.ids();

  truth->p_WB = Vec3Map(d->qpos + ids.root_qpos);
  truth->q_WB = QuatAt(d->qpos + ids.root_qpos + 3);
  truth->v_WB_W = Vec3Map(d->qvel + ids.root_qvel);
  truth->w_WB_B = Vec3Map(d->qvel + ids.root_qvel + 3);  // free joint: angular part in B

  truth->d_m = d->qpos[ids.linear_qpos];
  truth->d_vel_mps = d->qvel[ids.linear_qvel];
  truth->theta_rad = d->qpos[ids.revolute_qpos];
  truth->theta_vel_radps = d->qvel[ids.revolute_qvel];

  truth->p_WE = Vec3Map(d->xpos + 3 * ids.plate);
  const Eigen::Matrix3d R_WP = Mat3Map(d->xmat + 9 * ids.plate);
  truth->q_WP = Eigen::Quaterniond(R_WP);
  truth->p_WO = Vec3Map(d->site_xpos + 3 * ids.site_tcp);
  Eigen::Vector3d w_WP_W, v_WP_W;
  BodyVelocity(m, d, ids.plate, &w_WP_W, &v_WP_W);
  truth->v_WO_W = v_WP_W + w_WP_W.cross(truth->p_WO - truth->p_WE);

  truth->ee_imu_gyro_radps = Vec3Map(d->sensordata + ids.sensor_ee_gyro);
  truth->ee_imu_accel_mps2 = Vec3Map(d->sensordata + ids.sensor_ee_accel);
  truth->q_W_ee_imu = Eigen::Quaterniond(Mat3Map(d->site_xmat + 9 * ids.site_ee_imu));
  truth->body_imu_gyro_radps = Vec3Map(d->sensordata + ids.sensor_body_gyro);
  truth->body_imu_accel_mps2 = Vec3Map(d->sensordata + ids.sensor_body_accel);

  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    ExtractBall(world, i, R_WP, w_WP_W, &truth->ball[i]);
  }
  // total ball-wall force on the end-effector, in W (normal pushes the balls out of the wall)
  const Eigen::Matrix3d R_W_wall = Mat3Map(d->xmat + 9 * ids.wall);
  for (int i = 0; i < 2; ++i) f_W += truth->ball[i].normal_force_n * R_W_wall.col(1);
  truth->f_contact_W = f_W;

  truth->vehicle_touches_wall = VehicleTouchesWall(m, d, ids);

  truth->p_W_wall = Vec3Map(d->xpos + 3 * ids.wall);
  truth->q_W_wall = Eigen::Quaterniond(R_W_wall);
  for (int i = 0; i < 4; ++i) truth->rotor_thrust_n[i] = d->ctrl[ids.rotor_actuator[i]];
}

}  // namespace tacsim::sim
