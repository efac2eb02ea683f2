"""The Python MuJoCo plant's figures for 10 s of the controller FMU's open loop on flat ground:
speed, standing height, and the step cost per simulated second (the plant's steps timed alone,
the fastest of 3 rounds), beside the Rust plants' figures of
`cargo run --release -p physics-mujoco --example step_cost` (run both in one sitting).

    python mujoco-plant/step_cost.py [--fmu target/fmu/CpgFeedbackController.fmu]
"""

import argparse
import pathlib
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import oncilla_mujoco as om  # noqa: E402

STEP = 0.006
SECONDS = 10.0


def open_loop(path):
    """The controller FMU's 12 targets at every control step (the open loop reads no sensor)."""
    md = read_model_description(path)
    c = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="c")
    s.instantiate()
    s.setupExperiment(startTime=0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    targets = []
    for k in range(round(SECONDS / STEP)):
        targets.append(s.getReal([c[n] for n in om.TARGETS]))
        s.doStep(k * STEP, STEP)
    s.terminate()
    s.freeInstance()
    return targets


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default="target/fmu/CpgFeedbackController.fmu")
    targets = open_loop(parser.parse_args().fmu)
    best = float("inf")
    for _ in range(3):
        p = om.MujocoPlant()
        t0 = time.perf_counter()
        for th in targets:
            p.set_targets(th)
            p.do_step(STEP)
        best = min(best, time.perf_counter() - t0)
    stand = om.MujocoPlant()
    stand.do_step(1.0)
    print(
        f"MuJoCo (Python)  speed {p.get('distance') / SECONDS:.3f} m/s  standing {stand.get('trunk.z'):.4f} m  "
        f"step cost {best / SECONDS * 1e3:.1f} ms per simulated s ({SECONDS / best:.0f}x real time)"
    )


if __name__ == "__main__":
    main()
