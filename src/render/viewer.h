#pragma once
// The interactive viewer: a GLFW window running a Simulation live at a chosen speed, with the
// recorder's cameras and overlays. Keys: space pause, right arrow one frame (1/fps of simulated
// time) while paused, + / - speed (0.125x to 8x real time), c next camera (side, top, follow,
// free), Esc quit; mouse: left drag orbit, right drag pan, wheel zoom (switches to the free
// camera). A `screenshot_path` run renders `frames` frames without waiting, saves the last one
// as PNG and ends (for tests under `xvfb-run -a`).

#include <string>

#include "render/render_error.h"
#include "render/render_options.h"
#include "sim/simulation.h"

namespace tacsim::render {

struct ViewerOptions {
  FrameOptions frame;  ///< window size, start camera; fps = frame step of single steps
  double speed = 1.0;  ///< simulated seconds per real second, 0.125 .. 8
  bool start_paused = false;
  std::string screenshot_path;  ///< not empty: render `frames` frames, save the last, exit
  int frames = 30;
};

/// Runs the viewer until Esc, the window is closed, or the screenshot is written. kUnavailable
/// when there is no display or no GL context; kOutput when the screenshot cannot be written.
RenderError RunViewer(sim::Simulation* simulation, const ViewerOptions& options);

/// The speed factor one +/- step away from `speed`, within 0.125x .. 8x.
double NextSpeed(double speed, bool faster);

}  // namespace tacsim::render
