#!/bin/bash
#SBATCH --job-name=dgap-bench
#SBATCH --array=1-8
#SBATCH --cpus-per-task=2
#SBATCH --requeue
# One shard of a dgap bench batch per array task (0- or 1-based arrays both work):
#   sbatch [--array=1-N] bench_array.sbatch OUT_DIR [dgap bench options...]
# Each task writes OUT_DIR/shard_<task id>; -j follows --cpus-per-task; a requeued or re-run
# task continues where it stopped (--resume also starts an empty folder).
set -euo pipefail
out=$1
shift
exec "${DGAP:-dgap}" bench --shard auto --resume --out "$out/shard_${SLURM_ARRAY_TASK_ID}" "$@"
