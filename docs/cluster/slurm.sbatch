#!/bin/bash
# The paper's campaign (or one training run) across the nodes of a SLURM job.
#
# Build once, on a node with the same CPU and libraries as the compute nodes:
#   make deps && cargo build --release -p orchestrate --features mpi && make fmu
# and keep the binary and target/fmu/CpgFeedbackController.fmu on a file system every node
# sees (rank 0 refuses to start if a rank runs another build or another FMU).
#
# One node:      sbatch --nodes=1 --ntasks-per-node=1 --cpus-per-task=64 docs/cluster/slurm.sbatch
# Several nodes: sbatch --nodes=8 --ntasks-per-node=1 --cpus-per-task=64 docs/cluster/slurm.sbatch
# (one rank per node, one worker thread per core; --ntasks-per-node=4 --cpus-per-task=16
# works too: each rank takes --workers threads, or its share of the node's cores.)
#
#SBATCH --job-name=cpg-campaign
#SBATCH --time=12:00:00
#SBATCH --nodes=8
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=64
# SIGTERM to every rank 10 minutes before the time limit: the run stops after the current
# iteration's checkpoint, and the next job continues it with --resume.
#SBATCH --signal=TERM@600
#SBATCH --output=%x-%j.out

set -euo pipefail
BIN=${BIN:-./target/release/orchestrate}
FMU=${FMU:-target/fmu/CpgFeedbackController.fmu}
DIR=${DIR:-runs/campaign-paper}
WORKERS=${SLURM_CPUS_PER_TASK:-1}

if [ -f "$DIR/campaign.toml" ]; then
  what=(reproduce --resume "$DIR")
else
  what=(reproduce --campaign campaigns/paper.toml --out "$DIR")
fi
# All runs side by side: a 100-particle swarm alone keeps at most 200 cores busy (see
# docs/cluster/README.md); the campaign's runs together keep hundreds.
what+=(--runs-at-once 18)
# srun starts the ranks itself (PMIx) and delivers SIGTERM to each of them. With mpirun
# instead, send SIGUSR1 to mpirun to stop cleanly: it forwards that one to every rank, while
# on SIGTERM it ends the job within a second (the last checkpoint is intact either way).
srun --mpi=pmix "$BIN" "${what[@]}" --fmu "$FMU" --workers "$WORKERS"
