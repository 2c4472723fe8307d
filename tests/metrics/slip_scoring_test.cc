// Slip-detection scoring on hand-made rows, and the log.csv slip columns: written,
// read back, and absent in logs written before them (read as zero).
#include "metrics/slip_scoring.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "metrics/metrics_json.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {
namespace {

// 20 Hz rows in contact from t = 0; slip distances per 50 ms window
std::vector<LogRow> Rows(const std::vector<double>& slip_x19_m,
                         const std::vector<double>& slip_x13_m, const std::vector<int>& flags) {
  std::vector<LogRow> rows(slip_x19_m.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].t_us = 50000 * static_cast<int64_t>(i);
    rows[i].est_valid = true;
    rows[i].true_slip_m[0] = slip_x19_m[i];
    rows[i].true_slip_m[1] = slip_x13_m[i];
    rows[i].est_slip = flags[i];
  }
  return rows;
}

TEST(SlipScoringTest, CountsAgainstTheTruthThreshold) {
  PhaseTimes phase;
  phase.t_contact_us = 0;
  // row 0 is the contact row (no window); then: X19 slides 5 mm (0.1 m/s) and is flagged (TP),
  // 0.5 mm (0.01 m/s, below 0.02) unflagged (TN), 2 mm unflagged (FN), nothing but flagged (FP),
  // X13 slides 3 mm and X19 is blamed (TP, wrong ball), X13 slides and is blamed (TP)
  const auto rows = Rows({0, 0.005, 0.0005, 0.002, 0, 0, 0}, {0, 0, 0, 0, 0, 0.003, 0.003},
                         {0, 1, 0, 0, 1, 1, 2});
  const SlipDetectionScore s = ScoreSlipDetection(rows, phase);
  EXPECT_EQ(s.samples, 6) << "scored rows";
  EXPECT_EQ(s.true_positive, 3) << "true positives";
  EXPECT_EQ(s.false_positive, 1) << "false positives";
  EXPECT_EQ(s.false_negative, 1) << "false negatives";
  EXPECT_EQ(s.ball_correct, 2) << "true positives naming the ball that slid";
  EXPECT_DOUBLE_EQ(s.precision, 0.75) << "precision 3 / 4";
  EXPECT_DOUBLE_EQ(s.recall, 0.75) << "recall 3 / 4";
  EXPECT_DOUBLE_EQ(s.flagged_per_100, 100.0 * 4 / 6) << "flagged per 100";
}

TEST(SlipScoringTest, UndefinedWithoutFlagsOrSlipAndOutsideThePhase) {
  PhaseTimes phase;
  phase.t_contact_us = 100000;  // rows 0-2 are before or at contact
  phase.t_end_us = 250000;      // rows 5.. are after the path
  auto rows =
      Rows({0.01, 0.01, 0.01, 0, 0, 0.01, 0.01}, {0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 0, 0, 1, 1});
  rows[4].est_valid = false;
  const SlipDetectionScore s = ScoreSlipDetection(rows, phase);
  EXPECT_EQ(s.samples, 1) << "only row 3 is in the phase with a valid estimate";
  EXPECT_LT(s.precision, 0.0) << "precision undefined without a flag";
  EXPECT_LT(s.recall, 0.0) << "recall undefined without true slip";
  const nlohmann::ordered_json j = SlipDetectionJson(s);
  EXPECT_TRUE(j["precision"].is_null()) << "undefined precision is null in metrics.json";
  EXPECT_TRUE(j["recall"].is_null()) << "undefined recall is null in metrics.json";
}

TEST(SlipLogColumnsTest, WrittenAndReadBackAndAbsentInOlderLogs) {
  const auto& columns = LogColumns();
  const size_t slip_end = columns.size() - kLogColumnsAddedForFeedback;
  ASSERT_GE(slip_end, kLogColumnsAddedForSlip);
  EXPECT_EQ(columns[slip_end - 3], "true_slip_x19_m") << "appended column";
  EXPECT_EQ(columns[slip_end - 2], "true_slip_x13_m") << "appended column";
  EXPECT_EQ(columns[slip_end - 1], "est_slip") << "appended column";
  EXPECT_EQ(columns[slip_end], "fb_p_SB_x") << "feedback columns after the slip columns";
  EXPECT_EQ(columns.back(), "des_p_SO_z") << "appended column";

  // the two older layouts: before the feedback columns, and before the slip columns too
  for (const size_t missing :
       {kLogColumnsAddedForFeedback, kLogColumnsAddedForFeedback + kLogColumnsAddedForSlip}) {
    std::string header, row;
    for (size_t i = 0; i + missing < columns.size(); ++i) {
      header += (i ? "," : "") + columns[i];
      row += i ? ",0" : "0.05";
    }
    std::istringstream old_log(header + "\n" + row + "\n");
    const std::vector<LogRow> rows = ParseLogCsv(old_log, "old.csv");
    ASSERT_EQ(rows.size(), 1u) << "rows of the older log without " << missing << " columns";
    EXPECT_EQ(rows[0].t_us, 50000) << "t_s of the older log";
    EXPECT_EQ(rows[0].est_slip, 0) << "est_slip of an older log";
    EXPECT_EQ(rows[0].true_slip_m[0], 0.0) << "true_slip_x19_m of an older log";
    EXPECT_FALSE(rows[0].feedback_tactile) << "fb_tactile of an older log";
    EXPECT_TRUE(IsLogHeader(std::vector<std::string>(columns.begin(), columns.end() - missing)))
        << "the older header (" << missing << " columns fewer) is a tacsim log header";
    // a row of the older layout in a new-layout file is still an error
    std::string new_header;
    for (const std::string& c : columns) new_header += (new_header.empty() ? "" : ",") + c;
    std::istringstream mixed(new_header + "\n" + row + "\n");
    EXPECT_THROW(ParseLogCsv(mixed, "mixed.csv"), std::runtime_error) << "short row, new header";
  }
  EXPECT_FALSE(IsLogHeader(std::vector<std::string>(columns.begin(), columns.end() - 1)))
      << "a header missing only some of the new columns is not";
  EXPECT_FALSE(IsLogHeader(std::vector<std::string>(columns.begin(), columns.end() - 3)))
      << "a header missing part of a column group is not";
}

}  // namespace
}  // namespace tacsim::metrics
