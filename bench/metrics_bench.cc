// The per-run metrics (what `tacsim run` computes after a flight) on a synthetic log of a 20 Hz
// contact phase (tests/metrics/synthetic_log.h): a wavy path at 0.1 m/s on a 10 deg wall, the
// estimate 2 % long and turned by 1 deg, so every segment has errors. Arg: seconds of contact
// (120 = a long paper flight: 2400 rows). Also the parts: phase extraction (eq 17 per row),
// on/off-track segments, coverage.
//
// TACSIM_BENCH_LOG=run/log.csv adds BM_RunMetricsOfLog: the same metrics on that recorded log
// (phase from its in_contact column), as scripts/bench_growth.sh uses it.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "metrics/run_metrics.h"
#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {

struct SyntheticRun {
  std::vector<LogRow> rows;
  PhaseTimes phase;
};

SyntheticRun MakeRun(double contact_s) {
  const double speed_mps = 0.1;
  const std::vector<Eigen::Vector2d> p_true = test::SamplePath(
      [&](double t) -> Eigen::Vector2d {
        return {speed_mps * t, 0.1 * std::sin(2.0 * test::kDeg * 18.0 * t)};
      },
      contact_s);
  std::vector<Eigen::Vector2d> p_est;
  for (const Eigen::Vector2d& p : p_true) {
    p_est.push_back(1.02 * test::RotateAboutWallNormal(p, 1.0 * test::kDeg));
  }
  test::SyntheticOptions options;
  options.wall_yaw_deg = 10.0;
  options.pre_contact_rows = 20;
  options.post_contact_rows = 20;
  SyntheticRun run;
  run.rows = test::MakeLog(p_true, p_est, options);
  run.phase = PhaseTimesFromLog(run.rows);
  return run;
}

void BM_RunMetrics(benchmark::State& state) {
  const SyntheticRun run = MakeRun(static_cast<double>(state.range(0)));
  const EeGeometry geometry;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ComputeRunMetrics(run.rows, run.phase, geometry));
  }
  state.counters["rows"] = static_cast<double>(run.rows.size());
}
BENCHMARK(BM_RunMetrics)
    ->ArgName("contact_s")
    ->Arg(30)
    ->Arg(60)
    ->Arg(120)
    ->Arg(240)
    ->Unit(benchmark::kMillisecond);

void BM_ExtractPhase(benchmark::State& state) {
  const SyntheticRun run = MakeRun(120.0);
  const EeGeometry geometry;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ExtractPhase(run.rows, run.phase, geometry));
  }
}
BENCHMARK(BM_ExtractPhase)->Unit(benchmark::kMillisecond);

// segments of one length (Arg in cm) over the 120 s phase
void BM_TrackErrors(benchmark::State& state) {
  const SyntheticRun run = MakeRun(120.0);
  const PhaseSamples samples = ExtractPhase(run.rows, run.phase, EeGeometry{});
  const double length_m = 0.01 * static_cast<double>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(SegmentErrors(samples.p_true_xz, samples.p_est_xz, length_m));
  }
}
BENCHMARK(BM_TrackErrors)->ArgName("length_cm")->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// every configured segment length (metrics.json) over the 120 s phase
void BM_TrackErrorsAllLengths(benchmark::State& state) {
  const SyntheticRun run = MakeRun(120.0);
  const PhaseSamples samples = ExtractPhase(run.rows, run.phase, EeGeometry{});
  const MetricsConfig config;
  for (auto _ : state) {
    benchmark::DoNotOptimize(AllSegmentErrors(samples, config.segment_lengths_m));
  }
}
BENCHMARK(BM_TrackErrorsAllLengths)->Unit(benchmark::kMillisecond);

void BM_Coverage(benchmark::State& state) {
  const SyntheticRun run = MakeRun(120.0);
  const PhaseSamples samples = ExtractPhase(run.rows, run.phase, EeGeometry{});
  const std::vector<CoverageSample> coverage = CoverageSamples(samples);
  const CoverageParams params;
  for (auto _ : state) {
    benchmark::DoNotOptimize(CoveragePct(coverage, params));
  }
}
BENCHMARK(BM_Coverage)->Unit(benchmark::kMillisecond);

// what logging adds to the tick loop: one row (built field by field, as the simulation does from
// the tick's truth and samples) appended to the preallocated log, once per trackball sample
void BM_RunLogAppend(benchmark::State& state) {
  const SyntheticRun run = MakeRun(120.0);
  RunLog log;
  log.Reserve(run.rows.size());
  size_t i = 0;
  for (auto _ : state) {
    if (i == run.rows.size()) {
      log.mutable_rows().clear();  // keeps the capacity
      i = 0;
    }
    const LogRow& source = run.rows[i++];
    LogRow row;
    row.t_us = source.t_us;
    row.p_WB = source.p_WB;
    row.q_WB = source.q_WB;
    row.p_WO = source.p_WO;
    row.d_m = source.d_m;
    row.theta_rad = source.theta_rad;
    row.p_W_wall = source.p_W_wall;
    row.tb_counts_x = source.tb_counts_x;
    row.tb_counts_z = source.tb_counts_z;
    row.mocap_p_WB = source.mocap_p_WB;
    row.mocap_q_WB = source.mocap_q_WB;
    row.mocap_p_W_wall = source.mocap_p_W_wall;
    row.mocap_q_W_wall = source.mocap_q_W_wall;
    row.p_SO_est = source.p_SO_est;
    row.p_SB_est = source.p_SB_est;
    row.p_WB_des = source.p_WB_des;
    benchmark::DoNotOptimize(log.Append(row));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RunLogAppend);

// registered only when TACSIM_BENCH_LOG names a log.csv
const bool kLogBenchmarkRegistered = [] {
  const char* path = std::getenv("TACSIM_BENCH_LOG");
  if (path == nullptr || *path == '\0') return false;
  benchmark::RegisterBenchmark("BM_RunMetricsOfLog", [log_path = std::string(path)](
                                                         benchmark::State& state) {
    const std::vector<LogRow> rows = ReadLogCsv(log_path);
    const PhaseTimes phase = PhaseTimesFromLog(rows);
    const EeGeometry geometry;
    for (auto _ : state) {
      benchmark::DoNotOptimize(ComputeRunMetrics(rows, phase, geometry));
    }
    state.counters["rows"] = static_cast<double>(rows.size());
  })->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace tacsim::metrics
