#pragma once
// Plain options of off-screen rendering and the viewer: which camera, which GL backend, the frame
// size and rate, and the quality switches. No GL, no MuJoCo.

#include <array>
#include <optional>
#include <string>

#include "core/named_values.h"

namespace tacsim::render {

/// The camera framings (render/camera_rig.h).
enum class CameraMode {
  kSide,    ///< along the wall surface from the side: drone, EE and wall in view
  kTop,     ///< from above, fixed over the take-off point and the wall
  kFollow,  ///< behind and above the body, tracking it
  kFree,    ///< viewer only: mouse orbit, never behind the wall
};

/// Where the off-screen GL context comes from.
enum class Backend {
  kOsmesa,  ///< Mesa's software rasteriser, no display, no GPU (default)
  kEgl,     ///< EGL device platform, surfaceless (GPU when there is one)
};

/// fast: no shadows, no reflections, no MSAA (about 3x faster); high: all three on.
enum class Quality { kFast, kHigh };

// the spellings of the command-line options (--camera, --backend, --quality)
inline constexpr std::array<NamedValue<CameraMode>, 4> kCameraModes = {{
    {CameraMode::kSide, "side", ""},
    {CameraMode::kTop, "top", ""},
    {CameraMode::kFollow, "follow", ""},
    {CameraMode::kFree, "free", ""},
}};
static_assert(RowsAreIndexed(kCameraModes), "kCameraModes: one row per CameraMode");
inline constexpr std::array<NamedValue<Backend>, 2> kBackends = {{
    {Backend::kOsmesa, "osmesa", ""},
    {Backend::kEgl, "egl", ""},
}};
static_assert(RowsAreIndexed(kBackends), "kBackends: one row per Backend");
inline constexpr std::array<NamedValue<Quality>, 2> kQualities = {{
    {Quality::kFast, "fast", ""},
    {Quality::kHigh, "high", ""},
}};
static_assert(RowsAreIndexed(kQualities), "kQualities: one row per Quality");

inline const char* ToString(CameraMode mode) { return NameOf(kCameraModes, mode); }
inline const char* ToString(Backend backend) { return NameOf(kBackends, backend); }
inline const char* ToString(Quality quality) { return NameOf(kQualities, quality); }
inline std::optional<CameraMode> ParseCameraMode(const std::string& text) {
  return ValueOf(kCameraModes, text);
}
inline std::optional<Backend> ParseBackend(const std::string& text) {
  return ValueOf(kBackends, text);
}
inline std::optional<Quality> ParseQuality(const std::string& text) {
  return ValueOf(kQualities, text);
}

/// What one rendered frame looks like.
struct FrameOptions {
  int width = 640;    ///< [px]
  int height = 480;   ///< [px]
  double fps = 30.0;  ///< frames per second of simulated time
  CameraMode camera = CameraMode::kSide;
  Quality quality = Quality::kFast;
  bool text_panel = true;  ///< time, mission state, d, theta, odometry error
  bool paths = true;       ///< true and estimated TCP paths, contact-force arrow
  /// Grid spacing the floor plane is drawn with [m] (MJCF plane size[2], rendering only): the
  /// model's 0.1 m makes llvmpipe draw 360 000 quads; under directional lights a flat plane
  /// looks the same at 2 m, at 0.5-0.57 of the frame time (docs/render.md "Speed").
  double floor_grid_m = 2.0;
  /// Slices and stacks the round geoms (spheres, capsules, cylinders: rotors, legs, balls) are
  /// tessellated with (MuJoCo vis.quality numslices / numstacks, rendering only; 0 = the
  /// model's own 28 / 16). 16 / 8 halves llvmpipe's scene time; at the frame's scale the
  /// vehicle looks the same (docs/render.md "Speed").
  int geom_slices = 16;
  int geom_stacks = 8;
};

/// The frame options `tacsim render --benchmark` times beside the chosen ones: the defaults
/// before 2026-12-17 (floor grid 0.1 m, the model's own tessellation), so a speed-up is measured
/// in one run.
FrameOptions PreviousDefaults(const FrameOptions& frame);

}  // namespace tacsim::render
