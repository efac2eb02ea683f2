#!/usr/bin/env bash
# Issue 21's calibration and transfer measurements (docs/results/mujoco-transfer/README.md): the
# open loop on flat ground in ODE and MuJoCo, held-out tests of ODE-trained controllers in both
# engines, and a controller trained in MuJoCo tested in both. About 15 minutes on 2 cores.
# Resumable: finished pieces are kept.
#
#   make venv fmu && cargo build --release -p orchestrate --features mujoco
#   docs/results/mujoco-transfer/run.sh [OUT]
set -euo pipefail
bin=${ORCHESTRATE:-./target/release/orchestrate}
here=$(dirname "$0")
out=${1:-runs/mujoco-transfer}
py=${PYTHON:-.venv/bin/python}
mkdir -p "$out/test"
engines=(native mujoco) # --plant: ODE in process, the same robot in MuJoCo

# The open loop: the controller FMU's own parameter file (all weights zero).
open=$out/open-loop.json
[ -f "$open" ] || unzip -p target/fmu/CpgFeedbackController.fmu resources/controller.json > "$open"

# 1. The open loop on flat ground, 20 s: speed, duty factor, heading drift per engine.
for e in "${engines[@]}"; do
  [ -f "$out/flat-$e.csv" ] ||
    "$bin" evaluate "$open" --experiment flat --world flat:100 --config "$here/long-episode.toml" \
      --plant $e --controller native --csv "$out/flat-$e.csv" > "$out/flat-$e.txt"
done
"$py" "$here/gait.py" "$out"/flat-native.csv "$out"/flat-mujoco.csv > "$out/gait.md"

# 2. A controller trained in MuJoCo: ARS on slope / gyro, the sample-efficiency runs' settings.
mj=$out/train-mujoco-ars-s1
#    The paper's 12 hidden neurons, as the ODE runs it is compared with (the slope preset's smaller network came later).
#    A stopped run writes best_params.json too: only a finished run's summary says "finished".
if ! grep -qs '^status: *finished' "$mj/summary.txt"; then
  if [ -d "$mj" ]; then "$bin" --pso --resume "$mj" --controller native --plant mujoco
  else "$bin" --pso --experiment slope --sensor gyro --seed 1 --optimizer ars --iterations 37 \
         --config campaigns/paper-network.toml --controller native --plant mujoco --out "$mj"; fi
fi

# 3. Held-out tests (100 worlds of the paper's test set, seed 0) in both engines.
#    NAME PARAMS EXPERIMENT
controllers=(
  "ode-ars-slope-s1 docs/results/sample-efficiency/slope/runs/ars-s1/best_params.json slope"
  "ode-ars-slope-s2 docs/results/sample-efficiency/slope/runs/ars-s2/best_params.json slope"
  "ode-ars-slope-s3 docs/results/sample-efficiency/slope/runs/ars-s3/best_params.json slope"
  "mujoco-ars-slope-s1 $mj/best_params.json slope"
  "ode-pso-heightmap-gyro+phase-r0 docs/results/inputs/runs/heightmap-gyro+phase-r0/best_params.json heightmap"
  "ode-pso-heightmap-gyro+phase-r2 docs/results/inputs/runs/heightmap-gyro+phase-r2/best_params.json heightmap"
)
for c in "${controllers[@]}"; do
  read -r name params experiment <<< "$c"
  for e in "${engines[@]}"; do
    g=$out/test/$name-$e
    [ -f "$g/summary.txt" ] && continue
    "$bin" generalize "$params" --experiment $experiment --worlds 100 --seed 0 --plant $e \
      --controller native --out "$g" > "$g.txt"
    mv "$g.txt" "$g/summary.txt"
  done
done

# transfer.csv: one row per controller and engine, from what generalize printed
{
  echo "controller,engine,success_m,success_closed_pct,success_open_pct,closed_at_least_open_pct,closed_better_pct,distance_change_pct"
  for c in "${controllers[@]}"; do
    read -r name _ _ <<< "$c"
    for e in "${engines[@]}"; do
      awk -v name="$name" -v e=$e '
        /^success at/ && !s { s = 1; split($0, a, /success at | m: closed loop | %, open loop | % \(/); m = a[2]; c = a[3]; o = a[4] }
        /^closed loop >= open loop/ { split($0, b, /in | % of| better in | %$/); ge = b[2]; bt = b[4] }
        /^distance:/ { match($0, /\([-+0-9.]+ %\)/); d = substr($0, RSTART + 1, RLENGTH - 4) }
        END { printf "%s,%s,%s,%s,%s,%s,%s,%s\n", name, (e == "native" ? "ode" : e), m, c, o, ge, bt, d }
      ' "$out/test/$name-$e/summary.txt"
    done
  done
} > "$out/transfer.csv"
echo "wrote $out/transfer.csv and $out/gait.md"
