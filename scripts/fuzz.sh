#!/usr/bin/env bash
# Coverage-guided fuzzing of every reader of user input (issue 15): the scene spec, the
# experiment spec, the OBJ reader, a sweep's summary.csv and manifest.json (tests/fuzz/). Builds
# them with clang and libFuzzer + ASan + UBSan into build-fuzz/ (or $TABV_FUZZ_DIR), then runs
# each for SECONDS (default 60) from a seed corpus of the project's own files. A crash, a leak,
# an exception other than the reader's bad-input one, or a run over 10 s per input stops it: the
# input is left in build-fuzz/findings/<target>/ and the script exits 1.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TABV_FUZZ_DIR:-$root/build-fuzz}"
seconds="${1:-60}"
jobs="${TABV_JOBS:-$(nproc)}"
"$root/scripts/setup.sh" --fuzz
# -O1 -g, as libFuzzer's docs advise; a build type of its own so that no -O3 is added.
flags="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Fuzz \
  -DTABV_BUILD_TESTS=OFF -DTABV_FUZZ=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
targets=(fuzz_scene_spec fuzz_experiment_spec fuzz_obj fuzz_sweep_files)
cmake --build "$build" -j "$jobs" $(printf -- '--target %s ' "${targets[@]}")

# Seed corpora: the project's own valid inputs (the fuzzer mutates from there).
corpus="$build/corpus"
rm -rf "$corpus"; mkdir -p "$corpus"/{fuzz_scene_spec,fuzz_experiment_spec,fuzz_obj,fuzz_sweep_files}
cp "$root"/scenarios/specs/*.toml "$root"/harness/experiments/scenes/*.toml "$corpus/fuzz_scene_spec/"
find "$root/harness/experiments" -name '*.toml' -exec cp -t "$corpus/fuzz_experiment_spec/" {} +
find "$root/tests" -name '*.obj' -exec cp -t "$corpus/fuzz_obj/" {} + 2>/dev/null || true
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$corpus/fuzz_obj/triangle.obj"
i=0
for f in "$root"/results/baselines/nightly/runs/*/summary.csv; do
  [ $i -lt 8 ] || break
  { printf '\x00'; cat "$f"; } > "$corpus/fuzz_sweep_files/summary-$i"; i=$((i + 1))
done
{ printf '\x01'; cat "$root/results/baselines/nightly/manifest.json"; } > "$corpus/fuzz_sweep_files/manifest"

status=0
for t in "${targets[@]}"; do
  findings="$build/findings/$t"; mkdir -p "$findings"
  start=$(date +%s)
  if ASAN_OPTIONS="detect_leaks=1" "$build/$t" -max_total_time="$seconds" -timeout=10 \
       -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$findings/" "$corpus/$t" \
       > "$build/$t.log" 2>&1; then
    echo "fuzz: $t: $(( $(date +%s) - start )) s, no finding ($(grep -o 'Done [0-9]* runs' "$build/$t.log" | awk '{print $2}') inputs)"
  else
    echo "fuzz: $t: FINDING after $(( $(date +%s) - start )) s: $(ls "$findings" | head -1) (log: $build/$t.log)"
    status=1
  fi
done
exit $status
