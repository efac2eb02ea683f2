"""The `optim` crate's sep-CMA-ES against pycma's (`cma`, `CMA_diagonal=True`) at D = 30.

Both sides run the same algorithm from the same start at the same budget: Ros and Hansen's
separable CMA-ES with its default population (lambda = 4 + floor(3 ln 30) = 14), the mean
started at lower + 0.25 (upper - lower) in every dimension, sigma_0 = 0.2 of the box's width,
and 20,000 evaluations (whole iterations only, on both sides). Our example
(`optim/examples/optimizers.rs --json`) prints the noise-free value at the final mean of each
seed; pycma's counterpart is the value at its final mean (`result.xfavorite`). pycma handles
the box with its smooth boundary transformation, ours clamps: the optimum lies inside the box
on both functions, far from the bounds.

Rule: median over 5 seeds of our final value <= 10 x pycma's median + 1e-12. On Sphere both
end far below 1e-30, where the factor only says "as good"; on Rosenbrock (not separable, so
the diagonal model learns the valley slowly) both end in the valley at a value of order 10
and the factor allows for the spread of 5-run medians of a stochastic search. A wrong update
rule (a bad learning rate, a step size that does not adapt) ends orders of magnitude off on
Sphere and stalls on Rosenbrock.

The noisy case: Gaussian noise of spread 1 on Sphere, uncertainty handling on both sides (ours;
pycma's NoiseHandler with one evaluation per candidate, so it too only adapts sigma), both
counting the re-evaluations in the budget. Both end near f = 2-3 at the final mean (from 197),
where the noise floor of a 14-candidate ranking lies; the rule is a factor 3 on the medians,
wider than the noise-free one's purpose needs because the two re-evaluate different counts
(ours about 2 per iteration, pycma 1.5 + lambda / 20). Run pytest with -s to see the figures.
"""

import json
import subprocess

import cma
import numpy as np
import pytest

from test_pso_benchmarks import release_example

DIM, BUDGET, SEEDS = 30, 20_000, 5
TOLERANCE_RATIO, TOLERANCE_ABS = 10.0, 1e-12


def sphere(x):
    return float(np.sum(np.asarray(x) ** 2))


def rosenbrock(x):
    x = np.asarray(x)
    return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2))


FUNCTIONS = {"sphere": sphere, "rosenbrock": rosenbrock}


@pytest.fixture(scope="module")
def example_binary():
    return release_example("optimizers")


def ours(binary, function, noise=0.0):
    out = subprocess.run(
        [
            str(binary),
            "--json",
            "--optimizers", "sep-cma-es",
            "--functions", function,
            "--dim", str(DIM),
            "--budget", str(BUDGET),
            "--seeds", str(SEEDS),
            "--noise", str(noise),
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    return json.loads(out.stdout)


def theirs(function, mine, noise=0.0):
    f = FUNCTIONS[function]
    lower, upper = mine["lower"], mine["upper"]
    finals = []
    for seed in range(SEEDS):
        # pycma treats seed 0 as "draw a seed": start at 1.
        options = {
            "CMA_diagonal": True,
            "seed": seed + 1,
            "bounds": [lower, upper],
            "verbose": -9,
            # Only the budget stops a run, as on our side.
            "tolfun": 0,
            "tolx": 0,
            "tolfunhist": 0,
            "tolflatfitness": 10**9,
            "tolstagnation": 10**9,
            "tolconditioncov": 10**30,
        }
        es = cma.CMAEvolutionStrategy([mine["start"]] * DIM, mine["sigma"] * (upper - lower), options)
        rng = np.random.default_rng(seed)
        noisy = (lambda x: f(x) + noise * rng.standard_normal()) if noise > 0 else f
        handler = cma.NoiseHandler(es.N, maxevals=[1, 1, 1]) if noise > 0 else None
        while es.countevals + es.popsize * (2 if handler else 1) <= BUDGET:
            X = es.ask()
            values = [noisy(x) for x in X]
            es.tell(X, values)
            if handler is not None:
                es.sigma *= handler(X, values, noisy, es.ask)
                es.countevals += handler.evaluations_just_done
        finals.append(f(es.result.xfavorite))
    return finals


@pytest.mark.parametrize("function", sorted(FUNCTIONS))
def test_no_worse_than_pycmas_separable_cma_es(example_binary, function):
    mine = ours(example_binary, function)
    assert mine["dim"] == DIM and mine["budget"] == BUDGET and len(mine["final"]) == SEEDS
    assert all(BUDGET - 14 < e <= BUDGET for e in mine["evaluations"]), mine["evaluations"]
    # Real values of the function (its minimum is 0) that the search drove down from the start.
    start_value = FUNCTIONS[function]([mine["start"]] * DIM)
    assert all(0.0 <= v < 0.01 * start_value for v in mine["final"]), mine["final"]
    peer = theirs(function, mine)
    our_median, their_median = float(np.median(mine["final"])), float(np.median(peer))
    print(
        f"\n{function:10s} D={DIM} {BUDGET} evaluations: ours median {our_median:.4g} "
        f"(min {min(mine['final']):.4g}, max {max(mine['final']):.4g}) | pycma CMA_diagonal "
        f"median {their_median:.4g} (min {min(peer):.4g}, max {max(peer):.4g})"
    )
    assert our_median <= TOLERANCE_RATIO * their_median + TOLERANCE_ABS, (
        f"{function}: our median {our_median:.6g} is worse than pycma's {their_median:.6g} "
        "beyond the stated tolerance"
    )


def test_noisy_sphere_no_worse_than_pycma_with_its_noise_handler(example_binary):
    mine = ours(example_binary, "sphere", noise=1.0)
    peer = theirs("sphere", mine, noise=1.0)
    start_value = sphere([mine["start"]] * DIM)
    print(
        f"\nnoisy sphere (sd 1) D={DIM} {BUDGET} evaluations, f(final mean) from {start_value:.4g}: "
        f"ours (uncertainty handling) median {np.median(mine['final']):.4g} | "
        f"pycma CMA_diagonal + NoiseHandler median {np.median(peer):.4g}"
    )
    our_median, their_median = float(np.median(mine["final"])), float(np.median(peer))
    assert our_median < 0.05 * start_value
    assert our_median <= 3.0 * their_median, (
        f"noisy sphere: our median {our_median:.6g} vs pycma's {their_median:.6g}"
    )
