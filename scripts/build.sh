#!/usr/bin/env bash
# Configure and build tabvbench (Release) into build/ (or $TABV_BUILD_DIR).
# Arguments, if any, are the targets to build (default: everything).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TABV_BUILD_DIR:-$root/build}"
jobs="${TABV_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
