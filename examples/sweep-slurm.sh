#!/bin/bash
# The tippe top's (alpha, gamma) phase diagram as a Slurm array job: 8 parts,
# each on 4 cores. Submit from the repository's folder:
#   mkdir -p parts && sbatch examples/sweep-slurm.sh
# then, when every part is done:
#   tt sweep merge parts/part-*.csv --output phase.csv --plot phase.svg
#
# Array task I of N runs part I of N (--shard I/N), from SLURM_ARRAY_TASK_ID
# and SLURM_ARRAY_TASK_COUNT, which Slurm sets: the array must be numbered 1
# to N, and any N works (`sbatch --array=1-16 examples/sweep-slurm.sh`).
# Each part runs on SLURM_CPUS_PER_TASK threads (1 where it is not set) and
# writes parts/part-I.csv. Variables read from the environment (sbatch
# passes the submitting shell's on):
#   TT             the tt binary (default: tt, found on the PATH)
#   TT_SWEEP_ARGS  what is swept and how, split at white space (default:
#                  --grid alpha=0.05:0.6:100 --grid gamma=0.7:1.4:100 --rtol 1e-8)
# e.g. a small sweep of the same kind:
#   TT_SWEEP_ARGS="--grid alpha=0.1:0.5:4 --grid gamma=0.8:1.3:3 --t-end 2 --rtol 1e-8" sbatch --array=1-3 examples/sweep-slurm.sh
#SBATCH --job-name=tt-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --time=00:15:00
#SBATCH --output=parts/slurm-%A_%a.out
set -euo pipefail
TT=${TT:-tt}
: "${SLURM_ARRAY_TASK_ID:?is not set: submit this script with sbatch as an array job (--array=1-N), or set SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT}"
: "${SLURM_ARRAY_TASK_COUNT:?is not set: submit this script with sbatch as an array job (--array=1-N), or set it to N}"
read -r -a sweep_args <<< "${TT_SWEEP_ARGS:---grid alpha=0.05:0.6:100 --grid gamma=0.7:1.4:100 --rtol 1e-8}"
"$TT" sweep "${sweep_args[@]}" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --output "parts/part-$SLURM_ARRAY_TASK_ID.csv"
