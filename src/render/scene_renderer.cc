#include "render/scene_renderer.h"

#include <algorithm>

#include "render/mjr_guard.h"
#include "render/scene_decorations.h"

namespace tacsim::render {
namespace {

// room for the model's geoms plus the two paths (each capsule one geom)
constexpr int kOverlayGeoms = 6000;

mjvCamera ToMjvCamera(const CameraPose& pose) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = pose.lookat[i];
  camera.distance = pose.distance_m;
  camera.azimuth = pose.azimuth_deg;
  camera.elevation = pose.elevation_deg;
  return camera;
}

CameraPose FromMjvCamera(const mjvCamera& camera) {
  CameraPose pose;
  pose.lookat = Eigen::Vector3d(camera.lookat[0], camera.lookat[1], camera.lookat[2]);
  pose.distance_m = camera.distance;
  pose.azimuth_deg = camera.azimuth;
  pose.elevation_deg = camera.elevation;
  return pose;
}

int FontScaleFor(int height) {
  if (height <= 600) return mjFONTSCALE_100;
  if (height <= 900) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

}  // namespace

std::string CheckFrameSize(const mjModel* m, int width, int height, bool even) {
  if (width < 16 || height < 16) return "the frame must be at least 16 x 16 pixels";
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight) {
    return "a " + std::to_string(width) + "x" + std::to_string(height) +
           " frame does not fit the model's off-screen buffer of " +
           std::to_string(m->vis.global.offwidth) + "x" + std::to_string(m->vis.global.offheight) +
           " (MJCF <visual><global offwidth offheight>)";
  }
  if (even && (width % 2 != 0 || height % 2 != 0)) {
    return "H.264 (yuv420p) needs an even width and height";
  }
  return "";
}

WallPlane ModelWall(const mjModel* m, const mjData* d) {
  const int wall = mj_name2id(m, mjOBJ_BODY, "wall");
  WallPlane plane;
  if (wall < 0) return plane;
  plane.p_W = Eigen::Vector3d(d->xpos[3 * wall], d->xpos[3 * wall + 1], d->xpos[3 * wall + 2]);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) plane.R_WS(i, j) = d->xmat[9 * wall + 3 * i + j];
  }
  return plane;
}

std::unique_ptr<SceneRenderer> SceneRenderer::Create(const mjModel* m, int framebuffer,
                                                     const FrameOptions& options,
                                                     std::string* error) {
  std::unique_ptr<SceneRenderer> renderer(new SceneRenderer());
  renderer->framebuffer_ = framebuffer;
  renderer->options_ = options;
  renderer->model_ = mj_copyModel(nullptr, m);
  mjModel* copy = renderer->model_;
  // the off-screen buffer is exactly the frame; MSAA only at high quality
  copy->vis.global.offwidth = std::max(options.width, 16);
  copy->vis.global.offheight = std::max(options.height, 16);
  copy->vis.quality.offsamples = options.quality == Quality::kHigh ? 4 : 0;
  if (options.geom_slices > 0) copy->vis.quality.numslices = options.geom_slices;
  if (options.geom_stacks > 0) copy->vis.quality.numstacks = options.geom_stacks;
  const int floor = mj_name2id(copy, mjOBJ_GEOM, "floor");
  if (floor >= 0 && copy->geom_type[floor] == mjGEOM_PLANE) {
    copy->geom_size[3 * floor + 2] = options.floor_grid_m;
  }
  // the sun grazes the wall; a brighter headlight keeps the wall and the drone readable
  const float headlight_ambient[3] = {0.25f, 0.25f, 0.25f};
  const float headlight_diffuse[3] = {0.55f, 0.55f, 0.55f};
  for (int i = 0; i < 3; ++i) {
    copy->vis.headlight.ambient[i] = headlight_ambient[i];
    copy->vis.headlight.diffuse[i] = headlight_diffuse[i];
  }

  mjv_defaultOption(&renderer->option_);
  mjv_defaultScene(&renderer->scene_);
  mjv_makeScene(copy, &renderer->scene_, copy->ngeom + copy->nsite + kOverlayGeoms);
  renderer->scene_made_ = true;
  const bool high = options.quality == Quality::kHigh;
  renderer->scene_.flags[mjRND_SHADOW] = high ? 1 : 0;
  renderer->scene_.flags[mjRND_REFLECTION] = high ? 1 : 0;

  mjr_defaultContext(&renderer->context_);
  if (!GuardedMakeContext(copy, &renderer->context_, FontScaleFor(options.height), error)) {
    return nullptr;
  }
  renderer->context_made_ = true;
  mjr_setBuffer(framebuffer, &renderer->context_);
  if (renderer->context_.currentBuffer != framebuffer) {
    *error = framebuffer == mjFB_OFFSCREEN ? "the GL context has no off-screen framebuffer"
                                           : "the GL context has no window framebuffer";
    return nullptr;
  }
  return renderer;
}

SceneRenderer::~SceneRenderer() {
  if (context_made_) mjr_freeContext(&context_);
  if (scene_made_) mjv_freeScene(&scene_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

void SceneRenderer::Render(const mjrRect& viewport, mjData* d, const CameraPose& camera,
                           const RunOverlay* overlay, const std::string& extra_titles,
                           const std::string& extra_values) {
  mjvCamera mjv_camera = ToMjvCamera(camera);
  mjv_updateScene(model_, d, &option_, nullptr, &mjv_camera, mjCAT_ALL, &scene_);
  if (overlay != nullptr && options_.paths) AddOverlayGeoms(&scene_, *overlay);
  mjr_setBuffer(framebuffer_, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (overlay != nullptr && options_.text_panel) {
    FormatStatus(overlay->status(), &titles_, &values_);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, titles_.c_str(), values_.c_str(),
                &context_);
    if (options_.paths) {
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, "green\nmagenta\nyellow",
                  "true TCP path\nestimated TCP path\ncontact force", &context_);
    }
  }
  if (!extra_titles.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, extra_titles.c_str(),
                extra_values.c_str(), &context_);
  }
}

void SceneRenderer::ReadPixels(const mjrRect& viewport, unsigned char* rgb) {
  mjr_readPixels(rgb, nullptr, viewport, &context_);
}

void SceneRenderer::MoveCamera(int action, double dx, double dy, CameraPose* camera) {
  mjvCamera mjv_camera = ToMjvCamera(*camera);
  mjv_moveCamera(model_, action, dx, dy, &scene_, &mjv_camera);
  *camera = FromMjvCamera(mjv_camera);
}

}  // namespace tacsim::render
