#!/usr/bin/env bash
# The sample-efficiency experiments of docs/results/sample-efficiency (issue 18): three
# optimizers at one budget in evaluations, repeated with seeds; then each run's held-out learning
# curve (5 points per run, 100 worlds of the paper's and of the calibrated test set, seed 0) and
# the held-out test of every run's chosen controller (after validation racing).
#   slope      slope / gyro, seeds 1-3, about 1,200 evaluations of 4 episodes (~60 min on 2 cores):
#              ARS with and without normalized inputs, sep-CMA-ES, the 16-particle PSO
#   heightmap  height map / gyro+phase, seeds 1-2, about 600 evaluations of 6 episodes (~40 min)
# Resumable: run it again and it goes on where it stopped (training runs resume from their
# checkpoints, curve points already measured are kept).
#
#   cargo build --release -p orchestrate && docs/results/sample-efficiency/run.sh slope [OUT]
set -euo pipefail
bin=${ORCHESTRATE:-./target/release/orchestrate}
experiment=${1:?usage: run.sh slope|heightmap [OUT]}
out=${2:-runs/sample-efficiency/$experiment}
mkdir -p "$out"

train() { # NAME ARGS...
  local dir=$out/$1; shift
  if [ -f "$dir/best_params.json" ]; then return; fi
  if [ -d "$dir" ]; then
    "$bin" --pso --resume "$dir" --controller native
  else
    "$bin" --pso --controller native "$@" --out "$dir"
  fi
}

case $experiment in
  slope)
    for s in 1 2 3; do
      set -- --experiment slope --sensor gyro --seed $s
      train ars-s$s "$@" --optimizer ars --iterations 37                  # 37 x 32 = 1,184 evaluations
      train ars-norm-s$s "$@" --optimizer ars --iterations 37 --normalize-inputs
      train cma-s$s "$@" --optimizer sep-cma-es --iterations 52           # 52 x 23 = 1,196 (+4 racing)
      train pso-s$s "$@" --optimizer pso --particles 16 --iterations 39   # 16 + 38 x 32 = 1,232
    done ;;
  heightmap)
    for s in 1 2; do
      set -- --experiment heightmap --sensor gyro+phase --seed $s
      train ars-s$s "$@" --optimizer ars --iterations 19                  # 19 x 32 = 608 evaluations
      train cma-s$s "$@" --optimizer sep-cma-es --iterations 27           # 27 x 23 = 621
      train pso-s$s "$@" --optimizer pso --particles 16 --iterations 19   # 16 + 18 x 32 = 592
    done ;;
  *) echo "unknown experiment $experiment: slope or heightmap" >&2; exit 2 ;;
esac

shopt -s nullglob
runs=("$out"/ars-s? "$out"/ars-norm-s? "$out"/cma-s? "$out"/pso-s?)
for set in paper calibrated; do
  "$bin" curve "${runs[@]}" --points 5 --worlds 100 --seed 0 --set $set --controller native \
    --out "$out/curve-$set" --title "$experiment, held-out $set set (100 worlds)"
  for r in "${runs[@]}"; do
    [ -f "$r/gen-$set/generalization.csv" ] ||
      "$bin" generalize "$r/best_params.json" --worlds 100 --set $set --controller native --out "$r/gen-$set"
  done
done
