#!/usr/bin/env bash
# Merges the shards of a sweep run as a job array into OUTDIR/points.csv and its tables
# (`stringbed merge`). It checks that every shard and every point is there; failed points are rows, and make it exit 1.
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID tools/slurm/stringbed-merge.sbatch OUTDIR
#
# tools/slurm/submit.sh submits it after the array; see docs/slurm.md.
# The binary is $STRINGBED (submit.sh sets it to an absolute path), else `stringbed` on PATH.
#SBATCH --job-name=stringbed-merge
#SBATCH --nodes=1
#SBATCH --ntasks=1
set -euo pipefail

if [ $# -ne 1 ]; then
    echo "usage: sbatch --dependency=afterok:ARRAY_JOB_ID stringbed-merge.sbatch OUTDIR" >&2
    exit 2
fi

stringbed=${STRINGBED:-stringbed}
echo "stringbed-merge: (job ${SLURM_JOB_ID:-?}) on $(hostname -s): $stringbed merge $1" >&2
exec "$stringbed" merge "$1"
