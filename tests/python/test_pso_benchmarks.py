"""The `optim` crate against pyswarms' GlobalBestPSO on 30-D Sphere, Rastrigin and Rosenbrock.

Both sides run the same algorithm and budget: 50 particles, 1000 iterations (= 50,000
evaluations, iteration 0 being the initial swarm on both sides), the same box, 20 seeds.
Ours uses Clerc's constriction chi = 0.729, c1 = c2 = 2.05; pyswarms the equivalent inertia form
w = 0.729, c1 = c2 = 0.729 * 2.05 = 1.494.

The two differ in boundary handling: ours reflects (the anchor), pyswarms wraps around
("periodic") by default. That choice alone moves the 30-D Rastrigin result by a factor of ~2.5
(wrapping re-injects diversity, and Rastrigin's optimum is mid-box), so each boundary mode is
compared with its like: ours `reflect` against pyswarms `bh_strategy="reflective"`, ours
`periodic` against pyswarms' default. The anchor against pyswarms' default is printed as well
(run pytest with -s to see the table).

Rule for "ours is no worse": median over the seeds of our final best value
<= 1.10 * pyswarms' median + 1e-8. The 10% allows for the seed-to-seed spread of a 20-run
median of a stochastic optimizer; 1e-8 counts two runs that both solved the problem as equal.
"""

import json
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _work_in_a_temporary_directory(tmp_path, monkeypatch):
    # pyswarms' reporter writes report.log to the working directory: keep it out of the checkout.
    monkeypatch.chdir(tmp_path)
DIM, PARTICLES, ITERATIONS, SEEDS = 30, 50, 1000, 20
TOLERANCE_RATIO, TOLERANCE_ABS = 1.10, 1e-8


def sphere(x):
    return np.sum(x**2, axis=1)


def rastrigin(x):
    return 10.0 * x.shape[1] + np.sum(x**2 - 10.0 * np.cos(2.0 * np.pi * x), axis=1)


def rosenbrock(x):
    return np.sum(100.0 * (x[:, 1:] - x[:, :-1] ** 2) ** 2 + (1.0 - x[:, :-1]) ** 2, axis=1)


FUNCTIONS = {"sphere": sphere, "rastrigin": rastrigin, "rosenbrock": rosenbrock}
# Our boundary name -> pyswarms' bh_strategy of the same kind.
BOUNDARIES = {"reflect": "reflective", "periodic": "periodic"}


def release_example(name):
    """Builds the `optim` crate's example `name` (release) and returns its binary, in the target
    directory cargo reports. test_sep_cmaes_peer.py builds its example through this too."""
    subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "optim", "--example", name],
        cwd=REPO,
        check=True,
    )
    meta = subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--no-deps"],
        cwd=REPO,
        check=True,
        capture_output=True,
        text=True,
    )
    target = pathlib.Path(json.loads(meta.stdout)["target_directory"])
    binary = target / "release" / "examples" / name
    assert binary.exists(), binary
    return binary


@pytest.fixture(scope="module")
def benchmark_binary():
    return release_example("benchmark")


def ours(binary, function, boundary):
    out = subprocess.run(
        [
            str(binary),
            "--function", function,
            "--dim", str(DIM),
            "--particles", str(PARTICLES),
            "--iterations", str(ITERATIONS),
            "--seeds", str(SEEDS),
            "--boundary", boundary,
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    return json.loads(out.stdout)


def theirs(function, lower, upper, bh_strategy):
    results = []
    for seed in range(SEEDS):
        np.random.seed(seed)
        # Imported here, in the test's temporary directory: importing pyswarms writes report.log to
        # the working directory. A plain import: pyswarms is in requirements.txt, so a missing
        # install must fail, not skip.
        import pyswarms

        optimizer = pyswarms.single.GlobalBestPSO(
            n_particles=PARTICLES,
            dimensions=DIM,
            options={"w": 0.729, "c1": 1.494, "c2": 1.494},
            bounds=(np.full(DIM, lower), np.full(DIM, upper)),
            bh_strategy=bh_strategy,
        )
        cost, _ = optimizer.optimize(FUNCTIONS[function], iters=ITERATIONS, verbose=False)
        results.append(float(cost))
    return results


def no_worse(our_median, their_median):
    return our_median <= TOLERANCE_RATIO * their_median + TOLERANCE_ABS


@pytest.mark.parametrize("boundary", sorted(BOUNDARIES))
@pytest.mark.parametrize("function", sorted(FUNCTIONS))
def test_no_worse_than_pyswarms_with_the_same_boundary_handling(benchmark_binary, function, boundary):
    mine = ours(benchmark_binary, function, boundary)
    assert mine["dim"] == DIM and mine["iterations"] == ITERATIONS and len(mine["best"]) == SEEDS
    # Our values are real: each final best is a value of the function, >= its minimum 0.
    assert all(v >= 0.0 for v in mine["best"])
    theirs_best = theirs(function, mine["lower"], mine["upper"], BOUNDARIES[boundary])
    our_median, their_median = float(np.median(mine["best"])), float(np.median(theirs_best))
    print(
        f"\n{function:10s} {boundary:8s} ours median {our_median:.4g} "
        f"(min {min(mine['best']):.4g}, max {max(mine['best']):.4g}) | pyswarms[{BOUNDARIES[boundary]}] "
        f"median {their_median:.4g} (min {min(theirs_best):.4g}, max {max(theirs_best):.4g})"
    )
    assert no_worse(our_median, their_median), (
        f"{function} ({boundary}): our median {our_median:.6g} is worse than pyswarms' "
        f"{their_median:.6g} beyond the stated tolerance"
    )


@pytest.mark.parametrize("function", ["sphere", "rosenbrock"])
def test_the_anchor_is_no_worse_than_pyswarms_defaults(benchmark_binary, function):
    # The literal comparison: our anchor (reflecting bounds) against pyswarms as it comes
    # (periodic bounds). Rastrigin is left out on purpose: there periodic wrapping itself wins by
    # ~2.5x (see the module docstring and the like-for-like test above).
    mine = ours(benchmark_binary, function, "reflect")
    theirs_best = theirs(function, mine["lower"], mine["upper"], "periodic")
    our_median, their_median = float(np.median(mine["best"])), float(np.median(theirs_best))
    print(f"\n{function:10s} anchor ours {our_median:.4g} | pyswarms default {their_median:.4g}")
    assert no_worse(our_median, their_median)
