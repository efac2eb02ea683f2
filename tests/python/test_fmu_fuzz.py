"""Random FMI call sequences on the project's FMUs (the controller, the ODE plant, the MuJoCo
plant; fmi_fuzz.py, each batch in a child process): none crashes or hangs any FMU, no accepted step gives a non-finite output, and at least half of
the sequences reach an accepted step. `make fuzz` runs 10,000 per FMU."""

import subprocess
import sys

import pytest

from conftest import FMU, MUJOCO_FMU, PLANT_FMU, ROOT, need

SEQUENCES = 1000


@pytest.mark.parametrize("path", [FMU, PLANT_FMU, MUJOCO_FMU], ids=["controller", "plant", "mujoco"])
def test_random_call_sequences_never_crash_hang_nor_give_non_finite_outputs(path, tmp_path):
    need(path, "run `make fmu mujoco-fmu` (make test does it) to package the FMUs")
    out = subprocess.run(
        [sys.executable, str(ROOT / "tests" / "python" / "fmi_fuzz.py"), str(path),
         "--sequences", str(SEQUENCES), "--seed", "20"],
        capture_output=True, text=True, timeout=900,
    )
    print(out.stdout)
    assert out.returncode == 0, out.stdout + out.stderr
    assert f"{SEQUENCES} sequences" in out.stdout
