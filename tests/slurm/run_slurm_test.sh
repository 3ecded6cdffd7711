#!/usr/bin/env bash
# The slurm ctest entry: runs examples/slurm/synvis-array.sbatch as a real job array on a
# single-node Slurm started here (munged, slurmctld, slurmd, all under a temporary directory, on
# ports of their own, with nothing from /etc/slurm, /etc/munge or systemd), merges the shards as the
# guide (docs/guide/command-line.md) does and compares them with the unsharded run.
#   run_slurm_test.sh SYNVIS SOURCE_DIR
# Exit 0: pass, 1: fail, 77: skip (Slurm or munge not installed, or a daemon cannot start here;
# the daemon's own log says why). KEEP=1 keeps the temporary directory (its path is printed).
# SYNVIS_SLURM_TASKS sets the array's size (default 3, one observer of patrol.json each).
set -uo pipefail
umask 022

synvis=${1:?usage: run_slurm_test.sh SYNVIS SOURCE_DIR}
source_dir=${2:?usage: run_slurm_test.sh SYNVIS SOURCE_DIR}
synvis=$(realpath "$synvis")
source_dir=$(realpath "$source_dir")
script=$source_dir/examples/slurm/synvis-array.sbatch
scene=$source_dir/docs/scenes/patrol.json
frames=$source_dir/docs/scenes/patrol-frames.jsonl
tasks=${SYNVIS_SLURM_TASKS:-3}

say() { echo "slurm test: $*"; }
skip() { say "SKIP: $*"; exit 77; }
fail() { say "FAIL: $*"; exit 1; }

[ -x "$synvis" ] || fail "$synvis is not an executable"
[ -f "$script" ] || fail "$script is missing"

# The daemons and the client commands, where Debian's slurm-wlm and munge put them.
PATH=$PATH:/usr/sbin:/sbin
missing=()
for tool in munged munge slurmctld slurmd slurmstepd sbatch sinfo squeue scontrol scancel; do
  command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
done
[ ${#missing[@]} -eq 0 ] ||
  skip "not installed: ${missing[*]} (packages slurm-wlm and munge, scripts/install_deps.sh)"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/synvis-slurm.XXXXXX") || fail "cannot make a temporary directory"
chmod 0755 "$tmp"   # slurmstepd and the job may run as another user than this script's
pids=()
# A watchdog for a script killed outright (ctest's TIMEOUT): once this shell is gone it cancels the
# jobs, ends sbatch and then the daemons listed in $tmp/daemons. The EXIT trap below stops it first
# and does the same itself.
(
  trap '' INT TERM HUP
  while kill -0 $$ 2>/dev/null; do sleep 1; done
  if [ -f "$tmp/submitted" ]; then
    SLURM_CONF=$tmp/etc/slurm.conf timeout 15 scancel --full --quiet --user="$(id -un)"
    sleep 3
    xargs -r kill -TERM <"$tmp/submitted"   # timeout passes it on to sbatch
  fi
  [ -f "$tmp/daemons" ] && xargs -r kill -KILL <"$tmp/daemons"
  [ -n "${KEEP:-}" ] || rm -rf "$tmp"
) </dev/null >/dev/null 2>&1 &
watchdog_pid=$!
started_daemon() { pids+=("$1"); printf '%s\n' "${pids[@]}" >"$tmp/daemons"; }
# Kills the daemons started last ($1 of them), for another try on other ports.
drop_daemons() {
  local n=$1 pid
  while [ "$n" -gt 0 ]; do
    pid=${pids[-1]}
    kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
    unset 'pids[-1]'
    n=$((n - 1))
  done
  printf '%s\n' "${pids[@]}" >"$tmp/daemons"
}
cleanup() {
  local rc=$?
  kill -KILL "$watchdog_pid" 2>/dev/null; wait "$watchdog_pid" 2>/dev/null
  # A job still there (a failure, a timeout) is cancelled while slurmd can still end its tasks.
  if [ -n "${submitted:-}" ] && kill -0 "${ctld_pid:-0}" 2>/dev/null; then
    timeout 20 scancel --full --quiet --user="$user" >/dev/null 2>&1 || true
    for _ in $(seq 20); do
      [ -z "$(timeout 5 squeue --noheader --all 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  if [ -n "${sbatch_pid:-}" ] && kill -TERM "$sbatch_pid" 2>/dev/null; then
    wait "$sbatch_pid" 2>/dev/null
  fi
  # The daemons this script started, newest first: slurmd, slurmctld, munged.
  local i pid
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  if [ -n "${KEEP:-}" ]; then
    say "kept $tmp"
  else
    rm -rf "$tmp"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

# The last lines of a daemon's log, for a skip or a failure.
show_log() {
  local name=$1 file=$2
  echo "----- $name: last lines of $file -----"
  if [ -s "$file" ]; then tail -n 25 "$file"; else echo "(empty or missing)"; fi
}
# A daemon's log file, or what it wrote to stderr where it failed before opening that.
show_daemon_log() {
  if [ -s "$tmp/log/$1.log" ]; then show_log "$1" "$tmp/log/$1.log"; else show_log "$1" "$tmp/log/$1.out"; fi
}
show_logs() {
  show_log munged "$tmp/munge/munged.out"
  show_daemon_log slurmctld
  show_daemon_log slurmd
}

# Waits up to $1 seconds, while process $2 lives, for the command after them to succeed.
wait_for() {
  local seconds=$1 pid=$2; shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [ $SECONDS -lt $deadline ] && kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.5
  done
}

# A port nothing listens on: probed with ss where there is one, else with a connect.
port_in_use() {
  if command -v ss >/dev/null 2>&1; then
    [ -n "$(ss -Htan "( sport = :$1 )" 2>/dev/null)" ]
  else
    (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null
  fi
}
free_port_pair() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + (RANDOM * 32768 + RANDOM + $$) % 40000))
    if ! port_in_use "$port" && ! port_in_use $((port + 1)); then
      echo "$port"; return 0
    fi
  done
  return 1
}

user=$(id -un)
host=$(hostname -s 2>/dev/null || uname -n); host=${host%%.*}
cpus=$(nproc)
mkdir -p "$tmp/munge" "$tmp/etc" "$tmp/log" "$tmp/state" "$tmp/spool" "$tmp/run" "$tmp/work"

# munged with a key of its own, in the foreground (it logs to munged.out then); --force lets it run
# as root and past its checks of the directories above ours (the key stays 0400, its owner's).
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --log-file="$tmp/munge/munged.log" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" >"$tmp/munge/munged.out" 2>&1 &
munged_pid=$!
started_daemon "$munged_pid"
munge_ready() { munge --socket="$socket" --no-input 2>/dev/null | unmunge --socket="$socket" >/dev/null 2>&1; }
if ! wait_for 20 "$munged_pid" munge_ready; then
  show_log munged "$tmp/munge/munged.out"
  skip "munged does not start here"
fi

cat >"$tmp/etc/slurm.conf" <<EOF
# A single-node Slurm for tests/slurm/run_slurm_test.sh.
ClusterName=synvis$$
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=@CTLD_PORT@
SlurmdPort=@SLURMD_PORT@
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
PlugStackConfig=$tmp/etc/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=100 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
: >"$tmp/etc/plugstack.conf"
# slurmd loads a cgroup plugin whatever the other plugins are (autodetect by default); cgroup/v2's
# wants systemd's dbus or a writable cgroup tree, while cgroup/v1's does nothing until a cgroup
# plugin (task/cgroup, proctrack/cgroup) asks, and none is configured: so v1 on any host.
printf 'CgroupPlugin=cgroup/v1\n' >"$tmp/etc/cgroup.conf"
template=$(cat "$tmp/etc/slurm.conf")
export SLURM_CONF=$tmp/etc/slurm.conf
# The client commands must not pick up the developer's or the CI's own cluster.
unset SLURM_JOB_ID SLURM_JOBID SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_JOB_ID \
  SLURM_CLUSTERS SLURM_PARTITION SBATCH_PARTITION SLURM_ACCOUNT SBATCH_ACCOUNT SQUEUE_FORMAT \
  SINFO_FORMAT JOB_COMPLETION_INDEX SYNVIS_SHARD_COUNT

node_idle() { [ "$(sinfo --noheader --nodes="$host" --format=%t 2>/dev/null)" = idle ]; }

# slurmctld, then slurmd; a port taken meanwhile by someone else means another pair of ports.
started=""
for _ in 1 2 3; do
  port=$(free_port_pair) || fail "no free pair of TCP ports"
  printf '%s\n' "$template" | sed -e "s/@CTLD_PORT@/$port/" -e "s/@SLURMD_PORT@/$((port + 1))/" \
    >"$SLURM_CONF"
  : >"$tmp/log/slurmctld.log"
  : >"$tmp/log/slurmd.log"
  slurmctld -D -i -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
  ctld_pid=$!
  started_daemon "$ctld_pid"
  if ! wait_for 30 "$ctld_pid" scontrol ping >/dev/null 2>&1; then
    if grep -q "Address already in use" "$tmp/log/slurmctld.log" "$tmp/log/slurmctld.out"; then
      say "port $port taken, trying another"
      drop_daemons 1
      rm -rf "${tmp:?}/state/"*
      continue
    fi
    show_daemon_log slurmctld
    kill -0 "$ctld_pid" 2>/dev/null && fail "slurmctld runs but does not answer scontrol ping"
    skip "slurmctld does not start here"
  fi
  slurmd -D -N "$host" -f "$SLURM_CONF" >"$tmp/log/slurmd.out" 2>&1 &
  slurmd_pid=$!
  started_daemon "$slurmd_pid"
  if ! wait_for 60 "$slurmd_pid" node_idle; then
    if grep -q "Address already in use" "$tmp/log/slurmd.log" "$tmp/log/slurmd.out"; then
      say "port $((port + 1)) taken, trying another"
      drop_daemons 2
      rm -rf "${tmp:?}/state/"* "${tmp:?}/spool/"*
      continue
    fi
    show_logs
    sinfo --long --Node 2>&1 || true
    kill -0 "$slurmd_pid" 2>/dev/null && fail "slurmd runs but the node is not idle within 60 s"
    skip "slurmd does not start here"
  fi
  started=yes
  break
done
[ -n "$started" ] || fail "no free ports after 3 tries"
say "Slurm $(sinfo --version | sed 's/^slurm //'), node $host idle with $cpus CPUs (slurmctld port $port, slurmd $((port + 1)))"
sinfo

# The documented job array (docs/guide/command-line.md), as users submit it: from the working directory, with the scene and the
# binary from the environment sbatch passes on; one CPU a task so that they run side by side here.
cd "$tmp/work" || fail "cannot cd to $tmp/work"
export SYNVIS=$synvis SYNVIS_SCENE=$scene SYNVIS_FRAMES=$frames SYNVIS_OUT=out
start=$SECONDS
submitted=yes
timeout 150 sbatch --wait --array=0-$((tasks - 1)) --cpus-per-task=1 "$script" &
sbatch_pid=$!
echo "$sbatch_pid" >"$tmp/submitted"
if ! wait "$sbatch_pid"; then
  squeue --all 2>&1 || true
  scontrol --oneliner show job 2>&1 |
    awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^(JobId|ArrayTaskId|JobState|Reason|ExitCode)=/) printf "%s ", $i; print "" }' || true
  for f in slurm-*.out; do [ -f "$f" ] && show_log "job output" "$f"; done
  show_logs
  fail "the job array failed"
fi
say "the array of $tasks ran in $((SECONDS - start)) s"
for f in slurm-*.out; do [ -s "$f" ] && show_log "job output" "$f"; done

shards=(out/shard-*.jsonl)
if [ ! -f "${shards[0]}" ] || [ ${#shards[@]} -ne "$tasks" ]; then
  fail "expected $tasks shards in out/, found: $(ls out 2>&1 | tr '\n' ' ')"
fi

# The documented merge, against the unsharded run sorted the same way.
cat out/shard-*.jsonl | sort >all.jsonl
if ! "$synvis" batch "$scene" --frames "$frames" --seed 7 --no-timing >unsharded.jsonl 2>unsharded.err; then
  cat unsharded.err
  fail "the unsharded synvis batch failed"
fi
sort unsharded.jsonl >expected.jsonl
[ -s expected.jsonl ] || fail "the unsharded run wrote nothing"
if ! diff -u expected.jsonl all.jsonl >merge.diff; then
  cat merge.diff
  fail "the merged shards differ from the unsharded run (above: - unsharded, + merged)"
fi
say "PASS: $tasks shards, $(wc -l <all.jsonl) lines, merged = unsharded"
