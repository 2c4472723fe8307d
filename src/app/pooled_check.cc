#include "app/pooled_check.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "app/band_line.h"
#include "campaign/run_inputs.h"
#include "metrics/batch_expect_check.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

nlohmann::json LoadSummaryJson(const std::string& batch_dir) {
  const std::string path = (fs::path(batch_dir) / "summary.json").string();
  std::ifstream in(path);
  if (!in) {
    throw InputError(path +
                     ": cannot open: expect_batch: bands are checked on the batch summary "
                     "(`tacsim batch` writes it, `tacsim report " +
                     batch_dir + "` rewrites it)");
  }
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object() || !j.contains("scenarios") || !j["scenarios"].is_array()) {
      throw InputError(path + ": no \"scenarios\" list (not a batch summary)");
    }
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed JSON: " + e.what());
  }
}

const nlohmann::json* FindScenario(const nlohmann::json& summary, const std::string& name) {
  for (const nlohmann::json& g : summary["scenarios"]) {
    if (g.is_object() && g.value("name", std::string()) == name) return &g;
  }
  return nullptr;
}

metrics::BandCheck StaleSummary(const std::string& note) {
  metrics::BandCheck check;
  check.metric = "pooled summary";
  check.value = std::numeric_limits<double>::quiet_NaN();
  check.note = note;
  return check;
}

// the checks of one scenario: the pool must cover the batch's runs of it, then every band
std::vector<metrics::BandCheck> CheckScenario(const nlohmann::json* group, int folders,
                                              const std::map<std::string, ExpectBand>& bands) {
  if (group == nullptr) {
    return {StaleSummary("the scenario is not in summary.json (stale: re-run tacsim report)")};
  }
  const int pooled = group->value("runs", -1);
  if (pooled != folders) {
    return {StaleSummary("summary.json pools " + std::to_string(pooled) +
                         " runs, the batch folder holds " + std::to_string(folders) +
                         " (stale: re-run tacsim report)")};
  }
  std::vector<metrics::BandCheck> checks;
  for (const auto& [metric, band] : bands) {
    const metrics::ExpectBounds bounds{band.min, band.max, band.band, band.min_length_m};
    for (const metrics::BandCheck& check : metrics::CheckBatchExpectBand(metric, bounds, *group)) {
      checks.push_back(check);
    }
  }
  return checks;
}

}  // namespace

PooledVerdict CheckPooledBands(const std::string& batch_dir, const std::vector<CheckedRun>& runs,
                               bool verbose, std::ostream& out) {
  // scenarios in order of first appearance, with their run folder count
  std::vector<const CheckedRun*> firsts;
  std::map<std::string, int> folders;
  for (const CheckedRun& run : runs) {
    if (folders[run.scenario]++ == 0) firsts.push_back(&run);
  }
  PooledVerdict verdict;
  const bool any = std::any_of(firsts.begin(), firsts.end(),
                               [](const CheckedRun* r) { return !r->expect_batch.empty(); });
  if (!any) return verdict;
  const nlohmann::json summary = LoadSummaryJson(batch_dir);
  const std::string summary_path = (fs::path(batch_dir) / "summary.json").string();
  for (const CheckedRun* first : firsts) {
    if (first->expect_batch.empty()) continue;
    const nlohmann::json* group = FindScenario(summary, first->scenario);
    const std::vector<metrics::BandCheck> checks =
        CheckScenario(group, folders[first->scenario], first->expect_batch);
    int failed = 0;
    for (const metrics::BandCheck& check : checks) failed += check.pass ? 0 : 1;
    ++verdict.scenarios;
    verdict.bands += static_cast<int>(checks.size());
    verdict.failed += failed;
    const int scored = group != nullptr ? group->value("n", 0) : 0;
    out << summary_path << " [" << first->scenario << ", " << scored
        << " trials pooled]: " << checks.size() << " pooled bands, " << failed << " failed\n";
    for (const metrics::BandCheck& check : checks) {
      if (!check.pass || verbose) out << BandLine(check) << "\n";
    }
  }
  return verdict;
}

}  // namespace tacsim::app
