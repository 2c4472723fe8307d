#!/usr/bin/env bash
# A tacsim campaign or sweep on a Slurm cluster: one array task per shard, then one merge job.
#
#   sbatch --array=1-8 scripts/slurm/tacsim_array.sbatch scenarios/paper runs/paper-campaign
#   sbatch --array=1-4 --cpus-per-task=2 scripts/slurm/tacsim_array.sbatch \
#     scenarios/sweeps/envelope_map.yaml runs/envelope-map
#
# Each task runs `tacsim batch ... --shard K/N` (or `tacsim sweep SWEEP.yaml --shard K/N` when the
# input is a sweep file, one with a top-level `axes:`) into OUT/shards/shard-K (N = the array
# size) with -j = the CPUs Slurm gave the task (--cpus-per-task at submission, default 1; no
# fixed number here, so the defaults run on any node). When this script is submitted as an array it also submits the merge step itself,
# `tacsim merge OUT/shards/shard-* --out OUT/merged`, dependent on the whole array
# (afterok: the merge runs only when every shard succeeded; a shard with a failed run exits 1,
# see TACSIM_MERGE_DEPENDENCY). Resubmitting the same array resumes: complete runs are kept.
#
# Environment: TACSIM (binary, default build/src/app/tacsim), TACSIM_BATCH_ARGS (extra batch or
# sweep options, e.g. "--trials 50 --set sensors.mocap.rate_hz=100"), TACSIM_MERGE_DEPENDENCY
# (afterok | afterany, default afterany: merge whatever finished, failed runs are listed),
# TACSIM_COMMAND (batch | sweep, default: sweep for a sweep file), TACSIM_NO_MERGE.
#SBATCH --job-name=tacsim
#SBATCH --mem-per-cpu=1G
#SBATCH --time=01:00:00
#SBATCH --output=tacsim-%A_%a.out
set -euo pipefail

scenarios="${1:?usage: sbatch --array=1-N tacsim_array.sbatch SCENARIOS OUT}"
out="${2:?usage: sbatch --array=1-N tacsim_array.sbatch SCENARIOS OUT}"
root="${SLURM_SUBMIT_DIR:-$(pwd)}"
tacsim="${TACSIM:-$root/build/src/app/tacsim}"
mode="${3:-shard}"

if [ "$mode" = "merge" ]; then
  # the merge step: every shard folder of this batch into one, with one summary
  exec "$tacsim" merge "$out"/shards/shard-* --out "$out/merged"
fi

k="${SLURM_ARRAY_TASK_ID:?submit as an array: sbatch --array=1-N ...}"
n="${SLURM_ARRAY_TASK_COUNT:?submit as an array: sbatch --array=1-N ...}"
# the CPUs of this task: --cpus-per-task when given, else what Slurm allocated on the node
jobs="${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}"
command="${TACSIM_COMMAND:-}"
if [ -z "$command" ]; then
  command=batch
  if [ -f "$scenarios" ] && grep -q '^axes:' "$scenarios"; then command=sweep; fi
fi

# the first task submits the merge, to run after every task of the array has ended
if [ "$k" = "${SLURM_ARRAY_TASK_MIN:-1}" ] && [ -z "${TACSIM_NO_MERGE:-}" ]; then
  sbatch --dependency="${TACSIM_MERGE_DEPENDENCY:-afterany}:${SLURM_ARRAY_JOB_ID}" \
    --job-name=tacsim-merge --cpus-per-task=1 --output="tacsim-%j-merge.out" \
    "$0" "$scenarios" "$out" merge
fi

# shellcheck disable=SC2086  # TACSIM_BATCH_ARGS is a list of options
if [ "$command" = sweep ]; then
  # the figure is drawn once, by `tacsim report OUT/merged` (or merge --plots)
  exec "$tacsim" sweep "$scenarios" --shard "$k/$n" -j "$jobs" --out "$out/shards/shard-$k" \
    --no-plots ${TACSIM_BATCH_ARGS:-}
fi
exec "$tacsim" batch "$scenarios" --shard "$k/$n" -j "$jobs" --out "$out/shards/shard-$k" \
  ${TACSIM_BATCH_ARGS:-}
