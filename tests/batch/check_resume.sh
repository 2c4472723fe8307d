#!/bin/sh
# Kill a batch (SIGTERM) after its first run completes, resume it: only the unfinished runs run
# again and the complete ones are untouched; then delete one metrics.json: only that one reruns.
set -u
tacsim="$1"; data="$2"; out="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
count() { ls "$out"/*/metrics.json 2>/dev/null | wc -l; }

"$tacsim" batch "$data/tiny_a.yaml" "$data/tiny_b.yaml" -j 1 --out "$out" >"$out.log1" 2>&1 &
pid=$!
i=0
while [ "$(count)" -lt 1 ]; do
  i=$((i + 1)); [ $i -lt 1200 ] || fail "no run completed within 120 s"
  kill -0 $pid 2>/dev/null || fail "batch ended before it was interrupted: $(cat "$out.log1")"
  sleep 0.1
done
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "interrupted batch exited $rc (expected 130): $(cat "$out.log1")"
done_before=$(count)
[ "$done_before" -lt 4 ] || fail "all 4 runs completed before the interrupt; nothing to resume"
touch -d '2000-01-01' "$out"/*/metrics.json   # marks the complete runs

"$tacsim" batch "$data/tiny_a.yaml" "$data/tiny_b.yaml" -j 2 --out "$out" >"$out.log2" 2>&1
rc=$?
[ $rc -eq 0 ] || fail "resumed batch exited $rc: $(cat "$out.log2")"
todo=$((4 - done_before))
grep -q "$done_before complete before (skipped), $todo to run" "$out.log2" ||
  fail "resume did not skip exactly the $done_before complete runs: $(cat "$out.log2")"
[ "$(count)" -eq 4 ] || fail "not all runs complete after the resume"
old=$(find "$out" -name metrics.json ! -newermt '2001-01-01' | wc -l)
[ "$old" -eq "$done_before" ] || fail "$old untouched runs, expected $done_before (complete runs rerun?)"

rm "$out/tiny_b-seed22/metrics.json"
"$tacsim" batch "$data/tiny_a.yaml" "$data/tiny_b.yaml" -j 2 --out "$out" >"$out.log3" 2>&1 ||
  fail "third batch failed: $(cat "$out.log3")"
grep -q "3 complete before (skipped), 1 to run" "$out.log3" ||
  fail "a deleted metrics.json did not rerun exactly that run: $(cat "$out.log3")"
grep -q "tiny_b-seed22 ok" "$out.log3" || fail "tiny_b-seed22 was not rerun: $(cat "$out.log3")"
[ -f "$out/summary.json" ] || fail "no summary after the resume"
echo "resume ok: $done_before complete at the interrupt, $todo rerun"
