#pragma once
// The pooled half of `tacsim check BATCH_DIR`: each scenario's `expect_batch:` bands evaluated
// on the statistics summary.json pools over that scenario's trials
// (metrics/batch_expect_check.h).

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace tacsim::app {

/// A run folder of the batch as `check` read it.
struct CheckedRun {
  std::string scenario;
  std::map<std::string, ExpectBand> expect_batch;
};

struct PooledVerdict {
  int scenarios = 0;  ///< scenarios with expect_batch: bands
  int bands = 0;
  int failed = 0;
};

/// Evaluates the expect_batch: bands of every scenario among `runs` (the first run of a
/// scenario gives them) on `batch_dir`/summary.json and prints a block per scenario to `out`.
/// A scenario missing from summary.json, or pooled over another number of run folders than the
/// batch holds (a stale summary), fails. Throws InputError when summary.json is missing or
/// malformed while a scenario has expect_batch: bands.
PooledVerdict CheckPooledBands(const std::string& batch_dir, const std::vector<CheckedRun>& runs,
                               bool verbose, std::ostream& out);

}  // namespace tacsim::app
