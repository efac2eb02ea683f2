"""A build without the `mpi` feature started by an MPI launcher refuses at once.

`mpirun -n 3 orchestrate --pso ...` with the default build used to start three independent
runs into one directory (two failed with "exists and is not an empty directory"). The release
binary that `make test` builds has no `mpi` feature; the launcher's environment is what Open
MPI, MPICH and Slurm give each process they start.
"""

import os
import subprocess

import pytest

from conftest import RELEASE, need


@pytest.mark.parametrize("variable", ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"])
def test_default_build_refuses_to_run_as_one_of_several_copies(tmp_path, variable):
    exe = need(RELEASE / "orchestrate", "cargo build --release -p orchestrate")
    env = dict(os.environ, **{variable: "3"})
    out = tmp_path / "run"
    r = subprocess.run(
        [str(exe), "--pso", "--particles", "2", "--iterations", "1", "--out", str(out)],
        env=env, capture_output=True, text=True, timeout=60,
    )
    assert r.returncode != 0
    assert f"{variable}=3" in r.stderr and "--features mpi" in r.stderr, r.stderr
    assert not out.exists(), "nothing is created before the refusal"


def test_one_process_under_a_launcher_runs(tmp_path):
    exe = need(RELEASE / "orchestrate", "cargo build --release -p orchestrate")
    env = dict(os.environ, OMPI_COMM_WORLD_SIZE="1")
    r = subprocess.run([str(exe), "config", "--experiment", "slope"], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "[pso]" in r.stdout
