#!/usr/bin/env bash
# A real single-node Slurm cluster on this machine: munged, slurmctld and slurmd with a minimal
# slurm.conf (this host, 2 CPUs, private ports, state and sockets in WORK). `hri sweep --slurm 4`
# runs a 2x2 sweep as 4 array tasks (sbatch --wait) and merges them; the report must equal the
# local run's (timing members aside). The daemons are stopped on every exit path.
# usage: slurm_sweep_test.sh HRI WORK        exit 0 pass, 1 fail, 77 skipped (not root / no Slurm)
set -euo pipefail
hri=$1
work=$2

skip() {
  echo "slurm_sweep_test: $*"
  # In CI the prerequisites are installed by dev.sh: a skip there would hide a broken setup.
  if [ "${CI:-}" = true ]; then echo "slurm_sweep_test: FAIL (CI must run this test)"; exit 1; fi
  echo "slurm_sweep_test: SKIP"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs jobs as their user)"
for b in munged slurmctld slurmd sbatch sinfo scontrol python3; do
  command -v "$b" >/dev/null || skip "$b not found (Debian: slurm-wlm munge; dev.sh installs them)"
done

rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,log}
chmod 700 "$work/munge"
pids=()
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  if [ -f "$work/munge/munged.pid" ]; then kill "$(cat "$work/munge/munged.pid")" 2>/dev/null || true; fi
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    echo "--- slurmctld log"; tail -n 30 "$work/log/slurmctld.log" 2>/dev/null || true
    echo "--- slurmd log"; tail -n 30 "$work/log/slurmd.log" 2>/dev/null || true
    echo "--- munged log"; tail -n 10 "$work/munge/munged.log" 2>/dev/null || true
    for f in "$work"/slurm-out/slurm-*.out; do [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done
  fi
  exit $rc
}
trap cleanup EXIT

# munge: its own key, socket and pid file (a system munged, if any, is left alone).
head -c 1024 /dev/urandom >"$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
munged --force --socket="$work/munge/munge.sock" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed"

host=$(hostname -s)
base=$((20000 + $$ % 20000))  # private ports, so that other clusters on the host do not clash
cat >"$work/slurm.conf" <<EOF
ClusterName=hritest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
MinJobAge=30
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=hri Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"

t0=$SECONDS
slurmctld -D -c -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 1 60); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || { echo "slurm_sweep_test: node not idle after 60 s (state '$state')"; exit 1; }
echo "slurm_sweep_test: cluster up in $((SECONDS - t0)) s: $(sinfo -h -o '%P %D %c %T')"

args=(sweep --vmax 0.4:1.0:2 --dmax 0.1:0.3:2 --runs 2 --duration 2)
# Exit 1 means "ran, some run unsafe": still a report to compare.
rc=0
"$hri" "${args[@]}" --threads 2 --report "$work/local.json" >"$work/local.log" || rc=$?
[ $rc -le 1 ] || { cat "$work/local.log"; echo "slurm_sweep_test: local sweep exit $rc"; exit 1; }
t1=$SECONDS
rc=0
"$hri" "${args[@]}" --threads 1 --slurm 4 --out "$work/slurm-out" --report "$work/slurm.json" \
  >"$work/slurm.log" || rc=$?
cat "$work/slurm.log"
[ $rc -le 1 ] || { echo "slurm_sweep_test: hri sweep --slurm exit $rc"; exit 1; }
echo "slurm_sweep_test: 4 array tasks ran and merged in $((SECONDS - t1)) s"

shards=$(ls "$work"/slurm-out/sweep-shard-*-of-4.json | wc -l)
[ "$shards" -eq 4 ] || { echo "slurm_sweep_test: $shards shard files, want 4"; exit 1; }
python3 - "$work/local.json" "$work/slurm.json" <<'EOF'
import json, sys
def strip(j):
    if isinstance(j, dict):
        return {k: strip(v) for k, v in j.items() if k != "timing"}
    if isinstance(j, list):
        return [strip(v) for v in j]
    return j
local, slurm = (strip(json.load(open(p))) for p in sys.argv[1:3])
assert len(local["cells"]) == 4, "want 4 cells"
assert all(c["runs"] == 2 for c in local["cells"]), "want 2 runs per cell"
if local != slurm:
    sys.exit("slurm_sweep_test: the Slurm report differs from the local run")
print("slurm_sweep_test: Slurm report == local report (4 cells, 8 runs)")
EOF
echo "slurm_sweep_test: PASS in $((SECONDS - t0)) s"
