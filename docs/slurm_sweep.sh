#!/bin/bash
# A ΔP_c table on a SLURM cluster: `pcrit sweep` on MPI (a build with -DPCRIT_WITH_MPI=ON, which
# ./scripts/setup.sh makes). Rank 0 hands the grid's points out, longest expected first, and alone
# writes the SQLite database; every rank, rank 0 included, computes one point at a time in a
# forked child. Submit with `sbatch docs/slurm_sweep.sh`; submit it again after a time limit or a
# failed node and only the points missing from the database are computed.
#
# One rank per core (below), or one rank per socket with OpenMP threads inside it
# (e.g. --ntasks-per-node=2 --cpus-per-task=16 on two 16-core sockets): ranks × threads = cores.
#SBATCH --job-name=pcrit-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
#SBATCH --output=pcrit-sweep-%j.log
set -euo pipefail
threads=${SLURM_CPUS_PER_TASK:-1}
export OMP_NUM_THREADS=$threads OMP_PROC_BIND=close OMP_PLACES=cores
# Only rank 0 opens the database: keep it on a disk that rank 0's node sees reliably (SQLite's WAL
# journal wants a local or a well-behaved shared file system, not NFS).
db=${PCRIT_DB:-$SLURM_SUBMIT_DIR/static_threshold_table.sqlite}
# srun starts the ranks where Open MPI was built with SLURM/PMIx support; otherwise use
# `mpirun -np $SLURM_NTASKS --map-by ppr:$SLURM_NTASKS_PER_NODE:node:pe=$threads` in its place.
srun --cpu-bind=cores build/pcrit sweep --config data/scenes/wu2015.toml \
  --method quasi-static --equilibrium-solver lbfgs --d-over-r0 0.15 --dp-step-pa 2 --tol 1e-3 \
  --grid "t_um=2.5:4.2:0.17 w_um=1.5:3.4:0.19 kappa_j=0,2e-19,1e-18,5e-18" \
  --threads "$threads" --db "$db" --csv static_threshold_table.csv --json static_threshold_table.json
