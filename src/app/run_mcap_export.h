#pragma once
// run.mcap of a run folder (metrics/run_mcap.h), from its files alone: scenario.yaml (the scene's
// geometry), log.csv and events.csv. `tacsim run --mcap` and `batch --mcap` call it after the run
// folder is complete, `tacsim export RUN_DIR --mcap FILE` on any run folder.

#include <string>

namespace tacsim::app {

/// Writes `out_file` from the run folder `run_dir`.
/// @throws InputError (campaign/run_inputs.h) for a missing or malformed file of the folder,
///         rosbag::BagError naming `out_file` when it cannot be written.
void ExportRunMcap(const std::string& run_dir, const std::string& out_file);

}  // namespace tacsim::app
