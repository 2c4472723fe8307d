#pragma once
// RAII ownership of a compiled MuJoCo model and its data, loaded from an MJCF string, with the
// ids the simulation needs. MuJoCo's error and warning callbacks are routed here: no "Press
// Enter" prompt, no MUJOCO_LOG.TXT in the working folder.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace tacsim::sim {

struct ModelIds {
  int body = -1, carriage = -1, plate = -1, wall = -1, driver = -1;
  int ball_body[2] = {-1, -1};
  int ball_geom[2] = {-1, -1};
  int wall_geom = -1, floor_geom = -1;
  int root_qpos = -1, root_qvel = -1;
  int linear_qpos = -1, linear_qvel = -1;
  int revolute_qpos = -1, revolute_qvel = -1;
  int ball_qpos[2] = {-1, -1};
  int ball_qvel[2] = {-1, -1};
  int site_tcp = -1, site_ee_imu = -1, site_body_imu = -1;
  int sensor_body_gyro = -1, sensor_body_accel = -1, sensor_ee_gyro = -1, sensor_ee_accel = -1;
  int driver_weld = -1;
  int rotor_actuator[4] = {-1, -1, -1, -1};
  /// radius about the body frame's origin that holds every collision geom of the vehicle body
  /// (frame, rotor disks, legs): the wall check's early out
  double vehicle_geom_radius_m = 0.0;
};

/// Compiles an MJCF string through an in-memory file; throws std::runtime_error with MuJoCo's
/// message (prefixed by `source`). The caller owns the model (mj_deleteModel).
mjModel* LoadModelFromXml(const std::string& xml, const std::string& source);

class MujocoWorld {
 public:
  /// Compiles `xml`; throws std::runtime_error with MuJoCo's message (prefixed by `source`).
  MujocoWorld(const std::string& xml, const std::string& source);
  ~MujocoWorld();
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  mjModel* model() const { return model_; }
  mjData* data() const { return data_; }
  const ModelIds& ids() const { return ids_; }

  /// Total mass of the vehicle (body subtree; the static wall has mass too and is excluded).
  double VehicleMass() const;
  /// Inertia of the vehicle subtree about its centre of mass, in B, at the current state.
  void VehicleInertia(double inertia_B[9]) const;

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  ModelIds ids_;
};

/// Installs tacsim's MuJoCo error and warning handlers (idempotent). Warnings are counted and the
/// last text kept; errors jump back to the innermost GuardedStep (they never return into MuJoCo).
void InstallMujocoHandlers();

/// Text of the last MuJoCo warning or error seen by the handlers ("" if none).
std::string LastMujocoMessage();

/// Runs mj_step1 or mj_step2 so that a MuJoCo error (mju_error) ends in a false return with the
/// message in LastMujocoMessage() instead of exiting the process.
bool GuardedStep1(const mjModel* m, mjData* d);
bool GuardedStep2(const mjModel* m, mjData* d);

}  // namespace tacsim::sim
