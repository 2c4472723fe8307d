#!/usr/bin/env bash
# A tacsim campaign on a Slurm cluster: one array task per shard, then one merge job.
#
#   sbatch --array=1-8 scripts/slurm/tacsim_array.sbatch scenarios/paper runs/paper-campaign
#
# Each task runs `tacsim batch ... --shard K/N` into OUT/shards/shard-K (N = the array size) with
# -j = its CPUs. When this script is submitted as an array it also submits the merge step itself,
# `tacsim merge OUT/shards/shard-* --out OUT/merged`, dependent on the whole array
# (afterok: the merge runs only when every shard succeeded; a shard with a failed run exits 1,
# see TACSIM_MERGE_DEPENDENCY). Resubmitting the same array resumes: complete runs are kept.
#
# Environment: TACSIM (binary, default build/src/app/tacsim), TACSIM_BATCH_ARGS (extra batch
# options, e.g. "--trials 50 --set sensors.mocap.rate_hz=100"), TACSIM_MERGE_DEPENDENCY
# (afterok | afterany, default afterany: merge whatever finished, failed runs are listed).
#SBATCH --job-name=tacsim
#SBATCH --cpus-per-task=4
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
jobs="${SLURM_CPUS_PER_TASK:-1}"

# the first task submits the merge, to run after every task of the array has ended
if [ "$k" = "${SLURM_ARRAY_TASK_MIN:-1}" ] && [ -z "${TACSIM_NO_MERGE:-}" ]; then
  sbatch --dependency="${TACSIM_MERGE_DEPENDENCY:-afterany}:${SLURM_ARRAY_JOB_ID}" \
    --job-name=tacsim-merge --cpus-per-task=1 --output="tacsim-%j-merge.out" \
    "$0" "$scenarios" "$out" merge
fi

# shellcheck disable=SC2086  # TACSIM_BATCH_ARGS is a list of options
"$tacsim" batch "$scenarios" --shard "$k/$n" -j "$jobs" --out "$out/shards/shard-$k" \
  ${TACSIM_BATCH_ARGS:-}
