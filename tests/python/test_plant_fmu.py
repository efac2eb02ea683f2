"""The plant FMU (OncillaPlant.fmu) on its own: its interface meets the controller FMU's name to
name, instances in threads equal serial runs bit for bit, reset starts over (random call
sequences: test_fmu_fuzz.py; ranges and bounds: test_plant_fmu_bounds.py)."""

import math
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

from conftest import Log, in_threads, initialized, make_slave

STEP = 0.006
LEGS = ["LF", "RF", "LH", "RH"]
JOINTS = ["hip", "knee", "abduction"]
TARGETS = [f"{leg}.{j}" for leg in LEGS for j in JOINTS]
SENSORS = ["gyro_x", "gyro_y", "gyro_z"] + [f"flow[{p}].{a}" for p in range(1, 5) for a in "xy"]


def test_interface_meets_the_controller_name_to_name(plant, model_description):
    ctl = {v.name: v for v in model_description.modelVariables}
    pl = {v.name: v for v in plant.md.modelVariables}
    for name in TARGETS:
        assert ctl[name].causality == "output" and pl[name].causality == "input", name
        assert ctl[name].unit == pl[name].unit, name
    for name in SENSORS:
        assert ctl[name].causality == "input" and pl[name].causality == "output", name
    # the foot sensors too, with the same types and units (Boolean contacts, forces in N)
    for name in [f"{leg}.{s}" for leg in LEGS for s in ["contact", "force"]]:
        assert ctl[name].causality == "input" and pl[name].causality == "output", name
        assert (ctl[name].type, ctl[name].unit) == (pl[name].type, pl[name].unit), name
    for name in ["trunk.x", "trunk.pitch", "trunk.vx", "LF.contact", "RH.force", "distance", "status", "fall_reason"]:
        assert pl[name].causality == "output", name
    for name in ["terrain.kind", "terrain.slope.angle", "terrain.heightmap.h_max", "terrain.heightmap.seed", "start.x", "physics.dt", "physics.seed", "camera.on", "sensors.gyro_noise"]:
        assert pl[name].causality == "parameter", name


def test_outputs_have_no_direct_feedthrough(plant_path):
    """Every output is declared with dependencies="" (no algebraic loop for any master)."""
    with zipfile.ZipFile(plant_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    outputs = [v for v in root.iter("ScalarVariable") if v.get("causality") == "output"]
    unknowns = root.find("ModelStructure/Outputs").findall("Unknown")
    assert len(unknowns) == len(outputs) > 20
    assert all(u.get("dependencies") == "" for u in unknowns)


def gait(k, seed):
    """Joint targets at step k: a trot-like sine, phase-shifted by the seed."""
    t = k * STEP
    out = []
    for leg in range(4):
        phase = 2 * math.pi * 2.5 * t + (math.pi if leg in (1, 2) else 0.0) + 0.1 * seed
        out += [0.25 * math.sin(phase), 0.3 * max(0.0, math.sin(phase + 1.0)), 0.0]
    return out


def new_plant(plant, name, seed, noise=0.02):
    s = make_slave(plant.md, plant.unzipdir, name=name)
    s.instantiate(loggingOn=False, callbacks=Log().callbacks)
    vr = plant.vr
    s.setInteger([vr["physics.seed"], vr["physics.seed_high"]], [seed, -seed])
    s.setReal([vr["sensors.gyro_noise"]], [noise])
    initialized(s)
    return s


def drive(s, vr, seed, steps=400):
    outs = [vr[n] for n in SENSORS + ["trunk.x", "trunk.y", "trunk.z", "trunk.pitch", "LF.force"]]
    targets = [vr[n] for n in TARGETS]
    rows = []
    t = 0.0
    for k in range(steps):
        s.setReal(targets, gait(k, seed))
        s.doStep(t, STEP)
        t += STEP
        rows.append(s.getReal(outs))
    return np.array(rows)


def test_instances_in_threads_equal_serial_runs(plant):
    n = 6
    serial = []
    for k in range(n):
        s = new_plant(plant, f"p{k}", k)
        serial.append(drive(s, plant.vr, k))
        s.freeInstance()
    slaves = [new_plant(plant, f"q{k}", k) for k in range(n)]
    parallel = in_threads(lambda k: drive(slaves[k], plant.vr, k), n)
    for k in range(n):
        assert np.array_equal(serial[k], parallel[k]), f"instance {k} differs"
        slaves[k].freeInstance()
    # other seeds and targets give other runs, so the comparison above means something
    assert not np.array_equal(serial[0], serial[1])
    # the sine gait walks the robot forward, standing
    assert serial[0][-1, len(SENSORS)] > 0.3 and np.all(serial[0][:, len(SENSORS) + 2] > 0.1)


def test_interleaved_instances_on_one_thread_equal_separate_runs(plant):
    a, b = new_plant(plant, "a", 1), new_plant(plant, "b", 2)
    vr = plant.vr
    outs = [vr[n] for n in SENSORS + ["trunk.x", "trunk.y"]]
    targets = [vr[n] for n in TARGETS]
    ra, rb = [], []
    for k in range(300):
        for s, seed, rows in ((a, 1, ra), (b, 2, rb)):
            s.setReal(targets, gait(k, seed))
            s.doStep(k * STEP, STEP)
            rows.append(s.getReal(outs))
    a.freeInstance()
    b.freeInstance()
    for seed, rows in ((1, ra), (2, rb)):
        s = new_plant(plant, "alone", seed)
        alone = drive(s, vr, seed, steps=300)[:, : len(outs)]
        s.freeInstance()
        assert np.array_equal(np.array(rows), alone), seed


def test_reset_starts_the_episode_over(plant):
    s = new_plant(plant, "r", 3)
    first = drive(s, plant.vr, 3, steps=150)
    s.reset()
    s.setInteger([plant.vr["physics.seed"], plant.vr["physics.seed_high"]], [3, -3])
    s.setReal([plant.vr["sensors.gyro_noise"]], [0.02])
    initialized(s)
    again = drive(s, plant.vr, 3, steps=150)
    s.freeInstance()
    assert np.array_equal(first, again)


def test_worlds_status_and_camera(plant):
    """A slope world ends at its finish line (status 2) or in a fall (status 1 with a reason);
    the camera gives non-zero flow while the robot moves."""
    vr = plant.vr
    s = make_slave(plant.md, plant.unzipdir, name="slope")
    s.instantiate(loggingOn=False, callbacks=Log().callbacks)
    s.setInteger([vr["terrain.kind"]], [1])
    s.setReal([vr["terrain.slope.finish"], vr["terrain.slope.run_up"]], [0.05, 0.3])
    s.setBoolean([vr["camera.on"]], [True])
    initialized(s)
    status = []
    flow = []
    t = 0.0
    for k in range(200):
        s.setReal([vr[n] for n in TARGETS], gait(k, 0))
        s.doStep(t, STEP)
        t += STEP
        status.append(s.getInteger([vr["status"], vr["fall_reason"]]))
        flow.append(s.getReal([vr[n] for n in SENSORS[3:]]))
    s.freeInstance()
    assert status[0] == [0, 0]
    final = status[-1]
    assert final == [2, 0] or (final[0] == 1 and final[1] > 0), final
    assert np.max(np.abs(np.array(flow))) > 0.0
