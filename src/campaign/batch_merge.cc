#include "campaign/batch_merge.h"

#include <filesystem>
#include <map>
#include <set>

#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

std::string ShardName(const BatchManifest& m) {
  return std::to_string(m.shard.k) + "/" + std::to_string(m.shard.n);
}

void CheckSamePlan(const BatchManifest& first, const std::string& first_dir,
                   const BatchManifest& other, const std::string& other_dir) {
  BatchManifest a = first, b = other;
  // compare everything but the shard itself
  a.shard = b.shard = Shard{};
  a.run_dirs = b.run_dirs = {};
  if (!SameBatch(a, b) || first.shard.n != other.shard.n) {
    throw InputError(other_dir + ": not a shard of the same batch as " + first_dir +
                     " (scenarios, seeds, --set or shard count differ)");
  }
}

// hard links (or copies) every file of `from` into `to`
void LinkTree(const fs::path& from, const fs::path& to, bool copy) {
  std::error_code error;
  fs::create_directories(to, error);
  if (error) throw InputError(to.string() + ": cannot create: " + error.message());
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    const fs::path target = to / entry.path().filename();
    if (entry.is_directory()) {
      LinkTree(entry.path(), target, copy);
      continue;
    }
    fs::remove(target, error);
    bool linked = false;
    if (!copy) {
      fs::create_hard_link(entry.path(), target, error);
      linked = !error;
    }
    if (!linked) {
      fs::copy_file(entry.path(), target, fs::copy_options::overwrite_existing, error);
      if (error) throw InputError(target.string() + ": cannot copy: " + error.message());
    }
  }
}

}  // namespace

MergeResult MergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                        bool copy) {
  if (shard_dirs.empty()) throw InputError("no shard folder given");
  std::vector<BatchManifest> manifests;
  for (const std::string& dir : shard_dirs) manifests.push_back(LoadManifest(dir));
  const BatchManifest& first = manifests.front();
  std::map<int, size_t> shard_of_k;
  for (size_t s = 0; s < manifests.size(); ++s) {
    CheckSamePlan(first, shard_dirs.front(), manifests[s], shard_dirs[s]);
    if (!shard_of_k.emplace(manifests[s].shard.k, s).second) {
      throw InputError(shard_dirs[s] + ": shard " + ShardName(manifests[s]) +
                       " given twice (also " + shard_dirs[shard_of_k[manifests[s].shard.k]] + ")");
    }
  }
  for (int k = 1; k <= first.shard.n; ++k) {
    if (shard_of_k.count(k) == 0) {
      throw InputError("shard " + std::to_string(k) + "/" + std::to_string(first.shard.n) +
                       " is missing");
    }
  }
  // each run must be listed in exactly one shard, finished there and nowhere else
  std::map<std::string, size_t> owner;
  for (size_t s = 0; s < manifests.size(); ++s) {
    const std::vector<PlannedRun> expected = ShardRuns(manifests[s].plan, manifests[s].shard);
    std::vector<std::string> expected_dirs;
    for (const PlannedRun& run : expected) expected_dirs.push_back(run.dir);
    if (expected_dirs != manifests[s].run_dirs) {
      throw InputError(shard_dirs[s] + "/batch.json: run list does not match shard " +
                       ShardName(manifests[s]) + " of its plan");
    }
    for (const std::string& dir : manifests[s].run_dirs) owner[dir] = s;
  }
  MergeResult result;
  result.manifest = first;
  result.manifest.shard = Shard{};
  result.manifest.run_dirs.clear();
  result.manifest.timing = nullptr;
  for (const std::string& dir : shard_dirs) {
    result.manifest.merged_from.push_back(fs::absolute(dir).lexically_normal().string());
  }
  for (const PlannedRun& run : first.plan.runs) {
    const auto it = owner.find(run.dir);
    if (it == owner.end()) throw InputError("run " + run.dir + " is in no shard");
    const size_t s = it->second;
    for (size_t other = 0; other < shard_dirs.size(); ++other) {
      std::error_code error;
      if (other != s && fs::exists(fs::path(shard_dirs[other]) / run.dir / "metrics.json", error)) {
        throw InputError("run " + run.dir + " is in two shards: " + shard_dirs[s] + " and " +
                         shard_dirs[other]);
      }
    }
    const std::string run_dir = (fs::path(shard_dirs[s]) / run.dir).string();
    RunOutcome outcome;
    if (RunComplete(run_dir)) {
      outcome = ReadCompleteRun(run_dir);
    } else if (const std::optional<RunOutcome> failure = ReadFailureRecord(run_dir)) {
      outcome = *failure;
    } else {
      throw InputError(run_dir + ": run missing or unfinished in shard " + ShardName(manifests[s]) +
                       " (rerun that shard's batch to resume it)");
    }
    result.outcomes.push_back(outcome);
    result.manifest.run_dirs.push_back(run.dir);
  }

  std::error_code error;
  if (fs::exists(fs::path(out_dir) / "batch.json", error)) {
    if (!SameBatch(LoadManifest(out_dir), result.manifest)) {
      throw InputError(out_dir + ": holds a different batch; use another --out");
    }
  } else if (fs::exists(out_dir, error) && !fs::is_empty(out_dir, error)) {
    throw InputError(out_dir + ": exists, is not empty and is not a batch folder");
  }
  fs::create_directories(out_dir, error);
  if (error) throw InputError(out_dir + ": cannot create: " + error.message());
  for (const PlannedRun& run : first.plan.runs) {
    const fs::path target = fs::path(out_dir) / run.dir;
    fs::remove_all(target, error);
    LinkTree(fs::path(shard_dirs[owner[run.dir]]) / run.dir, target, copy);
  }
  WriteFileAtomic((fs::path(out_dir) / "batch.json").string(),
                  ManifestToJson(result.manifest).dump(2) + "\n");
  return result;
}

}  // namespace tacsim::app
