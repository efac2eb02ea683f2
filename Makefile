# Two entry points on a fresh Debian machine: `make run` (the main job) and `make test` (all tests).
# Each installs what it needs: Debian packages with apt-get, Python tools into .venv.

SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
CARGO ?= cargo
DEBIAN_PACKAGES := libode-dev libclang-dev pkg-config python3-venv python3-pip build-essential
FMU := target/fmu/CpgFeedbackController.fmu

.PHONY: run test deps system-deps venv fmu rust-test python-test lint bench clean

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

## Build the FMU binary, package it, and build the Rust helpers the Python tests call.
fmu: system-deps
	$(CARGO) build --release -p fmu --lib --bins --examples
	./target/release/package --out $(FMU)

rust-test: system-deps
	$(CARGO) test --workspace

python-test: venv fmu
	$(PY) -m pytest -q tests/python

lint: system-deps
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets -- -D warnings

test: deps lint rust-test python-test

bench: fmu
	./target/release/examples/bench_step

## The main job: package the FMU and simulate it in fmpy for 10 s.
run: venv fmu
	$(PY) tests/python/run_fmu.py $(FMU) runs/fmu-demo

clean:
	$(CARGO) clean
	rm -rf $(VENV) runs
