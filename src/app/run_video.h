#pragma once
// `tacsim run --video FILE`: records the run while it runs (the side camera, 640x480, 30 fps,
// OSMesa), through the same VideoRecorder as `tacsim render`. Compiles with rendering off, then
// StartRunVideo reports that rendering is unavailable.

#include <memory>
#include <string>

#include "sim/simulation.h"

namespace tacsim::app {

class RunVideo {
 public:
  virtual ~RunVideo() = default;
  /// After every Simulation::Step that returned true.
  virtual void OnTick(const sim::Simulation& simulation) = 0;
  /// Finishes the file; false and a one-line `*message` when it could not be completed.
  virtual bool Finish(std::string* message) = 0;
};

/// The recorder, or nullptr with a one-line `*message` and `*exit_code` (2 bad path or size, 3
/// rendering unavailable: no GL context, no ffmpeg, built without rendering).
std::unique_ptr<RunVideo> StartRunVideo(const sim::Simulation& simulation, const std::string& path,
                                        std::string* message, int* exit_code);

}  // namespace tacsim::app
