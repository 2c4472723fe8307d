#include "render/render_options.h"

namespace tacsim::render {

FrameOptions PreviousDefaults(const FrameOptions& frame) {
  FrameOptions previous = frame;
  previous.floor_grid_m = 0.1;
  previous.geom_slices = 0;
  previous.geom_stacks = 0;
  return previous;
}

}  // namespace tacsim::render
