#!/usr/bin/env bash
# check_foxglove.sh TACSIM REPO NPM_PREFIX OUT: runs a fault scenario through `tacsim batch
# --mcap` and `tacsim run` with and without --mcap, exports the run as MCAP (for Foxglove and as
# a rosbag) and lets judge.js (Foxglove's libraries) read them; then write_bag.js writes bags of
# the fault run and a dual-ball run with Foxglove's libraries, and `tacsim replay` of them must
# reproduce the runs' estimates. Exit 77 (skipped) when node, npm or the npm registry cannot be
# had.
set -euo pipefail
tacsim=$1 repo=$2 prefix=$3 out=$4
packages=(@mcap/core@2 @foxglove/schemas@2 @foxglove/rosmsg@5 @foxglove/rosmsg2-serialization@3
  @foxglove/crc@0 @foxglove/wasm-zstd@1)

for tool in node npm; do
  if ! command -v "$tool" > /dev/null; then
    echo "SKIP: $tool is not installed (scripts/setup installs nodejs and npm)"
    exit 77
  fi
done
# installed once per build tree; again when the list above changes
if [[ "$(cat "$prefix/installed.txt" 2>/dev/null)" != "${packages[*]}" ]]; then
  mkdir -p "$prefix"
  if ! npm install --prefix "$prefix" --no-audit --no-fund --loglevel=error "${packages[@]}"; then
    echo "SKIP: npm could not install ${packages[*]} from $(npm config get registry)"
    exit 77
  fi
  echo "${packages[*]}" > "$prefix/installed.txt"
fi
export NODE_PATH="$prefix/node_modules"

rm -rf "$out" && mkdir -p "$out"
scenario="$repo/scenarios/faults/slip.yaml"
"$tacsim" batch "$scenario" --trials 1 -j 1 --quiet --mcap --out "$out/batch" > /dev/null
run=$(dirname "$(find "$out/batch" -name run.mcap | head -1)")
[[ -n "$run" && -f "$run/metrics.json" ]] || { echo "FAIL: batch --mcap wrote no run.mcap"; exit 1; }

# --mcap leaves the simulation untouched: the run folder's files are byte for byte the same
seed=$(awk '/^seed:/ {print $2}' "$scenario")
"$tacsim" run "$scenario" --out "$out/plain" > /dev/null
"$tacsim" run "$scenario" --out "$out/with" --mcap > /dev/null
for file in log.csv events.csv scenario.yaml model.xml tcp_true.tum tcp_est.tum body_true.tum \
  body_est.tum; do
  cmp "$out/plain/$file" "$out/with/$file" || { echo "FAIL: --mcap changed $file"; exit 1; }
done
[[ -f "$out/with/run.mcap" && ! -e "$out/plain/run.mcap" ]] || { echo "FAIL: run.mcap"; exit 1; }
# the export of the folder afterwards is the very file the run wrote
"$tacsim" export "$out/plain" --mcap "$out/plain.mcap" > /dev/null
cmp "$out/plain.mcap" "$out/with/run.mcap" || { echo "FAIL: export --mcap != run --mcap"; exit 1; }
"$tacsim" export "$out/plain" --rosbag "$out/bag" --storage mcap > /dev/null
echo "seed ${seed:-?}: judging $run/run.mcap and $out/with/run.mcap"
node "$repo/tests/foxglove/judge.js" "$run" "$run/run.mcap" "$out/bag/bag_0.mcap"
node "$repo/tests/foxglove/judge.js" "$out/with" "$out/with/run.mcap"
# a mocap dropout: /tacsim/mocap/* leave out the rows where the vehicle received nothing
"$tacsim" run "$repo/scenarios/faults/mocap_dropout.yaml" --out "$out/dropout" --mcap > /dev/null
node "$repo/tests/foxglove/judge.js" "$out/dropout" "$out/dropout/run.mcap"

# a bag written by Foxglove's libraries from a run's log (write_bag.js): `tacsim replay` of it
# reproduces the run's own estimate, for the fault run and a dual-ball run (X13 on its topic);
# a replay that leaves out the X13 topic must not pass the comparison
judge_replay() {  # RUN_DIR NAME [tacsim replay options]
  local run=$1 name=$2
  shift 2
  node "$repo/tests/foxglove/write_bag.js" write "$run" "$out/$name.mcap"
  "$tacsim" replay "$out/$name.mcap" --scenario "$run/scenario.yaml" --out "$out/$name-replayed" \
    "$@" > /dev/null
  node "$repo/tests/foxglove/write_bag.js" compare "$run/log.csv" "$out/$name-replayed/log.csv"
}
judge_replay "$out/plain" foxglove-bag
"$tacsim" run "$repo/scenarios/dual_ball/slip_line0_sev03.yaml" --set estimator.fusion=dual_ball \
  --out "$out/dual" > /dev/null
judge_replay "$out/dual" foxglove-dual-bag
echo 'trackball_x13: {topic: null}' > "$out/without_x13.yaml"
if judge_replay "$out/dual" foxglove-dual-blind --mapping "$out/without_x13.yaml" 2> /dev/null; then
  echo "FAIL: the comparison passed a replay without the X13 trackball"
  exit 1
fi
echo "foxglove-written bags: ok"
