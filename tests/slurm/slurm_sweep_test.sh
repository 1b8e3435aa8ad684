#!/usr/bin/env bash
# A real single-node Slurm (Debian's slurm-wlm + munge, started here without systemd; see
# ../shared/notes/slurm-single-node.md) runs a 4-run sweep as a 2-task job array plus the merge
# step; the merged rows must equal those of a local `sweep` of the same spec (every column but
# the wall-clock ones). The daemons this script started are stopped by their PIDs.
# Usage: slurm_sweep_test.sh BUILD_DIR SOURCE_DIR. Exit 77 (skipped) when not root.
set -euo pipefail
build="$(realpath "$1")"; src="$(realpath "$2")"
exe="$build/tabvbench"
[ "$(id -u)" -eq 0 ] || { echo "skip: needs root to start slurmd"; exit 77; }
for c in slurmctld slurmd munged sbatch squeue sinfo; do
  command -v "$c" >/dev/null || [ -x "/usr/sbin/$c" ] || { echo "missing $c (scripts/setup.sh installs slurm-wlm munge)"; exit 1; }
done
work="$(mktemp -d /tmp/tabv-slurm-XXXXXX)"
chmod 755 "$work"  # munged runs as the munge user and must reach its folder
conf="$work/etc"; mkdir -p "$conf" "$work/spool" "$work/state" "$work/log"
pids=()
cleanup() {
  for f in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
  for f in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [ -f "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT

# munge: its own socket and pid file under $work, so a munged already running is not touched.
mkdir -p "$work/munge"; chown munge:munge "$work/munge" 2>/dev/null || true
[ -f /etc/munge/munge.key ] || { /usr/sbin/mungekey --create 2>/dev/null || /usr/sbin/create-munge-key -f; }
runuser -u munge -- /usr/sbin/munged --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/seed" --log-file="$work/munge/munged.log" -f
for _ in $(seq 50); do [ -f "$work/munge/munged.pid" ] && break; sleep 0.1; done
cp "$work/munge/munged.pid" "$work/munged.pid"

host="$(hostname -s)"; cpus="$(nproc)"; mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
cat > "$conf/slurm.conf" <<CONF
ClusterName=tabv
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true
MpiDefault=none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf/slurm.conf"
/usr/sbin/slurmctld -i
/usr/sbin/slurmd
for _ in $(seq 100); do
  [ "$(sinfo -h -N -o %t 2>/dev/null | head -n1)" = "idle" ] && break; sleep 0.2
done
[ "$(sinfo -h -N -o %t | head -n1)" = "idle" ] || { echo "slurm did not come up"; cat "$work/log/"*; exit 1; }

# The 4-run sweep: two planners x two seeds on the tiny two-room scene.
spec="$work/exp.toml"
cat > "$spec" <<SPEC
name = "slurm-test"
[grid]
scene = ["$src/harness/experiments/scenes/two_rooms.toml"]
planner = ["bm-mcts", "nbv"]
energy = [400]
time = [200]
seeds = 2
[limits]
run_wall_s = 300
SPEC

out="$work/slurm-out"
ids=$("$src/scripts/slurm/submit.sh" "$spec" "$out" 2 "$exe")
echo "submitted: $ids"
array=$(echo "$ids" | awk '{print $2}'); merge=$(echo "$ids" | awk '{print $4}')
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break; sleep 1
done
[ -f "$out/report/summary.csv" ] || { echo "merge step wrote no summary"; ls -R "$out"; cat "$out"/*.log; exit 1; }

"$exe" sweep "$spec" --jobs 2 --out "$work/local" >/dev/null 2>&1 || true
strip() {  # drop the header and the wall-clock columns (plan_ms_mean, plan_ms_p95, wall_s)
  awk -F, 'NR > 1 { out = ""; for (i = 1; i <= NF; ++i) if (i != 23 && i != 24 && i != 26) out = out $i ","; print out }' "$1" | sort
}
if ! diff <(strip "$out/report/summary.csv") <(strip "$work/local/summary.csv"); then
  echo "FAIL: Slurm shards and the local sweep disagree"; exit 1
fi
n=$(strip "$out/report/summary.csv" | wc -l)
[ "$n" -eq 4 ] || { echo "FAIL: expected 4 rows, got $n"; exit 1; }
echo "PASS: 4 runs over a 2-task Slurm array equal the local sweep"
