#!/usr/bin/env bash
# The scaling experiment on a Slurm cluster: one array task per shard, each on one core.
#   sbatch --array=0-99 tools/cluster/scaling.sbatch MAP CONFIG OUT
# then, once every task has finished (or chained with --dependency=afterok:<job id>):
#   deroa experiment merge --out OUT OUT.shards/shard-*
# The shard count is the array's task count, so every run lands in exactly one shard whatever
# the array size. Environment: DEROA (the binary, default `deroa` on PATH), KIND (default scaling).
#SBATCH --job-name=deroa-scaling
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=2G
#SBATCH --time=12:00:00
set -euo pipefail
map=${1:?usage: sbatch --array=0-N scaling.sbatch MAP CONFIG OUT}
config=${2:?CONFIG missing}
out=${3:?OUT missing}
: "${SLURM_ARRAY_TASK_ID:?run it as an array job: sbatch --array=0-N}"
count=${SLURM_ARRAY_TASK_COUNT:?run it as an array job: sbatch --array=0-N}
mkdir -p "$out.shards"
exec "${DEROA:-deroa}" --quiet experiment "${KIND:-scaling}" --map "$map" --config "$config" \
  --jobs 1 --shard "$SLURM_ARRAY_TASK_ID/$count" --out "$out.shards/shard-$SLURM_ARRAY_TASK_ID"
