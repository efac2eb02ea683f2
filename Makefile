# Two entry points on a fresh Debian machine: `make run` (the main job) and `make test` (all tests).
# Each installs what it needs: Debian packages with apt-get, Python tools into .venv.

SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
CARGO ?= cargo
DEBIAN_PACKAGES := libode-dev libclang-dev pkg-config python3-venv python3-pip build-essential chromium libopenmpi-dev openmpi-bin
FMU := target/fmu/CpgFeedbackController.fmu
PLANT_FMU := target/fmu/OncillaPlant.fmu
SSP := target/ssp/OncillaClosedLoop.ssp
# The SSP's controller: the learned slope controller (gyro) of the reference campaign.
SSP_CONTROLLER := docs/results/reference/runs/slope-gyro-r0/best_params.json

.PHONY: run test deps system-deps venv web fmu mujoco-fmu ssp fmu-demo rust-test python-test lint bench bench-mpi clean reproduce fuzz

## Install the Debian packages the build needs (skipped when all are present).
system-deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

## The Python venv with the third-party FMI tools and test libraries.
$(VENV)/.installed: tests/python/requirements.txt
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r tests/python/requirements.txt
	touch $@

venv: system-deps $(VENV)/.installed

deps: system-deps venv

## three.js for the 3-D replay (`orchestrate evaluate --replay`): `npm ci` installs the version
## pinned in replay/web/package-lock.json from the npm registry into node_modules (not
## committed); replay/build.rs embeds it into the binary, so pages and binary need no network.
WEB := replay/web
$(WEB)/node_modules/.package-lock.json: $(WEB)/package.json $(WEB)/package-lock.json
	@command -v npm >/dev/null || { echo "npm is missing: install Node.js (Debian: apt-get install nodejs npm)"; exit 1; }
	cd $(WEB) && npm ci --no-audit --no-fund
	touch $@

web: $(WEB)/node_modules/.package-lock.json

## Build both FMU binaries (the controller and the plant), package them into target/fmu/, and
## build the Rust helpers the Python tests call.
fmu: system-deps
	$(CARGO) build --release -p fmu -p plant-fmu -p plant-fmu-binary --lib --bins --examples
	./target/release/package --out $(FMU)
	./target/release/package-plant --out $(PLANT_FMU)

## The MuJoCo plant as an FMU (plant-fmu/mujoco: the plant FMU's variable table and FMI layer
## over the MuJoCo plant of physics-mujoco), libmujoco shipped beside its binary. Its own target,
## not part of `fmu`, so that `make run` and `make fmu` need no Python venv (the build takes
## MuJoCo's headers and library from the venv's mujoco wheel).
MUJOCO_FMU := target/fmu/OncillaMujoco.fmu
mujoco-fmu: system-deps venv
	$(CARGO) build --release -p plant-mujoco-fmu -p plant-mujoco-fmu-binary --lib --bins
	./target/release/package-mujoco-plant --out $(MUJOCO_FMU)

## The closed loop as an SSP archive (ssp/SystemStructure.ssd with both FMUs and the plant's
## parameter bindings ssp/plant.ssv), for fmpy, fmucontainer, libcosim or any SSP 1.0 tool.
ssp: fmu
	rm -rf target/ssp/stage && mkdir -p target/ssp/stage/resources
	./target/release/package --params $(SSP_CONTROLLER) --out target/ssp/stage/resources/CpgFeedbackController.fmu
	cp $(PLANT_FMU) ssp/plant.ssv target/ssp/stage/resources/
	cp ssp/SystemStructure.ssd target/ssp/stage/
	rm -f $(SSP) && cd target/ssp/stage && python3 -m zipfile -c ../$(notdir $(SSP)) SystemStructure.ssd resources
	@echo "wrote $(SSP)"

## Open MPI refuses to start as root unless told twice (CI runs as root); nothing else changes.
MPI_ENV := OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

## The workspace's tests with the `mpi` feature, which adds the multi-rank tests
## (orchestrate/tests/mpi.rs, under mpirun --oversubscribe), and the `mujoco` feature, which
## adds the MuJoCo plant (physics-mujoco, built from the venv's mujoco wheel; `--plant mujoco`).
## In the release profile, so the tests reuse the dependencies `make fmu` compiled and the
## binaries the Python tests run instead of building the workspace a second time (plain
## `cargo test` works as well, without the venv: it skips the MuJoCo crates).
RUST_FEATURES := orchestrate/mpi,orchestrate/mujoco
rust-test: system-deps venv web fmu mujoco-fmu
	$(MPI_ENV) $(CARGO) test --release --workspace --features $(RUST_FEATURES)
	$(CARGO) run --release -q -p cosim --example closed_loop -- --fmu $(FMU) --plant-fmu $(PLANT_FMU) --params $(SSP_CONTROLLER)

python-test: venv web fmu mujoco-fmu
	$(CARGO) build --release -p orchestrate -p experiments --bin orchestrate --example plant_fmu_parameters
	$(PY) -m pytest -q -n auto --dist loadfile tests/python

lint: system-deps venv web
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --features $(RUST_FEATURES) -- -D warnings

test: deps lint rust-test python-test

## 10,000 seeded random FMI call sequences per FMU (the controller, the ODE and the MuJoCo
## plant; tests/python/fmi_fuzz.py, batches in child processes, 30 s per call): crashes, hangs,
## non-finite outputs after an accepted step and accepted steps; fails unless the first three
## are 0 and half the sequences step (make test runs 1,000 per FMU). FUZZ_SEED picks another set of sequences.
FUZZ_SEED ?= 1
fuzz: venv fmu mujoco-fmu
	$(PY) tests/python/fmi_fuzz.py $(PLANT_FMU) $(MUJOCO_FMU) $(FMU) --sequences 10000 --seed $(FUZZ_SEED) --jobs 2 --json runs/fuzz-$(FUZZ_SEED).json

## Speed: the FMU's step (fmu crate), then the co-simulation (episodes/s, simulated s per wall s,
## 1 and 2 workers, FMU vs native controller, plant FMU vs in-process plant), then the closed
## loop of ssp/ in libcosim, fmucontainer and fmpy (report only).
bench: venv web fmu
	./target/release/examples/bench_step
	$(CARGO) build --release -p orchestrate -p experiments --bin orchestrate --example plant_fmu_parameters
	./target/release/orchestrate bench --episodes 16 --seconds 5 --rounds 3
	$(PY) tests/python/bench_masters.py 5 2>/dev/null

## The MPI layer's figures (docs/cluster/bench-mpi.sh): threads only, 1 rank x 2 threads,
## 2 ranks x 1 thread, in one sitting; the summary ends with the cluster model of the campaign.
bench-mpi: web fmu
	$(CARGO) build --release -p orchestrate --features mpi
	$(MPI_ENV) bash docs/cluster/bench-mpi.sh ./target/release/orchestrate runs/bench-mpi.json

## The main job: a small training of the paper's slope experiment (ARS over the controller FMU
## in the ODE plant: 19 iterations of 16 antithetic pairs = 608 evaluations, 4 new random slopes
## per iteration, the slope preset's network of 2 hidden neurons; 3.5 minutes on 2 cores),
## then its held-out test on 100 new 5 m slopes against the open loop; prints where the results
## are. At this budget ARS with the small network is the winner (docs/results/sample-efficiency,
## slope-hidden: 87 % of the held-out slopes over 3 seeds, 88 % over 5; 4 neurons 79 %, the PSO 65 %).
## Other searches: make run RUN_OPTIMIZER=pso RUN_PARTICLES=100 RUN_ITERATIONS=300 (the paper's
## scale); RUN_ARGS adds other training flags, e.g. RUN_ARGS="--controller native".
RUN_OPTIMIZER ?= ars
RUN_ITERATIONS ?= 19
RUN_PARTICLES ?= 20
RUN_ARGS ?=
RUN_SEARCH = --optimizer $(RUN_OPTIMIZER) --iterations $(RUN_ITERATIONS) $(if $(filter pso,$(RUN_OPTIMIZER)),--particles $(RUN_PARTICLES))
run: system-deps web fmu
	$(CARGO) build --release -p orchestrate
	@dir=runs/make-run-$$(date -u +%Y%m%d-%H%M%S); \
	./target/release/orchestrate --pso --experiment slope --sensor gyro $(RUN_SEARCH) --seed 1 --fmu $(FMU) --out $$dir $(RUN_ARGS) && \
	./target/release/orchestrate generalize $$dir/best_params.json --experiment slope --fmu $(FMU) --out $$dir/generalize && \
	echo && echo "results in $$dir: summary.txt, history.csv, fitness.svg, best_params.json (package it: ./target/release/package --params $$dir/best_params.json --out X.fmu), generalize/"

## The paper's experiments as one campaign (campaigns/small.toml: every terrain, sensor and
## figure at a small scale, under 30 minutes on 2 cores), with REPORT.md and its figures.
## CAMPAIGN=campaigns/reference.toml is the checked-in report's; a stopped campaign continues
## with ./target/release/orchestrate reproduce --resume DIR.
CAMPAIGN ?= campaigns/small.toml
reproduce: system-deps web fmu
	$(CARGO) build --release -p orchestrate
	@dir=runs/reproduce-$$(basename $(CAMPAIGN) .toml)-$$(date -u +%Y%m%d-%H%M%S); \
	./target/release/orchestrate reproduce --campaign $(CAMPAIGN) --fmu $(FMU) --out $$dir && \
	echo "report: $$dir/REPORT.md"

## The controller FMU alone in fmpy for 10 s (CSV and plot of its outputs).
fmu-demo: venv fmu
	$(PY) tests/python/run_fmu.py $(FMU) runs/fmu-demo

clean:
	$(CARGO) clean
	rm -rf $(VENV) runs
