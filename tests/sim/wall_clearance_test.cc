// Integration: the geometric wall-crash check (sim/wall_clearance.h) agrees with MuJoCo's own
// narrow phase. The flight model lets the vehicle's frame, rotor disks and legs collide with the
// floor only; here a copy of the model lets them collide with the wall again, and for vehicle
// poses all around the wall the check must say "touching" exactly when MuJoCo finds a contact.
#include "sim/wall_clearance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "core/rotation.h"
#include "core/vehicle_outline.h"
#include "flight_rig.h"

namespace tacsim::sim {
namespace {

// true when MuJoCo, with the vehicle allowed to collide with the wall, finds a vehicle-wall contact
bool MujocoFindsAVehicleWallContact(const mjModel* m, const mjData* d, const ModelIds& ids) {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int other = c.geom1 == ids.wall_geom ? c.geom2 : c.geom2 == ids.wall_geom ? c.geom1 : -1;
    if (other >= 0 && m->geom_bodyid[other] == ids.body) return true;
  }
  return false;
}

// the wall's face from the compiled model: its frame, outward normal and a point of its surface
struct WallFace {
  Eigen::Matrix3d R_WWall;
  Eigen::Vector3d n_W;
  Eigen::Vector3d p_W_surface;
};

WallFace WallFaceOf(const mjData* d, const ModelIds& ids) {
  WallFace face;
  face.R_WWall = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat +
                                                                                9 * ids.wall_geom);
  face.n_W = face.R_WWall.col(1);
  face.p_W_surface = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * ids.wall);
  return face;
}

struct BodyPose {
  double distance_m;  ///< of the body centre in front of the surface
  Eigen::Vector3d p_WB;
  Eigen::Matrix3d R_WB;
};

// the body centre 0.02-0.40 m in front of the surface, +-0.5 m along it, 1 m up, any yaw, tilts
// to 30 deg (the draws in this order, so a seed gives the same poses)
BodyPose DrawPoseInFrontOf(const WallFace& face, RandomStream* rng) {
  BodyPose pose;
  pose.distance_m = 0.02 + 0.38 * rng->Uniform();
  const double along_m = -0.5 + rng->Uniform();
  pose.p_WB = face.p_W_surface + pose.distance_m * face.n_W + along_m * face.R_WWall.col(0) +
              Eigen::Vector3d(0.0, 0.0, 1.0);
  const double yaw_rad = 2.0 * kPi * rng->Uniform();
  const double roll_rad = (rng->Uniform() - 0.5) * 60.0 * kDegToRad;
  const double pitch_rad = (rng->Uniform() - 0.5) * 60.0 * kDegToRad;
  pose.R_WB = Rz(yaw_rad) * Rx(roll_rad) * Ry(pitch_rad);
  return pose;
}

// the vehicle at pose (p_WB, q_WB), everything else at its reset state, kinematics computed
void PlaceBody(const mjModel* m, mjData* d, const ModelIds& ids, const Eigen::Vector3d& p_WB,
               const Eigen::Quaterniond& q_WB) {
  mj_resetData(m, d);
  for (int k = 0; k < 3; ++k) d->qpos[ids.root_qpos + k] = p_WB[k];
  d->qpos[ids.root_qpos + 3] = q_WB.w();
  d->qpos[ids.root_qpos + 4] = q_WB.x();
  d->qpos[ids.root_qpos + 5] = q_WB.y();
  d->qpos[ids.root_qpos + 6] = q_WB.z();
  mj_forward(m, d);
}

TEST(WallClearance, AgreesWithMujocosContactsForPosesAllAroundTheWall) {
  VehiclePlant plant(testing::DefaultSpec());
  const MujocoWorld& world = plant.world();
  const ModelIds& ids = world.ids();
  // the same model with the vehicle's collision geoms colliding with the wall's bit too
  mjModel* m = mj_copyModel(nullptr, world.model());
  mjData* d = mj_makeData(m);
  int vehicle_geoms = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == ids.body && m->geom_contype[g] != 0) {
      m->geom_conaffinity[g] |= m->geom_contype[ids.wall_geom];
      ++vehicle_geoms;
    }
  }
  ASSERT_EQ(vehicle_geoms, 9) << "frame box, four rotor disks, four legs";
  // the wall's surface, its outward normal and up direction from the compiled model
  mj_forward(m, d);
  const WallFace face = WallFaceOf(d, ids);

  RandomStream rng(7, 0);
  int touching = 0, clear = 0, compared = 0, early_outs = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const BodyPose pose = DrawPoseInFrontOf(face, &rng);
    const double distance_m = pose.distance_m;
    const Eigen::Vector3d& p_WB = pose.p_WB;
    PlaceBody(m, d, ids, p_WB, Eigen::Quaterniond(pose.R_WB));
    const double penetration_m = VehicleWallPenetration(m, d, ids);
    EXPECT_EQ(VehicleTouchesWall(m, d, ids), penetration_m > 0.0)
        << "trial " << trial << ": the early-out check against the full one, body " << distance_m
        << " m from the wall";
    const Eigen::Vector3d p_W_wall_centre =
        Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * ids.wall_geom);
    const double clearance_m =
        face.n_W.dot(p_WB - p_W_wall_centre) - m->geom_size[3 * ids.wall_geom + 1];
    early_outs += clearance_m > ids.vehicle_geom_radius_m;
    // MuJoCo's convex solver (MPR) decides a grazing touch within its tolerance either way
    if (std::abs(penetration_m) < 2e-4) continue;
    ++compared;
    const bool mujoco = MujocoFindsAVehicleWallContact(m, d, ids);
    (penetration_m > 0.0 ? touching : clear)++;
    EXPECT_EQ(penetration_m > 0.0, mujoco)
        << "trial " << trial << ": body " << distance_m << " m from the wall, penetration "
        << penetration_m << " m, MuJoCo contact " << mujoco;
  }
  EXPECT_GT(touching, 300) << "poses that touch the wall";
  EXPECT_GT(clear, 300) << "poses that clear the wall";
  EXPECT_GT(compared, 2900) << "poses compared";
  EXPECT_GT(early_outs, 100) << "poses beyond the vehicle's geom sphere (the early out)";
  EXPECT_GT(ids.vehicle_geom_radius_m, 0.3) << "the rotor disks reach ~0.3 m from the centre";
  EXPECT_LT(ids.vehicle_geom_radius_m, 0.6) << "vehicle geom sphere radius";
  mj_deleteData(d);
  mj_deleteModel(m);
}

// The onboard clearance model (core/vehicle_outline.h, the approach turn's limit) and the crash
// check measure the same shapes: for poses all around the wall, the outline's clearance from
// the wall's face plane equals minus the crash check's penetration, on a model whose rotor arm
// and leg height are not the defaults (the geoms are generated from the outline).
TEST(WallClearance, TheOnboardOutlineIsTheModelsCollisionGeometry) {
  ModelSpec spec = testing::DefaultSpec();
  spec.vehicle.rotor_arm_m = 0.2;
  spec.vehicle.leg_height_m = 0.18;
  VehiclePlant plant(spec);
  const mjModel* m = plant.world().model();
  const ModelIds& ids = plant.world().ids();
  mjData* d = mj_makeData(m);
  const VehicleOutline outline = MakeVehicleOutline(0.2, 0.18);
  mj_forward(m, d);
  const WallFace face = WallFaceOf(d, ids);
  RandomStream rng(11, 0);
  double worst_m = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const BodyPose pose = DrawPoseInFrontOf(face, &rng);
    const Eigen::Matrix3d& R_WB = pose.R_WB;
    PlaceBody(m, d, ids, pose.p_WB, Eigen::Quaterniond(R_WB));
    const double outline_clearance_m = OutlineClearance(
        outline, R_WB.transpose() * face.n_W, R_WB.transpose() * (face.p_W_surface - pose.p_WB));
    const double difference_m = outline_clearance_m + VehicleWallPenetration(m, d, ids);
    worst_m = std::max(worst_m, std::abs(difference_m));
    EXPECT_NEAR(difference_m, 0.0, 1e-9)
        << "trial " << trial << ": outline clearance " << outline_clearance_m
        << " m against the crash check's penetration " << VehicleWallPenetration(m, d, ids) << " m";
  }
  RecordProperty("worst_difference_m", std::to_string(worst_m));
  mj_deleteData(d);
}

TEST(WallClearance, TheFlightModelLetsOnlyTheBallsTouchTheWall) {
  VehiclePlant plant(testing::DefaultSpec());
  const mjModel* m = plant.world().model();
  const ModelIds& ids = plant.world().ids();
  const int wall = ids.wall_geom;
  for (int g = 0; g < m->ngeom; ++g) {
    const bool collides = (m->geom_contype[g] & m->geom_conaffinity[wall]) != 0 ||
                          (m->geom_contype[wall] & m->geom_conaffinity[g]) != 0;
    const bool ball = g == ids.ball_geom[0] || g == ids.ball_geom[1];
    // the floor and the wall are static (MuJoCo never pairs two of them); the rest is the vehicle
    const bool on_vehicle = m->geom_bodyid[g] != 0 && m->geom_bodyid[g] != ids.wall;
    if (on_vehicle) {
      EXPECT_EQ(collides, ball) << "vehicle geom " << g << " against the wall";
    }
  }
}

}  // namespace
}  // namespace tacsim::sim
