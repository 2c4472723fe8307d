#!/bin/sh
# A runner killed with SIGKILL mid-batch leaves its claims behind; they are stale (the pid is
# gone), so (1) a second runner working beside it takes its runs over and completes the batch,
# and (2) a new runner on a folder whose only runner was killed does too: all runs ok, exit 0,
# the same summary as a single runner's.
# usage: check_killed_runner.sh TACSIM OUT BATCH_ARGS...
set -u
tacsim="$1"; out="$2"; shift 2
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
pids=""
cleanup() { for p in $pids; do kill -9 "$p" 2>/dev/null; done; }
trap cleanup EXIT
complete() { ls "$1"/*/metrics.json 2>/dev/null | wc -l; }
claims() { ls "$1/.claims" 2>/dev/null | grep -v '\.lock$' | wc -l; }
# a claim file of pid $1 in folder $2 (a claim records {"pid":PID,...}) whose run is in flight: a
# claim stays a moment after its run's metrics.json is written, and a runner killed then leaves
# nothing to take over (seen under the sanitizers, whose runs start slower)
holds() {
  for claim in $(grep -l "\"pid\":$1," "$2"/.claims/*-seed* 2>/dev/null); do
    [ -f "$2/$(basename "$claim")/metrics.json" ] || { echo "$claim"; return; }
  done
}
# waits until runner $1 has finished a run (in folder $2) and holds the claim of the next
wait_mid_batch() {
  i=0
  while [ "$(complete "$2")" -lt 1 ] || [ -z "$(holds "$1" "$2")" ]; do
    i=$((i + 1)); [ $i -lt 1200 ] || fail "no run completed within 120 s"
    kill -0 "$1" 2>/dev/null || fail "the runner ended before it was killed"
    sleep 0.1
  done
}

"$tacsim" batch "$@" -j 2 --out "$out/ref" >"$out/ref.log" 2>&1 || fail "reference: $(cat "$out/ref.log")"
runs=$(ls -d "$out"/ref/*-seed* | wc -l)

# (1) two runners, one of them killed: the other takes over its claimed runs
"$tacsim" batch "$@" -j 1 --out "$out/pair" >"$out/pair-a.log" 2>&1 &
a=$!
"$tacsim" batch "$@" -j 1 --out "$out/pair" >"$out/pair-b.log" 2>&1 &
b=$!
pids="$a $b"
wait_mid_batch $a "$out/pair"
kill -9 $a
wait $a 2>/dev/null
wait $b; rb=$?
pids=""
[ $rb -eq 0 ] || fail "the surviving runner exited $rb: $(cat "$out/pair-b.log")"
grep -q " 0 failed" "$out/pair-b.log" || fail "the surviving runner reports a failure: $(cat "$out/pair-b.log")"
grep -q "taking over .* from a runner that is gone (pid $a on " "$out/pair-b.log" ||
  fail "the surviving runner did not take over the killed runner's run: $(cat "$out/pair-b.log")"
[ "$(complete "$out/pair")" -eq "$runs" ] || fail "not every run is complete"

# (2) the only runner killed: the next one takes its stale claim over
"$tacsim" batch "$@" -j 1 --out "$out/alone" >"$out/alone-a.log" 2>&1 &
a=$!
pids="$a"
wait_mid_batch $a "$out/alone"
kill -9 $a
wait $a 2>/dev/null
pids=""
[ "$(claims "$out/alone")" -ge 1 ] || fail "the killed runner left no claim"
"$tacsim" batch "$@" -j 2 --out "$out/alone" >"$out/alone-b.log" 2>&1 ||
  fail "the next runner failed: $(cat "$out/alone-b.log")"
grep -q "taking over .* from a runner that is gone (pid $a on " "$out/alone-b.log" ||
  fail "the next runner did not take the stale claim over: $(cat "$out/alone-b.log")"
grep -q " 0 failed" "$out/alone-b.log" || fail "the next runner reports a failure"

for dir in pair alone; do
  [ "$(complete "$out/$dir")" -eq "$runs" ] || fail "$dir: not every run is complete"
  [ "$(claims "$out/$dir")" -eq 0 ] || fail "$dir: claims left behind: $(ls "$out/$dir/.claims")"
  for f in summary.json summary.csv summary.md; do
    cmp -s "$out/ref/$f" "$out/$dir/$f" ||
      fail "$dir: $f differs: $(diff "$out/ref/$f" "$out/$dir/$f")"
  done
done
echo "killed runners: their claims were taken over, $runs runs ok, summaries identical"
