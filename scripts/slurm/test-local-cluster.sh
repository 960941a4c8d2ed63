#!/usr/bin/env bash
# The Slurm test (CI, after scripts/test.sh; needs root): starts a throwaway
# single-node Slurm cluster on localhost (munged, slurmctld, slurmd, all
# configured in a temporary folder), submits a 3-task array sweep and its
# dependent merge with scripts/slurm/submit.sh, waits for both, checks that
# the merged records equal an unsharded run's record for record (timing fields
# aside) and stops the daemons it started. Installs slurm-wlm, munge and jq
# from Debian when they are missing.
#
#   bash scripts/slurm/test-local-cluster.sh      # RANAV_BIN defaults to build/ranav
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$(pwd)
ranav=${RANAV_BIN:-$repo/build/ranav}
deadline_s=${RANAV_SLURM_TIMEOUT_S:-240}  # for the jobs, after the daemons are up

say() { echo "slurm-test: $*"; }
die() { say "FAILED: $*"; exit 1; }

[ "$(id -u)" -eq 0 ] || die "needs root (it starts munged, slurmctld and slurmd)"
[ -x "$ranav" ] || die "$ranav not built (run scripts/build.sh or scripts/test.sh first)"
missing=()
for p in slurm-wlm munge jq; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi

tmp=$(mktemp -d /tmp/ranav-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  local rc=$?
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
  if [ $rc -ne 0 ]; then
    for log in "$tmp"/*.log "$tmp"/out/slurm-*.out; do
      [ -f "$log" ] && { echo "---- $log (last 20 lines)"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT
t0=$(date +%s)

# ---- munge: its own key and socket ------------------------------------------
mkdir -m 711 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" > "$tmp/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
munge --socket="$socket" -n | unmunge --socket="$socket" > /dev/null || die "munge round trip"

# ---- Slurm: one node, this machine, on two free ports -----------------------
free_port() {
  local p
  for p in $(seq "$1" $(($1 + 200))); do
    (exec 3<> "/dev/tcp/127.0.0.1/$p") 2> /dev/null || { echo "$p"; return; }
  done
  die "no free port from $1"
}
ctld_port=$(free_port 16817)
slurmd_port=$(free_port $((ctld_port + 1)))
cpus=$(nproc)
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/out"
export SLURM_CONF=$tmp/slurm.conf
cat > "$SLURM_CONF" << EOF
ClusterName=ranavtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=ranavtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" > "$tmp/slurmctld.stderr.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$tmp/slurmd.stderr.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  state=$(sinfo -h -N -o '%T' 2> /dev/null | head -n 1 || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || die "node not idle after 20 s (state '${state:-none}')"
say "cluster up in $(($(date +%s) - t0)) s: $(sinfo -h -N -o '%N %T %c CPUs') (slurmctld :$ctld_port, slurmd :$slurmd_port)"

# ---- the sweep: sharded on the cluster, and unsharded here ------------------
sweep=(sweep --scenarios scenarios/sample_standing_person.json,scenarios/sample_walkers.json
  --planners straight --grid robot.v_max=1.5,2.5 --trials 4 --jobs 1)
out=$tmp/out
read -r array merge < <(RANAV_BIN=$ranav bash scripts/slurm/submit.sh 3 "$out" "${sweep[@]}")
[ -n "${merge:-}" ] || die "sbatch did not return two job ids"
say "submitted array job $array (3 tasks) and merge job $merge (afterok:$array)"
"$ranav" "${sweep[@]}" --out "$tmp/whole" > /dev/null

t1=$(date +%s)
while squeue -h -j "$array,$merge" 2> /dev/null | grep -q .; do
  [ $(($(date +%s) - t1)) -lt "$deadline_s" ] || { squeue; die "jobs not finished after $deadline_s s"; }
  sleep 1
done
job_states() { scontrol show job "$1" | grep -oE '^JobId=[0-9]+|ArrayTaskId=[0-9]+|JobState=[A-Z_]+|ExitCode=[0-9:]+' | paste -sd ' '; }
say "array: $(job_states "$array")"
say "merge: $(job_states "$merge")"
ok_tasks=$(scontrol show job "$array" | grep -c 'JobState=COMPLETED' || true)
[ "$ok_tasks" -eq 3 ] || die "$ok_tasks of 3 array tasks COMPLETED"
scontrol show job "$merge" | grep -q 'JobState=COMPLETED' || die "merge job not COMPLETED"

# ---- record for record, timings aside ---------------------------------------
strip='with_entries(select(.key | test("_ms|wall") | not))'
jq -cS "$strip" "$tmp/whole/trials.jsonl" > "$tmp/whole.jsonl"
jq -cS "$strip" "$out/all/trials.jsonl" > "$tmp/merged.jsonl"
n=$(wc -l < "$tmp/whole.jsonl")
[ "$n" -eq 16 ] || die "the unsharded run has $n records, expected 16"
for k in 0 1 2; do
  say "shard $k: $(wc -l < "$out/shard$k/trials.jsonl") records"
done
cmp -s "$tmp/whole.jsonl" "$tmp/merged.jsonl" || {
  diff "$tmp/whole.jsonl" "$tmp/merged.jsonl" | head -n 20
  die "merged records differ from the unsharded run"
}
say "merged == unsharded: $n records identical (timing fields aside)"
say "PASSED in $(($(date +%s) - t0)) s"
