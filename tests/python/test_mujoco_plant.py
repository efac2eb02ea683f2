"""The Oncilla in MuJoCo (mujoco-plant/): the generated MJCF loads and MuJoCo compiles it to the
model table's masses, lengths and limits; the robot stands at the ODE plant's height; the
MuJoCo plant keeps the plant FMU's conventions; and the controller FMU's open loop walks it
forward on flat ground at the ODE plant's speed (within a factor of 1.5), without falling, its
legs' pantographs closed."""

import math
import pathlib
import sys

import mujoco
import numpy as np
import pytest

from conftest import Log, ROOT, initialized, make_slave, need

sys.path.insert(0, str(ROOT / "mujoco-plant"))
import oncilla_mujoco as om  # noqa: E402

STEP = 0.006
LEGS = om.LEGS
REALS = ["gyro_x", "gyro_y", "gyro_z"] + om.FLOW + [f"{leg}.force" for leg in LEGS]
BOOLS = [f"{leg}.contact" for leg in LEGS]


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(om.MJCF))


def table(m, name):
    """A number of the model table, as the MJCF's custom field carries it."""
    return float(m.numeric(f"oncilla.{name}").data[0])


def leg_length(m, delta):
    """Hip to foot centre at knee angle delta, the table's formula (RobotSpec::leg_length)."""
    a = table(m, "femur_length") + table(m, "distal_length")
    b = table(m, "tibia_length")
    return math.sqrt(a * a + b * b + 2 * a * b * math.cos(delta))


def test_mujoco_compiles_the_table(model):
    m = model
    # 13 bodies besides the world, their masses the table's total
    assert m.nbody == 14 and m.nu == 8 and m.neq == 4
    assert math.isclose(m.body_mass.sum(), table(m, "total_mass"), rel_tol=1e-12)
    assert math.isclose(m.body_subtreemass[m.body("trunk").id], 5.1, rel_tol=1e-12)
    for leg in LEGS:
        # joint limits as the table's
        assert np.allclose(m.joint(f"{leg}.hip").range, [-table(m, "hip_range"), table(m, "hip_range")])
        assert np.allclose(m.joint(f"{leg}.abduction").range, [-table(m, "abd_range"), table(m, "abd_range")])
        assert np.allclose(m.joint(f"{leg}.knee").range, [0, table(m, "knee_max") - table(m, "knee_min")])
        # servo torque limits
        for j in ("hip", "abduction"):
            assert np.allclose(m.actuator(f"{leg}.{j}").forcerange, [-3.0, 3.0])
    d = mujoco.MjData(m)
    knee_min, knee_max = table(m, "knee_min"), table(m, "knee_max")
    # Segment lengths and the pantograph, as MuJoCo poses the legs: with the knee flexed by x
    # (and the ankle where the coupling puts it) the foot is at the table's leg length, and
    # the distal segment stays parallel to the femur.
    for x in [0.0, 0.4, knee_max - knee_min]:
        d.qpos[:] = m.qpos0
        for leg in LEGS:
            d.qpos[m.joint(f"{leg}.knee").qposadr[0]] = x
            d.qpos[m.joint(f"{leg}.ankle").qposadr[0]] = x
        mujoco.mj_forward(m, d)
        assert np.all(np.abs(d.efc_pos[d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY]) < 1e-12)
        for leg in LEGS:
            hip = d.xanchor[m.joint(f"{leg}.hip").id]
            knee = d.xanchor[m.joint(f"{leg}.knee").id]
            ankle = d.xanchor[m.joint(f"{leg}.ankle").id]
            foot = d.geom_xpos[m.geom(f"{leg}.foot").id]
            assert math.isclose(np.linalg.norm(knee - hip), table(m, "femur_length"), rel_tol=1e-9)
            assert math.isclose(np.linalg.norm(ankle - knee), table(m, "tibia_length"), rel_tol=1e-9)
            assert math.isclose(np.linalg.norm(foot - ankle), table(m, "distal_length"), rel_tol=1e-9)
            assert math.isclose(np.linalg.norm(foot - hip), leg_length(m, knee_min + x), rel_tol=1e-9)
            femur = d.xmat[m.body(f"{leg}.femur").id].reshape(3, 3)
            distal = d.xmat[m.body(f"{leg}.distal").id].reshape(3, 3)
            assert np.allclose(femur, distal, atol=1e-12)


def ode_plant(name="ode"):
    from fmpy import extract, read_model_description

    path = need(ROOT / "target/fmu/OncillaPlant.fmu", "run `make fmu` to package the plant FMU")
    md = read_model_description(str(path))
    s = make_slave(md, extract(str(path)), name=name)
    s.instantiate(loggingOn=False, callbacks=Log().callbacks)
    return s, {v.name: v.valueReference for v in md.modelVariables}


def test_stands_at_the_ode_plants_height():
    """Zero targets for 2 s: both robots settle standing; MuJoCo's trunk height within 15 % of
    the ODE plant's (its soft contact sinks the feet a little), its feet carrying the weight."""
    ode, vr = ode_plant()
    initialized(ode)
    mj = om.MujocoPlant()
    for k in range(round(2.0 / STEP)):
        ode.doStep(k * STEP, STEP)
        mj.do_step(STEP)
    z_ode = ode.getReal([vr["trunk.z"]])[0]
    assert ode.getInteger([vr["status"]]) == [0] and mj.status == om.RUNNING
    ode.terminate()
    ode.freeInstance()
    z_mj = mj.get("trunk.z")
    print(f"standing trunk height: ODE {z_ode:.4f} m, MuJoCo {z_mj:.4f} m")
    assert abs(z_mj - z_ode) < 0.15 * z_ode
    weight = 5.1 * 9.81
    assert abs(sum(mj.get(f"{leg}.force") for leg in LEGS) - weight) < 0.02 * weight
    assert all(mj.get(f"{leg}.contact") for leg in LEGS)
    # at rest: the gyro reads (nearly) nothing, the knees sit compressed by the load above full
    # extension (the spring gives way), under the cable's full flexion
    assert max(abs(mj.get(f"gyro_{a}")) for a in "xyz") < 1e-3
    assert all(0.0 < mj.get(f"measured.{leg}.knee") < 0.2 for leg in LEGS)


def test_conventions_and_episode_ends():
    """In the air (2 m up) the targets move the feet as the controller's convention says
    (hip +: forward, abduction +: outward on both sides, knee 1: the leg at full flexion), the
    measured joints follow them; a trunk upside down ends the episode as fallen."""
    for targets, check in [
        ([0.3, 0.0, 0.0], lambda f, leg: f[0] > 0.03),
        ([0.0, 0.0, 0.2], lambda f, leg: f[1] * (1 if leg in ("LF", "LH") else -1) > 0.02),
    ]:
        p = om.MujocoPlant({"start.height": 2.0})
        p.set_targets(targets * 4)
        p.do_step(0.3)
        for i, leg in enumerate(LEGS):
            foot = p.data.geom_xpos[p.model.geom(f"{leg}.foot").id] - p.data.xpos[p.model.body(f"{leg}.femur").id]
            # in the trunk's frame, which the swinging legs' reaction turns
            rel = p.data.xmat[p.model.body("trunk").id].reshape(3, 3).T @ foot
            assert check(rel, leg), (targets, leg, rel)
            for j, name in enumerate(om.JOINTS):
                assert abs(p.get(f"measured.{leg}.{name}") - targets[j]) < 0.02, (leg, name)
    p = om.MujocoPlant({"start.height": 2.0})
    p.set_targets([0.0, 1.0, 0.0] * 4)
    p.do_step(0.3)
    m = p.model
    lengths = [
        np.linalg.norm(p.data.geom_xpos[m.geom(f"{leg}.foot").id] - p.data.xanchor[m.joint(f"{leg}.hip").id])
        for leg in LEGS
    ]
    full = leg_length(m, table(m, "knee_max"))
    assert all(abs(length - full) < 0.01 for length in lengths), lengths
    # upside down: tilted past 1 rad, a fall with the plant FMU's code 2 at the first step,
    # after which the plant steps no more
    p = om.MujocoPlant({"start.height": 0.1})
    p.data.qpos[3:7] = [0.0, 1.0, 0.0, 0.0]
    p.do_step(1.0)
    assert (p.status, p.fall_reason) == (om.FALLEN, om.TILT)
    assert p.get("status") == 1 and p.get("fall_reason") == 2
    assert p.get("physics.time") == pytest.approx(p.model.opt.timestep)


def controller():
    from fmpy import extract, read_model_description

    path = need(ROOT / "target/fmu/CpgFeedbackController.fmu", "run `make fmu` to package the FMU")
    md = read_model_description(str(path))
    s = make_slave(md, extract(str(path)), name="ctl")
    s.instantiate(loggingOn=False, callbacks=Log().callbacks)
    return s, {v.name: v.valueReference for v in md.modelVariables}


def walk(plant, seconds=10.0):
    """The controller FMU's open loop (its default: zero feedback weights) driving `plant`, an
    adapter with get(names), get_bool(names), set_targets(values), step(t), status(): both step
    with the other's outputs at t_k, name to name. Returns the distance, the trunk's heading
    drift (rad) and the status at the end."""
    ctl, c = controller()
    initialized(ctl)
    targets = [c[n] for n in om.TARGETS]
    for k in range(round(seconds / STEP)):
        theta = ctl.getReal(targets)
        reals, bools = plant.get(REALS), plant.get_bool(BOOLS)
        plant.set_targets(theta)
        ctl.setReal([c[n] for n in REALS], reals)
        ctl.setBoolean([c[n] for n in BOOLS], bools)
        ctl.doStep(k * STEP, STEP)
        plant.step(k * STEP)
        if plant.status() != 0:
            break
    ctl.terminate()
    ctl.freeInstance()
    distance, yaw = plant.get(["distance", "trunk.yaw"])
    return distance, yaw, plant.status()


class OdeAdapter:
    def __init__(self):
        self.s, self.vr = ode_plant()
        initialized(self.s)

    def get(self, names):
        return self.s.getReal([self.vr[n] for n in names])

    def get_bool(self, names):
        return self.s.getBoolean([self.vr[n] for n in names])

    def set_targets(self, values):
        self.s.setReal([self.vr[n] for n in om.TARGETS], values)

    def step(self, t):
        self.s.doStep(t, STEP)

    def status(self):
        return self.s.getInteger([self.vr["status"]])[0]


class MujocoAdapter:
    def __init__(self):
        self.p = om.MujocoPlant()

    def get(self, names):
        return [self.p.get(n) for n in names]

    get_bool = get

    def set_targets(self, values):
        self.p.set_targets(values)

    def step(self, t):
        self.p.do_step(STEP)
        # how far the pantograph's coupling gives way (ankle angle - knee angle, rad)
        q, m = self.p.data.qpos, self.p.model
        gap = max(abs(q[m.joint(f"{leg}.ankle").qposadr[0]] - q[m.joint(f"{leg}.knee").qposadr[0]]) for leg in LEGS)
        self.pantograph_gap = max(getattr(self, "pantograph_gap", 0.0), gap)

    def status(self):
        return self.p.status


def test_open_loop_walks_forward_at_the_ode_plants_speed():
    """10 s of the open loop on flat ground in each engine: MuJoCo's robot does not fall, walks
    forward, and its speed is within a factor of 1.5 of the ODE plant's."""
    ode = OdeAdapter()
    d_ode, yaw_ode, status_ode = walk(ode)
    ode.s.terminate()
    ode.s.freeInstance()
    mj = MujocoAdapter()
    d_mj, yaw_mj, status_mj = walk(mj)
    print(
        f"open loop, 10 s flat: ODE {d_ode / 10:.3f} m/s (yaw {yaw_ode:+.2f} rad), "
        f"MuJoCo {d_mj / 10:.3f} m/s (yaw {yaw_mj:+.2f} rad), ratio {d_mj / d_ode:.3f}; "
        f"pantograph gives way by at most {mj.pantograph_gap:.3f} rad"
    )
    assert status_ode == 0 and status_mj == 0
    assert d_ode > 1.0 and d_mj > 1.0
    assert 1 / 1.5 < d_mj / d_ode < 1.5
    # the legs stay pantographs while walking: the distal segment within 0.1 rad of parallel
    assert mj.pantograph_gap < 0.1


def test_slope_world_is_the_ode_plants_profile():
    """The slope world's ground, found by casting rays down onto MuJoCo's geoms, is the ODE
    plant's profile: flat to the run-up, down at the angle over the length, flat after; the
    robot starts 1 mm above it and stands."""
    p = om.MujocoPlant({"terrain.kind": 1, "terrain.slope.angle": 0.3, "terrain.slope.run_up": 0.5, "terrain.slope.length": 1.0})
    m, d = p.model, p.data
    geomid = np.zeros(1, dtype=np.int32)
    robot = m.body("trunk").id
    for x in [-2.5, 0.0, 0.49, 0.51, 1.0, 1.49, 1.51, 4.0]:
        for y in [-2.0, 0.7]:
            top = 1.0
            dist = mujoco.mj_ray(m, d, np.array([x, y, top]), np.array([0.0, 0.0, -1.0]), None, 1, robot, geomid)
            expected = 0.0 if x < 0.5 else -(min(x, 1.5) - 0.5) * math.tan(0.3)
            assert abs((top - dist) - expected) < 1e-9, (x, y, top - dist, expected)
    assert p.get("trunk.z") == pytest.approx(m.qpos0[2], abs=1e-12)
    p.do_step(1.0)
    assert p.status == om.RUNNING and all(p.get(f"{leg}.contact") for leg in LEGS)
