#!/bin/bash
# One shard of an hri campaign or sweep per Slurm array task: runs
#   <hri> <campaign|sweep> ARGS... --shard TASK/N
# where TASK is SLURM_ARRAY_TASK_ID (1..N). ARGS must contain --out DIR on a folder every node
# sees; `hri <kind> merge DIR` afterwards gives the report. `hri campaign|sweep --slurm N`
# submits this script with `sbatch --wait` and merges; by hand:
#   sbatch --array=1-8 host/sim/campaign/hri-array.sbatch 8 "$PWD/build/release/bin/hri" \
#       sweep --vmax 0.2:1.2:6 --dmax 0.05:0.3:6 --runs 200 --threads 1 --out /shared/sweep
#   hri sweep merge /shared/sweep --report sweep.json --figures sweep-figures
# Partition, time limit, account: sbatch flags or SBATCH_* variables (SBATCH_PARTITION, ...).
#SBATCH --job-name=hri-shard
#SBATCH --ntasks=1
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N $0 N HRI campaign|sweep ARGS... --out DIR" >&2
  exit 2
fi
n=$1
shift
exec "$@" --shard "${SLURM_ARRAY_TASK_ID}/${n}"
