#!/usr/bin/env bash
# slurm-test.sh DGAP_BINARY: a one-node Slurm cluster on this machine (munged, slurmctld and
# slurmd on localhost, no cgroups, everything in a temporary folder), the 75 path-follower
# episodes as an sbatch array of 4 shards (tools/slurm/bench_array.sbatch, 0-based), the merge
# job with --expect (tools/slurm/merge.sbatch), and the merged canonical hash compared with an
# unsharded run. Exit 0: passed; 1: failed; 77: skipped (not root, Slurm or munge missing, or
# the daemons cannot start here), with the reason. Stops its daemons and removes its folder on
# every exit; every wait is bounded.
set -euo pipefail
skip() { echo "slurm-test: SKIPPED: $*"; exit 77; }
fail() { echo "slurm-test: FAILED: $*" >&2; exit 1; }

[ $# -eq 1 ] || { echo "usage: slurm-test.sh DGAP_BINARY" >&2; exit 2; }
dgap=$(readlink -f "$1")
[ -x "$dgap" ] || fail "no dgap binary at $1"
here=$(cd "$(dirname "$0")" && pwd)
[ "$(id -u)" -eq 0 ] || skip "needs root to run munged and slurmd"
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" >/dev/null || skip "$tool not installed (tools/install-deps.sh installs slurm-wlm and munge)"
done

T=$(mktemp -d /tmp/dgap_slurm_XXXXXX)
chmod 755 "$T"
pids=()
cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
logs() { tail -n 20 "$T"/log/*.log 2>/dev/null || true; }

# --- munge, on its own socket and key ---
mkdir -p "$T/munge" "$T/log" "$T/state" "$T/spool" "$T/run"
chmod 700 "$T/munge"
mungekey --create --keyfile="$T/munge/munge.key" 2>/dev/null ||
  dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$T/munge/munge.key"
socket="$T/munge/munge.socket"
timeout 20 munged --force --socket="$socket" --key-file="$T/munge/munge.key" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/log/munged.log" \
  --seed-file="$T/munge/munged.seed" || { logs; skip "munged does not start here"; }
pids+=("$(cat "$T/munge/munged.pid")")

# --- slurm.conf: one node with this machine's CPUs, ports picked at random ---
cpus=$(nproc)
port=$((20000 + RANDOM % 20000))
export SLURM_CONF="$T/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=dgaptest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool/%n
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
NodeName=dgapnode NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=dgapnode Default=YES MaxTime=60 State=UP
CONF

timeout 20 slurmctld -f "$SLURM_CONF" || { logs; skip "slurmctld does not start here"; }
for _ in $(seq 50); do [ -s "$T/slurmctld.pid" ] && break; sleep 0.2; done
[ -s "$T/slurmctld.pid" ] || { logs; skip "slurmctld wrote no pid file"; }
pids+=("$(cat "$T/slurmctld.pid")")
timeout 20 slurmd -f "$SLURM_CONF" -N dgapnode || { logs; skip "slurmd does not start here"; }
for _ in $(seq 50); do [ -s "$T/slurmd.pid" ] && break; sleep 0.2; done
[ -s "$T/slurmd.pid" ] || { logs; skip "slurmd wrote no pid file"; }
pids+=("$(cat "$T/slurmd.pid")")
idle=""
for _ in $(seq 60); do
  state=$(timeout 10 sinfo -h -n dgapnode -o %T 2>/dev/null || true)
  case "$state" in idle*|mix*|alloc*) idle=yes; break ;; esac
  sleep 0.5
done
[ -n "$idle" ] || { logs; skip "the node did not become idle (state: '${state:-none}')"; }
echo "slurm-test: one-node cluster up (slurmctld port $port, $cpus CPUs)"

# --- the batch: plan, an array of 4 shards, the merge job after it ---
run="$T/run"
export DGAP="$dgap"
"$dgap" bench --planners path --plan "$run/plan" 2>/dev/null
array=$(timeout 20 sbatch --parsable --array=0-3 --cpus-per-task=1 --chdir="$run" \
  --output="$run/bench_%A_%a.out" "$here/slurm/bench_array.sbatch" "$run" --planners path)
merge=$(timeout 20 sbatch --parsable --dependency="afterany:$array" --chdir="$run" \
  --output="$run/merge_%j.out" "$here/slurm/merge.sbatch" "$run")
echo "slurm-test: submitted array job $array and merge job $merge"

job_state() { timeout 10 scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' '; }
deadline=$((SECONDS + 400))
while :; do
  state=$(job_state "$merge")
  case "$state" in *COMPLETED*|*FAILED*|*CANCELLED*|*TIMEOUT*|*NODE_FAIL*|*OUT_OF_MEMORY*) break ;; esac
  [ $SECONDS -lt $deadline ] || { logs; fail "the jobs did not finish within 400 s (merge: $state)"; }
  sleep 1
done
echo "slurm-test: array tasks: $(job_state "$array"); merge: $state"
cat "$run"/merge_*.out
case "$state" in *COMPLETED*) ;; *) cat "$run"/bench_*.out | tail -20; fail "the merge job ended $state" ;; esac
for k in 0 1 2 3; do [ -s "$run/shard_$k/results.jsonl" ] || fail "shard $k wrote no results"; done

# --- the unsharded run and the comparison ---
"$dgap" bench --planners path --out "$run/single" 2>/dev/null
hash_of() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["canonical_hash"])' "$1"; }
merged=$(hash_of "$run/all/summary.json")
single=$(hash_of "$run/single/summary.json")
episodes=$(wc -l <"$run/all/results.jsonl")
[ "$episodes" -eq 75 ] || fail "the merge holds $episodes episodes, not 75"
[ "$merged" = "$single" ] || fail "canonical hash of the merged shards $merged != unsharded $single"
echo "slurm-test: 75 episodes, merged shards = unsharded run (canonical hash $merged)"

# --- a missing shard is named by merge --expect ---
if "$dgap" merge --expect "$run/plan" "$run/partial" "$run"/shard_0 "$run"/shard_1 \
  "$run"/shard_2 2>"$run/partial.err"; then
  fail "merge --expect accepted 3 of 4 shards"
fi
grep -q "(missing)" "$run/partial.err" || fail "merge --expect did not name the missing episodes"
[ ! -e "$run/partial" ] || fail "a failed merge --expect left $run/partial behind"
echo "slurm-test: PASSED"
