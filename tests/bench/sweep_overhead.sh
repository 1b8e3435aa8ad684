#!/usr/bin/env bash
# Sweep figures of issue 6 (README, Performance), measured on the built tabvbench:
#  - harness overhead per run: the slope between a 16-run and a 32-run sweep (--jobs 1) of
#    very short episodes, less the episodes' own wall_s (so the sweep's fixed start-up, ~0.15 s,
#    cancels out): what one more run costs beyond its episode (worker hand-over, run.log,
#    CSVs, map.bt, final.png, the completion marker and rename, summary);
#  - --jobs 2 / --jobs 1 wall time of a 16-run sweep, for short and very short episodes.
# usage: tests/bench/sweep_overhead.sh [BUILD_DIR]   (default: build/); REPEAT=N (default 3)
# sweeps per figure, the median reported.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${1:-$root/build}/tabvbench"
specs="$root/tests/bench/sweep"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

sweep() {  # sweep SPEC JOBS NAME: runs it, prints its wall time in s
  python3 - "$bin" "$specs/$1.toml" "$2" "$tmp/$3" <<'PY'
import subprocess, sys, time
start = time.monotonic()
subprocess.run([sys.argv[1], "sweep", sys.argv[2], "--jobs", sys.argv[3], "--out", sys.argv[4]],
               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
print(time.monotonic() - start)
PY
}
episodes() {  # the sum of the runs' wall_s
  python3 -c "import csv,sys; print(sum(float(r['wall_s']) for r in csv.DictReader(open(sys.argv[1]))))" "$tmp/$1/summary.csv"
}

repeat="${REPEAT:-3}"
for ((i = 0; i < repeat; ++i)); do
  w16=$(sweep very_short16 1 "a16_$i"); e16=$(episodes "a16_$i")
  w32=$(sweep very_short32 1 "a32_$i"); e32=$(episodes "a32_$i")
  python3 -c "print((($w32 - $e32) - ($w16 - $e16)) / 16 * 1000)"
done > "$tmp/overhead"
python3 -c "
import statistics
v = [float(x) for x in open('$tmp/overhead')]
print('overhead per run: median %.1f ms (%s)' % (statistics.median(v), ', '.join('%.1f' % x for x in v)))"
for spec in short16 very_short16; do
  for ((i = 0; i < repeat; ++i)); do
    j1=$(sweep $spec 1 "${spec}_1_$i"); j2=$(sweep $spec 2 "${spec}_2_$i")
    echo "$j1 $j2"
  done > "$tmp/$spec.ratio"
  python3 -c "
import statistics
pairs = [tuple(map(float, l.split())) for l in open('$tmp/$spec.ratio')]
r = [b / a for a, b in pairs]
print('$spec: --jobs 2 / --jobs 1 median %.3f (%s; --jobs 1 %.2f s)' % (statistics.median(r),
      ', '.join('%.3f' % x for x in r), statistics.median(a for a, _ in pairs)))"
done
