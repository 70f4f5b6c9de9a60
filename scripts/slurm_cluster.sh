#!/usr/bin/env bash
# Start/stop a private ONE-NODE Slurm cluster (munged + slurmctld + slurmd) for tests.
#
#   bash scripts/slurm_cluster.sh start STATE_DIR   # last stdout line: export SLURM_CONF=...
#   bash scripts/slurm_cluster.sh stop  STATE_DIR   # idempotent
#   bash scripts/slurm_cluster.sh status STATE_DIR
#
# Everything (munge key/socket/logs, slurm.conf, state, spool, logs, pid files)
# lives inside STATE_DIR; STATE_DIR/env.sh can be sourced to talk to the cluster.
# Nothing uses the system-wide /run/munge or /etc/slurm.  Daemons are only ever
# stopped by the pids recorded in STATE_DIR, never by name.
#
# Environment overrides:
#   SLURM_CLUSTER_CTLD_PORT / SLURM_CLUSTER_SLURMD_PORT  (default: first free pair
#                                  from 16817/16818 upwards, step 2)
#   SLURM_CLUSTER_MEM_MB           RealMemory of the node (default 1024)
#   SLURM_CLUSTER_CPUS             CPUs of the node (default $(nproc))
#   SLURM_CLUSTER_START_TIMEOUT    seconds to wait for the node to be idle (default 60)
#   SLURM_CLUSTER_DEBUG            SlurmctldDebug/SlurmdDebug level (default info)
set -u -o pipefail

PROG=$(basename "$0")

die() { echo "$PROG: error: $*" >&2; exit 1; }
log() { echo "$PROG: $*" >&2; }

usage() {
    echo "usage: $PROG {start|stop|status} STATE_DIR" >&2
    exit 2
}

[ $# -eq 2 ] || usage
CMD=$1
STATE_ARG=$2
[ -n "$STATE_ARG" ] || usage

for tool in munged mungekey slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin:/sbin
    command -v "$tool" >/dev/null 2>&1 || die "$tool not found (install munge / slurm-wlm)"
done

# ---------------------------------------------------------------- helpers
# The daemon kinds we manage, in stop order.
DAEMONS="slurmd slurmctld munged"

pid_file_of() {
    case $1 in
        munged) echo "$SD/munge/munged.pid" ;;
        slurmctld) echo "$SD/run/slurmctld.pid" ;;
        slurmd) echo "$SD/run/slurmd.pid" ;;
    esac
}

log_file_of() {
    case $1 in
        munged) echo "$SD/munge/munged.log" ;;
        slurmctld) echo "$SD/log/slurmctld.log" ;;
        slurmd) echo "$SD/log/slurmd.log" ;;
    esac
}

# Print the pid recorded for daemon $1 if that process is alive AND is really
# that daemon (guards against pid reuse); return 1 otherwise.
live_pid() {
    local pf pid exe
    pf=$(pid_file_of "$1")
    [ -s "$pf" ] || return 1
    pid=$(tr -dc '0-9' <"$pf")
    [ -n "$pid" ] || return 1
    kill -0 "$pid" 2>/dev/null || return 1
    exe=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null) || return 1
    case $exe in
        *"$1"*) echo "$pid"; return 0 ;;
    esac
    return 1
}

stop_daemon() {
    local name=$1 pid i pf
    pf=$(pid_file_of "$name")
    if ! pid=$(live_pid "$name"); then
        rm -f "$pf"
        return 0
    fi
    kill "$pid" 2>/dev/null
    for ((i = 0; i < 150; i++)); do          # up to 15 s
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
        log "$name (pid $pid) did not exit after SIGTERM, sending SIGKILL"
        kill -9 "$pid" 2>/dev/null
        for ((i = 0; i < 50; i++)); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
    fi
    if kill -0 "$pid" 2>/dev/null; then
        log "WARNING: $name (pid $pid) still alive"
        return 1
    fi
    rm -f "$pf"
    log "stopped $name (pid $pid)"
}

show_log_tail() {
    local f
    f=$(log_file_of "$1")
    echo "----- last 20 lines of $f -----" >&2
    if [ -f "$f" ]; then tail -n 20 "$f" >&2; else echo "(no log file)" >&2; fi
    echo "-----" >&2
}

# fail_start NAME MESSAGE : report, tear down what started, exit non-zero
fail_start() {
    log "error: $1 failed to start: $2"
    show_log_tail "$1"
    do_stop >/dev/null 2>&1
    exit 1
}

port_in_use() {
    ss -Hltn "sport = :$1" 2>/dev/null | grep -q . && return 0
    return 1
}

# Wait (up to $2 tenths of a second) for daemon $1 to write its pid file and
# be alive.  Prints the pid.
wait_for_pid() {
    local name=$1 tenths=$2 i pid
    for ((i = 0; i < tenths; i++)); do
        if pid=$(live_pid "$name"); then echo "$pid"; return 0; fi
        sleep 0.1
    done
    return 1
}

# ---------------------------------------------------------------- stop
do_stop() {
    local name rc=0 i jobs
    [ -d "$SD" ] || return 0
    # Cancel whatever is still queued/running so no slurmstepd/job processes
    # outlive the cluster (slurmstepd is not a child of slurmd we could track).
    if live_pid slurmctld >/dev/null && [ -f "$SD/slurm.conf" ]; then
        jobs=$(SLURM_CONF=$SD/slurm.conf timeout 10 squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ')
        if [ -n "${jobs// /}" ]; then
            log "cancelling jobs: $jobs"
            # shellcheck disable=SC2086
            SLURM_CONF=$SD/slurm.conf timeout 10 scancel $jobs 2>/dev/null
            for ((i = 0; i < 100; i++)); do   # up to 10 s
                [ -z "$(SLURM_CONF=$SD/slurm.conf timeout 5 squeue -h -o %A 2>/dev/null)" ] && break
                sleep 0.1
            done
        fi
    fi
    for name in $DAEMONS; do
        stop_daemon "$name" || rc=1
    done
    rm -f "$SD/munge/munge.socket" "$SD/munge/munge.socket.lock"
    return $rc
}

# ---------------------------------------------------------------- start
do_start() {
    local name host cpus mem ctld_port slurmd_port i pid state timeout debug key sock

    for name in $DAEMONS; do
        if pid=$(live_pid "$name"); then
            die "$name already running from $SD (pid $pid); run '$PROG stop $SD' first"
        fi
    done

    host=$(hostname -s) || die "hostname -s failed"
    [ -n "$host" ] || die "empty hostname"
    cpus=${SLURM_CLUSTER_CPUS:-$(nproc)}
    mem=${SLURM_CLUSTER_MEM_MB:-1024}
    timeout=${SLURM_CLUSTER_START_TIMEOUT:-60}
    debug=${SLURM_CLUSTER_DEBUG:-info}

    if [ -n "${SLURM_CLUSTER_CTLD_PORT:-}" ] || [ -n "${SLURM_CLUSTER_SLURMD_PORT:-}" ]; then
        ctld_port=${SLURM_CLUSTER_CTLD_PORT:-16817}
        slurmd_port=${SLURM_CLUSTER_SLURMD_PORT:-$((ctld_port + 1))}
        for p in "$ctld_port" "$slurmd_port"; do
            port_in_use "$p" && die "port $p is already in use"
        done
    else
        ctld_port=
        for ((p = 16817; p < 16917; p += 2)); do
            if ! port_in_use "$p" && ! port_in_use $((p + 1)); then
                ctld_port=$p
                slurmd_port=$((p + 1))
                break
            fi
        done
        [ -n "$ctld_port" ] || die "no free port pair in 16817-16917"
    fi

    umask 022
    mkdir -p "$SD"/{munge,state,spool,log,run} || die "cannot create $SD"
    chmod 0755 "$SD" "$SD/munge"
    # Fresh logs for every start so error tails are meaningful.
    rm -f "$SD"/log/*.log "$SD/munge/munged.log"

    sock=$SD/munge/munge.socket
    # sun_path is limited to 108 bytes (munged also appends ".lock" for its lock file)
    [ ${#sock} -lt 100 ] || die "STATE_DIR path too long for a unix socket: $sock"

    # ---- munge key (munged wants it owned by us and not group/world accessible)
    key=$SD/munge/munge.key
    if [ ! -s "$key" ]; then
        if ! mungekey --create --keyfile="$key" >/dev/null 2>&1; then
            dd if=/dev/urandom of="$key" bs=1 count=1024 status=none || die "cannot create munge key"
        fi
    fi
    chmod 0600 "$key"

    # ---- slurm config
    : >"$SD/plugstack.conf"
    cat >"$SD/cgroup.conf" <<EOF
# Not used (proctrack/linuxproc, task/none) but kept local so /etc/slurm is never read.
CgroupAutomount=no
EOF
    cat >"$SD/slurm.conf" <<EOF
# Generated by $PROG for a private one-node test cluster. Do not edit.
ClusterName=tecs
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root

AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock

StateSaveLocation=$SD/state
SlurmdSpoolDir=$SD/spool
SlurmctldPidFile=$SD/run/slurmctld.pid
SlurmdPidFile=$SD/run/slurmd.pid
SlurmctldLogFile=$SD/log/slurmctld.log
SlurmdLogFile=$SD/log/slurmd.log
SlurmctldDebug=$debug
SlurmdDebug=$debug
PlugStackConfig=$SD/plugstack.conf
JobCompType=jobcomp/filetxt
JobCompLoc=$SD/log/jobcomp.log

ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# Defaults (batch_sched_delay=3, bf_interval=30) make short array tasks start
# in 3-second waves; with these the backfill pass starts them every ~1 s.
SchedulerParameters=batch_sched_delay=0,bf_interval=1
# Bind to the configured addresses (127.0.0.1) instead of INADDR_ANY.
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
MailProg=/bin/true
# Accept NodeName CPUs/RealMemory even if they differ from the hardware
# (SLURM_CLUSTER_CPUS may oversubscribe the machine for trivial tasks).
SlurmdParameters=config_overrides
MpiDefault=none
SwitchType=switch/none

ReturnToService=2
SlurmctldTimeout=10
SlurmdTimeout=10
InactiveLimit=0
KillWait=5
MinJobAge=300
Waittime=0
MessageTimeout=10

NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Default=YES Nodes=ALL MaxTime=INFINITE State=UP
EOF

    export SLURM_CONF=$SD/slurm.conf

    # ---- munged
    # As root munged refuses to start in some setups unless --force is given;
    # --force only relaxes permission checks, our files are private anyway.
    munged --force \
        --socket="$sock" \
        --key-file="$key" \
        --pid-file="$SD/munge/munged.pid" \
        --log-file="$SD/munge/munged.log" \
        --seed-file="$SD/munge/munged.seed" \
        </dev/null >>"$SD/munge/munged.out" 2>&1 ||
        { cat "$SD/munge/munged.out" >&2; fail_start munged "munged exited non-zero"; }
    wait_for_pid munged 100 >/dev/null || fail_start munged "no live pid in $(pid_file_of munged)"
    for ((i = 0; i < 50; i++)); do
        [ -S "$sock" ] && break
        sleep 0.1
    done
    if ! munge -n -S "$sock" 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1; then
        fail_start munged "munge/unmunge round trip over $sock failed"
    fi

    # ---- slurmctld
    slurmctld -f "$SD/slurm.conf" </dev/null >>"$SD/log/slurmctld.out" 2>&1 ||
        { cat "$SD/log/slurmctld.out" >&2; fail_start slurmctld "slurmctld exited non-zero"; }
    wait_for_pid slurmctld 200 >/dev/null || fail_start slurmctld "no live pid in $(pid_file_of slurmctld)"

    # ---- slurmd
    slurmd -f "$SD/slurm.conf" -N "$host" </dev/null >>"$SD/log/slurmd.out" 2>&1 ||
        { cat "$SD/log/slurmd.out" >&2; fail_start slurmd "slurmd exited non-zero"; }
    wait_for_pid slurmd 200 >/dev/null || fail_start slurmd "no live pid in $(pid_file_of slurmd)"

    # ---- wait for the node to become idle
    state=
    for ((i = 0; i < timeout * 5; i++)); do
        state=$(timeout 5 sinfo -h -N -n "$host" -o %T 2>/dev/null | head -n1)
        case $state in
            idle) break ;;
        esac
        for name in munged slurmctld slurmd; do
            live_pid "$name" >/dev/null || fail_start "$name" "died while waiting for node to become idle"
        done
        sleep 0.2
    done
    if [ "$state" != idle ]; then
        log "error: node $host not idle after ${timeout}s (state: '${state:-unknown}')"
        show_log_tail slurmctld
        show_log_tail slurmd
        do_stop >/dev/null 2>&1
        exit 1
    fi

    echo "export SLURM_CONF=$SD/slurm.conf" >"$SD/env.sh"
    log "cluster up: node $host idle, ctld port $ctld_port, slurmd port $slurmd_port," \
        "pids munged=$(live_pid munged) slurmctld=$(live_pid slurmctld) slurmd=$(live_pid slurmd)"
    echo "export SLURM_CONF=$SD/slurm.conf"
}

do_status() {
    local name pid rc=0
    for name in munged slurmctld slurmd; do
        if pid=$(live_pid "$name"); then
            echo "$name running (pid $pid)"
        else
            echo "$name not running"
            rc=1
        fi
    done
    return $rc
}

case $CMD in
    start)
        mkdir -p "$STATE_ARG" || die "cannot create $STATE_ARG"
        SD=$(cd "$STATE_ARG" && pwd -P) || die "cannot resolve $STATE_ARG"
        do_start
        ;;
    stop)
        if [ ! -d "$STATE_ARG" ]; then exit 0; fi
        SD=$(cd "$STATE_ARG" && pwd -P) || die "cannot resolve $STATE_ARG"
        do_stop
        ;;
    status)
        [ -d "$STATE_ARG" ] || { echo "no such state dir: $STATE_ARG"; exit 1; }
        SD=$(cd "$STATE_ARG" && pwd -P) || die "cannot resolve $STATE_ARG"
        do_status
        ;;
    *) usage ;;
esac
