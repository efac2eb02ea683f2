"""A controller learned by `orchestrate --pso` becomes an FMU with `package --params`, which fmpy
validates and runs with the learned weights as its start values."""

import json
import subprocess

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import RELEASE, ROOT, need


def test_best_params_package_into_a_valid_fmu_with_the_learned_weights(tmp):
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "orchestrate"], cwd=ROOT, check=True)
    orchestrate = need(RELEASE / "orchestrate", "cargo build --release -p orchestrate")
    package = need(RELEASE / "package", "run `make fmu`")
    (tmp / "short.toml").write_text("[episode]\nduration_s = 0.5\n")
    run = tmp / "run"
    subprocess.run(
        [str(orchestrate), "--pso", "--experiment", "slope", "--particles", "3", "--iterations", "2",
         "--controller", "native", "--config", str(tmp / "short.toml"), "--seed", "4", "--out", str(run)],
        cwd=tmp, check=True, capture_output=True,
    )
    best = json.loads((run / "best_params.json").read_text())
    weights = best["weights"]
    hidden = best["network"]["hidden"]  # the slope preset's (experiments::config::SLOPE_HIDDEN; the FMU's own table has 12)
    assert len(weights) == 3 * hidden + 28 * hidden and any(w != 0.0 for w in weights)

    fmu = tmp / "Learned.fmu"
    subprocess.run([str(package), "--params", str(run / "best_params.json"), "--out", str(fmu)], check=True)
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    start = {v.name: v.start for v in md.modelVariables}
    # the learned gyro weights are the FMU's start values (W1 for inputs 1..3, then W2)
    for h in range(hidden):
        for i in range(3):
            assert float(start[f"nn.W1[{h + 1},{i + 1}]"]) == weights[h * 3 + i]
    off = 3 * hidden
    assert float(start[f"nn.W2[28,{hidden}]"]) == weights[off + 27 * hidden + hidden - 1]
    assert start["nn.use_flow"] in ("false", False)
    assert float(start["gains.gamma"]) == best["gains"]["gamma"]

    # with gyro input, the learned FMU's outputs differ from the open loop's
    t = np.arange(0.0, 2.0 + 0.003, 0.003)
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("gyro_x", np.float64), ("gyro_y", np.float64)])
    signal["time"], signal["gyro_x"], signal["gyro_y"] = t, np.sin(5 * t), 0.5 * np.cos(3 * t)
    learned = simulate_fmu(str(fmu), stop_time=2.0, output_interval=0.006, input=signal)
    default = simulate_fmu(str(ROOT / "target" / "fmu" / "CpgFeedbackController.fmu"), stop_time=2.0,
                           output_interval=0.006, input=signal)
    assert np.max(np.abs(learned["LF.hip"] - default["LF.hip"])) > 1e-6
