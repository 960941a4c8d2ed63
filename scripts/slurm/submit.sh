#!/usr/bin/env bash
# Submits a sharded sweep as an N-task Slurm array and its merge as a job that
# waits for the whole array (afterok: only when every task exited 0).
#
#   scripts/slurm/submit.sh N OUT_DIR sweep --scenarios ... --planners ... --grid ...
#
# Run it from the checkout; prints "ARRAY_JOB_ID MERGE_JOB_ID". Extra sbatch
# options (partition, time limit, account) go in SBATCH_* environment
# variables, e.g. SBATCH_PARTITION=short, which sbatch reads itself.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 N OUT_DIR sweep|bench|run ARGS..." >&2
  exit 2
fi
n=$1
out=$2
shift 2
case $n in '' | *[!0-9]* | 0) echo "$0: N must be a positive integer" >&2; exit 2 ;; esac
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
array=$(sbatch --parsable --array=0-$((n - 1)) --output="$out/slurm-sweep-%A_%a.out" \
  "$here/sweep.sbatch" "$out" "$@")
array=${array%%;*}  # --parsable prints "jobid[;cluster]"
merge=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  --output="$out/slurm-merge-%j.out" "$here/merge.sbatch" "$out")
merge=${merge%%;*}
echo "$array $merge"
