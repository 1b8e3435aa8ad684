#!/usr/bin/env bash
# Submits a sweep as a Slurm job array of N shards plus the merge step that runs after it.
#   scripts/slurm/submit.sh SPEC.toml OUT_DIR N [TABVBENCH] [extra sbatch options...]
# Prints the array job id and the merge job id.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
spec="$(realpath "$1")"; out="$(realpath -m "$2")"; n="$3"
exe="$(realpath "${4:-$here/../../build/tabvbench}")"
shift 4 || shift $#
mkdir -p "$out"
array=$(sbatch --parsable --array=1-"$n" --chdir="$out" "$@" "$here/sweep.sbatch" "$spec" "$out" "$exe")
merge=$(sbatch --parsable --dependency=afterany:"$array" --chdir="$out" "$here/merge.sbatch" "$out" "$exe")
echo "array $array merge $merge"
