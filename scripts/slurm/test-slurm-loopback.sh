#!/usr/bin/env bash
# Runs scripts/slurm/sweep-array.sh on a real one-node Slurm cluster on 127.0.0.1 and checks that
# the merged shards equal a single-process sweep (doc/eval.md §9). Everything lives in a temporary
# folder: a munge key and munged, slurm.conf, slurmctld and slurmd (as root), state and logs.
# Only the daemons this script started are stopped (by their process ids). The daemons run in
# their own sessions (setsid), away from the signals sent to this script's process group.
#
# usage (as root): scripts/slurm/test-slurm-loopback.sh [CROWDWALK_PROGRAM]
#   [default: build/apps/crowdwalk/crowdwalk]; needs the Debian packages slurm-wlm and munge.
# Takes well under a minute. Exit 0 and "slurm loopback test: passed" on success; exit 77 (ctest's
# SKIP_RETURN_CODE) with "slurm loopback test: SKIPPED: <why>" when a cluster cannot be started
# here (not root, slurm-wlm or munge missing, a daemon that does not come up); 1 on a real failure.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
crowdwalk=$(realpath "${1:-$root/build/apps/crowdwalk/crowdwalk}")
fail() { echo "slurm loopback test: FAILED: $*" >&2; exit 1; }
skip() { echo "slurm loopback test: SKIPPED: $*"; exit 77; }
[[ $(id -u) -eq 0 ]] || skip "not root (slurmd and munged run as root here)"
export PATH="$PATH:/usr/sbin:/sbin"
for p in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$p" >/dev/null || skip "$p not found: apt-get install -y slurm-wlm munge (scripts/install-deps.sh)"
done
[[ -x "$crowdwalk" ]] || fail "no crowdwalk program at $crowdwalk"

tmp=$(mktemp -d /tmp/crowdwalk-slurm.XXXXXX)
chmod 700 "$tmp"
pids=()
# The job steps (slurmstepd) that this cluster's slurmd started: the processes whose environment
# holds this test's SLURM_CONF (nobody else's).
our_steps() {
  local e
  for e in /proc/[0-9]*/environ; do
    if tr '\0' '\n' <"$e" 2>/dev/null | grep -qxF "SLURM_CONF=$tmp/slurm.conf"; then
      e=${e#/proc/}
      [[ ${e%/environ} != "$$" && ${e%/environ} != "$BASHPID" ]] && echo "${e%/environ}"
    fi
  done
}
cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  # Job steps still finishing: a few seconds to end by themselves, then stopped.
  local steps
  for _ in $(seq 50); do
    steps=$(our_steps)
    [[ -z "$steps" ]] && break
    sleep 0.1
  done
  for pid in $steps; do kill "$pid" 2>/dev/null || true; done
  if ((status == 77)); then
    tail -n 5 "$tmp"/*.log "$tmp"/*.out 2>/dev/null || true
    rm -rf "$tmp"
  elif ((status != 0)); then
    echo "--- logs in $tmp (kept) ---" >&2
    tail -n 20 "$tmp"/*.log >&2 2>/dev/null || true
  else
    rm -rf "$tmp"
  fi
}
trap cleanup EXIT

# Free TCP ports on loopback for slurmctld and slurmd.
free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
ctld_port=$(free_port)
slurmd_port=$(free_port)

# munge: its own key, socket and files.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
setsid munged --force --foreground --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/munge.seed" \
  >>"$tmp/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -S "$tmp/munge/munge.socket" ]] && break; sleep 0.1; done
[[ -S "$tmp/munge/munge.socket" ]] || skip "munged did not start ($(tail -n 3 "$tmp/munged.out" "$tmp/munged.log" 2>/dev/null | tr '\n' ' '))"

cpus=$(nproc)
cat > "$tmp/slurm.conf" <<CONF
ClusterName=crowdwalk-loopback
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=loopback Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
setsid slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
setsid slurmd -D -N localhost -f "$SLURM_CONF" >>"$tmp/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
  [[ "$state" == idle* ]] && break
  sleep 0.2
done
[[ "$state" == idle* ]] || skip "the one-node cluster did not come up (node state '$state'; slurmctld/slurmd logs above)"
echo "slurm loopback test: cluster up (slurmctld :$ctld_port, slurmd :$slurmd_port, $cpus CPUs)"

# The smoke sweep as a 3-task array, then merged.
sweep="$root/scenarios/smoke-sweep.yaml"
CROWDWALK="$crowdwalk" "$here/sweep-array.sh" "$sweep" "$tmp/out" 3 --cpus-per-task=1 --time=10
# Wait until squeue answers with an empty queue (a failed squeue, e.g. a busy controller, is not
# an empty queue).
drained=no
for _ in $(seq 600); do
  if queue=$(squeue -h -o %i 2>/dev/null) && [[ -z "$queue" ]]; then drained=yes; break; fi
  sleep 0.5
done
[[ $drained == yes ]] || fail "jobs still queued after 5 minutes: $(squeue 2>&1)"
[[ -f "$tmp/out/merged/runs.csv" ]] || fail "no merged runs.csv (logs: $(cat "$tmp"/out/logs/*.out))"
for i in 0 1 2; do
  grep -q "shard $i/3" "$tmp/out/logs/shard-$i.out" || fail "shard $i did not run: $(cat "$tmp/out/logs/shard-$i.out")"
done

# The single-process sweep: the same rows (the timing columns, *_us, aside).
"$crowdwalk" sweep "$sweep" --out "$tmp/single" --quiet >/dev/null
strip() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i !~ /_us$/) keep[++n] = i }
           { line = $keep[1]; for (j = 2; j <= n; ++j) line = line "," $keep[j]; print line }' "$1"
}
if ! diff <(strip "$tmp/single/runs.csv") <(strip "$tmp/out/merged/runs.csv") >"$tmp/diff.txt"; then
  fail "merged runs.csv differs from the single-process one: $(head -20 "$tmp/diff.txt")"
fi
rows=$(($(wc -l <"$tmp/out/merged/runs.csv") - 1))
echo "slurm loopback test: passed (3 shards merged: $rows runs, equal to the single-process sweep)"
