"""Random FMI call sequences on both FMUs (fmi_fuzz.py, each batch in a child process): none
crashes or hangs either FMU, no accepted step gives a non-finite output, and at least half of
the sequences reach an accepted step. `make fuzz` runs 10,000 per FMU."""

import subprocess
import sys

import pytest

from conftest import FMU, PLANT_FMU, ROOT, need

SEQUENCES = 1000


@pytest.mark.parametrize("path", [FMU, PLANT_FMU], ids=["controller", "plant"])
def test_random_call_sequences_never_crash_hang_nor_give_non_finite_outputs(path, tmp_path):
    need(path, "run `make fmu` (make test does it) to package both FMUs")
    out = subprocess.run(
        [sys.executable, str(ROOT / "tests" / "python" / "fmi_fuzz.py"), str(path),
         "--sequences", str(SEQUENCES), "--seed", "20"],
        capture_output=True, text=True, timeout=900,
    )
    print(out.stdout)
    assert out.returncode == 0, out.stdout + out.stderr
    assert f"{SEQUENCES} sequences" in out.stdout
