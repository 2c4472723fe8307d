// The contact phase and the estimator's contact transitions from events.csv and from the log's
// in_contact column.

#include "metrics/contact_phase.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "control/mission_types.h"

namespace tacsim::metrics {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(ContactPhaseTest, EventsGiveContactAlignmentAndPathEnd) {
  const std::string path = WriteTemp("tacsim_metrics_events.csv",
                                     "t_s,type,detail\n"
                                     "15.500000,contact_detected,\n"
                                     "15.500000,state_changed,APPROACH->CONTACT\n"
                                     "15.550000,aligned,\n"
                                     "17.000000,contact_lost,\n"
                                     "17.500000,contact_regained,\n"
                                     "19.550000,trajectory_finished,\n"
                                     "20.550000,state_changed,FOLLOW->DEPART\n");
  const std::vector<EventRecord> events = ReadEventsCsv(path);
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(events[1].detail, "APPROACH->CONTACT");
  const PhaseTimes phase = PhaseTimesFromEvents(events);
  EXPECT_EQ(phase.t_contact_us, 15500000);
  EXPECT_EQ(phase.t_aligned_us, 15550000);
  EXPECT_EQ(phase.t_end_us, 19550000) << "the path ends at trajectory_finished";
  const std::vector<ContactTransition> t = TransitionsFromEvents(events);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_TRUE(t[0].start);
  EXPECT_FALSE(t[1].start);
  EXPECT_EQ(t[1].t_us, 17000000);
  EXPECT_TRUE(t[2].start);
}

TEST(ContactPhaseTest, MalformedEventsNameFileAndLine) {
  const std::string path =
      WriteTemp("tacsim_metrics_bad_events.csv", "t_s,type,detail\n1.0,aligned,\nx,y\n");
  try {
    ReadEventsCsv(path);
    FAIL() << "no error for a bad time";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3:"), std::string::npos) << e.what();
  }
}

TEST(ContactPhaseTest, InContactEdgesStartAndStopButTheDepartureDoesNot) {
  // contact 1-3, lost 4 (LOST_CONTACT), regained 5-7, departs at 8
  std::vector<LogRow> rows(10);
  const bool contact[10] = {false, true, true, true, false, true, true, true, false, false};
  for (int i = 0; i < 10; ++i) {
    rows[i].t_us = i * 50000;
    rows[i].in_contact = contact[i];
  }
  rows[4].mission_state = static_cast<int>(control::MissionState::kLostContact);
  rows[8].mission_state = static_cast<int>(control::MissionState::kDepart);
  const std::vector<ContactTransition> t = TransitionsFromLog(rows);
  ASSERT_EQ(t.size(), 3u) << "start, stop, start; no stop at the departure";
  EXPECT_EQ(t[0].t_us, 50000);
  EXPECT_FALSE(t[1].start);
  EXPECT_EQ(t[1].t_us, 200000);
  EXPECT_EQ(t[2].t_us, 250000);
  const PhaseTimes phase = PhaseTimesFromLog(rows);
  EXPECT_EQ(phase.t_contact_us, 50000);
  EXPECT_EQ(phase.t_end_us, 400000);
}

}  // namespace
}  // namespace tacsim::metrics
