#!/usr/bin/env bash
# The README's main job on a fresh Debian 12 machine: install packages, build tabvbench, then
# the quickest real use of it: the paper's six scenes, one episode, and a quick budget sweep
# with its report.
# Output under results/quickstart/: scenes/<scene>/, episode/, sweep/ (report in sweep/report/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" tabvbench
build="${TABV_BUILD_DIR:-$root/build}"
out="${TABV_QUICKSTART_OUT:-$root/results/quickstart}"
for scene in two_story_house office_partition one_way large_two_story single_path_elevated parking_garage; do
  "$build/tabvbench" scene --scene "$scene" --seed 1 --out "$out/scenes/$scene"
done
"$build/tabvbench" run --scene "$root/harness/experiments/scenes/two_rooms.toml" --planner bm-mcts \
  --energy 400 --time 200 --seed 1 --out "$out/episode"
"$build/tabvbench" sweep "$root/harness/experiments/quick_budgets.toml" --out "$out/sweep"
"$build/tabvbench" report "$out/sweep"
echo "quickstart: scenes in $out/scenes, an episode in $out/episode, the sweep's report in $out/sweep/report/report.md"
