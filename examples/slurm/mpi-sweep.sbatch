#!/bin/bash
# A vibrogas sweep (or `paper --full`, `atlas`) under Slurm as one hybrid MPI x OpenMP job
# (docs/cluster.md): 8 ranks per node, 4 OpenMP threads per rank bound to their cores; rank 0
# hands out the cases, the others run them. Submit with
#   sbatch examples/slurm/mpi-sweep.sbatch
# and submit it again after a time limit: the job resumes where it stopped.
#SBATCH --job-name=vibrogas-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
# SIGTERM two minutes before the limit: every running case writes its checkpoint.
#SBATCH --signal=TERM@120
set -euo pipefail
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PLACES=cores OMP_PROC_BIND=close   # each rank's threads on its own cores
out=${OUT:-sweep_a0.90_xi1.022}
args=(sweep --engine dsmc --alpha 0.90 --xi 1.0221 --delta 2.0:3.2:0.1 --seeds 8
      --until-steady --case-dirs -o "$out")
# A second submission continues the same sweep: finished cases are read back.
[[ -f $out/run.json && ! -f $out/delta_c.json ]] && args+=(--resume)
srun --cpu-bind=cores vibrogas "${args[@]}"
