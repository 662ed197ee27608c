#!/usr/bin/env bash
# Runs a sweep on a real single-node Slurm cluster started here (munged, slurmctld, slurmd from
# Debian's munge and slurm-wlm, all in a temporary folder, on loopback and on free ports):
#   1. tools/slurm/submit.sh submits a 3-task array of `stringbed run --shard slurm` and the
#      dependent merge; each shard must hold the 4 points whose index mod 3 is its own, and the
#      merged points.csv and tables must equal a single-process `stringbed run` (with
#      `stringbed compare` at zero tolerance, and byte for byte once the *_ms columns are cut);
#   2. the same submission again: every task keeps its finished shard (--resume) and the merge
#      writes the same points.csv, byte for byte;
#   3. a config with a syntax error: every task must fail with exit code 2 and the merge must be
#      cancelled without running.
# Every daemon it started is stopped on exit. It fails, never skips, when the cluster cannot start.
# Needs root (munged and slurmd run as root here). See docs/slurm.md.
#
#   array_and_merge.sh STRINGBED CONFIG SUBMIT_SH
#
# STRINGBED_SLURM_KEEP=1 keeps the temporary folder (logs, configs, results) for inspection.
set -uo pipefail

readonly name=slurm.array_and_merge
readonly deadline_s=150  # + a last call (<= 40 s) + the cleanup (<= 45 s) < the CTest TIMEOUT of 240 s
readonly expected_points=12  # tests/slurm/sweep.json: 3 tensions x 4 friction coefficients
readonly tasks=3

log() { echo "$name: $*" >&2; }
fail() {
    log "FAILED: $*"
    exit 1
}

[ $# -eq 3 ] || fail "usage: array_and_merge.sh STRINGBED CONFIG SUBMIT_SH"
stringbed=$1
config=$2
submit=$3
[ -x "$stringbed" ] || fail "stringbed binary '$stringbed' is missing or not executable (build the stringbed target)"
[ -r "$config" ] || fail "cannot read config '$config'"
[ -r "$submit" ] || fail "cannot read '$submit'"
if [ "$(id -u)" -ne 0 ]; then
    # ctest shows it as skipped (SKIP_RETURN_CODE), not passed: CI runs it as root.
    log "SKIPPED: needs root, to start munged, slurmctld and slurmd"
    exit 77
fi
for tool in mungekey munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
    command -v "$tool" >/dev/null \
        || fail "'$tool' not found: install munge and slurm-wlm (tools/setup.sh)"
done

# Seconds left before the test's own deadline (at least 1, since `timeout 0` means no limit).
remaining() {
    local left=$((deadline_s - SECONDS))
    [ "$left" -ge 1 ] || left=1
    echo "$left"
}

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.5 s until it succeeds; fails the test
# after SECONDS (or at the test's deadline, whichever comes first).
wait_for() {
    local limit=$1 what=$2
    shift 2
    local left
    left=$(remaining)
    [ "$left" -lt "$limit" ] && limit=$left
    local end=$((SECONDS + limit))
    # A subshell, so that a trap running meanwhile keeps the test's own stdout and stderr.
    until ("$@") >/dev/null 2>&1; do
        [ "$SECONDS" -lt "$end" ] || fail "timed out after ${limit} s waiting for $what"
        sleep 0.5
    done
}

work=$(mktemp -d /tmp/stringbed-slurm.XXXXXX) || fail "mktemp failed"
chmod 755 "$work"  # munged requires every directory above its socket to be searchable by all
mkdir -p "$work"/{munge,state,spool,log,run,jobs}
chmod 700 "$work/state" "$work/spool"
cd "$work" || fail "cannot enter $work"

pid_of() { [ -s "$1" ] && cat "$1"; }

# ours PID: the process has its working directory or an open file inside $work, so it belongs to
# this cluster (a pid file's number reused by another process does not).
ours() {
    local target
    for target in "/proc/$1/cwd" /proc/"$1"/fd/*; do
        case $(readlink "$target" 2>/dev/null) in
            "$work" | "$work"/*) return 0 ;;
        esac
    done
    return 1
}

# stop_pids PIDFILE...: SIGTERM to each, up to 10 s for all of them to exit, then SIGKILL.
stop_pids() {
    local file pid pids=()
    for file in "$@"; do
        pid=$(pid_of "$file") && ours "$pid" && kill -TERM "$pid" 2>/dev/null && pids+=("$pid")
    done
    [ ${#pids[@]} -gt 0 ] || return 0
    local end=$((SECONDS + 10))
    local alive
    while [ "$SECONDS" -lt "$end" ]; do
        alive=()
        for pid in "${pids[@]}"; do
            if kill -0 "$pid" 2>/dev/null; then alive+=("$pid"); fi
        done
        [ ${#alive[@]} -gt 0 ] || return 0
        pids=("${alive[@]}")
        sleep 0.2
    done
    log "pids ${pids[*]} ($*) ignored SIGTERM; killing them"
    kill -KILL "${pids[@]}" 2>/dev/null
    sleep 0.5
}

# Processes of this cluster that outlived their daemon (job steps, jobs). Our own shell is never
# one of them.
leftover_pids() {
    local p
    for p in /proc/[0-9]*; do
        p=${p#/proc/}
        [ "$p" = "$$" ] || [ "$p" = "$BASHPID" ] && continue
        if ours "$p"; then echo "$p"; fi
    done
}

show_logs() {
    local f
    for f in "$work"/log/*.log "$work"/munge/munged.log "$work"/jobs/*/slurm-logs/*.out; do
        [ -f "$f" ] || continue
        echo "----- ${f#"$work"/} (last 30 lines)" >&2
        tail -n 30 "$f" >&2
    done
}

cleanup() {
    local status=$?
    trap - EXIT INT TERM
    cd / || true
    [ "$status" -ne 0 ] && show_logs
    if [ -s "$work/run/slurmctld.pid" ] && kill -0 "$(cat "$work/run/slurmctld.pid")" 2>/dev/null; then
        timeout 5 scancel --quiet --user=root 2>/dev/null
        local end=$((SECONDS + 5))
        while [ "$SECONDS" -lt "$end" ] && [ -n "$(timeout 2 squeue -h -o %i 2>/dev/null)" ]; do
            sleep 0.5
        done
    fi
    stop_pids "$work/run/slurmd.pid" "$work/run/slurmctld.pid"
    stop_pids "$work/munge/munged.pid"
    local left=()
    mapfile -t left < <(leftover_pids)
    if [ ${#left[@]} -gt 0 ]; then
        log "stopping leftover processes of this cluster: ${left[*]}"
        kill -KILL "${left[@]}" 2>/dev/null
        sleep 1
        mapfile -t left < <(leftover_pids)
        if [ ${#left[@]} -gt 0 ]; then
            log "FAILED: processes still running: ${left[*]}"
            status=1
        fi
    fi
    if [ "${STRINGBED_SLURM_KEEP:-0}" = 1 ]; then
        log "kept $work"
    else
        rm -rf "$work"
    fi
    exit "$status"
}
trap cleanup EXIT
trap 'fail "interrupted"' INT TERM

# ---- munge: a fresh key and a private daemon ----------------------------------------------------
mungekey --create --keyfile="$work/munge/munge.key" >/dev/null 2>&1 \
    || fail "mungekey --create failed"
socket=$work/munge/munge.socket
munged --socket="$socket" --key-file="$work/munge/munge.key" --pid-file="$work/munge/munged.pid" \
    --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" \
    || fail "munged did not start (see munge/munged.log above)"
round_trip() { munge -n --socket="$socket" | unmunge --socket="$socket"; }
wait_for 15 "munged to answer on $socket" round_trip

# ---- slurm.conf ---------------------------------------------------------------------------------
port_in_use() { timeout 2 bash -c "exec 3<>/dev/tcp/127.0.0.1/$1" 2>/dev/null; }
ctld_port=
for _ in $(seq 50); do
    p=$((20000 + (RANDOM * 32768 + RANDOM) % 40000))
    if ! port_in_use "$p" && ! port_in_use $((p + 1)); then
        ctld_port=$p
        break
    fi
done
[ -n "$ctld_port" ] || fail "found no two free ports"
node=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=stringbed-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
CommunicationParameters=NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=10 State=UP
EOF

# ---- the daemons --------------------------------------------------------------------------------
slurmctld -c -f "$SLURM_CONF" || fail "slurmctld did not start (see log/slurmctld.log above)"
slurmd -f "$SLURM_CONF" -N "$node" || fail "slurmd did not start (see log/slurmd.log above)"
node_idle() { [ "$(timeout 10 sinfo -h -n "$node" -o %T)" = idle ]; }
wait_for 60 "node $node to be idle in sinfo (controller on port $ctld_port)" node_idle
log "cluster up: node $node idle, controller on 127.0.0.1:$ctld_port, after ${SECONDS} s"

# ---- helpers on jobs ----------------------------------------------------------------------------
# field JOB KEY: KEY=VALUE of every record of `scontrol show job JOB` (an array has one per task).
field() { timeout 10 scontrol show job -o "$1" 2>/dev/null | grep -o "\<$2=[^ ]*" | cut -d= -f2; }
is_final() {
    case $1 in
        COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE | PREEMPTED) return 0 ;;
        *) return 1 ;;
    esac
}
# jobs_final JOB...: every record of every JOB is in a final state.
jobs_final() {
    local job state states
    for job in "$@"; do
        states=$(field "$job" JobState)
        [ -n "$states" ] || return 1
        for state in $states; do is_final "$state" || return 1; done
    done
}
# expect_states JOB STATE EXIT_CODE COUNT: JOB has COUNT records, each in STATE with EXIT_CODE.
expect_states() {
    local job=$1 state=$2 code=$3 count=$4 got_states got_codes
    got_states=$(field "$job" JobState | sort | uniq -c | awk '{print $2 "x" $1}' | xargs)
    got_codes=$(field "$job" ExitCode | sort | uniq -c | awk '{print $2 "x" $1}' | xargs)
    [ "$got_states" = "${state}x$count" ] && [ "$got_codes" = "${code}x$count" ] && return 0
    fail "job $job: expected $count x $state with exit code $code, got states [$got_states], exit codes [$got_codes]"
}
# submit_sweep CONFIG OUTDIR TASKS [-- SBATCH_OPTION...]: sets array_job and merge_job.
submit_sweep() {
    local ids
    ids=$(STRINGBED=$stringbed timeout 30 bash "$submit" "$@") || fail "submit.sh $* failed"
    read -r array_job merge_job <<<"$ids"
    [[ $array_job =~ ^[0-9]+$ && $merge_job =~ ^[0-9]+$ ]] \
        || fail "submit.sh printed '$ids', expected 'ARRAY_JOB_ID MERGE_JOB_ID'"
}

# ---- 1. a sweep as a job array plus its merge ---------------------------------------------------
out=$work/jobs/array
# Through submit.sh's options too: a throttle, and an sbatch option for the array alone.
STRINGBED_ARRAY_LIMIT=2 submit_sweep "$config" "$out" "$tasks" -- --time=7
log "submitted array job $array_job ($tasks tasks) and merge job $merge_job"
wait_for 120 "array job $array_job and merge job $merge_job to finish" jobs_final "$array_job" "$merge_job"
expect_states "$array_job" COMPLETED 0:0 "$tasks"
expect_states "$merge_job" COMPLETED 0:0 1
limits=$(field "$array_job" TimeLimit | sort -u | xargs)
[ "$limits" = 00:07:00 ] || fail "array tasks ran with TimeLimit [$limits], expected the 00:07:00 given after --"
limits=$(field "$merge_job" TimeLimit | sort -u | xargs)
[ "$limits" = 00:10:00 ] || fail "the merge ran with TimeLimit [$limits], expected the partition's 00:10:00"
log "array and merge completed after ${SECONDS} s"

# Row counts (header excluded); points.csv has no quoted line breaks in these columns.
data_rows() { [ -f "$1" ] && echo $(($(wc -l <"$1") - 1)); }
for ((k = 0; k < tasks; ++k)); do
    shard=$out/shard-$k-of-$tasks
    [ -f "$shard/points.csv" ] || fail "shard $k: no $shard/points.csv"
    [ -f "$shard/manifest.json" ] || fail "shard $k: no $shard/manifest.json (not finished)"
    [ "$(head -n 1 "$shard/points.csv" | cut -d, -f1)" = point ] \
        || fail "shard $k: the first column of points.csv is not 'point'"
    got=$(tail -n +2 "$shard/points.csv" | cut -d, -f1 | xargs)
    want=$(seq "$k" "$tasks" $((expected_points - 1)) | xargs)
    [ "$got" = "$want" ] || fail "shard $k of $tasks holds points [$got], expected [$want] (index mod $tasks == $k)"
done
[ -f "$out/points.csv" ] || fail "the merge wrote no $out/points.csv"
rows=$(data_rows "$out/points.csv")
[ "$rows" -eq "$expected_points" ] || fail "merged points.csv has $rows points, expected $expected_points"

single=$work/jobs/single
timeout "$(remaining)" "$stringbed" run "$config" --out "$single" >"$work/log/single.out" 2>&1 \
    || fail "single-process stringbed run failed: $(tail -n 5 "$work/log/single.out")"

# What must be equal, checked twice: by `stringbed compare` with zero tolerance, and byte for byte
# here, without stringbed, once the *_ms columns are cut out (the test config yields no quoted
# fields, which keeps the cut a plain split on commas).
timeout 30 "$stringbed" compare "$out" "$single" --rtol 0 --atol 0 >"$work/log/compare.out" 2>&1 \
    || fail "stringbed compare: the merged results differ from the single-process run: $(head -n 20 "$work/log/compare.out")"
without_ms() {
    awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; ++i) keep[i] = $i !~ /_ms$/ }
        { line = ""; sep = ""; for (i = 1; i <= NF; ++i) if (keep[i]) { line = line sep $i; sep = OFS }; print line }' "$1"
}
tables=0
for file in "$single"/*.csv; do
    base=${file##*/}
    [ -f "$out/$base" ] || fail "the merge wrote no $base (the single run did)"
    ! grep -q '"' "$file" "$out/$base" || fail "$base has quoted fields; this test's column cut cannot read them"
    cmp -s <(without_ms "$out/$base") <(without_ms "$file") \
        || fail "merged $base differs from the single-process run's (beyond the *_ms columns)"
    tables=$((tables + 1))
done
[ "$tables" -ge 2 ] || fail "expected points.csv and the stiffness table from the single run, found $tables CSV files"
log "merged results equal the single-process run ($rows points, $tables CSV files)"

# ---- 2. the same submission again: the finished shards are kept, the merge is the same bytes -----
cp "$out/points.csv" "$work/first-points.csv"
submit_sweep "$config" "$out" "$tasks"
wait_for 90 "array job $array_job and merge job $merge_job (again) to finish" jobs_final "$array_job" "$merge_job"
expect_states "$array_job" COMPLETED 0:0 "$tasks"
expect_states "$merge_job" COMPLETED 0:0 1
cmp -s "$out/points.csv" "$work/first-points.csv" \
    || fail "submitting the finished sweep again changed points.csv (its shards should have been kept)"
log "the same submission again keeps the finished shards and merges the same bytes"

# ---- 3. failed points are rows: every task finishes, the merge writes them and exits 1 -----------
# At 80 degrees without friction point 2 (shard 0 of 2) slides beyond a segment: collapsed_segment.
cat >"$work/some-fail.json" <<'JSON'
{ "name": "some-fail",
  "scene": { "bed": { "shape": "rectangle", "mains": 8, "crosses": 8, "main_spacing_mm": 12.0, "cross_spacing_mm": 12.0 },
             "load": { "force_N": 100.0, "angle_deg": 20.0, "at": { "main": 4, "cross": 4 } },
             "solver": { "method": "paper", "increments": 40 } },
  "sweep": { "grid": [ { "path": "scene.load.angle_deg", "values": [20.0, 80.0] },
                       { "path": "scene.friction.mu", "values": [0.0, 0.2] } ] } }
JSON
partly=$work/jobs/partly
submit_sweep "$work/some-fail.json" "$partly" 2
wait_for 90 "array job $array_job and merge job $merge_job (failed points) to finish" jobs_final "$array_job" "$merge_job"
expect_states "$array_job" COMPLETED 0:0 2
expect_states "$merge_job" FAILED 1:0 1
rows=$(data_rows "$partly/points.csv")
[ "$rows" = 4 ] || fail "the merge of a sweep with a failed point wrote [$rows] rows to $partly/points.csv, expected 4"
failed=$(grep -c ',collapsed_segment,' "$partly/points.csv" || true)
[ "$failed" = 1 ] || fail "merged points.csv holds $failed collapsed_segment rows, expected 1"
[ -f "$partly/manifest.json" ] || fail "the merge of a sweep with a failed point wrote no manifest.json"
log "a sweep with a failed point: every task completes, the merge writes all 4 rows and exits 1"

# ---- 4. a failing task keeps the merge from running ---------------------------------------------
printf '{ "name": "broken",\n  "scene": {\n' >"$work/broken.json"  # a syntax error: exit code 2
bad=$work/jobs/broken
submit_sweep "$work/broken.json" "$bad" 2
wait_for 90 "array job $array_job and merge job $merge_job (bad config) to finish" jobs_final "$array_job" "$merge_job"
expect_states "$array_job" FAILED 2:0 2
expect_states "$merge_job" CANCELLED 0:0 1
[ ! -e "$bad/points.csv" ] || fail "a merge ran although every task failed: $bad/points.csv exists"
ls "$bad"/slurm-logs/merge-*.out >/dev/null 2>&1 && fail "the merge job of failed tasks started"
log "a bad config fails every task with exit code 2 and the merge is cancelled"

log "passed in ${SECONDS} s"
