#!/usr/bin/env bash
# A throw-away single-node Slurm cluster for tests, all of its state under one folder:
#   slurm_single_node.sh start DIR   munge key + munged, slurm.conf naming this host, slurmctld, slurmd;
#                                    waits until the node is idle; prints `export SLURM_CONF=DIR/slurm.conf`
#   slurm_single_node.sh stop DIR    stops the daemons started by `start DIR` (by their pid files)
# Exit code 77 from `start`: the packages (slurm-wlm, munge) or the daemons are not available here,
# with the reason on stderr; the caller skips its test. Other non-zero codes: the set-up failed.
set -uo pipefail

DAEMONS_NAME=slurm_single_node
# shellcheck source=local_daemons.sh
source "$(dirname "$0")/local_daemons.sh"

if [ "$action" = stop ]; then
  stop_daemons "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"
  exit 0
fi
[ "$action" = start ] || { echo "slurm_single_node: unknown action $action (start or stop)" >&2; exit 2; }

for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin:/sbin
  command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool not found: install the Debian packages slurm-wlm and munge (scripts/install-deps.sh)"
done
# slurmd must run as root to start jobs as their user; the test cluster runs every daemon as root.
[ "$(id -u)" -eq 0 ] || skip "the daemons need root (slurmd runs jobs as their user); running as uid $(id -u)"

# A free TCP port: the kernel picks one for a socket bound to port 0.
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])'; }

mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
chmod 700 "$dir/munge"
rm -f "$dir/munge/munge.key"
mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 || skip "mungekey could not create a key"
munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/munged.seed" \
  2>"$dir/munged.err" || skip "munged did not start: $(cat "$dir/munged.err")"

node=$(slurmd -C | head -1)  # NodeName=<host> CPUs=.. Boards=.. ... RealMemory=..: this host as slurmd sees it
host=$(hostname -s)
cat > "$dir/slurm.conf" <<EOF
# Written by tests/experiments/slurm_single_node.sh: one node (this host), every daemon as root.
ClusterName=overtake-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
$node State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$dir/slurm.conf

slurmctld -i -f "$SLURM_CONF" 2>"$dir/slurmctld.err" || skip "slurmctld did not start: $(cat "$dir/slurmctld.err")"
slurmd -f "$SLURM_CONF" 2>"$dir/slurmd.err" || skip "slurmd did not start: $(cat "$dir/slurmd.err")"

# Ready when the node is idle (slurmd registered with slurmctld); up to 30 s.
for _ in $(seq 300); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null)
  if [ "$state" = idle ]; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.1
done
echo "slurm_single_node: node $host not idle after 30 s (state '${state:-none}'); logs in $dir" >&2
exit 1
