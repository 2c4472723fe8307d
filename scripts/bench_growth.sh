#!/usr/bin/env bash
# How the cost grows (docs/results/performance.md), as two Markdown tables of min-max over REPEATS runs:
# - with the path length: `tacsim run` of a line of 0.5, 1, 2 and 4 m (quick_line.yaml): the wall
#   time of the simulation loop (metrics.json) and of the metrics on that run's log.csv
#   (tacsim_bench_metrics BM_RunMetricsOfLog);
# - with the physics rate: `tacsim bench` at 500, 1000 and 2000 Hz (steps/s, real-time factor,
#   full/bare ratio, logging cost).
# Usage: scripts/bench_growth.sh [BUILD_DIR] [REPEATS]   (a benchmark, not a test; needs the
# targets tacsim and tacsim_bench_metrics)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
repeats="${2:-3}"
tacsim="$build/src/app/tacsim"
bench_metrics="$build/bench/tacsim_bench_metrics"
for binary in "$tacsim" "$bench_metrics"; do
  [[ -x "$binary" ]] || { echo "bench_growth: $binary is missing (build it first)" >&2; exit 2; }
done
work="$(mktemp -d "${TMPDIR:-/tmp}/tacsim-growth.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# json_get FILE KEY: one number from a JSON object (a Google Benchmark file: its first benchmark)
json_get() {
  python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
d = d["benchmarks"][0] if "benchmarks" in d else d
print(d[sys.argv[2]])' "$1" "$2"
}
# range DIGITS VALUE...: "min-max" ("min to max" below zero) rounded to DIGITS decimals
# (negative: -3 = thousands), or one value when both ends agree
range() {
  python3 -c 'import sys
p = int(sys.argv[1]); v = [float(x) for x in sys.argv[2:]]
fmt = lambda x: f"{round(x, p):.0f}" if p < 0 else f"{x:.{p}f}"
lo, hi = fmt(min(v)), fmt(max(v))
print(lo if lo == hi else f"{lo} to {hi}" if min(v) < 0 else f"{lo}-{hi}")' "$@"
}

echo "bench_growth: $(date -u +%Y-%m-%dT%H:%MZ) $(uname -n), $(nproc) cores," \
  "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load" \
  "$(cut -d' ' -f1-3 /proc/loadavg), $repeats repeats"
echo
echo "| line | simulated | run loop wall time | real-time factor | log rows | metrics of the run |"
echo "|---|---|---|---|---|---|"
for length in 0.5 1 2 4; do
  walls=() factors=() metrics_ms=()
  for ((i = 0; i < repeats; ++i)); do
    out="$work/line$length-$i"
    "$tacsim" run "$root/scenarios/examples/quick_line.yaml" --out "$out" \
      --set mission.trajectory.length_m="$length" --set wall.width_m=12 --set duration_s=150 \
      >/dev/null
    sim_s="$(json_get "$out/metrics.json" sim_time_s)"
    wall_s="$(json_get "$out/metrics.json" wall_time_s)"
    walls+=("$wall_s")
    factors+=("$(python3 -c "print($sim_s / $wall_s)")")
    TACSIM_BENCH_LOG="$out/log.csv" "$bench_metrics" --benchmark_filter=BM_RunMetricsOfLog \
      --benchmark_format=json >"$work/metrics.json" 2>/dev/null
    metrics_ms+=("$(json_get "$work/metrics.json" real_time)")
  done
  rows="$(($(wc -l <"$out/log.csv") - 1))"
  echo "| $length m | $(range 1 "$sim_s") s | $(range 2 "${walls[@]}") s |" \
    "$(range 0 "${factors[@]}")x | $rows | $(range 2 "${metrics_ms[@]}") ms |"
done

echo
echo "| physics rate | steps/s | real-time factor | full/bare | logging cost |"
echo "|---|---|---|---|---|"
for rate in 500 1000 2000; do
  steps=() factors=() ratios=() logging=()
  for ((i = 0; i < repeats; ++i)); do
    "$tacsim" bench --json --steps 10000 --set physics.rate_hz="$rate" >"$work/bench.json"
    steps+=("$(json_get "$work/bench.json" steps_per_s)")
    factors+=("$(json_get "$work/bench.json" realtime_factor)")
    ratios+=("$(json_get "$work/bench.json" ratio)")
    logging+=("$(json_get "$work/bench.json" logging_cost_pct)")
  done
  echo "| $rate Hz | $(range -3 "${steps[@]}") | $(range 0 "${factors[@]}")x |" \
    "$(range 2 "${ratios[@]}") | $(range 1 "${logging[@]}") % |"
done
