#include "campaign/batch_manifest.h"

#include <filesystem>
#include <fstream>

#include "campaign/run_inputs.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kFormat = 1;

}  // namespace

Json ManifestToJson(const BatchManifest& manifest) {
  Json j;
  j["tacsim_batch"] = kFormat;
  j["scenario_files"] = manifest.plan.scenario_files;
  j["overrides"] = manifest.overrides;
  j["shard"] = {{"k", manifest.shard.k}, {"n", manifest.shard.n}};
  if (manifest.sweep) {
    const SweepManifest& sweep = *manifest.sweep;
    j["sweep"] = {{"file", sweep.file},     {"name", sweep.name}, {"design", sweep.design},
                  {"metric", sweep.metric}, {"axes", sweep.axes}, {"points", sweep.points}};
  }
  Json plan = Json::array();
  for (const PlannedRun& run : manifest.plan.runs) {
    Json r = {{"index", run.index},
              {"dir", run.dir},
              {"name", run.name},
              {"seed", run.seed},
              {"scenario_file", run.scenario_file}};
    if (run.point >= 0) r["point"] = run.point;
    if (!run.overrides.empty()) r["overrides"] = run.overrides;
    plan.push_back(std::move(r));
  }
  j["plan"] = plan;
  j["runs"] = manifest.run_dirs;
  if (!manifest.merged_from.empty()) j["merged_from"] = manifest.merged_from;
  if (!manifest.timing.is_null()) j["timing"] = manifest.timing;
  return j;
}

BatchManifest LoadManifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / "batch.json").string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read (not a batch folder?)");
  BatchManifest manifest;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.value("tacsim_batch", 0) != kFormat) {
      throw InputError(path + ": not a tacsim batch manifest (format " + std::to_string(kFormat) +
                       ")");
    }
    manifest.plan.scenario_files = j.at("scenario_files").get<std::vector<std::string>>();
    manifest.overrides = j.at("overrides").get<std::vector<std::string>>();
    manifest.shard.k = j.at("shard").at("k").get<int>();
    manifest.shard.n = j.at("shard").at("n").get<int>();
    for (const nlohmann::json& r : j.at("plan")) {
      PlannedRun run;
      run.index = r.at("index").get<int>();
      run.dir = r.at("dir").get<std::string>();
      run.name = r.at("name").get<std::string>();
      run.seed = r.at("seed").get<int64_t>();
      run.scenario_file = r.at("scenario_file").get<std::string>();
      run.point = r.value("point", -1);
      if (r.contains("overrides")) run.overrides = r["overrides"].get<std::vector<std::string>>();
      manifest.plan.runs.push_back(std::move(run));
    }
    if (j.contains("sweep")) {
      const nlohmann::json& w = j["sweep"];
      SweepManifest sweep;
      sweep.file = w.at("file").get<std::string>();
      sweep.name = w.at("name").get<std::string>();
      sweep.design = w.at("design").get<std::string>();
      sweep.metric = w.at("metric").get<std::string>();
      sweep.axes = w.at("axes").get<std::vector<std::string>>();
      sweep.points = w.at("points").get<std::vector<std::vector<std::string>>>();
      manifest.sweep = std::move(sweep);
    }
    manifest.run_dirs = j.at("runs").get<std::vector<std::string>>();
    if (j.contains("merged_from")) {
      manifest.merged_from = j["merged_from"].get<std::vector<std::string>>();
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": malformed batch manifest: " + e.what());
  }
  return manifest;
}

bool SameBatch(const BatchManifest& a, const BatchManifest& b) {
  if (a.plan.scenario_files != b.plan.scenario_files || a.overrides != b.overrides ||
      a.shard.k != b.shard.k || a.shard.n != b.shard.n || a.run_dirs != b.run_dirs ||
      a.plan.runs.size() != b.plan.runs.size() || a.sweep.has_value() != b.sweep.has_value()) {
    return false;
  }
  if (a.sweep && (a.sweep->axes != b.sweep->axes || a.sweep->points != b.sweep->points)) {
    return false;
  }
  for (size_t i = 0; i < a.plan.runs.size(); ++i) {
    const PlannedRun& x = a.plan.runs[i];
    const PlannedRun& y = b.plan.runs[i];
    if (x.dir != y.dir || x.seed != y.seed || x.scenario_file != y.scenario_file ||
        x.point != y.point || x.overrides != y.overrides) {
      return false;
    }
  }
  return true;
}

}  // namespace tacsim::app
