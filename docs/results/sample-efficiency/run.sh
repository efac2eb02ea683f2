#!/usr/bin/env bash
# The sample-efficiency experiments of docs/results/sample-efficiency (issue 18): three
# optimizers at one budget in evaluations, repeated with seeds; then the held-out test of every
# run's chosen controller (after validation racing; 100 worlds of the paper's test set, seed 0)
# and, on slope / gyro, also of the calibrated test set and each run's held-out learning curve
# (5 points per run).
#   slope      slope / gyro, seeds 1-3, about 1,200 evaluations of 4 episodes (~60 min on 2 cores):
#              ARS with and without normalized inputs, sep-CMA-ES, the 16-particle PSO
#   heightmap  height map / gyro+phase, seeds 1-3, about 600 evaluations of 6 episodes (~45 min),
#              on the 2 m training course the preset had then (campaigns/heightmap-2m.toml)
#   heightmap-course  the same with sep-CMA-ES on the preset's 2.9 m course, seeds 1-5 (~40 min)
#   heightmap-heights  heightmap-course trained on the test's heights, 4-6 cm, not 4-7 (~25 min)
#   heightmap-angles  heightmap-course trained with beta_P = beta_R = 3 in Eq. (20)-(21), not 1
#              (heightmap-angles3.toml; ~25 min)
#   heightmap-draws  heightmap-course on 9 maps per evaluation, not 6, for 18 iterations, not 27:
#              the same 3,900 episodes (heightmap-draws.toml; ~25 min)
#   heightmap-validation  heightmap-course, its validation race on the test's heights (4-6 cm),
#              seeds 1-5 (heightmap-validation.toml; ~40 min)
#   heightmap-long  heightmap-course at 52 iterations, about 1,260 evaluations, seeds 1-5 (~75 min)
#   heightmap-population  heightmap-long's budget with a sep-CMA-ES population of 44, not 22, for
#              26 iterations, not 52 (heightmap-pop44.toml), seeds 1-3 (~45 min)
#   heightmap-race  heightmap-long with the validation race on 80 worlds (validation80.toml), and
#              on 80 worlds of 16 candidates (candidates16.toml over it), seeds 1-5 (~150 min fresh;
#              5 min per run when heightmap-long's are resumed with the file)
#   slope-bonus  slope / gyro, ARS as in `slope` with a finish bonus of 2.5 m (finish-bonus.toml;
#              ~20 min)
#   flat       flat / gyro, seeds 1-3, about 600 evaluations of 2 episodes (~25 min)
#   camera     slope / camera, about 1,200 evaluations of 4 episodes: ARS seeds 1-3, sep-CMA-ES
#              and the PSO seed 1 (~60 min)
#   camera-hidden  camera's ARS with the slope preset's 2 hidden neurons, seeds 1-3 (~80 min)
#   make-run-bonus  make-run's PSO with slope-bonus's finish bonus (~12 min)
#   make-run   slope / gyro at make run's budget, about 610 evaluations: ARS and make run's
#              20-particle PSO, seeds 1-3 (~25 min)
#   slope, slope-bonus, camera, make-run and make-run-bonus train the paper's network of 12
#   hidden neurons (campaigns/paper-network.toml), the slope preset's when they were made;
#   smaller networks (hidden4.toml, hidden2.toml; the preset's is experiments::config::SLOPE_HIDDEN):
#   slope-network  ARS as in slope with 4 hidden neurons (~35 min)
#   make-run-network  ARS and the PSO as in make-run with 4 hidden neurons (~30 min)
#   slope-hidden  ARS with 2 hidden neurons at 13, 16, 19 and 37 iterations, with 4 at 13, and seeds 4-5
#              at 19 and 37 (~100 min)
#   slope-race  slope-hidden's 37-iteration runs with the validation race on 80 worlds
#              (validation80.toml), seeds 1-5 (~70 min fresh; 2 min per run resumed with the file)
#   slope-ars  ARS with 2 hidden neurons at 16 iterations with other step, noise and top settings,
#              8 directions at 32 iterations, 3 slopes per evaluation at 19 (~65 min)
#   slope-course  ARS as in slope-network, trained on the test's 5 m courses only (~35 min)
#   slope-start  ARS as in slope, seed 1, its input-to-hidden weights starting at random
#              ([start] input_weights_sd = 0.5; ~12 min)
#   slope-average  slope's ARS runs (trained as in slope where OUT lacks them), each also as
#              the mean of its recommendations from iteration 18 and from 28 (average.py)
# Resumable: run it again and it goes on where it stopped (training runs resume from their
# checkpoints, curve points and tests already measured are kept).
#
#   cargo build --release -p orchestrate && docs/results/sample-efficiency/run.sh slope [OUT]
set -euo pipefail
bin=${ORCHESTRATE:-./target/release/orchestrate}
experiments="slope|heightmap|heightmap-course|heightmap-heights|heightmap-angles|heightmap-draws|heightmap-validation|heightmap-long|heightmap-population|heightmap-race|slope-bonus|flat|camera|camera-hidden|make-run|make-run-bonus|slope-network|make-run-network|slope-hidden|slope-race|slope-ars|slope-course|slope-start|slope-average"
experiment=${1:?usage: run.sh $experiments [OUT]}
out=${2:-runs/sample-efficiency/$experiment}
mkdir -p "$out"

train() { # NAME ARGS...
  local dir=$out/$1; shift
  # A stopped run (Ctrl-C) writes best_params.json too; only a finished one's summary says so.
  if grep -qs '^status: *finished' "$dir/summary.txt"; then return; fi
  if [ -d "$dir" ]; then
    "$bin" --pso --resume "$dir" --controller native
  else
    "$bin" --pso --controller native "$@" --out "$dir"
  fi
}

# heightmap_runs NAME "SEEDS" ITERATIONS [ARGS...]: heightmap-course's runs NAME-sSEED (sep-CMA-ES
# on height map / gyro+phase, the preset's 2.9 m course), each with ARGS; tested on the paper's
# set only, without learning curves
heightmap_runs() {
  local name=$1 seeds=$2 iterations=$3 s; shift 3
  sets=paper; curves=no
  for s in $seeds; do
    train "$name-s$s" --experiment heightmap --sensor gyro+phase --seed "$s" --optimizer sep-cma-es \
      --iterations "$iterations" "$@"
  done
}

here=$(dirname "$0")
paper_network=campaigns/paper-network.toml
sets="calibrated paper"; curves=yes
case $experiment in
  slope)
    for s in 1 2 3; do
      set -- --experiment slope --sensor gyro --seed $s --config $paper_network
      train ars-s$s "$@" --optimizer ars --iterations 37                  # 37 x 32 = 1,184 evaluations
      train ars-norm-s$s "$@" --optimizer ars --iterations 37 --normalize-inputs
      train cma-s$s "$@" --optimizer sep-cma-es --iterations 52           # 52 x 23 = 1,196 (+4 racing)
      train pso-s$s "$@" --optimizer pso --particles 16 --iterations 39   # 16 + 38 x 32 = 1,232
    done ;;
  heightmap|flat)
    sensor=gyro+phase; [ $experiment = flat ] && sensor=gyro
    sets=paper; curves=no
    for s in 1 2 3; do
      set -- --experiment $experiment --sensor $sensor --seed $s
      [ $experiment = heightmap ] && set -- "$@" --config campaigns/heightmap-2m.toml
      train ars-s$s "$@" --optimizer ars --iterations 19                  # 19 x 32 = 608 evaluations
      train cma-s$s "$@" --optimizer sep-cma-es --iterations 27           # 27 x 23 = 621
      train pso-s$s "$@" --optimizer pso --particles 16 --iterations 19   # 16 + 18 x 32 = 592
    done ;;
  heightmap-course)  # sep-CMA-ES, as in heightmap, on the preset's course (the test's 2.9 m);
    # seeds 4-5 were trained after the preset was chosen on seeds 1-3
    heightmap_runs cma "1 2 3 4 5" 27 ;;
  heightmap-heights)  # heightmap-course trained (and validated) on the test's heights, 4-6 cm
    heightmap_runs cma-h46 "1 2 3" 27 --config "$here/heightmap-heights.toml" ;;
  heightmap-angles)  # heightmap-course with the angles weighing more in training (beta 3)
    heightmap_runs cma-b3 "1 2 3" 27 --config "$here/heightmap-angles3.toml" ;;
  heightmap-draws)  # heightmap-course's episodes on 9 maps per evaluation (18 x 24 x 9 = 3,888)
    heightmap_runs cma-d9 "1 2 3" 18 --config "$here/heightmap-draws.toml" ;;
  heightmap-validation)  # heightmap-course with validation worlds of the test's heights (the
    # training is heightmap-course's, step for step: only the race at the end differs)
    heightmap_runs cma-v46 "1 2 3 4 5" 27 --config "$here/heightmap-validation.toml" ;;
  heightmap-long)  # heightmap-course at about 1,260 evaluations (made by resuming its runs with
    # --iterations 52: nothing in sep-CMA-ES or the validation archive depends on the total)
    heightmap_runs cma "1 2 3 4 5" 52 ;;
  heightmap-population)  # heightmap-long's budget with twice sep-CMA-ES's population, half the iterations
    heightmap_runs cma-p44 "1 2 3" 26 --config "$here/heightmap-pop44.toml" ;;
  heightmap-race)  # heightmap-long with the validation race on 80 worlds, of 8 and of 16 candidates
    # (made by resuming heightmap-long's finished runs with the file as --config: the race runs
    # after training, on the run's archive, so a fresh run with the file is the same run)
    heightmap_runs cma-w80 "1 2 3 4 5" 52 --config "$here/validation80.toml"
    heightmap_runs cma-w80c16 "1 2 3 4 5" 52 --config "$here/validation80.toml" \
      --config "$here/candidates16.toml" ;;
  slope-bonus)  # ARS as in slope, its objective F + 2.5 m for every episode that finishes
    sets=paper; curves=no
    for s in 1 2 3; do
      train ars-bonus-s$s --experiment slope --sensor gyro --seed $s --optimizer ars --iterations 37 \
        --config "$here/finish-bonus.toml"
    done ;;
  make-run-bonus)  # make run's PSO as in make-run, with the finish bonus of slope-bonus
    sets=paper; curves=no
    for s in 1 2 3; do
      train pso-bonus-s$s --experiment slope --sensor gyro --seed $s --optimizer pso --particles 20 \
        --iterations 16 --config "$here/finish-bonus.toml"
    done ;;
  camera)
    sets=paper; curves=no
    for s in 1 2 3; do
      train ars-s$s --experiment slope --sensor camera --seed $s --optimizer ars --iterations 37 \
        --config $paper_network
    done
    set -- --experiment slope --sensor camera --seed 1 --config $paper_network
    train cma-s1 "$@" --optimizer sep-cma-es --iterations 52
    train pso-s1 "$@" --optimizer pso --particles 16 --iterations 39 ;;
  camera-hidden)  # camera's ARS with the preset's network (2 hidden neurons, not the paper's 12)
    sets=paper; curves=no
    for s in 1 2 3; do
      train ars-h2-s$s --experiment slope --sensor camera --seed $s --optimizer ars --iterations 37
    done ;;
  make-run)  # make run's budget (about 610 evaluations of slope / gyro): ARS against its PSO
    sets=paper; curves=no
    for s in 1 2 3; do
      set -- --experiment slope --sensor gyro --seed $s --config $paper_network
      train ars-s$s "$@" --optimizer ars --iterations 19                  # 19 x 32 = 608
      train pso-s$s "$@" --optimizer pso --particles 20 --iterations 16   # 20 + 15 x 40 = 620
    done ;;
  slope-network)  # ARS as in slope, with 4 hidden neurons (130 parameters)
    sets=paper; curves=no
    for s in 1 2 3; do
      train ars-h4-s$s --experiment slope --sensor gyro --seed $s --optimizer ars --iterations 37 \
        --config "$here/hidden4.toml"
    done ;;
  make-run-network)  # make-run with 4 hidden neurons
    sets=paper; curves=no
    for s in 1 2 3; do
      set -- --experiment slope --sensor gyro --seed $s --config "$here/hidden4.toml"
      train ars-h4-s$s "$@" --optimizer ars --iterations 19
      train pso-h4-s$s "$@" --optimizer pso --particles 20 --iterations 16
    done ;;
  slope-hidden)  # ARS with 2 hidden neurons (68 parameters) at 13, 16, 19 and 37 iterations, and
    # with 4 at 13 (4 at 19 and 37: make-run-network, slope-network). The 37-iteration runs were
    # made by resuming the 19-iteration ones with --iterations 37 (ARS has no schedule and the
    # validation archive does not depend on the total: a fresh 37-iteration run is the same run).
    sets=paper; curves=no
    for s in 1 2 3 4 5; do  # seeds 4 and 5: make run's configuration and the 37-iteration one only
      set -- --experiment slope --sensor gyro --seed $s --optimizer ars
      if [ $s -le 3 ]; then
        train ars-h4-13-s$s "$@" --iterations 13 --config "$here/hidden4.toml"
        train ars-h2-13-s$s "$@" --iterations 13 --config "$here/hidden2.toml"
        train ars-h2-16-s$s "$@" --iterations 16 --config "$here/hidden2.toml"
      fi
      train ars-h2-19-s$s "$@" --iterations 19 --config "$here/hidden2.toml"
      train ars-h2-s$s "$@" --iterations 37 --config "$here/hidden2.toml"
    done ;;
  slope-race)  # slope-hidden's 37-iteration runs with the validation race on 80 worlds (made as
    # heightmap-race's, by resuming slope-hidden's finished runs with the file as --config)
    sets=paper; curves=no
    for s in 1 2 3 4 5; do
      train ars-h2-w80-s$s --experiment slope --sensor gyro --seed $s --optimizer ars --iterations 37 \
        --config "$here/hidden2.toml" --config "$here/validation80.toml"
    done ;;
  slope-ars)  # ARS's settings for the 2-neuron network at about make run's budget: each changes one
    # setting of slope-hidden's ars-h2-16 (512 evaluations, 2,048 episodes); 8 directions run 32
    # iterations for the same 512; 3 slopes per evaluation run 19 (608 evaluations, 1,824 episodes)
    sets=paper; curves=no
    for s in 1 2 3; do
      set -- --experiment slope --sensor gyro --seed $s --optimizer ars --config "$here/hidden2.toml"
      for setting in step10 step03 noise10 noise03 top4; do
        train ars-set-$setting-s$s "$@" --iterations 16 --config "$here/slope-ars/configs/$setting.toml"
      done
      train ars-set-dir8-s$s "$@" --iterations 32 --config "$here/slope-ars/configs/dir8.toml"
      train ars-set-draw3-s$s "$@" --iterations 19 --config "$here/slope-ars/configs/draw3.toml"
    done ;;
  slope-course)  # slope-network trained on the test's 5 m courses only
    sets=paper; curves=no
    for s in 1 2 3; do
      train ars-h4-course-s$s --experiment slope --sensor gyro --seed $s --optimizer ars \
        --iterations 37 --config "$here/slope-course.toml"
    done ;;
  slope-average)  # slope's ARS runs, and the mean of their recommendations over the last iterations
    sets=paper; curves=no
    for s in 1 2 3; do
      train ars-s$s --experiment slope --sensor gyro --seed $s --optimizer ars --iterations 37 \
        --config $paper_network
      for first in 18 28; do
        avg=$out/ars-avg$first-s$s
        [ -f "$avg/best_params.json" ] && continue
        mkdir -p "$avg"
        python3 "$here/average.py" "$out/ars-s$s" $first "$avg/best_params.json"
      done
    done ;;
  slope-start)  # slope's ARS, seed 1, from random input-to-hidden weights
    sets=paper; curves=no
    train ars-start-s1 --experiment slope --sensor gyro --seed 1 --optimizer ars --iterations 37 \
      --config "$here/random-start.toml" ;;
  *) echo "unknown experiment $experiment: run.sh $experiments [OUT]" >&2; exit 2 ;;
esac

# Every run's name pattern and its learner in chosen.csv, in the order chosen.csv lists them; {}
# in a learner is what the pattern's wildcard matched (a setting, an iteration, a beta).
learners='ars-s?            ars
ars-norm-s?       ars + normalized inputs
ars-bonus-s?      ars + finish bonus
ars-h4-s?         ars + 4 hidden
ars-h4-course-s?  ars + 4 hidden + 5 m course
ars-h4-??-s?      ars + 4 hidden
ars-h2-??-s?      ars + 2 hidden
ars-h2-s?         ars + 2 hidden
ars-h2-w80-s?     ars + 2 hidden + 80 validation worlds
ars-set-*-s?      ars + 2 hidden + {}
ars-start-s?      ars + random start
ars-avg??-s?      ars + mean from iteration {}
cma-s?            sep-cma-es
cma-h46-s?        sep-cma-es + 4-6 cm training
cma-b?-s?         sep-cma-es + beta {}
cma-d9-s?         sep-cma-es + 9 maps per evaluation
cma-v46-s?        sep-cma-es + 4-6 cm validation
cma-p44-s?        sep-cma-es + population 44
cma-w80-s?        sep-cma-es + 80 validation worlds
cma-w80c16-s?     sep-cma-es + 80 validation worlds + 16 candidates
pso-s?            pso
pso-bonus-s?      pso + finish bonus
pso-h4-s?         pso + 4 hidden'
shopt -s nullglob
runs=(); learner=()
while read -r pattern label; do
  for r in "$out"/$pattern; do
    wildcard=$(basename "$r"); wildcard=${wildcard#"${pattern%%[?*]*}"}
    runs+=("$r"); learner+=("${label//\{\}/${wildcard%-s?}}")
  done
done <<< "$learners"
for set in $sets; do
  if [ $curves = yes ]; then
    "$bin" curve "${runs[@]}" --points 5 --worlds 100 --seed 0 --set $set --controller native \
      --out "$out/curve-$set" --title "$experiment, held-out $set set (100 worlds)"
  fi
  # the held-out test of each run's chosen controller; its printed figures kept beside it
  for r in "${runs[@]}"; do
    [ -f "$r/gen-$set/summary.txt" ] && continue
    "$bin" generalize "$r/best_params.json" --worlds 100 --set $set --controller native --out "$r/gen-$set" > "$r/gen-$set.txt"
    mv "$r/gen-$set.txt" "$r/gen-$set/summary.txt"
  done
done

# chosen.csv: those figures, one row per run and test set (read from what generalize printed)
{
  echo "run,optimizer,set,worlds,success_closed_pct,success_open_pct,closed_at_least_open_pct,closed_better_pct,distance_change_pct,speed_change_pct,pitch_change_pct,roll_change_pct"
  for i in "${!runs[@]}"; do
    r=${runs[$i]}
    for set in $sets; do
      awk -v run="$(basename "$r")" -v opt="${learner[$i]}" -v set=$set '
        /^success at/ && !s { s = 1; split($0, a, /closed loop | %, open loop | % \(| worlds/); c = a[2]; o = a[3]; n = a[4] }
        /^closed loop >= open loop/ { split($0, b, /in | % of| better in | %$/); ge = b[2]; bt = b[4] }
        /^distance:/ { match($0, /\([-+0-9.]+ %\)/); d = substr($0, RSTART + 1, RLENGTH - 4) }
        /^speed:/ { match($0, /\([-+0-9.]+ %\)/); v = substr($0, RSTART + 1, RLENGTH - 4) }
        /^mean \|pitch\|:/ { match($0, /\([-+0-9.]+ %\)/); p = substr($0, RSTART + 1, RLENGTH - 4) }
        /^mean \|roll\|:/ { match($0, /\([-+0-9.]+ %\)/); q = substr($0, RSTART + 1, RLENGTH - 4) }
        END { printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", run, opt, set, n, c, o, ge, bt, d, v, p, q }
      ' "$r/gen-$set/summary.txt"
    done
  done
} > "$out/chosen.csv"
echo "wrote $out/chosen.csv"
