#pragma once
// MuJoCo's abstract scene and GPU context for one run, drawn into the current GL context: the
// model's geoms, the overlays of a RunOverlay and the text panel. Renders from a private copy of
// the model, so the visual settings it changes (off-screen size, MSAA) never touch the physics.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "render/camera_rig.h"
#include "render/render_options.h"
#include "render/run_overlay.h"

namespace tacsim::render {

/// Empty when a `width` x `height` frame fits the model's off-screen buffer (MJCF
/// `<visual><global offwidth offheight>`) and suits H.264 (`even`); otherwise what is wrong.
std::string CheckFrameSize(const mjModel* m, int width, int height, bool even);

/// The wall plane of the model (the `wall` body's frame is the S-oriented surface frame).
WallPlane ModelWall(const mjModel* m, const mjData* d);

class SceneRenderer {
 public:
  /// Needs a current GL context. `framebuffer` is mjFB_OFFSCREEN (video) or mjFB_WINDOW (viewer).
  /// nullptr and `*error` when MuJoCo cannot use the context.
  static std::unique_ptr<SceneRenderer> Create(const mjModel* m, int framebuffer,
                                               const FrameOptions& options, std::string* error);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws `d` seen from `camera` into `viewport`, with the overlays of `overlay` (may be null)
  /// and, top right, the lines of `extra_titles` / `extra_values` (may be empty).
  void Render(const mjrRect& viewport, mjData* d, const CameraPose& camera,
              const RunOverlay* overlay, const std::string& extra_titles = "",
              const std::string& extra_values = "");

  /// The pixels of `viewport` as RGB, rows bottom-up (OpenGL order).
  void ReadPixels(const mjrRect& viewport, unsigned char* rgb);

  /// Applies a mouse motion (mjtMouse action, relative to the viewport height) to `camera`.
  void MoveCamera(int action, double dx, double dy, CameraPose* camera);

  const mjModel* model() const { return model_; }

 private:
  SceneRenderer() = default;

  mjModel* model_ = nullptr;  // the private copy
  int framebuffer_ = mjFB_OFFSCREEN;
  FrameOptions options_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  bool scene_made_ = false;
  bool context_made_ = false;
  std::string titles_, values_;
};

}  // namespace tacsim::render
