#include "render/scene_decorations.h"

#include <algorithm>

namespace tacsim::render {
namespace {

constexpr float kTruePathRgba[4] = {0.1f, 0.85f, 0.2f, 1.0f};
constexpr float kEstimatedPathRgba[4] = {0.9f, 0.1f, 0.8f, 1.0f};
constexpr float kForceRgba[4] = {1.0f, 0.85f, 0.0f, 1.0f};
constexpr double kPathRadius_m = 0.004;
constexpr double kPathLift_m = 0.006;  // off the wall surface, so the path is not hidden in it
constexpr double kForceScale_mpn = 0.05;
constexpr double kForceWidth_m = 0.008;
constexpr int kReservedGeoms = 16;  // left free for the arrow and later additions

mjvGeom* NewDecorGeom(mjvScene* scn, const float rgba[4]) {
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  mjvGeom* geom = scn->geoms + scn->ngeom;
  mjv_initGeom(geom, mjGEOM_NONE, nullptr, nullptr, nullptr, rgba);
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->emission = 0.4f;
  return geom;
}

bool AddConnector(mjvScene* scn, int type, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  double width_m, const float rgba[4]) {
  if ((b - a).squaredNorm() < 1e-12) return false;
  mjvGeom* geom = NewDecorGeom(scn, rgba);
  if (geom == nullptr) return false;
  mjv_makeConnector(geom, type, width_m, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  ++scn->ngeom;
  return true;
}

}  // namespace

int AddPathGeoms(mjvScene* scn, const std::vector<PathPoint>& path, const Eigen::Vector3d& offset_W,
                 double radius_m, const float rgba[4], int max_geoms) {
  if (path.size() < 2 || max_geoms <= 0) return 0;
  // every stride-th point, plus the last point of every segment
  const size_t stride =
      (path.size() - 1 + static_cast<size_t>(max_geoms) - 1) / static_cast<size_t>(max_geoms);
  int added = 0;
  size_t anchor = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    if (path[i].starts_segment) {
      anchor = i;
      continue;
    }
    const bool segment_ends = i + 1 == path.size() || path[i + 1].starts_segment;
    if (i - anchor < stride && !segment_ends) continue;
    if (added >= max_geoms) break;
    if (AddConnector(scn, mjGEOM_CAPSULE, path[anchor].p_W + offset_W, path[i].p_W + offset_W,
                     radius_m, rgba)) {
      ++added;
    } else if (scn->ngeom >= scn->maxgeom) {
      break;
    }
    anchor = i;
  }
  return added;
}

bool AddArrowGeom(mjvScene* scn, const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                  double width_m, const float rgba[4]) {
  return AddConnector(scn, mjGEOM_ARROW, from_W, to_W, width_m, rgba);
}

void AddOverlayGeoms(mjvScene* scn, const RunOverlay& overlay) {
  const Eigen::Vector3d lift = kPathLift_m * overlay.wall_normal_W();
  const int free_geoms = std::max(0, scn->maxgeom - scn->ngeom - kReservedGeoms);
  AddPathGeoms(scn, overlay.true_path().points(), lift, kPathRadius_m, kTruePathRgba,
               free_geoms / 2);
  // the estimate a little further out, so both stay visible where they coincide
  AddPathGeoms(scn, overlay.estimated_path().points(), 1.5 * lift, kPathRadius_m,
               kEstimatedPathRgba, free_geoms / 2);
  const ContactArrow& arrow = overlay.arrow();
  if (arrow.active) {
    AddArrowGeom(scn, arrow.p_WC, arrow.p_WC + kForceScale_mpn * arrow.f_W, kForceWidth_m,
                 kForceRgba);
  }
}

}  // namespace tacsim::render
