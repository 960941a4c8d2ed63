#!/bin/bash
# One shard of a sharded `ranav sweep` (or `bench` / `run`) as a Slurm array
# task. Submit from the checkout (the job runs in the submit directory):
#
#   sbatch --array=0-2 scripts/slurm/sweep.sbatch OUT_DIR sweep --scenarios ... --planners ... --grid ...
#
# Task K of an array of N writes OUT_DIR/shardK. `ranav` takes its shard, K/N,
# from SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT,
# so the command line is the same for every task and for an unsharded run.
# Then merge with scripts/slurm/merge.sbatch (scripts/slurm/submit.sh submits
# both, the merge with --dependency=afterok on the whole array).
# RANAV_BIN (default build/ranav) names the binary; --jobs in the arguments
# should match --cpus-per-task.
#SBATCH --job-name=ranav-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 OUT_DIR sweep|bench|run ARGS..." >&2
  exit 2
fi
out=$1
shift
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "sweep.sbatch: not an array task (submit with sbatch --array=...)" >&2
  exit 2
fi
task=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
exec "${RANAV_BIN:-build/ranav}" "$@" --out "$out/shard$task"
