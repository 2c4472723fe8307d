#pragma once
// The status of a run folder: the "status" of its metrics.json (written by the run) or of its
// run_failure.json (written by the batch for a run that left no metrics.json), and the status
// the sweep's results give a run that has not run. One table: writers, readers and the tables of
// a batch use these names.

#include <array>
#include <string_view>

#include "core/named_values.h"

namespace tacsim::app {

enum class RunStatus { kOk, kFailed, kCrashed, kNoMetrics, kMissing };
inline constexpr std::array<NamedValue<RunStatus>, 5> kRunStatuses = {{
    {RunStatus::kOk, "ok", "the simulation ran to its end (metrics.json)"},
    {RunStatus::kFailed, "failed", "the simulation stopped on a failure (metrics.json: failure)"},
    {RunStatus::kCrashed, "crashed", "the run's process was killed (run_failure.json)"},
    {RunStatus::kNoMetrics, "no_metrics",
     "the run's process exited without metrics.json (run_failure.json)"},
    {RunStatus::kMissing, "missing", "not run (yet): a sweep's results before its resume"},
}};
static_assert(RowsAreIndexed(kRunStatuses), "kRunStatuses: one row per RunStatus");

inline const char* ToString(RunStatus status) { return NameOf(kRunStatuses, status); }

/// True for the status of a run that ran to its end; false for any other word, or none.
inline bool IsOk(std::string_view status) { return status == ToString(RunStatus::kOk); }

}  // namespace tacsim::app
