#!/bin/sh
# `tacsim sweep` end to end on tests/sweep/data (integration label). MODE:
#   end_to_end  a 2-point x 2-trial sweep: sweep.csv rows, outcome counts, the figure; `tacsim
#               report` rebuilds the same sweep.csv and the figure of another metric
#   resume      a deleted metrics.json reruns exactly that run; sweep.csv is unchanged
#   shards      shards 1/2 and 2/2 merged give the unsharded sweep.csv byte for byte
#   bad_axis    a bad axis: file:line:col: key: message lines, exit 2, no run folder
#   mcap        --mcap on a 2-point x 1-trial sweep: every run folder gets a run.mcap that `tacsim
#               bag info` reads (one /tacsim/log message per log.csv row) and that `tacsim export
#               --mcap` of the folder reproduces byte for byte; the runs' log.csv, events.csv and
#               TUM files are those of the same sweep without --mcap
set -u
tacsim="$1"; data="$2"; out="$3"; mode="$4"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
sweep="$data/tiny_sweep.yaml"
# a column of sweep.csv by header name, for row $2 (1 = first point)
column() { awk -F, -v name="$1" -v row="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i }
  NR == row + 1 { print $c }' "$3"; }

case "$mode" in
end_to_end)
  "$tacsim" sweep "$sweep" -j 2 --out "$out/s" >"$out/s.log" 2>&1 || fail "sweep: $(cat "$out/s.log")"
  csv="$out/s/sweep.csv"
  [ "$(tail -n +2 "$csv" | wc -l)" -eq 2 ] || fail "sweep.csv does not hold 2 points: $(cat "$csv")"
  head -1 "$csv" | grep -q '^point,wall.yaw_deg,runs,ok,failed,missing,completed,' ||
    fail "sweep.csv header: $(head -1 "$csv")"
  [ "$(column wall.yaw_deg 2 "$csv")" = 8 ] || fail "point 1 is not wall.yaw_deg=8"
  for row in 1 2; do
    [ "$(column runs $row "$csv")" = 2 ] || fail "point $row: runs is not 2"
    [ "$(column ok $row "$csv")" = 2 ] || fail "point $row: ok is not 2"
  done
  [ "$(ls -d "$out"/s/p00*-tiny_a-seed* | wc -l)" -eq 4 ] || fail "not 4 run folders: $(ls "$out/s")"
  # every point flies the same seeds, with its own wall angle in the resolved scenario
  grep -q 'yaw_deg: 8' "$out/s/p001-tiny_a-seed12/scenario.yaml" || fail "point 1 did not set yaw 8"
  # the csv's coverage mean is the mean of the runs' own metrics.json values
  expect=$(python3 -c "import json,sys; v=[json.load(open(f))['coverage_pct'] for f in sys.argv[1:]]; print('%.6g' % (sum(v)/len(v)))" \
    "$out"/s/p000-*/metrics.json)
  [ "$(column coverage_pct_mean 1 "$csv")" = "$expect" ] ||
    fail "coverage_pct_mean of point 0 is $(column coverage_pct_mean 1 "$csv"), the runs give $expect"
  [ -s "$out/s/plots/sweep_coverage_pct.png" ] || fail "no figure: $(cat "$out/s.log")"
  grep -q "figure: .*sweep_coverage_pct.png" "$out/s.log" || fail "figure path not printed"
  grep -q "^| 1 | 8 | 2 | 2 |" "$out/s/sweep.md" || fail "sweep.md row of point 1: $(cat "$out/s/sweep.md")"
  cp "$csv" "$out/first.csv"
  rm "$csv"
  "$tacsim" report "$out/s" --metric yaw_error_mean_deg >"$out/r.log" 2>&1 ||
    fail "report: $(cat "$out/r.log")"
  cmp -s "$out/first.csv" "$csv" || fail "report rebuilt another sweep.csv"
  [ -s "$out/s/plots/sweep_yaw_error_mean_deg.png" ] || fail "report drew no figure of --metric"
  "$tacsim" report "$out/s" --metric nonsense >"$out/r2.log" 2>&1
  [ $? -eq 2 ] || fail "an unknown --metric did not exit 2"
  grep -q "metric nonsense: unknown; one of completed_pct, coverage_pct" "$out/r2.log" ||
    fail "unknown metric message: $(cat "$out/r2.log")"
  ;;
resume)
  "$tacsim" sweep "$sweep" -j 2 --no-plots --out "$out/s" >"$out/1.log" 2>&1 || fail "sweep: $(cat "$out/1.log")"
  cp "$out/s/sweep.csv" "$out/first.csv"
  rm "$out/s/p001-tiny_a-seed11/metrics.json"
  "$tacsim" sweep "$sweep" -j 2 --no-plots --out "$out/s" >"$out/2.log" 2>&1 || fail "resume: $(cat "$out/2.log")"
  grep -q "3 complete before (skipped), 1 to run" "$out/2.log" || fail "resume: $(cat "$out/2.log")"
  grep -q "p001-tiny_a-seed11 ok" "$out/2.log" || fail "the deleted run was not rerun"
  cmp -s "$out/first.csv" "$out/s/sweep.csv" || fail "sweep.csv changed on resume"
  # another sweep into the same folder is refused
  mkdir -p "$out/other"
  sed "s|base: ../../batch/data/tiny_a.yaml|base: $data/../../batch/data/tiny_a.yaml|; s/\[0, 8\]/[0, 9]/" \
    "$sweep" >"$out/other/other.yaml"
  "$tacsim" sweep "$out/other/other.yaml" --no-plots --out "$out/s" >"$out/3.log" 2>&1
  [ $? -eq 2 ] || fail "a different sweep into the folder did not exit 2: $(cat "$out/3.log")"
  grep -q "holds a different batch" "$out/3.log" || fail "no different-batch message"
  ;;
shards)
  "$tacsim" sweep "$sweep" -j 2 --no-plots --out "$out/all" >"$out/all.log" 2>&1 || fail "sweep: $(cat "$out/all.log")"
  for k in 1 2; do
    "$tacsim" sweep "$sweep" -j 2 --no-plots --shard $k/2 --out "$out/shard$k" >"$out/shard$k.log" 2>&1 ||
      fail "shard $k: $(cat "$out/shard$k.log")"
  done
  [ "$(ls -d "$out"/shard1/p* | wc -l)" -eq 2 ] || fail "shard 1 does not hold 2 runs"
  "$tacsim" merge "$out/shard2" "$out/shard1" --out "$out/merged" >"$out/merged.log" 2>&1 ||
    fail "merge: $(cat "$out/merged.log")"
  grep -q "shards of sweep tiny_sweep, 2 points, 4 runs" "$out/merged.log" || fail "$(cat "$out/merged.log")"
  cmp -s "$out/all/sweep.csv" "$out/merged/sweep.csv" ||
    fail "merged sweep.csv differs: $(diff "$out/all/sweep.csv" "$out/merged/sweep.csv")"
  ;;
bad_axis)
  "$tacsim" sweep "$data/bad_axis.yaml" --out "$out/s" >"$out/s.log" 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "bad axis exited $rc (expected 2): $(cat "$out/s.log")"
  grep -q "^$data/bad_axis.yaml:4:3: wall.yaw_dge: unknown key" "$out/s.log" ||
    fail "no file:line:col line for the unknown key: $(cat "$out/s.log")"
  [ "$(grep -c 'wall.yaw_dge: unknown key' "$out/s.log")" -eq 1 ] || fail "the unknown key reported more than once"
  grep -q "^$data/bad_axis.yaml:5:24: wall.friction: .*(at wall.friction=-1)" "$out/s.log" ||
    fail "no file:line:col line for friction -1: $(cat "$out/s.log")"
  [ ! -e "$out/s" ] || fail "a run folder was created: $(ls -R "$out/s")"
  ;;
mcap)
  "$tacsim" sweep "$data/mcap_sweep.yaml" -j 2 --no-plots --mcap --out "$out/with" >"$out/with.log" 2>&1 ||
    fail "sweep --mcap: $(cat "$out/with.log")"
  "$tacsim" sweep "$data/mcap_sweep.yaml" -j 2 --no-plots --out "$out/plain" >"$out/plain.log" 2>&1 ||
    fail "sweep: $(cat "$out/plain.log")"
  runs=$(ls -d "$out"/with/p00* | wc -l)
  [ "$runs" -eq 2 ] || fail "not 2 run folders: $(ls "$out/with")"
  for run in "$out"/with/p00*; do
    name=$(basename "$run")
    [ -s "$run/run.mcap" ] || fail "$name: no run.mcap"
    [ ! -e "$out/plain/$name/run.mcap" ] || fail "$name: run.mcap without --mcap"
    for file in log.csv events.csv tcp_true.tum tcp_est.tum body_true.tum body_est.tum; do
      cmp -s "$run/$file" "$out/plain/$name/$file" || fail "$name: --mcap changed $file"
    done
    "$tacsim" bag info "$run/run.mcap" >"$out/$name.info" 2>&1 || fail "bag info: $(cat "$out/$name.info")"
    rows=$(($(wc -l <"$run/log.csv") - 1))
    grep -Eq "^  /tacsim/log +tacsim.LogRow +json +$rows\$" "$out/$name.info" ||
      fail "$name: run.mcap does not hold $rows /tacsim/log messages: $(cat "$out/$name.info")"
    "$tacsim" export "$out/plain/$name" --mcap "$out/$name.mcap" >/dev/null 2>&1 || fail "export --mcap"
    cmp -s "$out/$name.mcap" "$run/run.mcap" || fail "$name: export --mcap differs from sweep --mcap"
  done
  ;;
*) fail "unknown mode $mode" ;;
esac
echo "sweep $mode ok"
