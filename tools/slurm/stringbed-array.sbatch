#!/usr/bin/env bash
# One task of a sweep run as a Slurm job array: task K of an array of N computes the points whose
# index mod N == K into OUTDIR/shard-K-of-N/ (`stringbed run --shard slurm`).
#
#   sbatch --array=0-7 tools/slurm/stringbed-array.sbatch CONFIG OUTDIR
#
# tools/slurm/submit.sh submits it together with the merge job; see docs/slurm.md.
# The binary is $STRINGBED (submit.sh sets it to an absolute path), else `stringbed` on PATH.
# Threads: the task's CPUs (SLURM_CPUS_PER_TASK, else SLURM_CPUS_ON_NODE).
# It runs with --resume: a task that is requeued, or submitted again after a time limit, continues
# its shard where it stopped; a shard already finished with the same config is kept as it is.
# The exit code is stringbed's (2: bad config or usage, 3: I/O error, 4: internal error,
# 130: stopped by a signal, e.g. at the time limit), so a merge chained with --dependency=afterok
# runs only when every task finished its shard. A shard that is complete with some points failed
# (those points are rows with their status, as in a single run) is a finished task: the run gets
# --failed-points-ok and exits 0, and the merge writes the table with those rows and exits 1.
# stringbed replaces the shell (exec), so Slurm's signals reach it directly.
#SBATCH --job-name=stringbed
#SBATCH --nodes=1
#SBATCH --ntasks=1
set -euo pipefail

if [ $# -ne 2 ]; then
    echo "usage: sbatch --array=0-(N-1) stringbed-array.sbatch CONFIG OUTDIR" >&2
    exit 2
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
    echo "stringbed-array: not a job array task (submit with sbatch --array=0-(N-1))" >&2
    exit 2
fi

stringbed=${STRINGBED:-stringbed}
command=("$stringbed" run "$1" --out "$2" --shard slurm --resume --failed-points-ok)
cpus=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-}}
if [[ $cpus =~ ^[1-9][0-9]*$ ]]; then
    command+=(--jobs "$cpus")
fi
echo "stringbed-array: task ${SLURM_ARRAY_TASK_ID} of ${SLURM_ARRAY_TASK_COUNT}" \
     "(array job ${SLURM_ARRAY_JOB_ID:-?}) on $(hostname -s): ${command[*]}" >&2
exec "${command[@]}"
