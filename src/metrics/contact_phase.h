#pragma once
// The contact phase of a run: from the first stable contact t_c to the end of the path, and the
// contact transitions that drive the estimator. Derived from events.csv (a simulated run) or from
// the log's in_contact column (any log, e.g. a replayed real flight).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/mission_types.h"
#include "core/named_values.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// Times of the scored phase [t_contact_us, t_end_us); -1 = none (t_end_us -1: to the end).
struct PhaseTimes {
  int64_t t_contact_us = -1;
  int64_t t_aligned_us = -1;
  int64_t t_end_us = -1;
};

/// events.csv types the simulation writes itself; the mission's events are
/// control::kMissionEventTypes.
enum class RunEventType { kFaultStart, kFaultStop, kRunFailed };
inline constexpr std::array<NamedValue<RunEventType>, 3> kRunEventTypes = {{
    {RunEventType::kFaultStart, "fault_start", "a fault window opens (detail: faults[i] ...)"},
    {RunEventType::kFaultStop, "fault_stop", "a fault window closes"},
    {RunEventType::kRunFailed, "run_failed", "the run stopped on a failure (detail: the reason)"},
}};
static_assert(RowsAreIndexed(kRunEventTypes), "kRunEventTypes: one row per RunEventType");
inline const char* ToString(RunEventType type) { return NameOf(kRunEventTypes, type); }

/// One row of events.csv (t_s,type,detail).
struct EventRecord {
  int64_t t_us = 0;
  std::string type;
  std::string detail;

  bool Is(control::MissionEventType event) const { return type == control::ToString(event); }
  bool Is(RunEventType event) const { return type == ToString(event); }
};

/// A StartContact (start = true) or StopContact call on the estimator at t_us.
struct ContactTransition {
  int64_t t_us = 0;
  bool start = true;
};

/// Reads events.csv; throws std::runtime_error naming file:line on malformed input.
std::vector<EventRecord> ReadEventsCsv(const std::string& path);

/// t_c = first contact_detected, t_aligned = first aligned, end of the path = the first
/// trajectory_finished or "->DEPART" state change (what `tacsim run` scores).
PhaseTimes PhaseTimesFromEvents(const std::vector<EventRecord>& events);

/// From the log alone: t_c = the first row with in_contact, t_aligned = the first row at or after
/// t_c with aligned, end = the row after the last in_contact row (the end of contact).
PhaseTimes PhaseTimesFromLog(const std::vector<LogRow>& rows);

/// The estimator calls the simulation made: contact_detected and contact_regained start,
/// contact_lost stops.
std::vector<ContactTransition> TransitionsFromEvents(const std::vector<EventRecord>& events);

/// From the in_contact column: every rising edge starts (at the row's time); a falling edge stops
/// when contact is regained later or the row's mission_state is LOST_CONTACT. The final falling
/// edge is the end of the contact phase (the vehicle departs): like the simulation, it does not
/// stop the estimator.
std::vector<ContactTransition> TransitionsFromLog(const std::vector<LogRow>& rows);

/// Index of the first row at or after t_us (rows.size() when none).
size_t FirstRowAt(const std::vector<LogRow>& rows, int64_t t_us);

}  // namespace tacsim::metrics
