#!/usr/bin/env bash
# Address + undefined-behaviour sanitizers (issue 15): builds tabvbench and its tests with
# -fsanitize=address,undefined into build-sanitize/ (or $TABV_SANITIZE_DIR), runs every unit
# test and one short episode, and fails on the first report (halt_on_error). A first build takes
# about as long as the normal one; later runs rebuild only what changed.
#   scripts/sanitize.sh            # build, ctest, one two-room episode
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TABV_SANITIZE_DIR:-$root/build-sanitize}"
jobs="${TABV_JOBS:-$(nproc)}"
"$root/scripts/setup.sh"
# -O1 -g: the sanitizers' usual build (a build type of its own, so that no -O3 is added).
flags="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" -j "$jobs"
# handle_segv=0: the crash-isolation tests make children segfault on purpose and expect the
# signal (ASan's handler would turn it into exit 1); ASan's checks catch a bad access before
# it faults, and a real fault still fails its test.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:handle_segv=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Leaks in the system's GL and MPI-free libraries are not ours to fix: suppress by library.
supp="$build/lsan.supp"
printf 'leak:libOSMesa\nleak:libgallium\nleak:libLLVM\nleak:libglapi\n' > "$supp"
export LSAN_OPTIONS="suppressions=$supp"
(cd "$build" && ctest --output-on-failure -j "$jobs")
out="$(mktemp -d)"
"$build/tabvbench" run --scene "$root/harness/experiments/scenes/two_rooms.toml" \
  --planner bm-mcts --energy 300 --time 150 --out "$out/episode"
rm -rf "$out"
echo "sanitize: unit tests and one episode clean under ASan + UBSan ($build)"
