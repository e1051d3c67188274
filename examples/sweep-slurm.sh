#!/bin/bash
# The tippe top's (alpha, gamma) phase diagram as a Slurm array job: 8 parts,
# each on 4 cores. Submit from the repository's folder:
#   mkdir -p parts && sbatch examples/sweep-slurm.sh
# then, when every part is done:
#   tt sweep merge parts/part-*.csv --output phase.csv --plot phase.svg
#SBATCH --job-name=tt-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --time=00:15:00
#SBATCH --output=parts/slurm-%A_%a.out
set -euo pipefail
TT=${TT:-tt}
"$TT" sweep \
  --grid alpha=0.05:0.6:100 --grid gamma=0.7:1.4:100 --rtol 1e-8 \
  --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --output "parts/part-$SLURM_ARRAY_TASK_ID.csv"
