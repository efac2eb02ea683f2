"""fmpy simulate_fmu against the Rust controller run in-process on the same inputs."""

import json
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import rust_example

LEGS = ["LF", "RF", "LH", "RH"]
OUTPUTS = [f"{leg}.{j}" for leg in LEGS for j in ["hip", "knee", "abduction"]] + [f"{leg}.phase" for leg in LEGS]
INPUTS = ["gyro_x", "gyro_y", "gyro_z"] + [f"flow[{p}].{a}" for p in range(1, 5) for a in "xy"]
STEP = 0.006
STOP = 10.0


def input_signal(feedback_on=True, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, STOP + STEP / 2, STEP / 2)
    dtype = [("time", np.float64)] + [(n, np.float64) for n in INPUTS] + [("feedback_on", np.bool_)]
    signal = np.zeros(len(t), dtype=dtype)
    signal["time"] = t
    for n in INPUTS:
        f, phase, amp = rng.uniform(0.3, 3.0), rng.uniform(0, 6.28), rng.uniform(0.2, 1.5)
        signal[n] = amp * np.sin(2 * np.pi * f * t + phase) + 0.1 * rng.standard_normal(len(t))
    signal["feedback_on"] = feedback_on
    return signal


def open_loop_config():
    cfg = json.loads(subprocess.run([str(rust_example("print_config"))], capture_output=True, text=True, check=True).stdout)
    return cfg


def gyro_config(seed=1):
    cfg = open_loop_config()
    rng = np.random.default_rng(seed)
    hidden = cfg["network"]["hidden"]
    n = 3 * hidden + 28 * hidden
    cfg["weights"] = list(rng.uniform(-1.5, 1.5, n))
    return cfg


def fmu_start_values(cfg):
    """FMU parameter values for a gyro-only config (the FMU's network embeds it)."""
    hidden = cfg["network"]["hidden"]
    w = cfg["weights"]
    values = {"nn.use_gyro": True, "nn.use_flow": False}
    for h in range(hidden):
        for i in range(3):
            values[f"nn.W1[{h + 1},{i + 1}]"] = w[h * 3 + i]
    off = 3 * hidden
    for o in range(28):
        for h in range(hidden):
            values[f"nn.W2[{o + 1},{h + 1}]"] = w[off + o * hidden + h]
    return values


def simulate(fmu_path, signal, start_values=None):
    return simulate_fmu(
        str(fmu_path),
        stop_time=STOP,
        output_interval=STEP,
        input=signal,
        start_values=start_values or {},
        output=OUTPUTS + INPUTS + ["feedback_on"],
    )


def reference(result, cfg, tmp):
    params = tmp / "params.json"
    params.write_text(json.dumps(cfg))
    trace = tmp / "trace.csv"
    cols = ["time"] + INPUTS + ["feedback_on"]
    with open(trace, "w") as f:
        f.write(",".join(cols) + "\n")
        for row in result:
            f.write(",".join(repr(float(row[c])) for c in cols) + "\n")
    out = tmp / "reference.csv"
    subprocess.run([str(rust_example("reference_run")), str(params), str(trace), str(out)], check=True)
    return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def max_abs_diff(a, b):
    return max(float(np.max(np.abs(np.asarray(a[n]) - np.asarray(b[n])))) for n in OUTPUTS)


def test_open_loop_matches_rust_to_1e9(fmu_path, tmp):
    result = simulate(fmu_path, input_signal())
    assert len(result) == round(STOP / STEP) + 1
    ref = reference(result, open_loop_config(), tmp)
    assert np.allclose(ref["time"], result["time"], rtol=0, atol=1e-12)
    assert max_abs_diff(result, ref) <= 1e-9


def test_feedback_from_gyro_matches_rust_and_changes_the_gait(fmu_path, tmp):
    cfg = gyro_config()
    closed = simulate(fmu_path, input_signal(), fmu_start_values(cfg))
    ref = reference(closed, cfg, tmp)
    assert max_abs_diff(closed, ref) <= 1e-9
    open_ = simulate(fmu_path, input_signal())
    assert max_abs_diff(closed, open_) > 0.01, "non-zero weights with gyro input must change the outputs"


def test_switch_off_gives_the_open_loop(fmu_path):
    cfg = gyro_config()
    off = simulate(fmu_path, input_signal(feedback_on=False), fmu_start_values(cfg))
    open_ = simulate(fmu_path, input_signal())
    assert max_abs_diff(off, open_) == 0.0


def test_hip_amplitude_and_frequency_of_the_open_loop(fmu_path):
    """The paper's gait: 15 degree hip amplitude at 2.5 Hz (Section III)."""
    r = simulate(fmu_path, input_signal(feedback_on=False))
    hip = r["LF.hip"]
    assert np.isclose(hip.max() - hip.min(), 2 * np.radians(15), atol=2e-3)
    phase = np.unwrap(r["LF.phase"])
    freq = (phase[-1] - phase[0]) / (2 * np.pi * (r["time"][-1] - r["time"][0]))
    assert freq == pytest.approx(2.5, abs=1e-6)
