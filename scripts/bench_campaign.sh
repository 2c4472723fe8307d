#!/usr/bin/env bash
# Wall time of the paper campaign (scenarios/paper, 32 flights) at -j1 and -j2 with
# `tacsim batch --timing`, each into a fresh folder. Prints one line per setting and the speed-up.
# Usage: scripts/bench_campaign.sh [TACSIM] [SCENARIOS]   (a benchmark, not a test)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tacsim="${1:-$root/build/src/app/tacsim}"
scenarios="${2:-$root/scenarios/paper}"
work="$(mktemp -d "${TMPDIR:-/tmp}/tacsim-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
echo "bench_campaign: $(date -u +%Y-%m-%dT%H:%MZ) $(uname -n), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A total
for j in 1 2; do
  line="$("$tacsim" batch "$scenarios" -j "$j" --out "$work/j$j" --quiet --timing | grep 'timing:' || true)"
  echo "  -j$j: ${line#tacsim batch: timing: }"
  total[$j]="$(sed -n 's/.*total \([0-9.]*\) s.*/\1/p' <<<"$line")"
done
awk -v a="${total[1]}" -v b="${total[2]}" 'BEGIN { printf "  speed-up -j2 over -j1: %.2fx\n", a / b }'
