#include "metrics/contact_phase.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "control/mission_types.h"

namespace tacsim::metrics {

using Event = control::MissionEventType;

size_t FirstRowAt(const std::vector<LogRow>& rows, int64_t t_us) {
  size_t i = 0;
  while (i < rows.size() && rows[i].t_us < t_us) ++i;
  return i;
}

std::vector<EventRecord> ReadEventsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open events file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("t_s,type", 0) != 0) {
    throw std::runtime_error(path + ":1: not an events.csv (header t_s,type,detail expected)");
  }
  std::vector<EventRecord> events;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const size_t comma1 = line.find(',');
    const size_t comma2 = comma1 == std::string::npos ? comma1 : line.find(',', comma1 + 1);
    char* end = nullptr;
    const std::string time_text = line.substr(0, comma1);
    const double t_s = std::strtod(time_text.c_str(), &end);
    if (comma1 == std::string::npos || time_text.empty() || *end != '\0' || !std::isfinite(t_s)) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": expected t_s,type,detail");
    }
    EventRecord event;
    event.t_us = std::llround(t_s * 1e6);
    event.type = line.substr(comma1 + 1,
                             comma2 == std::string::npos ? std::string::npos : comma2 - comma1 - 1);
    if (comma2 != std::string::npos) event.detail = line.substr(comma2 + 1);
    events.push_back(event);
  }
  return events;
}

PhaseTimes PhaseTimesFromEvents(const std::vector<EventRecord>& events) {
  PhaseTimes phase;
  for (const EventRecord& event : events) {
    if (event.Is(Event::kContactDetected) && phase.t_contact_us < 0)
      phase.t_contact_us = event.t_us;
    if (event.Is(Event::kAligned) && phase.t_aligned_us < 0) phase.t_aligned_us = event.t_us;
    if (phase.t_end_us < 0 && (event.Is(Event::kTrajectoryFinished) ||
                               event.detail.find("->DEPART") != std::string::npos)) {
      phase.t_end_us = event.t_us;
    }
  }
  return phase;
}

PhaseTimes PhaseTimesFromLog(const std::vector<LogRow>& rows) {
  PhaseTimes phase;
  size_t last_contact = rows.size();
  for (size_t i = 0; i < rows.size(); ++i) {
    const LogRow& row = rows[i];
    if (!row.in_contact) continue;
    if (phase.t_contact_us < 0) phase.t_contact_us = row.t_us;
    last_contact = i;
  }
  for (const LogRow& row : rows) {
    if (phase.t_contact_us >= 0 && row.t_us >= phase.t_contact_us && row.aligned) {
      phase.t_aligned_us = row.t_us;
      break;
    }
  }
  if (last_contact + 1 < rows.size()) phase.t_end_us = rows[last_contact + 1].t_us;
  return phase;
}

std::vector<ContactTransition> TransitionsFromEvents(const std::vector<EventRecord>& events) {
  std::vector<ContactTransition> transitions;
  for (const EventRecord& event : events) {
    if (event.Is(Event::kContactDetected) || event.Is(Event::kContactRegained)) {
      transitions.push_back({event.t_us, true});
    } else if (event.Is(Event::kContactLost)) {
      transitions.push_back({event.t_us, false});
    }
  }
  return transitions;
}

std::vector<ContactTransition> TransitionsFromLog(const std::vector<LogRow>& rows) {
  constexpr int kLostContact = static_cast<int>(control::MissionState::kLostContact);
  std::vector<ContactTransition> transitions;
  size_t last_rise = rows.size();
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].in_contact && (i == 0 || !rows[i - 1].in_contact)) last_rise = i;
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const bool was = i > 0 && rows[i - 1].in_contact;
    if (rows[i].in_contact && !was) transitions.push_back({rows[i].t_us, true});
    const bool regained_later = last_rise != rows.size() && last_rise > i;
    if (!rows[i].in_contact && was && (regained_later || rows[i].mission_state == kLostContact)) {
      transitions.push_back({rows[i].t_us, false});
    }
  }
  return transitions;
}

}  // namespace tacsim::metrics
