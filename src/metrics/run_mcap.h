#pragma once
// run.mcap: a run for Foxglove, written from the run folder's files after the run (the
// simulation never sees it). JSON messages with Foxglove's published schemas
// (foxglove_schemas.h): the frames world -> body, body -> plate, world -> wall and world -> S as
// foxglove.FrameTransform, the vehicle, end-effector and wall as a foxglove.SceneUpdate
// (run_scene.h), the true (the paper's, from motion capture) and estimated TCP and body in S and
// the simulated tip in S as foxglove.PoseInFrame per row and as whole paths
// (foxglove.PosesInFrame), the physical truth and the motion capture the vehicle received apart
// in W, every log.csv column on /tacsim/log and the mission events and fault windows as
// foxglove.Log. docs/foxglove.md lists the topics.

#include <cstdint>
#include <string>
#include <vector>

#include "metrics/contact_phase.h"
#include "metrics/run_log.h"
#include "metrics/run_scene.h"

namespace tacsim::metrics {

struct RunMcapInput {
  std::vector<LogRow> rows;          ///< log.csv
  std::vector<std::string> columns;  ///< log.csv's header
  std::vector<std::string> lines;    ///< log.csv's data lines, one per row (its numbers' text)
  std::vector<EventRecord> events;   ///< events.csv (may be empty)
  PhaseTimes phase;                  ///< t_c: where S and the paths start
  RunSceneGeometry scene;
  /// the fault_flags bits of the scenario's mocap_dropout faults: rows with one set get no
  /// motion-capture message (the vehicle received none)
  std::uint32_t mocap_dropout_flags = 0;
};

/// The topics of run.mcap, in the order their channels are declared.
const std::vector<std::string>& RunMcapTopics();

/// Writes `input` to `path` (through a temporary file renamed at the end).
/// @throws rosbag::BagError naming the path when it cannot write.
void WriteRunMcap(const RunMcapInput& input, const std::string& path);

}  // namespace tacsim::metrics
