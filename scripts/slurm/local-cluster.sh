#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for tests and trials (docs/cluster.md): munge, slurmctld
# and slurmd as root, no systemd, state under DIR. Run as root.
#   scripts/slurm/local-cluster.sh start DIR   # prints "export SLURM_CONF=..." once the node is idle
#   scripts/slurm/local-cluster.sh stop DIR    # stops exactly the daemons that start recorded
# slurmd's spool holds the Unix sockets of the job steps (<node>_<job>.<step>), whose paths may not pass 108 bytes:
# it lives in a short private directory under /tmp (its path in DIR/spool.path, removed by stop), not under DIR,
# so that the cluster starts wherever DIR is (a clone in a deep folder).
set -euo pipefail
cmd=${1:?start|stop}
dir=$(mkdir -p "${2:?DIR}" && cd "$2" && pwd)
conf=$dir/slurm.conf

stop() {
  for name in slurmd slurmctld munged; do
    if [[ -f $dir/$name.pid ]]; then
      pid=$(cat "$dir/$name.pid")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
      rm -f "$dir/$name.pid"
    fi
  done
  if [[ -f $dir/spool.path ]]; then
    local spool_dir
    spool_dir=$(cat "$dir/spool.path")
    [[ $spool_dir == /tmp/autoland-slurm.* ]] && rm -rf "$spool_dir"
    rm -f "$dir/spool.path"
  fi
}

if [[ $cmd == stop ]]; then
  stop
  exit 0
fi
[[ $cmd == start ]] || { echo "local-cluster.sh: start or stop" >&2; exit 2; }
for tool in munged slurmctld slurmd sinfo sbatch; do
  command -v "$tool" >/dev/null || { echo "local-cluster.sh: $tool is not installed (scripts/install-deps.sh installs Slurm)" >&2; exit 1; }
done

host=$(hostname -s)
cpus=$(nproc)
mem_mb=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
stop  # whatever an earlier start in DIR left running, and its spool
mkdir -p "$dir/state" "$dir/log" /run/munge
spool=$(mktemp -d /tmp/autoland-slurm.XXXXXX)
echo "$spool" >"$dir/spool.path"
trap 'stop' ERR
# The longest socket path: the spool, the node's name, the largest job id (2^26) and the batch step's id (2^32 - 5).
sock="$spool/${host}_67108863.4294967291"
if ((${#sock} > 100)); then
  echo "local-cluster.sh: slurmd's socket path would be ${#sock} bytes ($sock), over the 108 of a Unix socket" >&2
  stop
  exit 1
fi
chown munge:munge /run/munge 2>/dev/null || true
chmod 0755 /run/munge
cat >"$conf" <<CONF
ClusterName=autoland-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MailProg=/bin/true
StateSaveLocation=$dir/state
SlurmdSpoolDir=$spool
SlurmctldPidFile=$dir/slurmctld.pidfile
SlurmdPidFile=$dir/slurmd.pidfile
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$conf
setpriv --reuid=munge --regid=munge --init-groups -- munged -F >"$dir/log/munged.out" 2>&1 &
echo $! >"$dir/munged.pid"
for _ in $(seq 1 50); do [[ -S /run/munge/munge.socket.2 ]] && break; sleep 0.1; done
slurmctld -D -i >"$dir/log/slurmctld.out" 2>&1 &
echo $! >"$dir/slurmctld.pid"
slurmd -D >"$dir/log/slurmd.out" 2>&1 &
echo $! >"$dir/slurmd.pid"
for _ in $(seq 1 150); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then
    echo "export SLURM_CONF=$conf"
    exit 0
  fi
  sleep 0.2
done
echo "local-cluster.sh: the node did not come up; logs in $dir/log" >&2
stop
exit 1
