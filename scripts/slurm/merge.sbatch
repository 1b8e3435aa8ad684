#!/usr/bin/env bash
# The merge step after a sweep's job array: one report over every shard folder, validated
# against the shards' expected run lists (missing runs are counted in the report).
#   sbatch --dependency=afterany:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUT_DIR [TABVBENCH]
#SBATCH --job-name=tabv-merge
#SBATCH --output=tabv-merge-%j.log
set -euo pipefail
out="$1"
exe="${2:-tabvbench}"
shopt -s nullglob
shards=("$out"/shard-*)
[ ${#shards[@]} -gt 0 ] || { echo "merge: no shard folders in $out" >&2; exit 2; }
exec "$exe" report "${shards[@]}" --out "$out/report"
