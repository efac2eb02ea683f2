"""The controller FMU's open loop (zero feedback) for 10 s on flat ground in the ODE plant FMU
and in the MuJoCo plant under variants of MuJoCo's choices (contact softness, servo velocity
stiffness, friction, friction cone, step): speed, heading drift, and whether and when it fell.

    python mujoco-plant/sensitivity.py [--fmu-dir target/fmu]

It shows how much of the agreement between the engines hangs on those choices; the defaults are
the first MuJoCo row.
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
REALS = ["gyro_x", "gyro_y", "gyro_z"] + om.FLOW + [f"{leg}.force" for leg in om.LEGS]
BOOLS = [f"{leg}.contact" for leg in om.LEGS]


def scale_servos(k):
    """kp and kv of every servo times k (their ratio, the ODE servo's gain, kept)."""

    def apply(m):
        m.actuator_gainprm[:, 0] *= k
        m.actuator_biasprm[:, 1:3] *= k

    return apply


def set_field(field, value, column=0):
    def apply(m):
        getattr(m, field)[:, column] = value

    return apply


def set_option(name, value):
    def apply(m):
        setattr(m.opt, name, value)

    return apply


VARIANTS = [
    ("defaults", None),
    ("contact time constant 4.5 ms", set_field("geom_solref", 0.0045)),
    ("contact time constant 6 ms", set_field("geom_solref", 0.006)),
    ("servo kv x 0.5", scale_servos(0.5)),
    ("servo kv x 2", scale_servos(2.0)),
    ("friction 0.6", set_field("geom_friction", 0.6)),
    ("friction 0.8", set_field("geom_friction", 0.8)),
    ("friction 1.2", set_field("geom_friction", 1.2)),
    ("friction 1.5", set_field("geom_friction", 1.5)),
    ("elliptic cone", set_option("cone", 1)),
    ("step 1 ms", set_option("timestep", 0.001)),
]


def slave(path, name):
    md = read_model_description(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, {v.name: v.valueReference for v in md.modelVariables}


def walk(ctl_path, get, get_bool, put, step, status):
    ctl, c = slave(ctl_path, "ctl")
    k = 0
    for k in range(round(SECONDS / STEP)):
        theta = ctl.getReal([c[n] for n in om.TARGETS])
        r, b = get(REALS), get_bool(BOOLS)
        put(theta)
        ctl.setReal([c[n] for n in REALS], r)
        ctl.setBoolean([c[n] for n in BOOLS], b)
        ctl.doStep(k * STEP, STEP)
        step(k * STEP)
        if status() != 0:
            break
    ctl.terminate()
    ctl.freeInstance()
    return (k + 1) * STEP


def report(name, t, distance, yaw, status, wall):
    fell = f"fell at {t:.2f} s" if status == 1 else "standing"
    print(f"{name:38s} {distance / SECONDS:6.3f} m/s  yaw {yaw:+.2f} rad  {fell:16s} ({wall:.1f} s wall)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu-dir", default="target/fmu", help="where make fmu put the FMUs")
    fmus = pathlib.Path(parser.parse_args().fmu_dir)
    ctl_path = fmus / "CpgFeedbackController.fmu"
    ode, p = slave(fmus / "OncillaPlant.fmu", "ode")
    t0 = time.time()
    t = walk(
        ctl_path,
        lambda n: ode.getReal([p[x] for x in n]),
        lambda n: ode.getBoolean([p[x] for x in n]),
        lambda th: ode.setReal([p[x] for x in om.TARGETS], th),
        lambda t: ode.doStep(t, STEP),
        lambda: ode.getInteger([p["status"]])[0],
    )
    distance, yaw = ode.getReal([p["distance"], p["trunk.yaw"]])
    report("ODE plant FMU", t, distance, yaw, ode.getInteger([p["status"]])[0], time.time() - t0)
    for name, change in VARIANTS:
        plant = om.MujocoPlant()
        if change is not None:
            change(plant.model)
        t0 = time.time()
        get = lambda n: [plant.get(x) for x in n]  # noqa: E731
        t = walk(ctl_path, get, get, plant.set_targets, lambda t: plant.do_step(STEP), lambda: plant.status)
        report(f"MuJoCo, {name}", t, plant.get("distance"), plant.get("trunk.yaw"), plant.status, time.time() - t0)


if __name__ == "__main__":
    main()
