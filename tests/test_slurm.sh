#!/usr/bin/env bash
# Runs a 4-shard sweep through scripts/slurm/submit.sh on a private single-node Slurm (munged,
# slurmctld and slurmd on localhost, config and state in a temporary folder), then checks that
# the merged trials.csv and summary.csv are byte-identical to a local run's. Stops only the
# daemons it started.
#   tests/test_slurm.sh HRISIM_BINARY
# Exit 77 (ctest SKIP_RETURN_CODE) when Slurm or munge is not installed and CI is not set.
set -euo pipefail
hrisim=$(realpath "${1:?usage: test_slurm.sh HRISIM_BINARY}")
src=$(cd "$(dirname "$0")/.." && pwd)
scenario="$src/tests/data/sweep-crossing.yaml"
shards=4
deadline_s=60

for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
  if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
    if [ -z "${CI:-}" ]; then
      echo "SKIP: $tool not found (install slurm-wlm and munge: scripts/install-deps.sh)"
      exit 77
    fi
    echo "FAIL: $tool not found and CI is set" >&2
    exit 1
  fi
done
export PATH="$PATH:/usr/sbin"

tmp=$(mktemp -d /tmp/hrisim-slurm.XXXXXX)
chmod 700 "$tmp"
pids=()
cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ]; then
    for log in "$tmp"/*.log "$tmp"/out/logs/*; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 30 "$log"; }
    done >&2
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# munge, with its key and socket in the temporary folder.
mungekey --create --keyfile="$tmp/munge.key" --force >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge.key"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge.seed" \
  >"$tmp/munged.stdout.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge.socket" ] || fail "munged did not start"

# Free TCP ports for slurmctld and slurmd.
free_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 20000))
    (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return; }
  done
  return 1
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$slurmd_port" != "$ctld_port" ] || slurmd_port=$((ctld_port + 1))

user=$(id -un)
# The node as slurmd sees it (CPUs, sockets, cores, memory), so it is not drained for a mismatch.
hw=$(slurmd -C | head -n 1 | sed -e 's/^NodeName=[^ ]* //')
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=hrisimtest
# An address, not only a name: minimal systems (debootstrap minbase) may lack /etc/hosts.
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.socket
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
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
MinJobAge=600
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeHostname=localhost NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"

slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.stdout.log" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$tmp/slurmd.stdout.log" 2>&1 &
pids+=($!)
start=$SECONDS
until [ "$(sinfo -h -n localhost -o %t 2>/dev/null)" = "idle" ]; do
  [ $((SECONDS - start)) -lt 30 ] || fail "the node did not become idle: $(sinfo -h -o '%t %E' 2>&1)"
  sleep 0.5
done
echo "slurm up in $((SECONDS - start)) s"

ids=$(HRISIM="$hrisim" bash "$src/scripts/slurm/submit.sh" "$scenario" "$tmp/out" "$shards" --quiet)
array=$(awk '$1 == "array" {print $2}' <<<"$ids")
merge=$(awk '$1 == "merge" {print $2}' <<<"$ids")
[ -n "$array" ] && [ -n "$merge" ] || fail "submit.sh printed: $ids"

# The local reference run meanwhile.
"$hrisim" run "$scenario" --out "$tmp/local" --quiet >/dev/null

job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }
while :; do
  state=$(job_state "$merge")
  case $state in
    COMPLETED) break ;;
    FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE) fail "merge job $merge: $state" ;;
  esac
  [ $((SECONDS - start)) -lt "$deadline_s" ] || fail "jobs not done after ${deadline_s} s (merge job: ${state:-unknown}); $(squeue 2>&1)"
  sleep 0.5
done
for ((i = 0; i < shards; i++)); do
  [ "$(job_state "${array}_$i")" = COMPLETED ] || fail "array task $i: $(job_state "${array}_$i")"
done

cmp "$tmp/local/trials.csv" "$tmp/out/trials.csv" || fail "merged trials.csv differs from the local run's"
cmp "$tmp/local/summary.csv" "$tmp/out/summary.csv" || fail "merged summary.csv differs from the local run's"
rows=$(($(wc -l <"$tmp/out/trials.csv") - 1))
echo "PASS: $shards Slurm array tasks + merge = local run ($rows trials, $((SECONDS - start)) s)"
