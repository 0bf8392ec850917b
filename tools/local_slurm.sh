#!/usr/bin/env bash
# A single-node SLURM on this machine, for testing profiles/slurm against a real scheduler.
#
#   sudo tools/local_slurm.sh start     # install (once), write the config, start munged, slurmctld, slurmd
#   sudo tools/local_slurm.sh status    # the daemons' pids and sinfo
#   sudo tools/local_slurm.sh stop      # stop the three daemons by their pid files, remove the config
#
# Debian/Ubuntu packages (slurm-wlm, munge; `apt-get update` and install when missing), no
# systemd: each daemon is started by hand and writes a pid file, and `stop` signals exactly those
# pids. Root is needed (the daemons, /etc/slurm, /run/munge).
#
# What a SLURM without its accounting daemon needs (measured on Debian bookworm, slurm 22.05,
# snakemake-executor-plugin-slurm 2.x):
# - the config must be /etc/slurm/slurm.conf: the jobs' inner `srun` reads that file whatever
#   SLURM_CONF says, so a config elsewhere works for sbatch and fails inside the job;
# - there is no slurmdbd, so `sacct` fails: query job status with squeue
#   (`--slurm-status-command squeue`), which sees a finished job only for MinJobAge seconds
#   (set to 300 here; the plugin wants >= 120), and submit without an account
#   (`--slurm-no-account`);
# - munge's socket directory must be 0755, or non-munge processes (sbatch, slurmd) cannot reach it.
#
# Refuses to touch an /etc/slurm/slurm.conf it did not write (a real site's config).
set -euo pipefail

STATE=${LOCAL_SLURM_STATE:-/var/lib/tiresnow-slurm}
CONF=/etc/slurm/slurm.conf
MARK="# written by tiresnow tools/local_slurm.sh"
PARTITION=${LOCAL_SLURM_PARTITION:-local}
MUNGE_PID=/run/munge/munged.pid

die() { echo "local_slurm: $*" >&2; exit 1; }

alive() { [ -s "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

install_packages() {
    if command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v munged >/dev/null; then
        return
    fi
    command -v apt-get >/dev/null || die "slurm-wlm and munge are not installed and there is no apt-get"
    echo "local_slurm: installing slurm-wlm and munge (apt-get)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
}

write_config() {
    if [ -f "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
        die "$CONF exists and was not written by this script; not touching a real site's config"
    fi
    local host cpus mem
    host=$(hostname -s)
    cpus=$(nproc)
    # what slurmd detects, so the node is not drained for claiming more than it has
    mem=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
    mkdir -p /etc/slurm "$STATE/ctld" "$STATE/d"
    cat >"$CONF" <<EOF
$MARK (single node, no accounting daemon)
ClusterName=tiresnow
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/d
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=300
InactiveLimit=0
KillWait=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$PARTITION Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
    if alive "$MUNGE_PID"; then return; fi
    if [ ! -s /etc/munge/munge.key ]; then
        install -d -m 0700 -o munge -g munge /etc/munge
        dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
        chown munge:munge /etc/munge/munge.key
        chmod 0400 /etc/munge/munge.key
    fi
    install -d -m 0755 -o munge -g munge /run/munge   # 0755: other users must reach the socket
    install -d -m 0700 -o munge -g munge /var/log/munge /var/lib/munge
    runuser -u munge -- munged --pid-file="$MUNGE_PID"
}

start() {
    [ "$(id -u)" = 0 ] || die "needs root (daemons, /etc/slurm, /run/munge)"
    install_packages
    write_config
    start_munge
    alive "$STATE/slurmctld.pid" || slurmctld
    alive "$STATE/slurmd.pid" || slurmd
    local i
    for i in $(seq 60); do
        if [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] || [ "$(sinfo -h -o %t 2>/dev/null)" = mix ]; then
            break
        fi
        sleep 1
    done
    sinfo -h -o %t | grep -qE '^(idle|mix|alloc)$' || die "node not up after 60 s; logs in $STATE/"
    srun -N1 -t 1 true || die "a test job (srun true) failed; logs in $STATE/"
    echo "local_slurm: up — partition $PARTITION, node $(hostname -s), $(nproc) CPUs; config $CONF, state $STATE"
}

stop_pid() {  # stop_pid NAME PIDFILE
    local pidfile=$2 pid i
    [ -s "$pidfile" ] || return 0
    pid=$(cat "$pidfile")
    if kill -0 "$pid" 2>/dev/null; then
        kill "$pid"
        for i in $(seq 30); do kill -0 "$pid" 2>/dev/null || break; sleep 1; done
        kill -0 "$pid" 2>/dev/null && { echo "local_slurm: $1 ($pid) ignored SIGTERM, sending SIGKILL"; kill -9 "$pid"; }
    fi
    rm -f "$pidfile"
}

stop() {
    [ "$(id -u)" = 0 ] || die "needs root"
    stop_pid slurmd "$STATE/slurmd.pid"
    stop_pid slurmctld "$STATE/slurmctld.pid"
    stop_pid munged "$MUNGE_PID"
    if [ -f "$CONF" ] && grep -qF "$MARK" "$CONF"; then
        rm -f "$CONF"
    fi
    echo "local_slurm: stopped"
}

status() {
    local name f
    for name in slurmctld slurmd; do
        f=$STATE/$name.pid
        if alive "$f"; then echo "$name: running, pid $(cat "$f")"; else echo "$name: not running"; fi
    done
    if alive "$MUNGE_PID"; then echo "munged: running, pid $(cat "$MUNGE_PID")"; else echo "munged: not running"; fi
    sinfo 2>/dev/null || true
}

case "${1:-}" in
    start) start ;;
    stop) stop ;;
    status) status ;;
    *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
