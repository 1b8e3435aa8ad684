#!/usr/bin/env bash
# The README's main job on a fresh Debian 12 machine: install packages, build tabvbench,
# then the quickest real use of what exists: generate and render the paper's six scenes.
# Output: results/quickstart/scenes/<scene>/{scene.obj,scene.json,scene.png}
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" tabvbench
build="${TABV_BUILD_DIR:-$root/build}"
out="${TABV_QUICKSTART_OUT:-$root/results/quickstart}"
for scene in two_story_house office_partition one_way large_two_story single_path_elevated parking_garage; do
  "$build/tabvbench" scene --scene "$scene" --seed 1 --out "$out/scenes/$scene"
done
echo "quickstart: scenes written to $out/scenes (scene.png in each folder)"
