#include "render/render_options.h"

namespace tacsim::render {

const char* ToString(CameraMode mode) {
  switch (mode) {
    case CameraMode::kSide:
      return "side";
    case CameraMode::kTop:
      return "top";
    case CameraMode::kFollow:
      return "follow";
    case CameraMode::kFree:
      return "free";
  }
  return "?";
}

const char* ToString(Backend backend) { return backend == Backend::kEgl ? "egl" : "osmesa"; }

FrameOptions PreviousDefaults(const FrameOptions& frame) {
  FrameOptions previous = frame;
  previous.floor_grid_m = 0.1;
  previous.geom_slices = 0;
  previous.geom_stacks = 0;
  return previous;
}

const char* ToString(Quality quality) { return quality == Quality::kHigh ? "high" : "fast"; }

std::optional<CameraMode> ParseCameraMode(const std::string& text) {
  for (CameraMode mode :
       {CameraMode::kSide, CameraMode::kTop, CameraMode::kFollow, CameraMode::kFree}) {
    if (text == ToString(mode)) return mode;
  }
  return std::nullopt;
}

std::optional<Backend> ParseBackend(const std::string& text) {
  if (text == "osmesa") return Backend::kOsmesa;
  if (text == "egl") return Backend::kEgl;
  return std::nullopt;
}

std::optional<Quality> ParseQuality(const std::string& text) {
  if (text == "fast") return Quality::kFast;
  if (text == "high") return Quality::kHigh;
  return std::nullopt;
}

}  // namespace tacsim::render
