#include "metrics/report.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <set>
#include <sstream>

#include "metrics/metrics_json.h"
#include "metrics/mission_outcomes.h"

namespace tacsim::metrics {
namespace {

using Json = nlohmann::ordered_json;

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

GroupSummary Summarize(const std::string& name, const std::string& paper_set,
                       const std::vector<const ReportRun*>& runs,
                       const std::vector<double>& lengths_m, bool calibrated,
                       bool calibrated_physical) {
  GroupSummary g;
  g.name = name;
  g.paper_set = paper_set;
  g.runs = static_cast<int>(runs.size());
  std::vector<double> yaw, coverage;
  std::vector<SegmentError> raw, cal, cal_functional, raw_physical, cal_physical;
  for (const ReportRun* run : runs) {
    const std::string outcome = run->mission_outcome.empty() ? "unknown" : run->mission_outcome;
    auto counted = std::find_if(g.outcomes.begin(), g.outcomes.end(),
                                [&](const auto& entry) { return entry.first == outcome; });
    if (counted == g.outcomes.end()) {
      g.outcomes.emplace_back(outcome, 1);
    } else {
      ++counted->second;
    }
    g.completed += outcome == kCompletedOutcome ? 1 : 0;
    if (!run->scored) {
      g.failed.push_back(run->dir + ": " + run->failure);
      continue;
    }
    yaw.push_back(run->yaw_error_mean_deg);
    coverage.push_back(run->coverage_pct);
    if (run->has_slip_detection) {
      const SlipDetectionScore& s = run->slip_detection;
      ++g.slip_scored_runs;
      g.slip_detection.truth_speed_mps = s.truth_speed_mps;
      g.slip_detection.samples += s.samples;
      g.slip_detection.true_positive += s.true_positive;
      g.slip_detection.false_positive += s.false_positive;
      g.slip_detection.false_negative += s.false_negative;
      g.slip_detection.ball_correct += s.ball_correct;
    }
    raw.insert(raw.end(), run->segments_raw.begin(), run->segments_raw.end());
    cal.insert(cal.end(), run->segments_calibrated.begin(), run->segments_calibrated.end());
    cal_functional.insert(cal_functional.end(), run->segments_calibrated_functional.begin(),
                          run->segments_calibrated_functional.end());
    raw_physical.insert(raw_physical.end(), run->segments_raw_physical.begin(),
                        run->segments_raw_physical.end());
    cal_physical.insert(cal_physical.end(), run->segments_calibrated_physical.begin(),
                        run->segments_calibrated_physical.end());
  }
  g.n = static_cast<int>(yaw.size());
  g.yaw_error_deg = ComputeStats(yaw);
  g.coverage_mean_pct = ComputeStats(coverage).mean;
  g.raw = SummarizeTrackErrors(raw, lengths_m);
  g.raw_functional = SummarizeTrackErrors(FunctionalOnly(raw), lengths_m);
  g.raw_physical = SummarizeTrackErrors(raw_physical, lengths_m);
  if (calibrated) {
    g.calibrated = SummarizeTrackErrors(cal, lengths_m);
    g.calibrated_functional = SummarizeTrackErrors(FunctionalOnly(cal_functional), lengths_m);
  }
  if (calibrated_physical) g.calibrated_physical = SummarizeTrackErrors(cal_physical, lengths_m);
  g.paper = paper_set.empty() ? nullptr : FindPaperSet(paper_set);
  FinishSlipScore(&g.slip_detection);
  return g;
}

Json StatsJson(const Stats& s) {
  return {{"mean", s.mean}, {"min", s.min}, {"max", s.max}, {"std", s.std}};
}

Json TrackJson(const std::vector<TrackErrorSummary>& summaries, bool on_track) {
  Json j = Json::object();
  for (const TrackErrorSummary& s : summaries) {
    j[LengthKey(s.length_m)] = BoxStatsJson(on_track ? s.on_track_pct : s.off_track_pct);
  }
  return j;
}

// the track-error variants of a group, in table order: JSON/CSV key, summary.md label, and
// whether the variant exists only with its calibration (absent: null in JSON, no table rows)
struct TrackVariant {
  const char* key;
  const char* label;
  const std::vector<TrackErrorSummary>* summaries;
  bool needs_fit;
};

std::array<TrackVariant, 6> TrackVariants(const GroupSummary& g) {
  return {
      {{"raw", "raw", &g.raw, false},
       {"calibrated", "calibrated", &g.calibrated, true},
       {"raw_functional", "raw functional", &g.raw_functional, false},
       {"calibrated_functional", "calibrated functional", &g.calibrated_functional, true},
       {"raw_physical_truth", "raw, physical truth", &g.raw_physical, false},
       {"calibrated_physical_truth", "calibrated, physical truth", &g.calibrated_physical, true}}};
}

Json GroupJson(const GroupSummary& g) {
  Json j;
  j["name"] = g.name;
  j["paper_set"] = g.paper_set.empty() ? Json(nullptr) : Json(g.paper_set);
  j["runs"] = g.runs;
  j["n"] = g.n;
  j["failed"] = g.failed;
  j["completed"] = g.completed;
  Json outcomes = Json::object();
  for (const auto& [outcome, count] : g.outcomes) outcomes[outcome] = count;
  j["mission_outcomes"] = outcomes;
  j["yaw_error_deg"] = g.n > 0 ? StatsJson(g.yaw_error_deg) : Json(nullptr);
  j["coverage_pct_mean"] = g.n > 0 ? Json(g.coverage_mean_pct) : Json(nullptr);
  if (g.paper != nullptr) {
    j["paper"] = {{"n", g.paper->n},
                  {"yaw_error_deg",
                   {{"mean", g.paper->yaw_mean_deg},
                    {"min", g.paper->yaw_min_deg},
                    {"max", g.paper->yaw_max_deg},
                    {"std", g.paper->yaw_std_deg}}},
                  {"coverage_pct_mean", g.paper->coverage_pct}};
  } else {
    j["paper"] = nullptr;
  }
  for (const bool on_track : {true, false}) {
    Json variants = Json::object();
    for (const TrackVariant& v : TrackVariants(g)) {
      const bool absent = v.needs_fit && v.summaries->empty();
      variants[v.key] = absent ? Json(nullptr) : TrackJson(*v.summaries, on_track);
    }
    j[on_track ? "on_track_pct" : "off_track_pct"] = variants;
  }
  // only batches with dual-ball runs get the key: the paper batches' summary keeps its keys
  if (g.slip_scored_runs > 0) {
    j["slip_detection"] = SlipDetectionJson(g.slip_detection);
    j["slip_detection"]["runs"] = g.slip_scored_runs;
  }
  return j;
}

std::string CsvNumber(double value, bool present) { return present ? Fixed(value, 4) : ""; }

// "completed 3, recovery_failed 1"
std::string OutcomeCounts(const GroupSummary& g, const char* separator) {
  std::string text;
  for (const auto& [outcome, count] : g.outcomes) {
    if (!text.empty()) text += separator;
    text += outcome + " " + std::to_string(count);
  }
  return text;
}

void OutcomeMarkdown(const Report& report, std::ostringstream* out) {
  std::ostringstream& o = *out;
  o << "\n## Mission outcomes\n\n";
  o << "A run's mission is `completed` when the whole path was flown and the vehicle landed; any "
       "other outcome (approach_timeout, align_timeout, recovery_failed, duration_elapsed, "
       "sim_failed) is a mission that did not do its job, whatever its coverage.\n\n";
  o << "| scenario | runs | completed | outcomes |\n|---|---|---|---|\n";
  for (const GroupSummary& g : report.scenarios) {
    o << "| " << g.name << " | " << g.runs << " | " << g.completed << " | "
      << OutcomeCounts(g, ", ") << " |\n";
  }
  o << "| total | " << report.total.runs << " | " << report.total.completed << " | "
    << OutcomeCounts(report.total, ", ") << " |\n";
  o << "\n### Runs\n\n| run | scenario | seed | status | mission outcome | coverage [%] |\n"
       "|---|---|---|---|---|---|\n";
  for (const ReportRun& run : report.runs) {
    o << "| " << run.dir << " | " << run.name << " | " << run.seed << " | "
      << (run.failure.rfind("status ", 0) == 0 ? run.failure : "ok") << " | "
      << (run.mission_outcome.empty() ? "unknown" : run.mission_outcome) << " | "
      << (run.coverage_pct_recorded >= 0 ? Fixed(run.coverage_pct_recorded, 1) : "-") << " |\n";
  }
}

void TableIIMarkdownRow(const GroupSummary& g, std::ostringstream* out) {
  std::ostringstream& o = *out;
  o << "| " << g.name << " | " << (g.paper_set.empty() ? "-" : g.paper_set) << " | " << g.n;
  if (g.n > 0) {
    o << " | " << Fixed(g.yaw_error_deg.mean, 2) << " | " << Fixed(g.yaw_error_deg.min, 2) << " | "
      << Fixed(g.yaw_error_deg.max, 2) << " | " << Fixed(g.yaw_error_deg.std, 2) << " | "
      << Fixed(g.coverage_mean_pct, 1);
  } else {
    o << " | - | - | - | - | -";
  }
  if (g.paper != nullptr) {
    o << " | " << g.paper->n << " | " << Fixed(g.paper->yaw_mean_deg, 1) << " | "
      << Fixed(g.paper->yaw_min_deg, 1) << " | " << Fixed(g.paper->yaw_max_deg, 1) << " | "
      << Fixed(g.paper->yaw_std_deg, 1) << " | " << Fixed(g.paper->coverage_pct, 1);
  } else {
    o << " | | | | | | ";
  }
  o << " | " << g.failed.size() << " |\n";
}

void TrackMarkdown(const GroupSummary& g, std::ostringstream* out) {
  std::ostringstream& o = *out;
  o << "\n### " << g.name << ": on-track / off-track error [% of segment length]\n\n";
  o << "| l [m] | variant | n | on p10 | p25 | p50 | p75 | p90 | out | off p10 | p25 | p50 | p75 "
       "| p90 | out |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < g.raw.size(); ++i) {
    for (const TrackVariant& v : TrackVariants(g)) {
      if (v.summaries->empty()) continue;
      const TrackErrorSummary& s = (*v.summaries)[i];
      o << "| " << LengthKey(s.length_m) << " | " << v.label << " | " << s.segments;
      for (const BoxStats* b : {&s.on_track_pct, &s.off_track_pct}) {
        if (b->count == 0) {
          o << " | - | - | - | - | - | -";
          continue;
        }
        o << " | " << Fixed(b->p10, 2) << " | " << Fixed(b->p25, 2) << " | " << Fixed(b->p50, 2)
          << " | " << Fixed(b->p75, 2) << " | " << Fixed(b->p90, 2) << " | " << b->outliers;
      }
      o << " |\n";
    }
  }
}

}  // namespace

const std::vector<PaperSetRow>& PaperTableII() {
  static const std::vector<PaperSetRow> table = {
      {"set1", "Line (0 deg), no alignment/distance control", 7, 5.5, 1.8, 11.9, 4.3, 99.9},
      {"set2", "Line (0 deg)", 8, 2.8, 0.9, 5.2, 1.7, 100.0},
      {"set3", "Line (15 deg)", 4, -3.3, -3.7, -3.0, 0.3, 60.1},
      {"set4", "Line (-10 deg)", 7, 2.0, -3.1, 4.3, 2.4, 83.1},
      {"set5", "Sine (0 deg), no alignment/distance control", 6, 5.3, -1.2, 14.5, 6.9, 93.3},
      {"total", "all", 32, 2.9, -3.7, 14.8, 4.6, 90.0},
  };
  return table;
}

const PaperSetRow* FindPaperSet(const std::string& set) {
  for (const PaperSetRow& row : PaperTableII()) {
    if (row.set == set) return &row;
  }
  return nullptr;
}

Report BuildReport(const std::vector<ReportRun>& runs, const std::vector<double>& lengths_m,
                   const CalibrationResult* calibration,
                   const CalibrationResult* calibration_functional,
                   const CalibrationResult* calibration_physical) {
  Report report;
  report.segment_lengths_m = lengths_m;
  for (const ReportRun& run : runs) {
    ReportRun listed = run;
    listed.segments_raw.clear();
    listed.segments_calibrated.clear();
    listed.segments_calibrated_functional.clear();
    listed.segments_raw_physical.clear();
    listed.segments_calibrated_physical.clear();
    report.runs.push_back(std::move(listed));
  }
  report.calibrated = calibration != nullptr;
  if (calibration != nullptr) report.calibration = *calibration;
  if (calibration_functional != nullptr) report.calibration_functional = *calibration_functional;
  report.calibrated_physical = calibration_physical != nullptr;
  if (calibration_physical != nullptr) report.calibration_physical = *calibration_physical;
  std::vector<std::string> names;
  for (const ReportRun& run : runs) {
    bool known = false;
    for (const std::string& name : names) known = known || name == run.name;
    if (!known) names.push_back(run.name);
  }
  std::set<std::string> paper_sets;
  for (const std::string& name : names) {
    std::vector<const ReportRun*> group;
    std::string paper_set;
    for (const ReportRun& run : runs) {
      if (run.name != name) continue;
      group.push_back(&run);
      if (paper_set.empty()) paper_set = run.paper_set;
    }
    if (FindPaperSet(paper_set) != nullptr) paper_sets.insert(paper_set);
    report.scenarios.push_back(Summarize(name, paper_set, group, lengths_m, report.calibrated,
                                         report.calibrated_physical));
  }
  std::vector<const ReportRun*> all;
  for (const ReportRun& run : runs) all.push_back(&run);
  const bool all_sets = paper_sets.size() == 5 && paper_sets.count("total") == 0;
  report.total = Summarize("total", all_sets ? "total" : "", all, lengths_m, report.calibrated,
                           report.calibrated_physical);
  return report;
}

namespace {

// precision and recall of the dual-ball slip flag, pooled per scenario (dual_ball runs only)
void SlipMarkdown(const Report& report, std::ostringstream* out) {
  bool any = false;
  for (const GroupSummary& g : report.scenarios) any = any || g.slip_scored_runs > 0;
  if (!any) return;
  std::ostringstream& o = *out;
  o << "\n## Slip detection (estimator.fusion: dual_ball)\n\n";
  o << "The per-sample slip flag against the truth: a sample truly slips when a ball's mean "
       "contact-point slip speed over the trackball window exceeds "
    << Fixed(report.total.slip_detection.truth_speed_mps, 3)
    << " m/s; counts pooled over the scenario's runs (docs/metrics.md).\n\n";
  o << "| scenario | runs | samples | TP | FP | FN | precision | recall | flagged per 100 | right "
       "ball |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const auto row = [&](const GroupSummary& g) {
    const SlipDetectionScore& s = g.slip_detection;
    const auto share = [](double x) { return x < 0.0 ? std::string("-") : Fixed(x, 3); };
    o << "| " << g.name << " | " << g.slip_scored_runs << " | " << s.samples << " | "
      << s.true_positive << " | " << s.false_positive << " | " << s.false_negative << " | "
      << share(s.precision) << " | " << share(s.recall) << " | " << Fixed(s.flagged_per_100, 2)
      << " | " << s.ball_correct << " |\n";
  };
  for (const GroupSummary& g : report.scenarios) {
    if (g.slip_scored_runs > 0) row(g);
  }
  if (report.scenarios.size() > 1 && report.total.slip_scored_runs > 0) row(report.total);
}

}  // namespace

namespace {

// "k_scale K, phi_offset_deg P (N segments)" of a secondary fit, warned when it hit its range
std::string FitText(const CalibrationResult& fit) {
  std::string text = "k_scale " + Fixed(fit.k_scale, 5) + ", phi_offset_deg " +
                     Fixed(fit.phi_offset_deg, 4) + " (" + std::to_string(fit.segments) +
                     " segments";
  if (fit.k_scale_at_bound || fit.phi_offset_at_bound) text += ", at the end of its search range";
  return text + ")";
}

}  // namespace

std::string ReportMarkdown(const Report& report) {
  std::ostringstream o;
  o << "# tacsim report\n\n";
  o << "## Table II: yaw error and coverage\n\n";
  o << "Yaw error = gamma_SB,est - gamma_SB,true: per run the mean over the contact phase, then "
       "mean/min/max/std (sample) across the N scored runs; coverage = mean of the per-run "
       "coverage. Paper values (Schuster et al., IROS 2024, Table II) beside ours where the "
       "scenario reproduces a paper set.\n\n";
  o << "| scenario | paper set | N | yaw mean [deg] | min | max | std | coverage [%] | paper N | "
       "paper mean | min | max | std | coverage | not scored |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const GroupSummary& g : report.scenarios) TableIIMarkdownRow(g, &o);
  TableIIMarkdownRow(report.total, &o);
  OutcomeMarkdown(report, &o);

  o << "\n## On-track and off-track errors (paper Fig. 6)\n\n";
  o << "Consecutive segments of constant true path length l over the contact phase, pooled over "
       "the runs; errors in percent of the segment's true length (on-track = L_true - L_odom, "
       "positive = odometry too short; off-track = tan(angle) |chord_true|, positive = estimate "
       "turned counter-clockwise seen from the UAV). raw = the estimate as flown";
  if (report.calibrated) {
    o << "; calibrated = re-estimated with k_scale " << Fixed(report.calibration.k_scale, 5)
      << ", phi_offset_deg " << Fixed(report.calibration.phi_offset_deg, 4) << " and a "
      << report.calibration.median_window << "-sample median (fit on this batch, "
      << report.calibration.segments << " segments)";
    if (report.calibration.k_scale_at_bound || report.calibration.phi_offset_at_bound) {
      o << " - WARNING: the fit sits at the end of its search range (no value zeroes the median "
           "error), so these runs are far from calibrated operation";
    }
  }
  o << ". The functional variants pool only the segments that lie wholly in covered coverage "
       "windows (the odometry was functional: spring compressed, estimate valid, at least "
       "min_ratio of the true motion seen; docs/metrics.md)";
  if (report.calibrated) {
    o << "; calibrated functional = re-estimated with the fit on those segments: "
      << FitText(report.calibration_functional);
  }
  o << ". Raw, physical truth = as flown, scored against the simulation's contact-point truth "
       "(the simulated ball tip and wall, no motion-capture noise; docs/metrics.md)";
  if (report.calibrated_physical) {
    o << "; calibrated, physical truth = re-estimated with the fit against that truth: "
      << FitText(report.calibration_physical);
  }
  o << ". Paper: calibrated p10/p90 a little above +-5 % on-track and within +-2.5 % "
       "off-track.\n";
  for (const GroupSummary& g : report.scenarios) TrackMarkdown(g, &o);
  if (report.scenarios.size() > 1) TrackMarkdown(report.total, &o);

  SlipMarkdown(report, &o);

  bool any_failed = false;
  for (const GroupSummary& g : report.scenarios) any_failed = any_failed || !g.failed.empty();
  if (any_failed) {
    o << "\n## Runs not scored\n\n";
    for (const GroupSummary& g : report.scenarios) {
      for (const std::string& f : g.failed) o << "- " << f << "\n";
    }
  }
  return o.str();
}

std::string ReportCsv(const Report& report) {
  std::ostringstream o;
  o << "scenario,paper_set,runs,n,not_scored,yaw_error_mean_deg,yaw_error_min_deg,"
       "yaw_error_max_deg,yaw_error_std_deg,coverage_mean_pct,paper_n,paper_yaw_error_mean_deg,"
       "paper_yaw_error_min_deg,paper_yaw_error_max_deg,paper_yaw_error_std_deg,"
       "paper_coverage_mean_pct,completed,mission_outcomes\n";
  std::vector<const GroupSummary*> groups;
  for (const GroupSummary& g : report.scenarios) groups.push_back(&g);
  groups.push_back(&report.total);
  for (const GroupSummary* g : groups) {
    const bool ours = g->n > 0;
    const bool paper = g->paper != nullptr;
    o << g->name << ',' << g->paper_set << ',' << g->runs << ',' << g->n << ',' << g->failed.size()
      << ',' << CsvNumber(g->yaw_error_deg.mean, ours) << ','
      << CsvNumber(g->yaw_error_deg.min, ours) << ',' << CsvNumber(g->yaw_error_deg.max, ours)
      << ',' << CsvNumber(g->yaw_error_deg.std, ours) << ','
      << CsvNumber(g->coverage_mean_pct, ours) << ',' << (paper ? std::to_string(g->paper->n) : "")
      << ',' << CsvNumber(paper ? g->paper->yaw_mean_deg : 0, paper) << ','
      << CsvNumber(paper ? g->paper->yaw_min_deg : 0, paper) << ','
      << CsvNumber(paper ? g->paper->yaw_max_deg : 0, paper) << ','
      << CsvNumber(paper ? g->paper->yaw_std_deg : 0, paper) << ','
      << CsvNumber(paper ? g->paper->coverage_pct : 0, paper) << ',' << g->completed << ','
      << OutcomeCounts(*g, "; ") << '\n';
  }
  return o.str();
}

std::string TrackErrorsCsv(const Report& report) {
  std::ostringstream o;
  o << "scenario,variant,metric,length_m,n,p10,p25,p50,p75,p90,outliers\n";
  std::vector<const GroupSummary*> groups;
  for (const GroupSummary& g : report.scenarios) groups.push_back(&g);
  groups.push_back(&report.total);
  for (const GroupSummary* g : groups) {
    for (const TrackVariant& v : TrackVariants(*g)) {
      for (const TrackErrorSummary& s : *v.summaries) {
        for (int metric = 0; metric < 2; ++metric) {
          const BoxStats& b = metric == 0 ? s.on_track_pct : s.off_track_pct;
          const bool present = b.count > 0;
          o << g->name << ',' << v.key << ',' << (metric == 0 ? "on_track_pct" : "off_track_pct")
            << ',' << LengthKey(s.length_m) << ',' << b.count << ',' << CsvNumber(b.p10, present)
            << ',' << CsvNumber(b.p25, present) << ',' << CsvNumber(b.p50, present) << ','
            << CsvNumber(b.p75, present) << ',' << CsvNumber(b.p90, present) << ',' << b.outliers
            << '\n';
        }
      }
    }
  }
  return o.str();
}

Json ReportJson(const Report& report) {
  Json j;
  Json lengths = Json::array();
  for (double l : report.segment_lengths_m) lengths.push_back(l);
  j["segment_lengths_m"] = lengths;
  const auto fit = [](bool fitted, const CalibrationResult& c) {
    if (!fitted) return Json(nullptr);
    return Json{{"k_scale", c.k_scale},
                {"phi_offset_deg", c.phi_offset_deg},
                {"median_window", c.median_window},
                {"segments", c.segments}};
  };
  j["calibration"] = fit(report.calibrated, report.calibration);
  j["calibration_functional"] = fit(report.calibrated, report.calibration_functional);
  j["calibration_physical_truth"] = fit(report.calibrated_physical, report.calibration_physical);
  Json scenarios = Json::array();
  for (const GroupSummary& g : report.scenarios) scenarios.push_back(GroupJson(g));
  j["scenarios"] = scenarios;
  j["total"] = GroupJson(report.total);
  Json runs = Json::array();
  for (const ReportRun& run : report.runs) {
    runs.push_back(
        {{"dir", run.dir},
         {"scenario", run.name},
         {"seed", run.seed},
         {"scored", run.scored},
         {"failure", run.failure.empty() ? Json(nullptr) : Json(run.failure)},
         {"mission_outcome",
          run.mission_outcome.empty() ? Json(nullptr) : Json(run.mission_outcome)},
         {"coverage_pct",
          run.coverage_pct_recorded >= 0 ? Json(run.coverage_pct_recorded) : Json(nullptr)}});
  }
  j["runs"] = runs;
  return j;
}

}  // namespace tacsim::metrics
