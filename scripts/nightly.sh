#!/usr/bin/env bash
# The nightly regression job (issue 6): build, run the quick nightly sweep
# (harness/experiments/nightly.toml, under 10 minutes on 2 cores), compare it against the
# checked-in baseline (results/baselines/nightly/) and write the report.
#   scripts/nightly.sh [OUT_DIR]        exit 1 when a metric regressed or a run newly failed
# Refreshing the baseline (after an intended change of behaviour, reviewed):
#   scripts/nightly.sh && scripts/nightly.sh --refresh-baseline
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TABV_BUILD_DIR:-$root/build}"
refresh=0
if [ "${1:-}" = "--refresh-baseline" ]; then refresh=1; shift; fi
out="${1:-$root/results/nightly/$(date -u +%Y%m%d-%H%M%S)}"
baseline="$root/results/baselines/nightly"

"$root/scripts/setup.sh"
"$root/scripts/build.sh" tabvbench

if [ "$refresh" -eq 1 ]; then
  # The baseline keeps each run's summary.csv and completion marker plus the manifest: what
  # `regress` reads. Trajectories, maps and pictures stay out of git.
  latest="$(ls -td "$root"/results/nightly/*/ 2>/dev/null | head -n1)"  # the newest sweep
  [ -n "$latest" ] || { echo "no nightly sweep to take as baseline; run scripts/nightly.sh first" >&2; exit 2; }
  rm -rf "$baseline"; mkdir -p "$baseline/runs"
  cp "$latest/manifest.json" "$latest/summary.csv" "$baseline/"
  for run in "$latest"/runs/*/; do
    id="$(basename "$run")"; mkdir -p "$baseline/runs/$id"
    cp "$run/summary.csv" "$run/complete" "$baseline/runs/$id/"
  done
  echo "nightly: baseline refreshed from $latest; commit results/baselines/nightly"
  exit 0
fi

"$build/tabvbench" sweep "$root/harness/experiments/nightly.toml" --out "$out" || true
"$build/tabvbench" report "$out" || true
status=0
"$build/tabvbench" regress --baseline "$baseline" --current "$out" --out "$out/regress.md" || status=$?
# The readers of user input under libFuzzer, 60 s each (issue 15; scripts/fuzz.sh, ~5 min and a
# first build of ~6 min on 2 cores). TABV_NIGHTLY_FUZZ=0 skips it (a quick local check).
if [ "${TABV_NIGHTLY_FUZZ:-1}" != "0" ]; then
  "$root/scripts/fuzz.sh" 60 > "$out/fuzz.log" 2>&1 || { echo "nightly: fuzzing found inputs (see $out/fuzz.log)" >&2; status=1; }
  grep '^fuzz:' "$out/fuzz.log" || true
fi
# Every unit test and one short episode under ASan + UBSan (issue 15; scripts/sanitize.sh: a
# first build of ~25 min on 2 cores, then ~5 min). TABV_NIGHTLY_SANITIZE=0 skips it.
if [ "${TABV_NIGHTLY_SANITIZE:-1}" != "0" ]; then
  "$root/scripts/sanitize.sh" > "$out/sanitize.log" 2>&1 || { echo "nightly: a sanitizer or test failed (see $out/sanitize.log)" >&2; status=1; }
  grep '^sanitize:' "$out/sanitize.log" || true
fi
exit $status
