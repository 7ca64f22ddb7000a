#!/bin/bash
# One shard of a poro sweep per task of a Slurm job array (docs/sweep.md, "Slurm job arrays").
#
#   sbatch --array=1-16 examples/sweeps/slurm-array.sh study.toml results
#
# Task K of the array 1-N runs `poro sweep study.toml --out results --shard K/N` on its
# allocated cores; when every task has finished, `poro sweep --merge results --out results`
# joins the shards into results/sweep.csv. A task cut off (time limit, lost node) resumes from
# its journal when submitted again, alone, with the shard count as a third argument:
#
#   sbatch --array=7 examples/sweeps/slurm-array.sh study.toml results 16
#
# PORO names the binary (default: poro on the PATH).
#SBATCH --job-name=poro-sweep
#SBATCH --array=1-16
#SBATCH --cpus-per-task=8
set -euo pipefail

sweep="${1:?usage: slurm-array.sh SWEEP.toml OUT [SHARDS]}"
out="${2:?usage: slurm-array.sh SWEEP.toml OUT [SHARDS]}"
shards="${3:-${SLURM_ARRAY_TASK_COUNT:?not a job array task: submit with sbatch --array=1-N}}"
shard="${SLURM_ARRAY_TASK_ID:?not a job array task: submit with sbatch --array=1-N}"

exec "${PORO:-poro}" sweep "$sweep" --out "$out" --shard "$shard/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
