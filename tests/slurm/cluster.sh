#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the tests: `cluster.sh start DIR` starts munged,
# slurmctld and slurmd with a slurm.conf generated into DIR (state, spool, logs and pid files
# there too) and prints the SLURM_CONF to use; `cluster.sh stop DIR` stops them by pid.
# Needs root (SlurmUser=root, munge's key) and Debian's slurmctld, slurmd and munge packages.
set -euo pipefail
cmd=${1:?start|stop}
dir=$(realpath -m "${2:?DIR}")
case "$cmd" in
start)
  [ "$(id -u)" = 0 ] || { echo "cluster.sh: needs root" >&2; exit 3; }
  for p in munged slurmctld slurmd sbatch; do
    command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] || { echo "cluster.sh: $p not installed" >&2; exit 3; }
  done
  # Daemons of an earlier test cluster that was never stopped (a killed test) hold the ports.
  pkill -f 'slurm(ctld|d) .*-f /tmp/md(slurm|bench)' 2>/dev/null && sleep 1 || true
  mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
  # munged runs as the munge user and must reach its log in DIR (mkdtemp made DIR 0700).
  chmod 0755 "$dir"
  # munge: a key owned by the munge user, mode 0400; the daemon's socket and pid in DIR.
  if [ ! -s /etc/munge/munge.key ]; then
    mkdir -p /etc/munge
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
  fi
  chown munge:munge /etc/munge/munge.key 2>/dev/null || true
  chmod 0400 /etc/munge/munge.key
  chown munge:munge "$dir/munge"
  mkdir -p /run/munge && chown munge:munge /run/munge
  sock=/run/munge/munge.socket.2
  if ! pgrep -x munged >/dev/null; then
    runuser -u munge -- /usr/sbin/munged --pid-file="$dir/munge/munged.pid" \
      --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" --socket="$sock"
  fi
  host=$(hostname -s)
  # Four task slots per core: the tests run small tasks side by side.
  cpus=$(( $(nproc) * 4 ))
  mem_mb=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))
  cat > "$dir/slurm.conf" <<CONF
ClusterName=meshdiff-test
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SlurmdParameters=config_overrides
ReturnToService=2
SchedulerType=sched/backfill
# batch_sched_delay=0: new batch jobs start at once (the default lets them wait up to 3 s).
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SlurmctldPort=6917
SlurmdPort=6918
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MinJobAge=2
NodeName=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
CONF
  export SLURM_CONF="$dir/slurm.conf"
  /usr/sbin/slurmctld -i -f "$SLURM_CONF"
  /usr/sbin/slurmd -f "$SLURM_CONF"
  # Ready when the node takes jobs.
  for _ in $(seq 1 60); do
    if sinfo -h -o %T 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; then
      echo "$SLURM_CONF"
      exit 0
    fi
    sleep 0.5
  done
  echo "cluster.sh: the node did not come up; see $dir/log" >&2
  exit 1
  ;;
stop)
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  ;;
esac
