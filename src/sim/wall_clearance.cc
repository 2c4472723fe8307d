#include "sim/wall_clearance.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tacsim::sim {
namespace {

using Vec3Map = Eigen::Map<const Eigen::Vector3d>;
using Mat3Map = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

// a collision geom of the vehicle body (frame, rotor disks, legs); the balls sit on other bodies
bool IsVehicleCollisionGeom(const mjModel* m, const ModelIds& ids, int g) {
  return m->geom_bodyid[g] == ids.body && (m->geom_contype[g] | m->geom_conaffinity[g]) != 0;
}

// the point of geom g that lies deepest along -n_W (n_W: the wall's outward normal)
Eigen::Vector3d DeepestPoint(const mjModel* m, const mjData* d, int g, const Eigen::Vector3d& n_W) {
  const Eigen::Vector3d c_W = Vec3Map(d->geom_xpos + 3 * g);
  const Mat3Map R_WG(d->geom_xmat + 9 * g);
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX: {
      Eigen::Vector3d p_W = c_W;
      for (int i = 0; i < 3; ++i) p_W -= Sign(R_WG.col(i).dot(n_W)) * size[i] * R_WG.col(i);
      return p_W;
    }
    case mjGEOM_CYLINDER: {
      const Eigen::Vector3d axis_W = R_WG.col(2);
      const double along = axis_W.dot(n_W);
      Eigen::Vector3d p_W = c_W - Sign(along) * size[1] * axis_W;
      const Eigen::Vector3d radial_W = n_W - along * axis_W;
      if (radial_W.norm() > 1e-12) p_W -= size[0] * radial_W.normalized();
      return p_W;
    }
    case mjGEOM_CAPSULE: {
      const Eigen::Vector3d axis_W = R_WG.col(2);
      return c_W - Sign(axis_W.dot(n_W)) * size[1] * axis_W - size[0] * n_W;
    }
    case mjGEOM_SPHERE:
      return c_W - size[0] * n_W;
    default:  // any other shape by its bounding sphere
      return c_W - m->geom_rbound[g] * n_W;
  }
}

}  // namespace

double VehicleWallPenetration(const mjModel* m, const mjData* d, const ModelIds& ids) {
  const int wall = ids.wall_geom;
  const Eigen::Vector3d c_W = Vec3Map(d->geom_xpos + 3 * wall);
  const Mat3Map R_WWall(d->geom_xmat + 9 * wall);
  const Eigen::Vector3d half(m->geom_size[3 * wall], m->geom_size[3 * wall + 1],
                             m->geom_size[3 * wall + 2]);
  const Eigen::Vector3d n_W = R_WWall.col(1);  // the wall's y axis points out, toward the UAV
  double deepest = -std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (!IsVehicleCollisionGeom(m, ids, g)) continue;
    const Eigen::Vector3d p_Wall = R_WWall.transpose() * (DeepestPoint(m, d, g, n_W) - c_W);
    // beside or above the wall it cannot touch the face
    if (std::abs(p_Wall.x()) > half.x() || std::abs(p_Wall.z()) > half.z()) continue;
    deepest = std::max(deepest, half.y() - p_Wall.y());
  }
  return deepest;
}

double VehicleGeomRadius(const mjModel* m, const ModelIds& ids) {
  double radius_m = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!IsVehicleCollisionGeom(m, ids, g)) continue;
    const double reach_m = Vec3Map(m->geom_pos + 3 * g).norm();  // geom centre in the body frame
    radius_m = std::max(radius_m, reach_m + m->geom_rbound[g]);
  }
  return radius_m;
}

bool VehicleTouchesWall(const mjModel* m, const mjData* d, const ModelIds& ids) {
  const int wall = ids.wall_geom;
  const Eigen::Vector3d n_W = Mat3Map(d->geom_xmat + 9 * wall).col(1);
  const Eigen::Vector3d p_WB = Vec3Map(d->xpos + 3 * ids.body);
  const double clearance_m =
      n_W.dot(p_WB - Vec3Map(d->geom_xpos + 3 * wall)) - m->geom_size[3 * wall + 1];
  if (clearance_m > ids.vehicle_geom_radius_m) return false;
  return VehicleWallPenetration(m, d, ids) > 0.0;
}

}  // namespace tacsim::sim
