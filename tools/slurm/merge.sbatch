#!/bin/bash
#SBATCH --job-name=dgap-merge
#SBATCH --cpus-per-task=1
# Merges the shards of bench_array.sbatch into OUT_DIR/all, failing (and naming them) when an
# episode of the manifest OUT_DIR/plan (dgap bench --plan) is missing or ended in an error:
#   sbatch --dependency=afterany:<array job id> merge.sbatch OUT_DIR
set -euo pipefail
out=$1
exec "${DGAP:-dgap}" merge --expect "$out/plan" "$out/all" "$out"/shard_*
