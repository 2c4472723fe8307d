#pragma once
// The words of metrics.json's mission_outcome: how a run's mission ended.

#include <array>
#include <cstddef>

#include "control/mission_names.h"
#include "core/named_values.h"

namespace tacsim::metrics {

/// The mission's own success ("completed").
/// (The generated table holds one row per value in enum order, so the value indexes it; a
/// search through NameOf compares pointers, which the sanitizer build cannot evaluate here.)
inline constexpr const char* kCompletedOutcome =
    control::kMissionOutcomes[static_cast<std::size_t>(control::MissionOutcome::kCompleted)].name;

/// What metrics.json's mission_outcome says when the run, not the mission, ended it.
enum class RunEnd { kDurationElapsed, kSimFailed };
inline constexpr std::array<NamedValue<RunEnd>, 2> kRunEnds = {{
    {RunEnd::kDurationElapsed, "duration_elapsed", "the run's duration_s ended before the mission"},
    {RunEnd::kSimFailed, "sim_failed", "the simulation failed"},
}};
static_assert(RowsAreIndexed(kRunEnds), "kRunEnds: one row per RunEnd");

/// The outcomes metrics.json can hold (sim::RunResult::mission_outcome): the mission's own
/// (control::kMissionOutcomes but in_progress, which a run reports as duration_elapsed), then
/// the run's two.
inline constexpr std::array<NamedChoice, control::kMissionOutcomes.size() - 1 + kRunEnds.size()>
    kMissionOutcomes = [] {
      std::array<NamedChoice, control::kMissionOutcomes.size() - 1 + kRunEnds.size()> rows{};
      std::size_t n = 0;
      for (const auto& row : control::kMissionOutcomes) {
        if (row.value != control::MissionOutcome::kInProgress) rows[n++] = {row.name, row.doc};
      }
      for (const auto& row : kRunEnds) rows[n++] = {row.name, row.doc};
      return rows;
    }();

}  // namespace tacsim::metrics
