#pragma once
// Evaluation of a scenario's `expect_batch:` bands against the statistics a batch report pools
// over all trials of that scenario (one entry of summary.json "scenarios", metrics/report.h).
// Per-run percentiles of a 1 m path rest on 2-10 segments; pooled over the trials they rest on
// all of them, so a band can be tight without being flaky.
//
// The grammar is that of `expect:` (metrics/expect_check.h), on pooled statistics:
//   scalars        coverage_pct                     mean coverage over the scored trials
//                  yaw_error_deg_{mean,min,max,std} over the scored trials' per-run means
//                  runs_scored                      scored trials in the pool
//   distributions  on_track_pct, off_track_pct      segments of every scored trial pooled per
//                  [@LEN][.pXX]                     length (as flown: summary.json "raw")
//                  physical_truth.on_track_pct,     the same against the contact-point truth
//                  physical_truth.off_track_pct     ("raw_physical_truth")

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/expect_check.h"

namespace tacsim::metrics {

/// True when `metric` is a name `expect_batch:` knows (see the header comment).
bool IsKnownBatchExpectMetric(const std::string& metric);
/// The valid names without the distribution suffixes, for messages.
const std::vector<std::string>& BatchExpectMetricNames();

/// Every bound of `metric` evaluated on `scenario_summary` (one element of summary.json
/// "scenarios"). Labels carry the prefix "pooled ". An unknown metric gives one failed check.
std::vector<BandCheck> CheckBatchExpectBand(const std::string& metric, const ExpectBounds& bounds,
                                            const nlohmann::json& scenario_summary);

}  // namespace tacsim::metrics
