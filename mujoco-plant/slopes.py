"""A first look at transfer: controller FMUs on the held-out test's slope layout (1 m run-up,
2.5 m of slope, success = 5 m of course within 25 s, as physics_ode's `slope_test` and the
cosim episode) in the ODE plant FMU and in the MuJoCo plant, on a grid of angles.

    python mujoco-plant/slopes.py target/fmu/CpgFeedbackController.fmu LEARNED.fmu [--angles 9]

(LEARNED.fmu: `target/release/package --params RUN/best_params.json --out LEARNED.fmu`.) Not the
project's held-out protocol: a regular grid of angles instead of its seeded draw, the start at
x = 0 without noise, one episode per angle; it says whether the question is worth the full
protocol, not its answer.
"""

import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import oncilla_mujoco as om  # noqa: E402
from sensitivity import REALS, BOOLS, STEP, slave  # noqa: E402

SECONDS = 25.0
COURSE = 5.0
LAYOUT = {"terrain.kind": 1, "terrain.slope.run_up": 1.0, "terrain.slope.length": 2.5, "terrain.slope.finish": COURSE + 10.0}


def episode(ctl_path, plant):
    """(reached the course, distance, end time) of one episode; `plant` has get, get_bool,
    put, step, status as sensitivity.walk's."""
    ctl, c = slave(ctl_path, "ctl")
    get, get_bool, put, step, status = plant
    k = 0
    for k in range(round(SECONDS / STEP)):
        theta = ctl.getReal([c[n] for n in om.TARGETS])
        r, b = get(REALS), get_bool(BOOLS)
        put(theta)
        ctl.setReal([c[n] for n in REALS], r)
        ctl.setBoolean([c[n] for n in BOOLS], b)
        ctl.doStep(k * STEP, STEP)
        step(k * STEP)
        if status() != 0 or get(["distance"])[0] >= COURSE:
            break
    ctl.terminate()
    ctl.freeInstance()
    d = get(["distance"])[0]
    return d >= COURSE, d, (k + 1) * STEP


def ode_plant(fmu, angle):
    s, p = slave_with(fmu, {**LAYOUT, "terrain.slope.angle": angle})
    return (
        lambda n: s.getReal([p[x] for x in n]),
        lambda n: s.getBoolean([p[x] for x in n]),
        lambda th: s.setReal([p[x] for x in om.TARGETS], th),
        lambda t: s.doStep(t, STEP),
        lambda: s.getInteger([p["status"]])[0],
    )


def slave_with(path, parameters):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="plant")
    s.instantiate()
    s.setupExperiment(startTime=0)
    p = {v.name: v.valueReference for v in md.modelVariables}
    for name, value in parameters.items():
        (s.setInteger if isinstance(value, int) else s.setReal)([p[name]], [value])
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, p


def mujoco_plant(angle):
    pl = om.MujocoPlant({**LAYOUT, "terrain.slope.angle": angle})
    get = lambda n: [pl.get(x) for x in n]  # noqa: E731
    return get, get, pl.set_targets, lambda t: pl.do_step(STEP), lambda: pl.status


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("controllers", nargs="+", help="controller FMUs")
    parser.add_argument("--angles", type=int, default=9, help="angles from 0.3 to 0.5 rad")
    parser.add_argument("--plant-fmu", default="target/fmu/OncillaPlant.fmu")
    args = parser.parse_args()
    angles = np.linspace(0.3, 0.5, args.angles)
    for ctl in args.controllers:
        for engine in ("ODE", "MuJoCo"):
            rows = []
            for a in angles:
                plant = ode_plant(args.plant_fmu, float(a)) if engine == "ODE" else mujoco_plant(float(a))
                rows.append(episode(ctl, plant))
            ok = sum(r[0] for r in rows)
            detail = " ".join(f"{a:.3f}:{'ok' if r[0] else f'{r[1]:.1f}m'}" for a, r in zip(angles, rows))
            print(f"{pathlib.Path(ctl).name} in {engine}: {ok}/{len(rows)} reached {COURSE} m  [{detail}]", flush=True)


if __name__ == "__main__":
    main()
