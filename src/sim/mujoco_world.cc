#include "sim/mujoco_world.h"

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include "sim/wall_clearance.h"

namespace tacsim::sim {
namespace {

// MuJoCo is C: unwinding an exception through its frames is undefined, so errors longjmp back
// to the guarded step (the approach of MuJoCo's own Python bindings).
thread_local std::jmp_buf* active_guard = nullptr;
thread_local std::string last_message;

void OnMujocoError(const char* message) {
  last_message = std::string("MuJoCo error: ") + message;
  if (active_guard != nullptr) std::longjmp(*active_guard, 1);
  // outside a guarded step (e.g. during compile) the message is kept and MuJoCo returns
}

void OnMujocoWarning(const char* message) {
  last_message = std::string("MuJoCo warning: ") + message;
}

int RequireId(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("model has no object named '") + name + "'");
  return id;
}

// `step` with MuJoCo's errors jumping back here: false when one did
bool Guarded(void (*step)(const mjModel*, mjData*), const mjModel* m, mjData* d) {
  std::jmp_buf guard;
  if (setjmp(guard) != 0) {
    active_guard = nullptr;
    return false;
  }
  active_guard = &guard;
  step(m, d);
  active_guard = nullptr;
  return true;
}

}  // namespace

void InstallMujocoHandlers() {
  mju_user_error = OnMujocoError;
  mju_user_warning = OnMujocoWarning;
}

std::string LastMujocoMessage() { return last_message; }

bool GuardedStep1(const mjModel* m, mjData* d) { return Guarded(mj_step1, m, d); }

bool GuardedStep2(const mjModel* m, mjData* d) { return Guarded(mj_step2, m, d); }

mjModel* LoadModelFromXml(const std::string& xml, const std::string& source) {
  // the VFS is ~2 MB: keep it off the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file_name = "tacsim_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file_name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error(source + ": cannot create the in-memory model file");
  }
  const int index = mj_findFileVFS(vfs.get(), file_name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(file_name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr)
    throw std::runtime_error(source + ": MuJoCo cannot load the model: " + error);
  return model;
}

MujocoWorld::MujocoWorld(const std::string& xml, const std::string& source) {
  InstallMujocoHandlers();
  model_ = LoadModelFromXml(xml, source);
  data_ = mj_makeData(model_);

  const mjModel* m = model_;
  ids_.body = RequireId(m, mjOBJ_BODY, "body");
  ids_.carriage = RequireId(m, mjOBJ_BODY, "carriage");
  ids_.plate = RequireId(m, mjOBJ_BODY, "plate");
  ids_.wall = RequireId(m, mjOBJ_BODY, "wall");
  ids_.driver = RequireId(m, mjOBJ_BODY, "driver");
  ids_.ball_body[0] = RequireId(m, mjOBJ_BODY, "ball_x19");
  ids_.ball_body[1] = RequireId(m, mjOBJ_BODY, "ball_x13");
  ids_.ball_geom[0] = RequireId(m, mjOBJ_GEOM, "ball_x19");
  ids_.ball_geom[1] = RequireId(m, mjOBJ_GEOM, "ball_x13");
  ids_.wall_geom = RequireId(m, mjOBJ_GEOM, "wall");
  ids_.floor_geom = RequireId(m, mjOBJ_GEOM, "floor");
  const int root = RequireId(m, mjOBJ_JOINT, "root");
  ids_.root_qpos = m->jnt_qposadr[root];
  ids_.root_qvel = m->jnt_dofadr[root];
  const int linear = RequireId(m, mjOBJ_JOINT, "ee_linear");
  ids_.linear_qpos = m->jnt_qposadr[linear];
  ids_.linear_qvel = m->jnt_dofadr[linear];
  const int revolute = RequireId(m, mjOBJ_JOINT, "ee_revolute");
  ids_.revolute_qpos = m->jnt_qposadr[revolute];
  ids_.revolute_qvel = m->jnt_dofadr[revolute];
  const char* ball_joints[2] = {"ball_x19", "ball_x13"};
  for (int i = 0; i < 2; ++i) {
    const int joint = RequireId(m, mjOBJ_JOINT, ball_joints[i]);
    ids_.ball_qpos[i] = m->jnt_qposadr[joint];
    ids_.ball_qvel[i] = m->jnt_dofadr[joint];
  }
  ids_.site_tcp = RequireId(m, mjOBJ_SITE, "tcp");
  ids_.site_ee_imu = RequireId(m, mjOBJ_SITE, "ee_imu");
  ids_.site_body_imu = RequireId(m, mjOBJ_SITE, "body_imu");
  ids_.sensor_body_gyro = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "body_gyro")];
  ids_.sensor_body_accel = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "body_accel")];
  ids_.sensor_ee_gyro = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "ee_gyro")];
  ids_.sensor_ee_accel = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "ee_accel")];
  ids_.driver_weld = RequireId(m, mjOBJ_EQUALITY, "driver_weld");
  const char* rotors[4] = {"rotor0", "rotor1", "rotor2", "rotor3"};
  for (int i = 0; i < 4; ++i) ids_.rotor_actuator[i] = RequireId(m, mjOBJ_ACTUATOR, rotors[i]);
  ids_.vehicle_geom_radius_m = VehicleGeomRadius(m, ids_);
  mj_forward(model_, data_);
}

MujocoWorld::~MujocoWorld() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

double MujocoWorld::VehicleMass() const { return model_->body_subtreemass[ids_.body]; }

void MujocoWorld::VehicleInertia(double inertia_B[9]) const {
  // composite inertia about the subtree CoM from the bodies' inertias (parallel-axis theorem)
  const mjModel* m = model_;
  const mjData* d = data_;
  const double* com = d->subtree_com + 3 * ids_.body;
  double I_W[9] = {0};
  for (int b = ids_.body; b < m->nbody; ++b) {
    // bodies of the subtree are contiguous after the root in MuJoCo's depth-first order
    int ancestor = b;
    while (ancestor > ids_.body) ancestor = m->body_parentid[ancestor];
    if (ancestor != ids_.body) continue;
    const double mass = m->body_mass[b];
    const double* R = d->ximat + 9 * b;  // inertia frame orientation
    const double* I_local = m->body_inertia + 3 * b;
    const double* p = d->xipos + 3 * b;
    const double r[3] = {p[0] - com[0], p[1] - com[1], p[2] - com[2]};
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        double value = 0;
        for (int k = 0; k < 3; ++k) value += R[3 * i + k] * I_local[k] * R[3 * j + k];
        value += mass * ((i == j ? r2 : 0.0) - r[i] * r[j]);
        I_W[3 * i + j] += value;
      }
    }
  }
  const double* R_WB = d->xmat + 9 * ids_.body;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double value = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) value += R_WB[3 * a + i] * I_W[3 * a + b] * R_WB[3 * b + j];
      inertia_B[3 * i + j] = value;
    }
  }
}

}  // namespace tacsim::sim
