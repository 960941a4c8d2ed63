#!/bin/bash
# Merges the shard folders OUT_DIR/shard* of a sharded sweep into OUT_DIR/all.
# Submit it to start after every task of the array succeeded:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUT_DIR
#
# `ranav merge` checks that the shards belong to one batch and hold every job
# exactly once, and writes what the unsharded run writes (timings aside).
#SBATCH --job-name=ranav-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB_ID $0 OUT_DIR" >&2
  exit 2
fi
out=$1
shopt -s nullglob
shards=("$out"/shard*)
if [ ${#shards[@]} -eq 0 ]; then
  echo "merge.sbatch: no shard folders in $out" >&2
  exit 2
fi
exec "${RANAV_BIN:-build/ranav}" merge "${shards[@]}" --out "$out/all"
