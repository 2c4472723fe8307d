#include "campaign/sweep_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "campaign/plot_runner.h"
#include "campaign/report_pages.h"
#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"
#include "campaign/run_status.h"
#include "metrics/expect_check.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

// a metric column and where metrics.json keeps it (a path of keys: "0.1" is one key)
struct MetricColumn {
  std::string name;
  std::vector<std::string> path;
};

const std::vector<MetricColumn>& MetricColumns() {
  static const std::vector<MetricColumn> kColumns = [] {
    std::vector<MetricColumn> columns = {
        {"coverage_pct", {"coverage_pct"}},
        {"yaw_error_mean_deg", {"yaw_error_deg", "mean"}},
        {"yaw_error_std_deg", {"yaw_error_deg", "std"}},
        {"path_length_true_m", {"path_length_true_m"}},
        {"path_length_odom_m", {"path_length_odom_m"}},
        {"tcp_error_final_m", {"tcp_error_final_m"}},
        {"body_error_rms_m", {"body_error_m", "rms"}},
    };
    for (const char* track : {"on_track", "off_track"}) {
      for (const char* length : {"0.1", "0.5"}) {
        for (const char* p : {"p10", "p50", "p90"}) {
          columns.push_back({std::string(track) + "_" + length + "_" + p,
                             {std::string(track) + "_pct", length, p}});
        }
      }
    }
    return columns;
  }();
  return kColumns;
}

std::optional<double> Lookup(const nlohmann::json& j, const std::vector<std::string>& path) {
  const nlohmann::json* node = &j;
  for (const std::string& key : path) {
    if (!node->is_object() || !node->contains(key)) return std::nullopt;
    node = &(*node)[key];
  }
  if (!node->is_number()) return std::nullopt;
  return node->get<double>();
}

std::string Num(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

// a CSV field: quoted when it holds a comma, a quote or a space (list values such as [0, 2])
std::string Field(const std::string& text) {
  if (text.find_first_of(",\" ") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

struct PointStats {
  int runs = 0, ok = 0, failed = 0, missing = 0;
  std::map<std::string, int> outcomes;  ///< mission_outcome of ok runs
  std::vector<std::vector<double>> values =
      std::vector<std::vector<double>>(MetricColumns().size());
  std::vector<std::string> failures;         ///< "dir: reason"
  std::map<std::string, int> failure_kinds;  ///< short reason of the failed runs
  int Completed() const {
    const auto it = outcomes.find(metrics::kCompletedOutcome);
    return it == outcomes.end() ? 0 : it->second;
  }
};

// "status failed: crashed into the wall (a rotor disk ...)" -> "crashed into the wall"
std::string FailureKind(const std::string& reason) {
  std::string kind = reason;
  if (kind.rfind("status ", 0) == 0 && kind.find(": ") != std::string::npos) {
    kind = kind.substr(kind.find(": ") + 2);
  }
  const size_t paren = kind.find(" (");
  if (paren != std::string::npos) kind = kind.substr(0, paren);
  return kind.empty() ? reason : kind;
}

// the most frequent failure kind of a point ("" when none failed); ties: the first by name
std::string MainFailure(const std::map<std::string, int>& kinds) {
  std::string main;
  int count = 0;
  for (const auto& [kind, n] : kinds) {
    if (n > count) main = kind, count = n;
  }
  return main;
}

void MeanStd(const std::vector<double>& v, std::string* mean, std::string* std_dev) {
  mean->clear();
  std_dev->clear();
  if (v.empty()) return;
  double sum = 0.0;
  for (const double x : v) sum += x;
  const double m = sum / v.size();
  *mean = Num(m);
  if (v.size() < 2) return;
  double sq = 0.0;
  for (const double x : v) sq += (x - m) * (x - m);
  *std_dev = Num(std::sqrt(sq / (v.size() - 1)));
}

// the ok runs' metrics, the outcomes and the failures of each sweep point
std::map<int, PointStats> GatherPointStats(const std::string& dir, const BatchManifest& manifest,
                                           const std::vector<RunOutcome>& outcomes) {
  std::map<std::string, int> point_of;
  for (const PlannedRun& run : manifest.plan.runs) point_of[run.dir] = run.point;
  std::map<int, PointStats> stats;
  const std::vector<MetricColumn>& columns = MetricColumns();
  for (const RunOutcome& o : outcomes) {
    const auto it = point_of.find(o.dir);
    if (it == point_of.end() || it->second < 0) continue;
    PointStats& s = stats[it->second];
    ++s.runs;
    if (o.status == ToString(RunStatus::kMissing)) {
      ++s.missing;
      s.failures.push_back(o.dir + ": " + o.reason);
      continue;
    }
    if (!o.ok) {
      ++s.failed;
      s.failures.push_back(o.dir + ": " + o.reason);
      ++s.failure_kinds[FailureKind(o.reason)];
      continue;
    }
    ++s.ok;
    // a folder from before mission_outcome counts as completed, as in the batch table
    ++s.outcomes[o.mission_outcome.empty() ? metrics::kCompletedOutcome : o.mission_outcome];
    const nlohmann::json j = LoadMetricsJson((fs::path(dir) / o.dir).string());
    for (size_t c = 0; c < columns.size(); ++c) {
      if (const std::optional<double> value = Lookup(j, columns[c].path)) {
        s.values[c].push_back(*value);
      }
    }
  }
  return stats;
}

std::string CsvHeader(const SweepManifest& sweep) {
  std::string csv = "point";
  for (const std::string& axis : sweep.axes) csv += "," + Field(axis);
  csv += ",runs,ok,failed,missing";
  for (const std::string& name : metrics::MissionOutcomeNames()) csv += "," + name;
  csv += ",failure,completed_pct";
  for (const MetricColumn& c : MetricColumns()) csv += "," + c.name + "_mean," + c.name + "_std";
  csv += "\n";
  return csv;
}

std::string MarkdownHeader(const SweepManifest& sweep) {
  std::string md = "# Sweep " + sweep.name + "\n\n" + sweep.design + " design over " +
                   std::to_string(sweep.axes.size()) + " axes, " +
                   std::to_string(sweep.points.size()) + " points (`" + sweep.file +
                   "`).\n\n| point |";
  for (const std::string& axis : sweep.axes) md += " " + axis + " |";
  md +=
      " runs | ok | completed | not completed | coverage % | yaw error mean deg | on-track p50 "
      "% (0.1 m) |\n|---|";
  for (size_t a = 0; a < sweep.axes.size(); ++a) md += "---|";
  md += "---|---|---|---|---|---|---|\n";
  return md;
}

// a point's sweep.csv row
std::string CsvRow(int point, const std::vector<std::string>& values, const SweepManifest& sweep,
                   const PointStats& s) {
  std::string csv = std::to_string(point);
  for (size_t a = 0; a < sweep.axes.size(); ++a) {
    csv += "," + Field(a < values.size() ? values[a] : "");
  }
  csv += "," + std::to_string(s.runs) + "," + std::to_string(s.ok) + "," +
         std::to_string(s.failed) + "," + std::to_string(s.missing);
  for (const std::string& name : metrics::MissionOutcomeNames()) {
    const auto it = s.outcomes.find(name);
    csv += "," + std::to_string(it == s.outcomes.end() ? 0 : it->second);
  }
  csv += "," + Field(MainFailure(s.failure_kinds));
  csv += "," + (s.runs > 0 ? Num(100.0 * s.Completed() / s.runs) : std::string());
  for (size_t c = 0; c < MetricColumns().size(); ++c) {
    std::string mean, std_dev;
    MeanStd(s.values[c], &mean, &std_dev);
    csv += "," + mean + "," + std_dev;
  }
  csv += "\n";
  return csv;
}

// "2 crashed, 1 failed (reason), 1 missing": the point's runs that did not complete, "" if none
std::string NotCompletedText(const PointStats& s) {
  std::string not_completed;
  for (const std::string& name : metrics::MissionOutcomeNames()) {
    const auto it = s.outcomes.find(name);
    const int count = it == s.outcomes.end() ? 0 : it->second;
    if (name != metrics::kCompletedOutcome && count > 0) {
      not_completed += (not_completed.empty() ? "" : ", ") + std::to_string(count) + " " + name;
    }
  }
  if (s.failed > 0) {
    not_completed += (not_completed.empty() ? "" : ", ") + std::to_string(s.failed) + " failed (" +
                     MainFailure(s.failure_kinds) + ")";
  }
  if (s.missing > 0) {
    not_completed += (not_completed.empty() ? "" : ", ") + std::to_string(s.missing) + " missing";
  }
  return not_completed;
}

// "mean ± std" of metric column c with 3 significant digits (sweep.csv keeps 6), "-" when none
std::string MeanStdText(const PointStats& s, size_t c) {
  std::string mean, std_dev;
  MeanStd(s.values[c], &mean, &std_dev);
  if (mean.empty()) return std::string("-");
  const auto short_text = [](const std::string& t) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.3g", std::stod(t));
    return std::string(text);
  };
  return std_dev.empty() ? short_text(mean) : short_text(mean) + " ± " + short_text(std_dev);
}

// a point's row of the sweep.md table
std::string MarkdownRow(int point, const std::vector<std::string>& values,
                        const SweepManifest& sweep, const PointStats& s) {
  const std::string not_completed = NotCompletedText(s);
  std::string md = "| " + std::to_string(point) + " |";
  for (size_t a = 0; a < sweep.axes.size(); ++a) {
    md += " " + (a < values.size() ? values[a] : std::string()) + " |";
  }
  md += " " + std::to_string(s.runs) + " | " + std::to_string(s.ok) + " | " +
        std::to_string(s.Completed()) + " | " + (not_completed.empty() ? "-" : not_completed) +
        " | " + MeanStdText(s, 0) + " | " + MeanStdText(s, 1) + " | " + MeanStdText(s, 8) + " |\n";
  return md;
}

}  // namespace

const std::vector<std::string>& SweepMetricNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names = {"completed_pct"};
    for (const MetricColumn& c : MetricColumns()) names.push_back(c.name);
    return names;
  }();
  return kNames;
}

void CheckSweepMetric(const std::string& metric) {
  const std::vector<std::string>& names = SweepMetricNames();
  if (std::find(names.begin(), names.end(), metric) != names.end()) return;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError("--metric " + metric + ": unknown; one of " + list);
}

std::vector<RunOutcome> CollectSweepOutcomes(const std::string& dir,
                                             const BatchManifest& manifest) {
  std::vector<RunOutcome> outcomes;
  for (const std::string& run_dir_name : manifest.run_dirs) {
    const std::string run_dir = (fs::path(dir) / run_dir_name).string();
    if (RunComplete(run_dir)) {
      outcomes.push_back(ReadCompleteRun(run_dir));
    } else if (const std::optional<RunOutcome> failure = ReadFailureRecord(run_dir)) {
      outcomes.push_back(*failure);
    } else {
      RunOutcome missing;
      missing.dir = run_dir_name;
      missing.status = ToString(RunStatus::kMissing);
      missing.reason = "not run (yet): run the sweep again to resume";
      outcomes.push_back(missing);
    }
  }
  return outcomes;
}

SweepTables BuildSweepTables(const std::string& dir, const BatchManifest& manifest,
                             const std::vector<RunOutcome>& outcomes) {
  if (!manifest.sweep) throw InputError(dir + ": not a sweep folder (batch.json has no sweep)");
  const SweepManifest& sweep = *manifest.sweep;
  const std::map<int, PointStats> stats = GatherPointStats(dir, manifest, outcomes);
  SweepTables tables;
  tables.csv = CsvHeader(sweep);
  tables.markdown = MarkdownHeader(sweep);
  std::string failures;
  for (const auto& [point, s] : stats) {
    ++tables.points;
    if (s.Completed() < s.runs) ++tables.incomplete_points;
    const std::vector<std::string>& values = point < static_cast<int>(sweep.points.size())
                                                 ? sweep.points[point]
                                                 : std::vector<std::string>{};
    tables.csv += CsvRow(point, values, sweep, s);
    tables.markdown += MarkdownRow(point, values, sweep, s);
    for (const std::string& f : s.failures) failures += "- " + f + "\n";
  }
  tables.markdown +=
      "\n" + std::to_string(tables.points) + " points, " +
      std::to_string(tables.incomplete_points) +
      " with a failed run or a mission that did not complete. Mean ± std over each point's ok "
      "runs; the track-error columns of sweep.csv are the mean and std of each run's own "
      "percentile.\n";
  if (!failures.empty()) tables.markdown += "\n## Failed runs\n\n" + failures;
  return tables;
}

SweepWritten WriteSweepResults(const std::string& dir, const BatchManifest& manifest,
                               const std::vector<RunOutcome>& outcomes, std::string metric,
                               bool plots, std::ostream& warnings) {
  if (metric.empty() && manifest.sweep) metric = manifest.sweep->metric;
  CheckSweepMetric(metric);
  SweepWritten written;
  written.tables = BuildSweepTables(dir, manifest, outcomes);
  const fs::path out(dir);
  const std::string csv_path = (out / "sweep.csv").string();
  WriteFileAtomic(csv_path, written.tables.csv);
  std::string md = written.tables.markdown;
  const fs::path png = out / "plots" / ("sweep_" + metric + ".png");
  if (plots) md += "\nFigure (" + metric + "): `plots/" + png.filename().string() + "`\n";
  WriteFileAtomic((out / "sweep.md").string(), md);
  if (!plots) return written;
  std::error_code error;
  fs::create_directories(png.parent_path(), error);
  if (error) throw OutputError(png.parent_path().string() + ": cannot create: " + error.message());
  PlotRunner runner("", "");  // its session says when python cannot draw ("... did not run")
  std::vector<std::string> figure = {
      "plot_sweep.py",        csv_path,  png.string(),         "--metric", metric, "--design",
      manifest.sweep->design, "--title", manifest.sweep->name, "--axes"};
  figure.insert(figure.end(), manifest.sweep->axes.begin(), manifest.sweep->axes.end());
  fs::remove(png, error);  // a figure left from before must not read as drawn now
  // the map, then report.html with it and the table, in one interpreter
  const bool drawn = runner.RunAll({figure, ReportHtmlCommand("sweep", dir, dir)});
  if (!drawn) warnings << "warning: sweep figure not drawn: " << runner.error() << "\n";
  if (fs::exists(png, error)) written.figure = png.string();
  return written;
}

}  // namespace tacsim::app
