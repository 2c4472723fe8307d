// Unit: the TUM tracks cover the scored phase [t_c, end of the path) only, so evo-style
// evaluations compare what metrics.json scores; the *_to_end tracks run on to the end of the log.
#include "metrics/tum.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {

std::vector<double> Times(const std::string& text) {
  std::vector<double> t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) t.push_back(std::stod(line.substr(0, line.find(' '))));
  return t;
}

TEST(Tum, ScoredTracksStopAtTheEndOfThePathAndToEndTracksRunOn) {
  test::SyntheticOptions o;
  o.post_contact_rows = 20;  // departure: the true TCP leaves the wall, the estimate stands
  const std::vector<LogRow> rows = test::MakeLog(test::Line(0.3), test::Line(0.3), o);
  PhaseTimes phase;
  phase.t_contact_us = o.t_contact_us;
  phase.t_end_us = o.t_contact_us + 3000000;  // the 0.3 m path at 0.1 m/s
  const EeGeometry geometry;
  for (const TumTrack track :
       {TumTrack::kTcpTrue, TumTrack::kTcpEstimate, TumTrack::kBodyTrue, TumTrack::kBodyEstimate}) {
    const std::vector<double> t = Times(TumText(rows, phase, geometry, track));
    ASSERT_FALSE(t.empty()) << TumFileName(track);
    EXPECT_DOUBLE_EQ(t.front(), 2.0) << TumFileName(track) << " starts at t_c";
    EXPECT_LT(t.back(), 5.0) << TumFileName(track) << " ends before the end of the path";
    EXPECT_NEAR(t.back(), 4.95, 1e-9) << TumFileName(track) << " last row of the path";
  }
  for (const TumTrack track : {TumTrack::kTcpTrueToEnd, TumTrack::kTcpEstimateToEnd}) {
    const std::vector<double> t = Times(TumText(rows, phase, geometry, track));
    ASSERT_FALSE(t.empty());
    EXPECT_NEAR(t.back(), 1e-6 * rows.back().t_us, 1e-9) << TumFileName(track) << " runs on";
  }
  // no end of the path known (t_end -1): to the end of the log
  phase.t_end_us = -1;
  const std::vector<double> t = Times(TumText(rows, phase, geometry, TumTrack::kTcpTrue));
  EXPECT_NEAR(t.back(), 1e-6 * rows.back().t_us, 1e-9);
}

TEST(Tum, FileNamesAreDistinct) {
  std::vector<std::string> names;
  for (const auto& track : kTumTracks) names.emplace_back(track.name);
  EXPECT_EQ(names, (std::vector<std::string>{"tcp_true.tum", "tcp_est.tum", "body_true.tum",
                                             "body_est.tum", "tcp_true_to_end.tum",
                                             "tcp_est_to_end.tum"}));
}

}  // namespace
}  // namespace tacsim::metrics
