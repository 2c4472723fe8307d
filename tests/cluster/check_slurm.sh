#!/usr/bin/env bash
# The Slurm path for real: a private single-node Slurm (munged, slurmctld, slurmd on localhost,
# every file in a temporary folder, daemons stopped by their own pids at the end, also on
# failure) runs scripts/slurm/tacsim_array.sbatch for a small campaign (2 shards) and a small sweep
# (2 shards), each with its merge job; the merged summary.json / sweep.csv must equal the
# unsharded ones byte for byte. Installs slurm-wlm and munge with apt-get when they are missing;
# exits 77 (ctest SKIP_RETURN_CODE) only when that is impossible.
#
# usage: check_slurm.sh TACSIM SOURCE_DIR WORK_DIR
set -u
tacsim="$1"; src="$2"; work="$3"
t0=$(date +%s)
log() { echo "[$(( $(date +%s) - t0 )) s] $*"; }
skip() { echo "SKIP: $*"; exit 77; }

need_packages() {
  for b in munged mungekey slurmctld slurmd sbatch squeue; do
    command -v "$b" >/dev/null 2>&1 || [ -x "/usr/sbin/$b" ] || return 0
  done
  return 1
}
if need_packages; then
  [ "$(id -u)" = 0 ] || skip "slurm-wlm/munge missing and not root (cannot apt-get install)"
  command -v apt-get >/dev/null || skip "slurm-wlm/munge missing and no apt-get"
  log "installing slurm-wlm and munge (apt-get)"
  DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y --no-install-recommends \
    slurm-wlm munge >"$work.apt.log" 2>&1 ||
    skip "apt-get install slurm-wlm munge failed (no network or repository?): $(tail -3 "$work.apt.log")"
  log "installed"
fi
export PATH="$PATH:/usr/sbin"
[ "$(id -u)" = 0 ] || skip "slurmd needs root to start jobs here"

rm -rf "$work"
mkdir -p "$work"
T="$(mktemp -d "$work/slurm.XXXXXX")"
chmod 700 "$T"
pids=()
ok=0
cleanup() {
  # the daemons this test started, by their own pids (slurmd first: it runs the jobs)
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[$i]}" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
  done
  if [ "$ok" = 1 ]; then
    rm -rf "$T"
  else
    for f in "$T"/munge/munged.log "$T"/slurmctld.log "$T"/slurmd.log "$T"/jobs/*.out; do
      [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }
    done
  fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM
fail() { echo "FAIL: $*"; exit 1; }

# munge with its own key, socket, pid, seed and log in the temporary folder
mkdir -m 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged -F --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" \
  --seed-file="$T/munge/munged.seed" >"$T/munge/stdout.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$T/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$T/munge/munge.socket" ] || fail "munged did not start: $(cat "$T/munge/stdout.log")"

# slurm.conf for this node only; the node line from `slurmd -C`
host="$(hostname -s)"
node_line="$(slurmd -C | head -1)"
case "$node_line" in NodeName=*) ;; *) fail "slurmd -C gave no node line: $node_line" ;; esac
port=$(( 20000 + ($$ % 20000) ))
mkdir -p "$T/state" "$T/spool" "$T/jobs"
export SLURM_CONF="$T/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=tacsimtest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=5
$node_line State=UNKNOWN
PartitionName=tacsim Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -c -f "$SLURM_CONF" >"$T/slurmctld.stdout" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$T/slurmd.stdout" 2>&1 &
pids+=($!)
for _ in $(seq 150); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^idle' && break
  sleep 0.2
done
sinfo -h -o %T 2>/dev/null | grep -qE '^idle' ||
  fail "the node did not come up idle: $(sinfo 2>&1); $(tail -5 "$T/slurmctld.stdout" "$T/slurmd.stdout")"
log "slurm up: $(sinfo -h -o '%N %c CPUs %T')"

sbatch_script="$src/scripts/slurm/tacsim_array.sbatch"
data="$src/tests/cluster/data/campaign"
sweep="$src/tests/sweep/data/tiny_sweep.yaml"
cd "$T/jobs" || fail "no jobs folder"
export TACSIM="$tacsim"
# a campaign: 2 scenarios x 2 trials as 2 shards; a sweep: 2 points x 2 trials as 2 shards
sbatch --parsable --array=1-2 "$sbatch_script" "$data" "$T/campaign" >"$T/campaign.jobid" ||
  fail "sbatch campaign failed"
# the sweep's tasks ask for 2 CPUs (the whole node): -j must follow what Slurm gave them
sbatch --parsable --array=1-2 --cpus-per-task=2 "$sbatch_script" "$sweep" "$T/sweep" \
  >"$T/sweep.jobid" ||
  fail "sbatch sweep failed"
log "submitted arrays $(cat "$T/campaign.jobid") and $(cat "$T/sweep.jobid")"

# meanwhile the unsharded references, outside Slurm
"$tacsim" batch "$data" -j 1 --quiet --out "$T/campaign-all" >"$T/campaign-all.log" 2>&1
rc=$?
[ $rc -eq 0 ] || [ $rc -eq 4 ] || fail "unsharded batch exited $rc: $(tail "$T/campaign-all.log")"
"$tacsim" sweep "$sweep" -j 1 --quiet --no-plots --out "$T/sweep-all" >"$T/sweep-all.log" 2>&1 ||
  fail "unsharded sweep: $(tail "$T/sweep-all.log")"
log "unsharded references done"

deadline=$(( $(date +%s) + ${TACSIM_SLURM_TIMEOUT_S:-150} ))
while :; do
  [ -f "$T/campaign/merged/summary.json" ] && [ -f "$T/sweep/merged/sweep.csv" ] &&
    [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  [ "$(date +%s)" -lt "$deadline" ] ||
    fail "jobs not done within the timeout: $(squeue 2>&1); $(ls "$T/jobs")"
  sleep 1
done
log "arrays and merge jobs done: $(ls "$T/jobs" | tr '\n' ' ')"

[ "$(ls -d "$T"/campaign/shards/shard-* | wc -l)" -eq 2 ] || fail "campaign: not 2 shard folders"
campaign_job=$(cat "$T/campaign.jobid"); sweep_job=$(cat "$T/sweep.jobid")
for k in 1 2; do
  grep -q "tacsim batch: 2 runs (shard $k/2 of 4) .* to run with -j 1" "$T/jobs/tacsim-${campaign_job}_$k.out" ||
    fail "campaign task $k did not run its shard with -j 1: $(cat "$T/jobs/tacsim-${campaign_job}_$k.out")"
  grep -q "tacsim sweep: 2 runs (2 points, shard $k/2 of 4 runs) .* to run with -j 2" "$T/jobs/tacsim-${sweep_job}_$k.out" ||
    fail "sweep task $k did not run its shard with -j 2: $(cat "$T/jobs/tacsim-${sweep_job}_$k.out")"
done
for f in summary.json summary.csv; do
  cmp -s "$T/campaign-all/$f" "$T/campaign/merged/$f" ||
    fail "campaign $f: merged differs from unsharded: $(diff "$T/campaign-all/$f" "$T/campaign/merged/$f" | head)"
done
cmp -s "$T/sweep-all/sweep.csv" "$T/sweep/merged/sweep.csv" ||
  fail "sweep.csv: merged differs from unsharded: $(diff "$T/sweep-all/sweep.csv" "$T/sweep/merged/sweep.csv" | head)"
[ "$(tail -n +2 "$T/sweep/merged/sweep.csv" | wc -l)" -eq 2 ] || fail "sweep.csv has not 2 points"
ok=1
log "PASS: merged summary.json/summary.csv and sweep.csv equal the unsharded ones"
