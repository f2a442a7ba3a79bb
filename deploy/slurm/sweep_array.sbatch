#!/usr/bin/env bash
# One shard of a hexswarm sweep per array task: task i of N runs
# `ground_world sweep --shard i/N` into its own directory on shared storage.
# Submit (N = 8 shards here), then merge when all are done:
#
#   jid=$(sbatch --parsable --array=1-8 deploy/slurm/sweep_array.sbatch)
#   sbatch --dependency=afterok:$jid --wrap \
#     "ground_world sweep-merge --out $SWEEP_ROOT/merged $SWEEP_ROOT/shard-*"
#
# A task that is preempted or times out is simply requeued or resubmitted:
# --resume keeps every finished run. Shards are whole (algorithm, drones,
# grid) cells, so N larger than the preset's cells (41 for paper) leaves
# shards empty.
#SBATCH --job-name=hexswarm-sweep
#SBATCH --cpus-per-task=8
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=hexswarm-sweep-%A_%a.log
set -euo pipefail

PRESET="${PRESET:-paper}"
SWEEP_ROOT="${SWEEP_ROOT:-$PWD/sweep-$PRESET}"
GROUND_WORLD="${GROUND_WORLD:-ground_world}"
INDEX="${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=1-N)}"
COUNT="${SLURM_ARRAY_TASK_COUNT:?run as an array job (sbatch --array=1-N)}"

mkdir -p "$SWEEP_ROOT"
exec "$GROUND_WORLD" sweep --preset "$PRESET" --shard "$INDEX/$COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-0}" --resume --no-plots \
  --out "$SWEEP_ROOT/shard-$INDEX"
