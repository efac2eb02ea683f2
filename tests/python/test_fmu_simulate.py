"""fmpy simulate_fmu against the Rust controller run in-process on the same inputs."""

import json
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import RELEASE, rust_example

LEGS = ["LF", "RF", "LH", "RH"]
OUTPUTS = [f"{leg}.{j}" for leg in LEGS for j in ["hip", "knee", "abduction"]] + [f"{leg}.phase" for leg in LEGS]
INPUTS = ["gyro_x", "gyro_y", "gyro_z"] + [f"flow[{p}].{a}" for p in range(1, 5) for a in "xy"]
FORCES = [f"{leg}.force" for leg in LEGS]
CONTACTS = [f"{leg}.contact" for leg in LEGS]
STEP = 0.006
STOP = 10.0


def input_signal(feedback_on=True, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, STOP + STEP / 2, STEP / 2)
    dtype = [("time", np.float64)] + [(n, np.float64) for n in INPUTS + FORCES] + [(n, np.bool_) for n in CONTACTS + ["feedback_on"]]
    signal = np.zeros(len(t), dtype=dtype)
    signal["time"] = t
    for n in INPUTS:
        f, phase, amp = rng.uniform(0.3, 3.0), rng.uniform(0, 6.28), rng.uniform(0.2, 1.5)
        signal[n] = amp * np.sin(2 * np.pi * f * t + phase) + 0.1 * rng.standard_normal(len(t))
    # forces of up to half the robot's weight; the contacts held (a Boolean input that changes is
    # an event to fmpy, which adds output rows): the left feet down, the right feet up
    for c, f in zip(CONTACTS, FORCES):
        signal[c] = c.startswith("L")
        signal[f] = rng.uniform(10.0, 25.0) * (1 + np.sin(2 * np.pi * 2.5 * t + rng.uniform(0, 6.28)))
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
        output=OUTPUTS + INPUTS + FORCES + CONTACTS + ["feedback_on"],
    )


def reference(result, cfg, tmp):
    params = tmp / "params.json"
    params.write_text(json.dumps(cfg))
    trace = tmp / "trace.csv"
    cols = ["time"] + INPUTS + FORCES + CONTACTS + ["feedback_on"]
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


def packaged(cfg, tmp, name):
    """An FMU whose start values are `cfg` (`package --params`), as a user ships a controller."""
    params = tmp / f"{name}.json"
    params.write_text(json.dumps(cfg))
    fmu = tmp / f"{name}.fmu"
    subprocess.run([str(RELEASE / "package"), "--params", str(params), "--out", str(fmu)], check=True, capture_output=True)
    return fmu


@pytest.mark.parametrize("groups", [{"contacts": True}, {"phase": True}, {"contacts": True, "phase": True}])
def test_contact_and_phase_feedback_matches_rust(tmp, groups):
    """A network reading the foot contacts and forces (wired by name, Boolean and N) and/or the
    CPG's phases, packaged and run by fmpy, gives the native controller's outputs, and these
    inputs change the gait."""
    cfg = open_loop_config()
    cfg["network"]["inputs"].update(groups)
    n_in = 3 + 8 * groups.get("contacts", False) + 8 * groups.get("phase", False)
    hidden = cfg["network"]["hidden"]
    rng = np.random.default_rng(7)
    cfg["weights"] = list(rng.uniform(-1.5, 1.5, n_in * hidden + 28 * hidden))
    # the gyro's weights zeroed: what changes the gait is the new inputs
    for h in range(hidden):
        cfg["weights"][h * n_in: h * n_in + 3] = [0.0] * 3
    fmu = packaged(cfg, tmp, "inputs")
    closed = simulate(fmu, input_signal())
    assert max_abs_diff(closed, reference(closed, cfg, tmp)) <= 1e-9
    open_ = simulate(fmu, input_signal(feedback_on=False))
    assert max_abs_diff(closed, open_) > 0.01


def test_reflex_baseline_matches_rust(tmp):
    """The hand-designed reflexes run in the FMU (`reflex.on`) as natively."""
    cfg = open_loop_config()
    cfg["network"]["inputs"]["contacts"] = True
    cfg["reflex"] = {"pitch_hip": 0.8, "pitch_knee": -0.6, "roll_knee": 0.5, "roll_abduction": 0.4, "extension": 0.15, "stumble": 2.0}
    cfg["gains"]["lambda"] = 5.0
    fmu = packaged(cfg, tmp, "reflex")
    closed = simulate(fmu, input_signal())
    assert max_abs_diff(closed, reference(closed, cfg, tmp)) <= 1e-9
    assert max_abs_diff(closed, simulate(fmu, input_signal(feedback_on=False))) > 0.01
