"""The FMU inside an fmu-manipulation-toolbox container (a C master), single- and multi-threaded."""

import shutil
import subprocess
import sys
import pathlib

import numpy as np
from fmpy import simulate_fmu

BIN = pathlib.Path(sys.executable).parent
STEP = 0.006


def build_container(fmu_path, tmp, mt):
    d = tmp / ("mt" if mt else "st")
    d.mkdir()
    shutil.copy(fmu_path, d / "ctl_a.fmu")
    shutil.copy(fmu_path, d / "ctl_b.fmu")
    rules = [
        "rule;from_fmu;from_port;to_fmu;to_port",
        "FMU;ctl_a.fmu;;;",
        "FMU;ctl_b.fmu;;;",
        # b's gyro_x is driven by a's LF phase; b's first hidden neuron feeds LF's hip radius
        "LINK;ctl_a.fmu;LF.phase;ctl_b.fmu;gyro_x",
        "START;ctl_b.fmu;nn.W1[1,1];1.0;",
        "START;ctl_b.fmu;nn.W2[1,1];2.0;",
        "OUTPUT;ctl_a.fmu;LF.hip;;a_LF_hip",
        "OUTPUT;ctl_b.fmu;LF.hip;;b_LF_hip",
    ]
    (d / "pair.csv").write_text("\n".join(rules) + "\n")
    cmd = [str(BIN / "fmucontainer"), "-fmu-directory", str(d), "-container", f"pair.csv:{STEP}", "-no-auto-input", "-no-auto-output"]
    if mt:
        cmd.append("-mt")
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    container = d / "pair.fmu"
    assert container.exists(), r.stdout + r.stderr
    return container


def run(fmu, outputs, start_values=None):
    return simulate_fmu(str(fmu), stop_time=3.0, output_interval=STEP, output=outputs, start_values=start_values or {})


def test_container_single_and_multi_threaded(fmu_path, tmp):
    alone = run(fmu_path, ["LF.hip"])
    results = {}
    for mt in (False, True):
        container = build_container(fmu_path, tmp, mt)
        r = run(container, ["a_LF_hip", "b_LF_hip"])
        assert len(r) == len(alone)
        # the unlinked instance runs exactly like the FMU on its own
        assert np.max(np.abs(r["a_LF_hip"] - alone["LF.hip"])) < 1e-12
        # the linked one sees a's phase through its network
        assert np.max(np.abs(r["b_LF_hip"] - r["a_LF_hip"])) > 1e-3
        results[mt] = r
    assert np.array_equal(results[False]["b_LF_hip"], results[True]["b_LF_hip"])
