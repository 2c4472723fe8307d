#!/bin/sh
# The batch as 2 shards, merged, gives the same summary as the unsharded batch; merge refuses a
# missing shard and a shard given twice.
set -u
tacsim="$1"; data="$2"; out="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
set -- "$data/tiny_a.yaml" "$data/tiny_b.yaml"
"$tacsim" batch "$@" -j 2 --out "$out/all" --quiet >"$out/all.log" 2>&1 ||
  fail "unsharded batch: $(cat "$out/all.log")"
for k in 1 2; do
  "$tacsim" batch "$@" -j 2 --shard $k/2 --out "$out/shard$k" --quiet >"$out/shard$k.log" 2>&1 ||
    fail "shard $k: $(cat "$out/shard$k.log")"
done
[ "$(ls -d "$out"/shard1/*-seed* | wc -l)" -eq 2 ] || fail "shard 1 does not hold 2 runs"
# run i belongs to shard i mod N + 1: shard 1 holds runs 0 and 2
[ -f "$out/shard1/tiny_a-seed11/metrics.json" ] && [ -f "$out/shard1/tiny_b-seed21/metrics.json" ] ||
  fail "shard 1 holds the wrong runs: $(ls "$out/shard1")"

"$tacsim" merge "$out/shard1" "$out/shard1" --out "$out/dup" >"$out/dup.log" 2>&1
[ $? -eq 2 ] || fail "merge of a duplicated shard did not exit 2: $(cat "$out/dup.log")"
"$tacsim" merge "$out/shard2" --out "$out/missing" >"$out/missing.log" 2>&1
[ $? -eq 2 ] || fail "merge with a missing shard did not exit 2: $(cat "$out/missing.log")"
grep -q "shard 1/2 is missing" "$out/missing.log" || fail "no missing-shard message"

"$tacsim" merge "$out/shard2" "$out/shard1" --out "$out/merged" >"$out/merged.log" 2>&1 ||
  fail "merge: $(cat "$out/merged.log")"
[ "$(ls -d "$out"/merged/*-seed* | wc -l)" -eq 4 ] || fail "merged folder does not hold 4 runs"
# summary.json holds no wall times, so it must match byte for byte
for f in summary.json summary.csv; do
  cmp -s "$out/all/$f" "$out/merged/$f" || fail "$f differs: $(diff "$out/all/$f" "$out/merged/$f")"
done
echo "merged shards match the unsharded batch"
