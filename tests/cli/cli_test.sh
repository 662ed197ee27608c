#!/usr/bin/env bash
# End-to-end tests of the stringbed binary. Usage: cli_test.sh CASE STRINGBED
# Each case runs in a fresh temporary directory and exits non-zero on the first failed check.
set -euo pipefail

case_name=$1
stringbed=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/stringbed-cli.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() { echo "FAIL [$case_name]: $*" >&2; exit 1; }
expect_exit() {  # expect_exit CODE COMMAND...: runs COMMAND, checks its exit code
    local want=$1; shift
    local got=0
    "$@" >"$work/stdout" 2>"$work/stderr" || got=$?
    [[ $got == "$want" ]] || { cat "$work/stderr" >&2; fail "'$*' exited $got, expected $want"; }
}
expect_in() {  # expect_in FILE TEXT
    grep -qF -- "$2" "$1" || { cat "$1" >&2; fail "$1 does not contain '$2'"; }
}
# Prints a CSV file without its *_ms columns (python's csv module: RFC 4180 quoting).
without_timings() {
    python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
keep = [i for i, name in enumerate(rows[0]) if not name.endswith("_ms")]
w = csv.writer(sys.stdout, lineterminator="\n")
for row in rows:
    w.writerow([row[i] for i in keep])
PY
}
same_results() {  # same_results DIR_A DIR_B: points/field/curve equal minus *_ms
    for f in points.csv field.csv curve.csv; do
        [[ -e $1/$f || -e $2/$f ]] || continue
        [[ -e $1/$f && -e $2/$f ]] || fail "$f only in one of $1 and $2"
        diff <(without_timings "$1/$f") <(without_timings "$2/$f") >/dev/null ||
            fail "$1/$f and $2/$f differ (timings aside)"
    done
}

# A sweep long enough to interrupt (about 1.5 s of work): 505 points, oblique loads on an 8 x 8 bed.
long_sweep() {
    cat >long.json <<'JSON'
{
  "name": "long",
  "scene": {
    "bed": { "shape": "rectangle", "mains": 8, "crosses": 8, "main_spacing_mm": 12.0, "cross_spacing_mm": 12.0 },
    "load": { "force_N": 50.0, "angle_deg": 20.0, "at": { "main": 4, "cross": 4 } },
    "solver": { "method": "paper", "increments": 100 },
    "output": { "curve": true }
  },
  "sweep": {
    "grid": [ { "path": "scene.mains.tension_N", "from": 100, "to": 300, "step": 2 },
              { "path": "scene.load.angle_deg", "values": [10, 20, 30, 40, 50] } ]
  }
}
JSON
}

case $case_name in
version_and_plan)
    expect_exit 0 "$stringbed" --version
    expect_in stdout "stringbed "
    expect_exit 0 "$stringbed" plan
    expect_in stdout "points: 4"
    expect_in stdout "scene.mains.tension_N  4 values: 150, 200, 250, 300"
    expect_in stdout "estimated run time:"
    # The axes in the order of the points' columns: list, zip, grid, outermost first.
    cat >axes.json <<'JSON'
{ "name": "axes",
  "scene": { "bed": { "shape": "rectangle", "mains": 4, "crosses": 4, "main_spacing_mm": 12, "cross_spacing_mm": 12 },
             "load": { "force_N": 50, "at": { "main": 2, "cross": 2 } } },
  "sweep": { "grid": [ { "path": "scene.mains.tension_N", "values": [200, 250] } ],
             "zip": [ { "path": "scene.crosses.tension_N", "values": [200, 210] } ],
             "list": [ { "scene.friction.mu": 0.1 } ] } }
JSON
    expect_exit 0 "$stringbed" plan axes.json
    [[ $(sed -n '/^axes/,/^points/p' stdout | awk '{print $1}' | tr '\n' ' ') == "axes list zip grid points: " ]] ||
        fail "axes not listed list, zip, grid: $(cat stdout)"
    expect_in stdout "list  scene.friction.mu  1 explicit point: {scene.friction.mu=0.1}"
    ! grep -q "1 explicit points" stdout || fail "plural for one list point"
    expect_in stdout "point  parameter_hash  scene.friction.mu  scene.crosses.tension_N  scene.mains.tension_N"
    # A list's paths and its first entries, each with what it sets.
    expect_exit 0 "$stringbed" plan axes.json --set 'sweep.list=[{}, {"scene.friction.mu": 0.3}, {"scene.friction.mu": 0.1, "scene.load.angle_deg": 20}, {"scene.load.angle_deg": 10}]'
    expect_in stdout "list  scene.friction.mu, scene.load.angle_deg  4 explicit points: {}, {scene.friction.mu=0.3}, {scene.friction.mu=0.1, scene.load.angle_deg=20}, ..."
    # A point far slower than the calibration waits for (hours): plan gives a lower bound in
    # about 3 s instead of running it.
    expect_exit 0 timeout 30 "$stringbed" plan --set scene.bed.mains=400 --set scene.bed.crosses=400 \
        --set scene.bed.main_spacing_mm=1 --set scene.bed.cross_spacing_mm=1 --set scene.load.angle_deg=30 \
        --set scene.solver.increments=1000000 --set 'scene.load.at={"x_mm": 200, "y_mm": 200}'
    expect_in stdout "calibration: 0 points done; point 0 still running after 3 s"
    expect_in stdout "estimated run time: more than"
    expect_exit 2 "$stringbed"
    # An empty CONFIG (an unset variable) is refused, not read as "the embedded default".
    expect_exit 2 "$stringbed" run "" --out empty-config
    expect_in stderr "stringbed: CONFIG: expected a config file, got an empty string"
    [[ ! -e empty-config ]] || fail "a refused run made its output folder"
    # An empty --out of bed is refused too, not read as stdout.
    expect_exit 2 "$stringbed" bed --out ""
    expect_in stderr "expected a file or -, got an empty string"
    [[ ! -s stdout ]] || fail "bed --out \"\" wrote to stdout"
    # A count beyond 64 bits is refused as such, not read as the largest one.
    expect_exit 2 "$stringbed" bed --point 99999999999999999999
    expect_in stderr "stringbed: --point: expected a count of at most 18446744073709551615, got '99999999999999999999'"
    expect_exit 2 "$stringbed" run --jobs 0
    [[ $(wc -l <"$work/stderr") == 1 ]] || fail "a bad option is one line of stderr"
    expect_in stderr "stringbed: --jobs: expected a number of threads from 1 to 4096, got '0'"
    expect_exit 2 "$stringbed" run --jobs abc
    expect_in stderr "stringbed: --jobs: expected a number of threads from 1 to 4096, got 'abc'"
    expect_exit 2 "$stringbed" run --jobs 5000
    expect_in stderr "stringbed: --jobs: expected a number of threads from 1 to 4096, got '5000'"
    # A leading zero is refused: the option parser would read 012 as octal, 10.
    expect_exit 2 "$stringbed" run --jobs 012
    expect_in stderr "stringbed: --jobs: expected a number of threads from 1 to 4096, got '012'"
    expect_exit 2 "$stringbed" bed --point 012
    expect_in stderr "stringbed: --point: expected a count (0 or more), got '012'"
    expect_exit 2 "$stringbed" frob
    expect_in stderr 'stringbed: unknown command "frob"; the commands are run, merge, plan, compare, bed, converge'
    # A negative count is refused, not read as the largest unsigned value.
    expect_exit 2 "$stringbed" bed --point -1
    expect_in stderr "stringbed: --point: expected a count (0 or more), got '-1'"
    # A shard that is not one is a bad option like any other, and nothing is written.
    expect_exit 2 "$stringbed" run --shard 4/4 --out shard-out
    expect_in stderr "stringbed: --shard: expected 0 <= K < N, got '4/4' (stringbed --help)"
    [[ ! -e shard-out ]] || fail "--shard 4/4 created its output directory"
    # Output that stdout cannot take (a full device) is an output error, not a success.
    for command in bed plan; do
        got=0
        "$stringbed" $command >/dev/full 2>"$work/stderr" || got=$?
        [[ $got == 3 ]] || fail "$command into a full stdout exited $got, expected 3"
        expect_in "$work/stderr" "stringbed: cannot write to standard output"
    done
    ;;

run_default)
    expect_exit 0 "$stringbed" run --out out --jobs 2
    header="point,parameter_hash,scene.mains.tension_N,scene.crosses.tension_N,status,message,stiffness_N_per_mm,stiffness_lb_per_in,deflection_mm,max_slide_mm,slipped,crossings,mean_main_spacing_mm,mean_cross_spacing_mm,bed_area_mm2,load_main,load_cross,increments,factorizations,solves,stiffness_error,deflection_error,residual,condition,plan,wall_ms"
    [[ $(head -1 out/points.csv) == "$header" ]] || fail "points.csv header: $(head -1 out/points.csv)"
    [[ $(wc -l <out/points.csv) == 5 ]] || fail "expected 4 points"
    for f in manifest.json summary.csv stiffness_vs_tension.csv; do [[ -s out/$f ]] || fail "no out/$f"; done
    [[ -z $(find out -name '.*.partial') ]] || fail "partial files left behind"
    expect_in out/manifest.json '"points": 4'
    expect_in out/manifest.json '"failures": 0'
    # Independent checks: a normal load on a bed of equal tensions is linear, so the stiffness is
    # proportional to the tension (150 N -> 300 N doubles it), and 1 N/mm = 5.710147 lb/in.
    python3 - out/points.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert [r["point"] for r in rows] == ["0", "1", "2", "3"], rows
assert all(r["status"] == "ok" for r in rows)
k = {float(r["scene.mains.tension_N"]): float(r["stiffness_N_per_mm"]) for r in rows}
assert abs(k[300.0] / k[150.0] - 2.0) < 1e-9, k
for r in rows:
    assert abs(float(r["stiffness_lb_per_in"]) / float(r["stiffness_N_per_mm"]) - 5.710147) < 1e-6
PY
    # Run again: refused, saying how to replace it; --replace runs it afresh (the README's first
    # command can be run again); not with --resume.
    cp out/points.csv first.csv
    expect_exit 2 "$stringbed" run --out out
    expect_in stderr "out already holds a finished run; choose a new --out, or run again with --replace to remove it"
    expect_exit 0 "$stringbed" run --out out --replace
    [[ $(cut -d, -f1-25 out/points.csv) == $(cut -d, -f1-25 first.csv) ]] || fail "--replace: other results"
    expect_exit 2 "$stringbed" run --out out --replace --resume
    expect_in stderr "--resume excludes --replace"
    ;;

bad_config_writes_nothing)
    echo '{"name": "bad", "scene": {"mains": {"tension_N": -5}}}' >bad.json
    expect_exit 2 "$stringbed" run bad.json --out out
    expect_in stderr "/scene/mains/tension_N: must be > 0"
    expect_in stderr "bad.json:"
    [[ ! -e out ]] || fail "a bad config created the output directory"
    printf '{"name": "x",\n  "scene": }' >syntax.json
    expect_exit 2 "$stringbed" run syntax.json --out out
    expect_in stderr "syntax.json:2:"
    [[ ! -e out ]] || fail "a malformed config created the output directory"
    expect_exit 2 "$stringbed" run missing.json --out out
    [[ ! -e out ]] || fail "a missing config created the output directory"
    # A file without end is refused by its size after 16 MiB, in bounded memory (1 GB of address
    # space; not under a sanitizer, whose shadow memory needs far more).
    if [[ -z ${ASAN_OPTIONS:-}${TSAN_OPTIONS:-} ]]; then
        (ulimit -v 1000000; expect_exit 2 "$stringbed" run /dev/zero --out out)
    else
        expect_exit 2 "$stringbed" run /dev/zero --out out
    fi
    expect_in stderr "/dev/zero: the file has more than 16777216 bytes"
    [[ ! -e out ]] || fail "an endless config created the output directory"
    ;;

failed_points_exit_1)
    # An oblique 5000 N load slides crossings past the ends of their segments.
    cat >fail.json <<'JSON'
{ "name": "fails",
  "scene": { "bed": { "shape": "rectangle", "mains": 8, "crosses": 8, "main_spacing_mm": 12.0, "cross_spacing_mm": 12.0 },
             "load": { "force_N": 50.0, "angle_deg": 30.0, "at": { "main": 4, "cross": 4 } } },
  "sweep": { "grid": [ { "path": "scene.load.force_N", "values": [50.0, 5000.0] } ] } }
JSON
    expect_exit 1 "$stringbed" run fail.json --out out
    [[ -s out/manifest.json ]] || fail "a sweep with failed points is still complete"
    python3 - out/points.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert rows[0]["status"] == "ok" and rows[0]["stiffness_N_per_mm"] != ""
assert rows[1]["status"] == "collapsed_segment", rows[1]
assert rows[1]["message"] != "" and rows[1]["stiffness_N_per_mm"] == "" and rows[1]["deflection_mm"] == ""
PY
    # --failed-points-ok: the same rows, exit 0 (what a Slurm task runs with).
    expect_exit 0 "$stringbed" run fail.json --out out-ok --failed-points-ok
    expect_in stdout "2 points, 1 failed"
    cmp -s <(without_timings out/points.csv) <(without_timings out-ok/points.csv) ||
        fail "--failed-points-ok changed the rows"
    ;;

set_overrides)
    expect_exit 0 "$stringbed" run --out base
    expect_exit 0 "$stringbed" run --out thin --set scene.crosses.diameter_mm=1.1 --set scene.load.force_N=50
    expect_in thin/manifest.json '"diameter_mm": 1.1'
    cmp -s <(without_timings base/points.csv) <(without_timings thin/points.csv) &&
        fail "--set changed nothing"
    # Linear case: half the force, half the deflection, same stiffness.
    python3 - base/points.csv thin/points.csv <<'PY'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1], newline="")))
b = list(csv.DictReader(open(sys.argv[2], newline="")))
for ra, rb in zip(a, b):
    assert abs(float(rb["deflection_mm"]) / float(ra["deflection_mm"]) - 0.5) < 1e-9
PY
    expect_exit 2 "$stringbed" run --out other --set scene.mains.tensoin_N=3
    expect_in stderr "tensoin_N"
    [[ ! -e other ]] || fail "a bad --set created the output directory"
    ;;

refuse_existing_output)
    expect_exit 0 "$stringbed" run --out out
    cp out/points.csv before.csv
    expect_exit 2 "$stringbed" run --out out
    expect_in stderr "finished run"
    cmp -s before.csv out/points.csv || fail "a refused run changed points.csv"
    mkdir part && printf 'point,parameter_hash\n' >part/.points.csv.partial
    expect_exit 2 "$stringbed" run --out part
    expect_in stderr "--resume"
    expect_exit 0 "$stringbed" run --out out --resume
    expect_in stdout "already complete"
    ;;

compare_errors)
    # What compare cannot read is an error like any command's: one line on stderr, exit 2, and
    # stdout keeps the report alone.
    printf 'point,v\n0,1\n' >good.csv
    printf 'point,v\n0,"1\n' >quote.csv
    expect_exit 2 "$stringbed" compare good.csv quote.csv
    [[ ! -s stdout ]] || fail "an error on stdout: $(cat stdout)"
    [[ $(wc -l <stderr) == 1 ]] || fail "expected a one-line message, got: $(cat stderr)"
    expect_in stderr "stringbed: compare: quote.csv:2: unterminated quoted field"
    expect_exit 2 "$stringbed" compare good.csv "missing"$'\n'"name.csv"
    [[ $(wc -l <stderr) == 1 ]] || fail "a newline in a path split the message: $(cat stderr)"
    expect_in stderr 'stringbed: compare: no such file or directory: missing\u000aname.csv'
    expect_exit 2 "$stringbed" compare good.csv good.csv --rtol abc
    expect_in stderr "stringbed: --rtol abc: expected X or COLUMN=X with X a number >= 0 (stringbed --help)"
    [[ ! -s stdout ]] || fail "an error on stdout: $(cat stdout)"
    expect_exit 0 "$stringbed" compare good.csv good.csv
    expect_in stdout "equal: 1 file compared"
    ;;

unwritable_output)
    # An --out that cannot be a folder is a bad option (2); a folder the system fails to make is
    # a failed write (3).
    echo x >file
    expect_exit 2 "$stringbed" run --out file/out
    [[ $(wc -l <stderr) == 1 ]] || fail "expected a one-line message, got: $(cat stderr)"
    expect_in stderr "file/out: cannot create the output directory: file is a file, not a directory"
    expect_exit 2 "$stringbed" run --out file
    expect_in stderr "file: cannot create the output directory: it is a file, not a directory"
    ln -s nowhere dangling
    expect_exit 2 "$stringbed" run --out dangling/out
    expect_in stderr "dangling/out: cannot create the output directory: dangling is a symbolic link to nothing"
    # bed's --out under a file, or under a link to nothing, is the same bad option.
    expect_exit 2 "$stringbed" bed --out file/bed.csv
    expect_in stderr "file: cannot create the output directory: it is a file, not a directory"
    expect_exit 2 "$stringbed" bed --out dangling/bed.csv
    expect_in stderr "dangling: cannot create the output directory: it is a symbolic link to nothing"
    # converge refuses it before its study, not after: on a scene whose study fails (the bed
    # gives way under 1e5 N at 30 degrees, exit 1 once studied), the --out comes first.
    expect_exit 2 "$stringbed" converge --set scene.load.force_N=100000 --set scene.load.angle_deg=30 --out file
    expect_in stderr "file: cannot create the output directory: it is a file, not a directory"
    # ... and so is a run's folder.
    mkdir ran && echo '{}' >ran/manifest.json
    expect_exit 2 "$stringbed" converge --set scene.load.force_N=100000 --set scene.load.angle_deg=30 --out ran
    expect_in stderr "ran holds a run (manifest.json): a study there would stand among its results; choose another --out"
    # A name longer than the file system takes: the path and the reason, not the library's wording.
    long_name=$(printf 'a%.0s' {1..300})
    expect_exit 3 "$stringbed" run --out "$long_name"
    [[ $(wc -l <stderr) == 1 ]] || fail "expected a one-line message, got: $(cat stderr)"
    expect_in stderr "$long_name"
    expect_in stderr ": File name too long"
    ! grep -q "filesystem error" stderr || fail "the library's wording: $(cat stderr)"
    ;;

disk_full_midway)
    # A file-size limit makes a write fail partway through the sweep, as a full disk would
    # (EFBIG instead of ENOSPC; SIGXFSZ ignored so that write() reports it).
    long_sweep
    sed -i 's/"from": 100, "to": 300/"from": 100, "to": 140/' long.json
    rc=0
    (trap '' XFSZ; ulimit -f 16; exec "$stringbed" run long.json --out out --jobs 2) >stdout 2>stderr || rc=$?
    [[ $rc == 3 ]] || { cat stderr >&2; fail "a failed write exited $rc, expected 3"; }
    [[ $(wc -l <stderr) == 1 ]] || fail "expected a one-line message, got: $(cat stderr)"
    expect_in stderr "File too large"
    [[ ! -e out/points.csv && ! -e out/curve.csv && ! -e out/manifest.json ]] ||
        fail "a failed run left a file under its final name"
    # What was written is resumable: the torn curve row and what follows it are cut off.
    expect_exit 0 "$stringbed" run long.json --out out --jobs 2 --resume
    expect_exit 0 "$stringbed" run long.json --out whole --jobs 2
    same_results out whole
    ;;

interrupt_and_resume)
    long_sweep
    # An output folder with a space and a quote: the printed resume command must still run. The
    # run replaces nothing there; the hint must leave its --replace out (not with --resume).
    cut="cut q'x"
    "$stringbed" run long.json --out "$cut" --replace=true --jobs 2 >cut.out 2>cut.err &
    pid=$!
    for _ in $(seq 200); do  # until some rows are written (at most 10 s)
        [[ -e $cut/.points.csv.partial && $(wc -l <"$cut/.points.csv.partial") -gt 20 ]] && break
        sleep 0.05
    done
    kill -INT $pid
    rc=0; wait $pid || rc=$?
    [[ $rc == 130 ]] || { cat cut.err >&2; fail "interrupted run exited $rc, expected 130"; }
    expect_in cut.err "--resume"
    [[ -e $cut/.points.csv.partial && ! -e $cut/points.csv && ! -e $cut/manifest.json ]] ||
        fail "an interrupted run must leave only the partial files"
    kept=$(($(wc -l <"$cut/.points.csv.partial") - 1))
    [[ $kept -lt 505 ]] || fail "the run finished before the signal"
    # Tear the last row as a crash would, then resume with the command the run printed.
    truncate -s -7 "$cut/.points.csv.partial"
    hint=$(sed -n 's/^stringbed: continue with: //p' cut.err)
    [[ -n $hint ]] || { cat cut.err >&2; fail "no 'continue with:' line"; }
    [[ $hint != *--replace* ]] || fail "the resume hint keeps --replace: $hint"
    eval "$hint" >resume.out 2>&1 || { cat resume.out >&2; fail "the printed resume command failed: $hint"; }
    expect_exit 0 "$stringbed" run long.json --out whole --jobs 2
    same_results "$cut" whole
    ;;

shard_and_merge)
    long_sweep
    sed -i 's/"from": 100, "to": 300/"from": 100, "to": 110/' long.json
    expect_exit 0 "$stringbed" run long.json --out whole --jobs 2
    for k in 0 1 2; do expect_exit 0 "$stringbed" run long.json --out sharded --shard $k/3 --jobs 1; done
    [[ -s sharded/shard-2-of-3/points.csv && ! -e sharded/points.csv ]] || fail "shards must write into their folders"
    expect_exit 0 "$stringbed" merge sharded
    expect_in stdout "merged 3 shards into sharded/points.csv: 30 points, 0 failed"
    same_results sharded whole
    [[ -s sharded/summary.csv ]] || fail "merge writes the tables"
    # One point in three shards: "1 point".
    for k in 0 1 2; do expect_exit 0 "$stringbed" run --set 'sweep.zip=[{"path": "scene.mains.tension_N", "values": [200]}]' --out one --shard $k/3 --jobs 1; done
    expect_exit 0 "$stringbed" merge one
    expect_in stdout "merged 3 shards into one/points.csv: 1 point, 0 failed"
    rm -r sharded/shard-1-of-3
    expect_exit 2 "$stringbed" merge sharded
    expect_in stderr "shard-1-of-3: missing"
    ;;

shard_from_slurm)
    SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 expect_exit 0 "$stringbed" run --out out --shard slurm
    [[ $(wc -l <out/shard-1-of-2/points.csv) == 3 ]] || fail "shard 1 of 2 of 4 points has 2 rows"
    env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT "$stringbed" run --out out2 --shard slurm 2>stderr &&
        fail "--shard slurm without Slurm must fail"
    expect_in stderr "SLURM_ARRAY_TASK_ID is not set (run inside a Slurm job array of N tasks: sbatch --array=0-(N-1))"
    ;;

bed_of_head_map)
    # A map over every (main, cross) of a head: its first point loads a corner outside the
    # outline, which fails as a row but still has a bed to draw.
    cat >map.json <<'JSON'
{
  "name": "map",
  "scene": { "bed": { "shape": "preset", "preset": "16x19-100" },
             "load": { "at": { "main": 1, "cross": 1 } }, "solver": { "increments": 1 } },
  "sweep": { "grid": [ { "path": "scene.load.at.cross", "from": 1, "to": 19, "step": 1 },
                       { "path": "scene.load.at.main", "from": 1, "to": 16, "step": 1 } ] }
}
JSON
    expect_exit 0 "$stringbed" bed map.json --out bed.csv
    [[ $(grep -c '^main,' bed.csv) == 16 && $(grep -c '^cross,' bed.csv) == 19 ]] ||
        fail "bed.csv must list the head's 16 mains and 19 crosses"
    # converge needs the config's own scene to be loadable: one line naming the file and the key.
    expect_exit 2 "$stringbed" converge map.json --out conv
    expect_in stderr "map.json: /scene/load/at: main 1 and cross 1 do not cross inside the frame"
    [[ $(wc -l <stderr) == 1 ]] || fail "one line per problem"
    # bed runs no sweep, so a sweep above the run's point limit is no reason to refuse it.
    cat >big.json <<'JSON'
{ "name": "big", "scene": { "bed": { "shape": "rectangle", "mains": 8, "crosses": 8, "main_spacing_mm": 12.0, "cross_spacing_mm": 12.0 },
    "load": { "at": { "main": 4, "cross": 4 } } },
  "sweep": { "grid": [ { "path": "scene.mains.tension_N", "from": 100, "to": 300, "count": 2000 },
                       { "path": "scene.crosses.tension_N", "from": 100, "to": 300, "count": 2000 } ] } }
JSON
    expect_exit 0 "$stringbed" bed big.json --point 3999999 --out big.csv
    [[ $(grep -c '^main,' big.csv) == 8 ]] || fail "bed.csv of the last point must list 8 mains"
    expect_exit 2 "$stringbed" run big.json --out big
    expect_in stderr "more than the limit of 1000000 (--max-points)"
    ;;

*)
    fail "unknown case"
    ;;
esac
echo "ok [$case_name]"
