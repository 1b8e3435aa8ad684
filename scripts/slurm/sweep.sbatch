#!/usr/bin/env bash
# One shard of a tabvbench sweep, as one task of a Slurm job array (issue 6).
# Submit with scripts/slurm/submit.sh, or by hand:
#   sbatch --array=1-N scripts/slurm/sweep.sbatch SPEC.toml OUT_DIR [TABVBENCH]
# Task K runs shard K/N (N = the array's size) into OUT_DIR/shard-K; runs inside a task use
# the task's CPUs (--cpus-per-task). `tabvbench report OUT_DIR/shard-*` merges the shards.
#SBATCH --job-name=tabv-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=tabv-sweep-%A_%a.log
set -euo pipefail
spec="$1"
out="$2"
exe="${3:-tabvbench}"
k="${SLURM_ARRAY_TASK_ID:?run me as a job array: sbatch --array=1-N}"
n="${SLURM_ARRAY_TASK_COUNT:?}"
# Arrays may start at 0 or 1: shards are 1-based.
if [ "${SLURM_ARRAY_TASK_MIN:-1}" = "0" ]; then k=$((k + 1)); fi
exec "$exe" sweep "$spec" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$k"
