#!/bin/bash
# `synvis batch` as a Slurm job array, one shard per array task (docs/guide/command-line.md,
# "`synvis batch`: time steps, shards, merging"). Submit from the directory the paths below are relative to (the tasks' working
# directory, where each writes its slurm-JOB_TASK.out), then merge the shards:
#   sbatch --wait synvis-array.sbatch
#   cat out/shard-*.jsonl | sort > all.jsonl    # the unsharded run's output, sorted the same way
# `--shard auto` takes the task's shard from SLURM_ARRAY_TASK_ID and the count from
# SLURM_ARRAY_TASK_COUNT, so the array must run 0 to N-1. Options given to sbatch override the
# lines below (`sbatch --array=0-3 --cpus-per-task=1 synvis-array.sbatch`), and the tasks see the
# submitting shell's environment, so these variables, set before sbatch, choose:
#   SYNVIS         the synvis binary (default: synvis on PATH)
#   SYNVIS_SCENE   the scene (default docs/scenes/patrol.json)
#   SYNVIS_FRAMES  its frames (default docs/scenes/patrol-frames.jsonl)
#   SYNVIS_OUT     the shards' directory (default out)
#SBATCH --job-name=synvis-batch
#SBATCH --array=0-7
#SBATCH --cpus-per-task=4
set -euo pipefail
task=${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch synvis-array.sbatch}
out=${SYNVIS_OUT:-out}
mkdir -p "$out"
exec "${SYNVIS:-synvis}" batch "${SYNVIS_SCENE:-docs/scenes/patrol.json}" \
    --frames "${SYNVIS_FRAMES:-docs/scenes/patrol-frames.jsonl}" --shard auto --seed 7 --no-timing \
    --output "$out/shard-$task.jsonl"
