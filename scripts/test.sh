#!/usr/bin/env bash
# The README's test command: install packages, configure, build, run every test.
# .ci/run calls exactly this.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build="${TABV_BUILD_DIR:-$root/build}"
cd "$build"
ctest --output-on-failure -j "${TABV_JOBS:-$(nproc)}"
