#!/usr/bin/env bash
# tools/slurm/submit.sh against stand-ins for sbatch and scontrol (no cluster needed): the
# MaxArraySize check, a controller that does not answer, and a % in the output folder's name. Usage: submit_checks.sh SUBMIT STRINGBED CONFIG
set -euo pipefail

submit=$(realpath "$1")
export STRINGBED=$(realpath "$2")
config=$(realpath "$3")
work=$(mktemp -d "${TMPDIR:-/tmp}/stringbed-submit.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL [slurm.submit_checks]: $*" >&2; exit 1; }

mkdir bin
# sbatch: logs its arguments and answers with a job id, as --parsable does.
cat >bin/sbatch <<'SH'
#!/bin/sh
echo "$*" >>"$SBATCH_LOG"
echo 4242
SH
chmod +x bin/sbatch
export SBATCH_LOG=$work/sbatch.log

# A cluster whose MaxArraySize is 3: 4 tasks are refused before anything is submitted.
printf '#!/bin/sh\necho "MaxArraySize            = 3"\n' >bin/scontrol && chmod +x bin/scontrol
rc=0
PATH=$work/bin:$PATH bash "$submit" "$config" out 4 >stdout 2>stderr || rc=$?
[[ $rc == 2 ]] || { cat stderr >&2; fail "4 tasks over MaxArraySize 3 exited $rc, expected 2"; }
grep -q "TASKS=4 exceeds this cluster's MaxArraySize=3" stderr || fail "no MaxArraySize message: $(cat stderr)"
[[ ! -e $SBATCH_LOG ]] || fail "submitted despite the refusal"

# A controller that does not answer: a warning, and the two jobs are submitted all the same.
printf '#!/bin/sh\nexit 1\n' >bin/scontrol
rc=0
PATH=$work/bin:$PATH bash "$submit" "$config" out 4 >stdout 2>stderr || rc=$?
[[ $rc == 0 ]] || { cat stderr >&2; fail "a silent scontrol made submit.sh exit $rc"; }
grep -q "warning: 'scontrol show config' failed; TASKS not checked against MaxArraySize" stderr ||
    fail "no warning: $(cat stderr)"
[[ $(wc -l <"$SBATCH_LOG") == 2 ]] || fail "expected the array and the merge job, got: $(cat "$SBATCH_LOG")"
grep -q -- "--array=0-3 " "$SBATCH_LOG" || fail "the array is not 0-3: $(cat "$SBATCH_LOG")"
grep -q -- "--dependency=afterok:4242" "$SBATCH_LOG" || fail "the merge does not wait for the array"
# A folder whose name holds a %: --output gets it as %%, not as the start of a pattern.
: >"$SBATCH_LOG"
PATH=$work/bin:$PATH bash "$submit" "$config" "100%-done" 4 >stdout 2>stderr || { cat stderr >&2; fail "a % in OUTDIR"; }
grep -q -- "--output=$work/100%%-done/slurm-logs/run-%A_%a.out " "$SBATCH_LOG" ||
    fail "the array's log path does not escape the %: $(cat "$SBATCH_LOG")"
grep -q -- "--output=$work/100%%-done/slurm-logs/merge-%j.out " "$SBATCH_LOG" ||
    fail "the merge's log path does not escape the %: $(cat "$SBATCH_LOG")"
[[ -d "100%-done/slurm-logs" ]] || fail "the log folder is not made under its own name"
echo "ok [slurm.submit_checks]"
