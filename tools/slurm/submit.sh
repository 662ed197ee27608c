#!/usr/bin/env bash
# Submits a sweep to Slurm as a job array of TASKS shards plus a merge job that runs once every
# shard is finished (--dependency=afterok; a shard with failed points is finished). See docs/slurm.md.
#
#   tools/slurm/submit.sh CONFIG OUTDIR [TASKS] [-- SBATCH_OPTION...]
#
# TASKS (default 8) is the number of array tasks, hence of shards: keep it small, since sites cap
# array sizes (MaxArraySize) and each task has a start-up cost. SBATCH_OPTIONs after `--` go to the
# array job only (e.g. --time=2:00:00 --cpus-per-task=8); sbatch's own environment variables
# (SBATCH_PARTITION, SBATCH_ACCOUNT, SBATCH_QOS, ...) apply to both jobs.
# Environment: STRINGBED, the stringbed binary (default: `stringbed` on PATH);
# STRINGBED_ARRAY_LIMIT, at most this many tasks running at once (sbatch --array=...%LIMIT).
# Prints "ARRAY_JOB_ID MERGE_JOB_ID" on stdout. Logs go to OUTDIR/slurm-logs/.
set -euo pipefail

usage="usage: submit.sh CONFIG OUTDIR [TASKS] [-- SBATCH_OPTION...]"
die() { echo "submit.sh: $*" >&2; exit 2; }

[ $# -ge 2 ] || die "$usage"
config=$1
out=$2
shift 2
tasks=8
if [ $# -gt 0 ] && [ "$1" != "--" ]; then
    tasks=$1
    shift
fi
if [ $# -gt 0 ]; then
    [ "$1" = "--" ] || die "unexpected argument '$1'; $usage"
    shift
fi
array_options=("$@")

[[ $tasks =~ ^[1-9][0-9]*$ ]] || die "TASKS must be a positive integer, got '$tasks'"
limit=${STRINGBED_ARRAY_LIMIT:-}
[ -z "$limit" ] || [[ $limit =~ ^[1-9][0-9]*$ ]] \
    || die "STRINGBED_ARRAY_LIMIT must be a positive integer, got '$limit'"
if [ ! -f "$config" ] || [ ! -r "$config" ]; then
    die "cannot read config '$config'"
fi
command -v sbatch >/dev/null || die "sbatch not found: run this on a Slurm login node"

stringbed=${STRINGBED:-stringbed}
resolved=$(command -v "$stringbed") || die "stringbed binary '$stringbed' not found (set STRINGBED)"
STRINGBED=$(realpath "$resolved")
export STRINGBED  # sbatch passes the environment to the jobs (--export=ALL by default)

# A controller that does not answer (or no scontrol) leaves the limit unchecked, with a warning:
# sbatch then says itself what is wrong.
if ! slurm_config=$(scontrol show config 2>/dev/null); then
    echo "submit.sh: warning: 'scontrol show config' failed; TASKS not checked against MaxArraySize" >&2
    slurm_config=
fi
max_array=$(sed -n 's/^MaxArraySize *= *\([0-9]*\).*/\1/p' <<<"$slurm_config")
if [ -n "$max_array" ] && [ "$tasks" -gt "$max_array" ]; then
    die "TASKS=$tasks exceeds this cluster's MaxArraySize=$max_array; use fewer, fatter tasks"
fi

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
config=$(realpath "$config")
mkdir -p "$out/slurm-logs"
out=$(realpath "$out")

# --output reads % as the start of a pattern: a % of the folder's own name is written %%.
logs=${out//%/%%}/slurm-logs
array_spec="0-$((tasks - 1))${limit:+%$limit}"
array_job=$(sbatch --parsable --array="$array_spec" \
    --output="$logs/run-%A_%a.out" \
    "${array_options[@]}" "$here/stringbed-array.sbatch" "$config" "$out") \
    || die "sbatch refused the array job (its message is above)"
array_job=${array_job%%;*}  # --parsable prints "ID" or "ID;CLUSTER"
[[ $array_job =~ ^[0-9]+$ ]] || die "sbatch returned no job id for the array (got '$array_job')"

# A failed task makes the dependency unsatisfiable: cancel the merge instead of leaving it pending.
merge_job=$(sbatch --parsable --dependency="afterok:$array_job" --kill-on-invalid-dep=yes \
    --output="$logs/merge-%j.out" \
    "$here/stringbed-merge.sbatch" "$out") \
    || die "merge job not submitted; array job $array_job is queued: run stringbed merge $out after it"
merge_job=${merge_job%%;*}
[[ $merge_job =~ ^[0-9]+$ ]] || die "sbatch returned no job id for the merge (got '$merge_job')"

echo "submit.sh: array job $array_job ($tasks tasks), merge job $merge_job; results in $out" >&2
echo "$array_job $merge_job"
