#include "campaign/batch_summary.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "campaign/exit_status.h"
#include "campaign/report_writer.h"
#include "campaign/run_folder.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json BatchJson(const std::vector<RunOutcome>& outcomes) {
  int complete = 0, ok = 0, completed = 0;
  Json failed = Json::array();
  Json incomplete = Json::array();
  for (const RunOutcome& o : outcomes) {
    complete += o.complete ? 1 : 0;
    ok += o.ok ? 1 : 0;
    completed += o.MissionCompleted() ? 1 : 0;
    if (!o.ok) failed.push_back({{"dir", o.dir}, {"status", o.status}, {"reason", o.reason}});
    if (o.ok && !o.MissionCompleted()) {
      incomplete.push_back({{"dir", o.dir}, {"mission_outcome", o.mission_outcome}});
    }
  }
  return {{"runs", outcomes.size()},
          {"complete", complete},
          {"ok", ok},
          {"missions_completed", completed},
          {"failed", failed},
          {"missions_not_completed", incomplete}};
}

std::string BatchMarkdown(const std::vector<RunOutcome>& outcomes) {
  int ok = 0, completed = 0;
  for (const RunOutcome& o : outcomes) {
    ok += o.ok ? 1 : 0;
    completed += o.MissionCompleted() ? 1 : 0;
  }
  std::string md = "\n## Batch\n\n" + std::to_string(outcomes.size()) + " runs, " +
                   std::to_string(ok) + " ok, " + std::to_string(outcomes.size() - ok) +
                   " failed; " + std::to_string(completed) + " missions completed.\n";
  if (completed == static_cast<int>(outcomes.size())) return md;
  md += "\n| run | status | mission outcome | reason |\n|---|---|---|---|\n";
  for (const RunOutcome& o : outcomes) {
    if (!o.MissionCompleted()) {
      md += "| " + o.dir + " | " + o.status + " | " +
            (o.mission_outcome.empty() ? "-" : o.mission_outcome) + " | " + o.reason + " |\n";
    }
  }
  return md;
}

}  // namespace

ReportRequest BatchReportRequest(const std::string& batch_dir, bool figures,
                                 std::ostream* progress) {
  ReportRequest request;
  request.dir = batch_dir;
  request.plots = figures;
  request.progress = progress;
  return request;
}

BatchSummary WriteBatchSummary(const std::string& batch_dir,
                               const std::vector<RunOutcome>& outcomes, bool figures,
                               std::ostream* progress, PlotSession* session) {
  const fs::path dir(batch_dir);
  bool any_complete = false;
  for (const RunOutcome& o : outcomes) any_complete = any_complete || o.complete;
  BatchSummary result;
  try {
    std::string md;
    Json summary;
    if (any_complete) {
      std::ofstream warnings((dir / "report.log").string(), std::ios::trunc);
      ReportRequest request = BatchReportRequest(batch_dir, figures, progress);
      request.session = session;
      // the batch section goes in before the files are written: the report page reads them
      request.amend = [&outcomes](std::string* markdown, Json* json) {
        (*json)["batch"] = BatchJson(outcomes);
        *markdown += BatchMarkdown(outcomes);
      };
      result.figures_dir = WriteReport(request, warnings).figures_dir;
    } else {
      // nothing the report could score: the failures are the summary
      Json summary;
      summary["batch"] = BatchJson(outcomes);
      WriteFileAtomic((dir / "summary.csv").string(), "");
      WriteFileAtomic((dir / "summary.md").string(),
                      "# Batch summary\n\nNo run completed.\n" + BatchMarkdown(outcomes));
      WriteFileAtomic((dir / "summary.json").string(), summary.dump(2) + "\n");
    }
    result.ok = true;
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  return result;
}

int CountFailed(const std::vector<RunOutcome>& outcomes) {
  int failed = 0;
  for (const RunOutcome& o : outcomes) failed += o.ok ? 0 : 1;
  return failed;
}

int PrintSummaryPaths(const std::string& who, const std::string& batch_dir,
                      const BatchSummary& summary, bool figures_asked,
                      const std::vector<RunOutcome>& outcomes) {
  if (!summary.ok) {
    std::cerr << who << ": no summary: " << summary.error << "\n";
    return 1;
  }
  const fs::path dir(batch_dir);
  std::cout << "  summary: " << (dir / "summary.md").string() << "\n";
  if (!summary.figures_dir.empty()) std::cout << "  figures: " << summary.figures_dir << "\n";
  if (figures_asked && summary.figures_dir.empty()) {
    std::cerr << who << ": no figures drawn (see " << (dir / "report.log").string() << ")\n";
  }
  if (CountFailed(outcomes) > 0) return 1;
  // every simulation ran, but a mission that did not do its job is no success either
  for (const RunOutcome& o : outcomes) {
    if (!o.MissionCompleted()) return kExitMissionIncomplete;
  }
  return 0;
}

std::string OutcomeTable(const std::vector<RunOutcome>& outcomes) {
  size_t width = 3;
  for (const RunOutcome& o : outcomes) width = std::max(width, o.dir.size());
  std::string table;
  char line[512];
  std::snprintf(line, sizeof(line), "%-*s  %-10s %-18s %8s %12s %10s  %s\n",
                static_cast<int>(width), "run", "status", "mission", "wall s", "yaw mean deg",
                "coverage %", "note");
  table += line;
  for (const RunOutcome& o : outcomes) {
    char yaw[32] = "-", coverage[32] = "-";
    if (o.yaw_error_mean_deg) std::snprintf(yaw, sizeof(yaw), "%.2f", *o.yaw_error_mean_deg);
    if (o.coverage_pct) std::snprintf(coverage, sizeof(coverage), "%.1f", *o.coverage_pct);
    const std::string status = o.ok ? "ok" : "FAILED";
    const std::string note = !o.ok         ? o.reason
                             : o.skipped   ? "complete before (skipped)"
                             : o.elsewhere ? "run by another runner"
                                           : "";
    const std::string mission = o.mission_outcome.empty() ? "-" : o.mission_outcome;
    std::snprintf(line, sizeof(line), "%-*s  %-10s %-18s %8.1f %12s %10s  %s\n",
                  static_cast<int>(width), o.dir.c_str(), status.c_str(), mission.c_str(),
                  o.wall_time_s, yaw, coverage, note.c_str());
    table += line;
  }
  return table;
}

}  // namespace tacsim::app
