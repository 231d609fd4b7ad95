#!/bin/bash
# The job-array alternative to one MPI job (docs/cluster.md): one array task per Delta value,
# each a one-Delta sweep on the threads of its node, in its own directory; no MPI needed.
# Collect after all tasks: put their case directories side by side and run the whole sweep with
# --resume there; it reads every finished case back (same options and seed give the same
# cases) and writes sweep.csv and delta_c.json:
#   sbatch examples/slurm/array-sweep.sbatch
#   mkdir -p sweep/all/cases && cp -r sweep/task_*/cases/* sweep/all/cases/
#   vibrogas sweep <the same options> --deltas 2.0,2.1,...,3.2 --resume -o sweep/all
#SBATCH --job-name=vibrogas-array
#SBATCH --array=0-12
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --signal=TERM@120
set -euo pipefail
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
deltas=(2.0 2.1 2.2 2.3 2.4 2.5 2.6 2.7 2.8 2.9 3.0 3.1 3.2)
d=${deltas[$SLURM_ARRAY_TASK_ID]}
out=${OUT:-sweep}   # all tasks share the case directories of one sweep
args=(sweep --engine dsmc --alpha 0.90 --xi 1.0221 --deltas "$d" --seeds 8 --until-steady
      --case-dirs -o "$out/task_$SLURM_ARRAY_TASK_ID")
[[ -f $out/task_$SLURM_ARRAY_TASK_ID/run.json ]] && args+=(--resume)
vibrogas "${args[@]}"
