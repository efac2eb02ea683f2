#!/usr/bin/env python3
"""average.py RUN FIRST OUT: the mean of an ARS or sep-CMA-ES run's recommendations from
iteration FIRST on (RUN/best_history.json), written as a parameter file like RUN/best_params.json.
Polyak averaging of the iterates, measured in README.md ("Slope: what did not help")."""
import json
import sys

run, first, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
entries = json.load(open(f"{run}/best_history.json"))["entries"]
chosen = [e["position"] for e in entries if e["iteration"] >= first]
if not chosen:
    sys.exit(f"{run}: no recommendation from iteration {first} on")
mean = [sum(column) / len(chosen) for column in zip(*chosen)]
params = json.load(open(f"{run}/best_params.json"))
# The parameter vector is [W1, W2, then the six gains in the order of controller::Gains::NAMES].
gains = ["gamma", "coupling", "kappa_r", "kappa_phi", "kappa_o", "lambda"]
params["weights"] = mean[: -len(gains)]
params["gains"] = dict(zip(gains, mean[-len(gains):]))
json.dump(params, open(out, "w"), indent=1)
print(f"{out}: the mean of {len(chosen)} recommendations of {run}")
