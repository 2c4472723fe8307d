#!/bin/sh
# Two `tacsim batch` on one folder at once split the runs: each run is claimed before it runs, so
# every run is simulated exactly once (counted from the progress lines of both), neither reports
# a failure, both exit 0, and the summary equals a single runner's on the same inputs.
# usage: check_two_runners.sh TACSIM OUT JOBS BATCH_ARGS...
set -u
tacsim="$1"; out="$2"; jobs="$3"; shift 3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
pids=""
cleanup() { for p in $pids; do kill "$p" 2>/dev/null; done; }
trap cleanup EXIT

t0=$(date +%s)
"$tacsim" batch "$@" -j 2 --out "$out/ref" >"$out/ref.log" 2>&1 || fail "reference: $(cat "$out/ref.log")"
t1=$(date +%s)
runs=$(ls -d "$out"/ref/*-seed* | wc -l)
[ "$runs" -ge 2 ] || fail "the reference batch holds $runs runs"

"$tacsim" batch "$@" -j "$jobs" --out "$out/common" >"$out/a.log" 2>&1 &
a=$!
"$tacsim" batch "$@" -j "$jobs" --out "$out/common" >"$out/b.log" 2>&1 &
b=$!
pids="$a $b"
wait $a; ra=$?
wait $b; rb=$?
pids=""
t2=$(date +%s)
[ $ra -eq 0 ] || fail "runner A exited $ra: $(cat "$out/a.log")"
[ $rb -eq 0 ] || fail "runner B exited $rb: $(cat "$out/b.log")"
for log in a b; do
  grep -q " 0 failed, 0 missions not completed" "$out/$log.log" ||
    fail "runner $log reports a failure: $(cat "$out/$log.log")"
  if grep -q "FAILED" "$out/$log.log"; then fail "runner $log lists a failed run: $(cat "$out/$log.log")"; fi
done

# the progress line of a run simulated here: "tacsim batch: [d/t] ... ETA 1:05: DIR ok 1.2 s" (the ETA
# may hold a colon, so the run is after the last ": "); one run by
# the other runner ends in "(run by another runner)"
sed -n 's/^tacsim batch: \[[0-9]*\/[0-9]*\].*: \([^ ]*\) ok [0-9.]* s$/\1/p' "$out/a.log" >"$out/a.runs"
sed -n 's/^tacsim batch: \[[0-9]*\/[0-9]*\].*: \([^ ]*\) ok [0-9.]* s$/\1/p' "$out/b.log" >"$out/b.runs"
na=$(wc -l <"$out/a.runs"); nb=$(wc -l <"$out/b.runs")
[ $((na + nb)) -eq "$runs" ] ||
  fail "$na + $nb runs simulated, expected $runs in all: $(cat "$out/a.log" "$out/b.log")"
dup=$(sort "$out/a.runs" "$out/b.runs" | uniq -d)
[ -z "$dup" ] || fail "simulated twice: $dup"
[ "$(sort "$out/a.runs" "$out/b.runs")" = "$(ls "$out/ref" | grep -- '-seed' | sort)" ] ||
  fail "the simulated runs are not the batch's runs"
# the final lines agree: what one ran, the other saw run by another runner
grep -q "($na run now, $nb by another runner, 0 skipped)" "$out/a.log" ||
  [ "$nb" -eq 0 ] || fail "runner A's final line: $(tail -3 "$out/a.log")"
grep -q "($nb run now, $na by another runner, 0 skipped)" "$out/b.log" ||
  [ "$na" -eq 0 ] || fail "runner B's final line: $(tail -3 "$out/b.log")"
[ "$na" -gt 0 ] && [ "$nb" -gt 0 ] || fail "one runner ran everything ($na / $nb): no sharing seen"
[ "$(ls "$out"/common/*/metrics.json | wc -l)" -eq "$runs" ] || fail "not every run is complete"

for f in summary.json summary.csv summary.md; do
  cmp -s "$out/ref/$f" "$out/common/$f" || fail "$f differs: $(diff "$out/ref/$f" "$out/common/$f")"
done
# no claim is left behind
left=$(ls "$out/common/.claims" | grep -v '\.lock$')
[ -z "$left" ] || fail "claims left behind: $left"
# and a resume afterwards skips everything
"$tacsim" batch "$@" -j "$jobs" --out "$out/common" >"$out/c.log" 2>&1 || fail "resume: $(cat "$out/c.log")"
grep -q "$runs complete before (skipped), 0 to run" "$out/c.log" || fail "resume: $(cat "$out/c.log")"
echo "two runners: $na + $nb of $runs runs, reference $((t1 - t0)) s, both runners $((t2 - t1)) s"
