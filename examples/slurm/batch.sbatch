#!/bin/bash
# Renders one batch (a JSON Lines jobs file or a TOML sweep) as a Slurm array job: task I of N
# runs `shadelab batch JOBS -o OUT --shard I/N`, the jobs whose index % N == I, so the N tasks
# together render every job once. All tasks write into the one folder OUT and append to its
# report.jsonl; see README.md beside this file.
#
#   JOBS=jobs.jsonl OUT=renders sbatch examples/slurm/batch.sbatch
#   JOBS=sweep.toml OUT=renders sbatch --array=0-63 examples/slurm/batch.sbatch
#
# Settings, read from the environment sbatch was called in (Slurm passes it to every task):
#   JOBS      the jobs file, .jsonl or .toml (required); paths inside it are relative to it
#   OUT       the output folder (required), on a file system every node sees
#   SHADELAB  the shadelab executable [shadelab, from PATH]
#   SHARDS    N, the number of shards [the array's task count]; set it when resubmitting only
#             some tasks (SHARDS=16 sbatch --array=3,7 ...), so that task 3 is still shard 3/16
#   WORKERS   jobs rendered at once in each task [the task's CPUs, --cpus-per-task]
#
# Slurm starts a task about once a second at best, while a job renders in milliseconds: keep
# the array small (tens of tasks) and let each shard be a chunk of many jobs.
#
#SBATCH --job-name=shadelab-batch
#SBATCH --array=0-15
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=shadelab-batch-%A_%a.log
set -euo pipefail

: "${JOBS:?set JOBS to the jobs file (.jsonl or .toml)}"
: "${OUT:?set OUT to the output folder}"
: "${SLURM_ARRAY_TASK_ID:?submit this script as an array job (sbatch --array=0-15)}"
SHADELAB="${SHADELAB:-shadelab}"
SHARDS="${SHARDS:-$SLURM_ARRAY_TASK_COUNT}"
WORKERS="${WORKERS:-${SLURM_CPUS_PER_TASK:-1}}"

# Exit status 0: every job of the shard rendered or skipped; 3: some job failed (the task shows
# as FAILED, and its lines in OUT/report.jsonl say which and why); 2: bad settings.
exec "$SHADELAB" batch "$JOBS" -o "$OUT" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" \
    --workers "$WORKERS"
