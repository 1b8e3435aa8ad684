#!/usr/bin/env bash
# Episode speed (issue 14): each planner once on each large scene, one core, one line each:
# planner, scene, budget, simulated s, wall s, ratio (sim / wall), peak RSS, and the three
# stages that took longest (the run's stages.csv). The ratio is the run's own (its summary's
# sim_time / wall_s, the scene's loading included); peak RSS is the run's process (wait4).
# Measure on a quiet machine: the load average is printed first.
# usage: tests/bench/episode_speed.sh [BUILD_DIR]   (default: build/)
#   SCENES="two_rooms office_partition ..." PLANNERS="bm-mcts fuel" SEED=1 to narrow or widen;
#   ALL_SCENES=1 runs every built-in scene (issue 14: none slower than 50x).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${1:-$root/build}/tabvbench"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if [ "${ALL_SCENES:-0}" = "1" ]; then
  scenes="${SCENES:-$(ls "$root"/scenarios/specs/*.toml | xargs -n1 basename | sed 's/\.toml$//' | tr '\n' ' ')}"
else
  scenes="${SCENES:-large_two_story two_story_house}"
fi
planners="${PLANNERS:-bm-mcts nbv tsp uav-only ugv-only ugv-cross fuel}"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores; $("$bin" --version)"
python3 - "$bin" "$tmp" "${SEED:-1}" "$scenes" "$planners" <<'PY'
import csv, os, subprocess, sys
binary, tmp, seed, scenes, planners = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split(), sys.argv[5].split()
# The issue's budgets: the large house at E = T = 900, the Fig. 7 house at its E1000/T600;
# every other scene at E = T = 900.
budgets = {"two_story_house": (1000, 600)}
print("%-10s %-22s %-10s %8s %7s %6s %8s  %s" % ("planner", "scene", "E/T", "sim_s", "wall_s", "ratio", "rss_MB", "top stages (wall s)"))
for scene in scenes:
    e, t = budgets.get(scene, (900, 900))
    for planner in planners:
        out = os.path.join(tmp, scene + "_" + planner)
        # One core: the episode itself is single-threaded; taskset keeps it on one.
        args = ["taskset", "-c", "0", binary, "run", "--scene", scene, "--planner", planner,
                "--energy", str(e), "--time", str(t), "--seed", seed, "--out", out]
        proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(proc.pid, 0)
        if os.waitstatus_to_exitcode(status) != 0:
            print("%-10s %-22s failed (exit %d)" % (planner, scene, os.waitstatus_to_exitcode(status)))
            continue
        row = next(csv.DictReader(open(os.path.join(out, "summary.csv"))))
        sim, wall = float(row["sim_time"]), float(row["wall_s"])
        stages = sorted(((float(r["wall_s"]), r["stage"]) for r in csv.DictReader(open(os.path.join(out, "stages.csv")))), reverse=True)[:3]
        print("%-10s %-22s %-10s %8.1f %7.2f %6.1f %8.0f  %s" % (
            planner, scene, "%d/%d" % (e, t), sim, wall, sim / wall if wall > 0 else 0.0,
            usage.ru_maxrss / 1024.0, ", ".join("%s %.2f" % (n, s) for s, n in stages)))
        sys.stdout.flush()
PY
