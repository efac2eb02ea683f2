#!/usr/bin/env bash
# The MPI layer's figures in one sitting: the same slope swarm evaluated on threads only,
# on 1 rank x 2 threads and on 2 ranks x 1 thread. Each run adds its record to the JSON file
# and prints the summary of all records there (the last one is the full table, with the MPI
# overhead, dynamic vs static efficiency and the model of the paper's campaign on a cluster).
#
#   bash docs/cluster/bench-mpi.sh [ORCHESTRATE] [RECORDS.json] [PARTICLES] [ROUNDS]
#
# ORCHESTRATE must be built with `--features mpi` (make bench-mpi does it).
set -euo pipefail
bin=${1:-./target/release/orchestrate}
out=${2:-runs/bench-mpi.json}
particles=${3:-40}
rounds=${4:-3}
mkdir -p "$(dirname "$out")"
rm -f "$out"
common=(bench --mpi --particles "$particles" --rounds "$rounds" --out "$out")
"$bin" "${common[@]}" --workers 2 > /dev/null
# mpirun binds each of up to 2 ranks to one core by default: a rank of 2 threads would run both
# on one core. Unbound, every layout has the same 2 cores.
mpirun -n 1 --oversubscribe --bind-to none "$bin" "${common[@]}" --workers 2 > /dev/null
mpirun -n 2 --oversubscribe --bind-to none "$bin" "${common[@]}" --workers 1
