#pragma once
// One mapping from a command's failure to its exit status (README, "Exit status"), shared by the
// subcommands instead of a ladder of catch blocks in each.

#include <exception>
#include <string>

namespace tacsim::app {

/// `tacsim run` / `tacsim batch`: the simulation ran (status ok) but a mission did not complete
/// (metrics.json mission_outcome says why).
constexpr int kExitMissionIncomplete = 4;

/// 1 when results could not be written (OutputError), 2 for bad input (ScenarioError,
/// InputError and anything else a command's set-up throws).
int ExitCodeFor(const std::exception& error);

/// Prints the failure to stderr (a ScenarioError's `file:line:col` lines as they are, anything
/// else as `who: what`) and returns ExitCodeFor(error).
int FailWith(const std::string& who, const std::exception& error);

}  // namespace tacsim::app
