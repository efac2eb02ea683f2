"""The Oncilla in MuJoCo: a plant with the variables of OncillaPlant.fmu, without FMI.

The robot is `oncilla.xml` beside this file, generated from the ODE plant's model table
(`physics_ode::RobotSpec`) by `cargo run -p physics-ode --bin oncilla-mjcf -- --out
mujoco-plant/oncilla.xml`; how each part of the ODE model maps to MJCF is the doc of
`physics-ode/src/mjcf.rs`. This module adds what a static MJCF cannot say and the plant FMU's
interface:

- the world parameters of flat ground and slopes (`terrain.kind` 0 and 1; height maps,
  kind 2, are not built yet and are refused);
- the knee cable: a one-way stop at the cable's end point, wound towards the commanded flexion
  at `knee_speed`, moved every physics step as the ODE plant moves its joint stop (MuJoCo reads
  `jnt_range` at every step);
- the servos' speed limit: the hip and abduction actuators are position actuators whose law is
  kv (gain x error - speed); clamping the control to within speed / gain of the joint clamps the
  commanded speed as the ODE servo does;
- the sensors and outputs under the plant FMU's names and units (gyro in the trunk frame with
  its noise, trunk pose and velocity, measured joints in the targets' convention, foot contacts
  and vertical ground forces, distance, status and fall reason with the FMU's codes);
- the same episode ends: trunk contact, tilt past 1 rad, a non-finite state, a body faster than
  20 m/s or 200 rad/s, the trunk 0.5 m below the ground, leaving the terrain; a slope's finish
  line ends it as finished.

Contact parameters (in the MJCF, `physics_ode::mjcf::MjcfOptions`): the ODE plant's contact is
nearly rigid (ERP 0.2, CFM 1e-4 at 1.5 ms: a 1.3e6 N/m spring), which MuJoCo's soft contacts
cannot be at this step; `solref` = (3 ms, 1) is the stiffest MuJoCo integrates stably at the
1.5 ms step (its time constant at least two steps), critically damped, with MuJoCo's default
`solimp`. The joint stops and the pantograph's coupling have the same `solref`, for the same
reason (ODE's are rigid too; with MuJoCo's default 20 ms the coupling gave way by 1.5 rad). The
foot friction is the table's Coulomb coefficient (1.0) on MuJoCo's default pyramid cone. Nothing
was tuned to make the gait match the ODE plant's: these are the values chosen before the first
walk, and `sensitivity.py` shows what other choices give. (A `physics.dt` above 1.5 ms makes
MuJoCo raise the time constants to two steps: its `refsafe` rule.)

Not modelled: the trunk camera (the flow outputs are 0, as the ODE plant's with the camera off);
`physics.iterations` is accepted for the interface but MuJoCo's Newton solver iterates to its own
tolerance.
"""

from __future__ import annotations

import math
import pathlib
import re

import mujoco
import numpy as np

#: The MJCF of the robot, generated from the model table.
MJCF = pathlib.Path(__file__).resolve().parent / "oncilla.xml"

LEGS = ["LF", "RF", "LH", "RH"]
JOINTS = ["hip", "knee", "abduction"]
#: The 12 joint targets (inputs), leg-major, as the controller FMU outputs them.
TARGETS = [f"{leg}.{j}" for leg in LEGS for j in JOINTS]
#: The plant FMU's 8 optical-flow outputs (0 here: no camera).
FLOW = [f"flow[{p}].{a}" for p in range(1, 5) for a in "xy"]

#: Status codes of the `status` output (the plant FMU's).
RUNNING, FALLEN, FINISHED = 0, 1, 2
#: Fall reasons of the `fall_reason` output, by the plant FMU's codes.
TRUNK_CONTACT, TILT, NON_FINITE_STATE, EXPLODED, FELL_THROUGH, LEFT_TERRAIN = 1, 2, 4, 5, 6, 9

#: Parameters and their defaults, as OncillaPlant.fmu declares them.
PARAMETERS = {
    "terrain.kind": 0,
    "terrain.slope.angle": 0.4,
    "terrain.slope.run_up": 1.0,
    "terrain.slope.length": 1.5,
    "terrain.slope.finish": 3.9,
    "start.x": 0.0,
    "start.y": 0.0,
    "start.yaw": 0.0,
    "start.height": 0.0,
    "physics.dt": 0.0015,
    "physics.iterations": 20,
    "physics.seed": 0,
    "physics.seed_high": 0,
    "sensors.gyro_noise": 0.0,
}

# The ODE plant's episode limits (physics_ode::PlantConfig and terrain.rs).
FALL_TILT = 1.0
MAX_SPEED = 20.0
MAX_ANGULAR_SPEED = 200.0
FLAT_HALF_EXTENT = 1000.0
SLOPE_MARGIN = 3.0
SLOPE_HALF_WIDTH = 3.0


class Slope:
    """The slope world of the ODE plant: flat z = 0 up to `run_up`, descending at `angle` over
    the horizontal `length`, flat after; finish line at `finish`; ground over x from -3 m to 3 m
    past the slope's end and the finish, y within +-3 m."""

    def __init__(self, angle, run_up, length, finish):
        self.angle, self.run_up, self.length, self.finish = angle, run_up, length, finish
        self.drop = length * math.tan(angle)

    def height_at(self, x, y=0.0):
        if x < self.run_up:
            return 0.0
        if x >= self.run_up + self.length:
            return -self.drop
        return -(x - self.run_up) * math.tan(self.angle)

    def reference_normal(self, x):
        s = -math.tan(self.angle) if self.run_up <= x < self.run_up + self.length else 0.0
        n = np.array([-s, 0.0, 1.0])
        return n / np.linalg.norm(n)

    def extent(self):
        end = max(self.finish, self.run_up + self.length) + SLOPE_MARGIN
        return (-SLOPE_MARGIN, end), (-SLOPE_HALF_WIDTH, SLOPE_HALF_WIDTH)

    def geoms(self, floor_attrs):
        """MJCF geoms of the run-up and the slope as boxes whose top faces are the ground (the
        floor plane, moved down to the run-out, is the rest); `floor_attrs` are the floor's
        contact attributes."""
        t = 0.5  # box thickness (m): far more than a foot sinks
        x0, x1 = -SLOPE_MARGIN - 1.0, self.run_up
        run_up = (
            f'<geom name="run_up" type="box" size="{(x1 - x0) / 2} {SLOPE_HALF_WIDTH} {t / 2}" '
            f'pos="{(x0 + x1) / 2} 0 {-t / 2}" {floor_attrs}/>'
        )
        a = self.angle
        # The slope box's top face runs from (run_up, 0) to (run_up + length, -drop); its
        # centre lies half a thickness below the face's midpoint, along the face's normal.
        half_len = self.length / math.cos(a) / 2
        mid = np.array([self.run_up + self.length / 2, 0.0, -self.drop / 2])
        normal = np.array([math.sin(a), 0.0, math.cos(a)])
        c = mid - normal * t / 2
        slope = (
            f'<geom name="slope" type="box" size="{half_len} {SLOPE_HALF_WIDTH} {t / 2}" '
            f'pos="{c[0]} {c[1]} {c[2]}" quat="{math.cos(a / 2)} 0 {math.sin(a / 2)} 0" {floor_attrs}/>'
        )
        return [run_up, slope]


class Flat:
    """Flat ground at z = 0, ground within +-1000 m (the ODE plant's FLAT_HALF_EXTENT)."""

    finish = None

    def height_at(self, x, y=0.0):
        return 0.0

    def reference_normal(self, x):
        return np.array([0.0, 0.0, 1.0])

    def extent(self):
        return (-FLAT_HALF_EXTENT, FLAT_HALF_EXTENT), (-FLAT_HALF_EXTENT, FLAT_HALF_EXTENT)

    def geoms(self, floor_attrs):
        return []


class MujocoPlant:
    """The Oncilla on flat ground or a slope in MuJoCo, stepped with the 12 joint targets.

    Parameters are set by the plant FMU's names at construction (`MujocoPlant(**{"terrain.kind":
    1})` or `MujocoPlant({"terrain.kind": 1})`); inputs with `set`, outputs with `get` or
    `outputs()`, time advanced by `do_step(h)` (whole physics steps, as the plant FMU rounds).
    """

    def __init__(self, parameters=None, mjcf=MJCF, **more):
        p = dict(PARAMETERS)
        for name, value in {**(parameters or {}), **more}.items():
            if name not in p:
                raise KeyError(f"unknown parameter {name!r}")
            p[name] = value
        self.parameters = p
        kind = int(p["terrain.kind"])
        if kind == 0:
            self.terrain = Flat()
        elif kind == 1:
            self.terrain = Slope(
                p["terrain.slope.angle"], p["terrain.slope.run_up"], p["terrain.slope.length"], p["terrain.slope.finish"]
            )
        else:
            raise NotImplementedError(f"terrain.kind = {kind}: only flat (0) and slope (1) worlds are built in MuJoCo")
        xml = pathlib.Path(mjcf).read_text()
        self.model = mujoco.MjModel.from_xml_string(self._world(xml))
        m = self.model
        m.opt.timestep = float(p["physics.dt"])
        self.data = mujoco.MjData(m)
        self._numbers = {
            name[len("oncilla.") :]: float(m.numeric(name).data[0])
            for name in (m.numeric(i).name for i in range(m.nnumeric))
            if name.startswith("oncilla.")
        }
        self._index()
        self._place()
        seed = (int(p["physics.seed"]) & 0xFFFFFFFF) | ((int(p["physics.seed_high"]) & 0xFFFFFFFF) << 32)
        self._noise = np.random.default_rng(seed)
        self.targets = np.zeros(12)
        self.status, self.fall_reason = RUNNING, 0
        self._trunk_touch = False
        self._contacts = np.zeros(4, dtype=bool)
        self._forces = np.zeros(4)
        mujoco.mj_forward(m, self.data)
        self._sense()

    # --- building -------------------------------------------------------------------------

    def _world(self, xml):
        """The MJCF with this world's ground: the floor plane moved to the run-out level and
        the run-up and slope boxes beside it, with the floor's contact attributes."""
        floor = re.search(r'<geom name="floor"([^/]*)/>', xml)
        attrs = re.search(r'(contype=.*)', floor.group(1)).group(1).strip()
        extra = self.terrain.geoms(attrs)
        z = self.terrain.height_at(1e9)
        line = floor.group(0).replace('size="0 0 1"', f'size="0 0 1" pos="0 0 {z}"')
        return xml.replace(floor.group(0), "\n    ".join([line] + extra))

    def _index(self):
        m = self.model
        jid = lambda n: m.joint(n).id  # noqa: E731
        self._trunk = m.body("trunk").id
        self._trunk_geom = m.geom("trunk").id
        self._feet = [m.geom(f"{leg}.foot").id for leg in LEGS]
        self._ground = {m.geom(n).id for n in ("floor", "run_up", "slope") if _has_geom(m, n)}
        self._free = m.jnt_qposadr[jid("trunk")]
        self._free_v = m.jnt_dofadr[jid("trunk")]
        # qpos and dof addresses of each leg's hip, knee (flexion) and abduction, and joint ids
        # of the knees (their lower range bound is the cable).
        self._q = np.array([m.jnt_qposadr[jid(t)] for t in TARGETS])
        self._v = np.array([m.jnt_dofadr[jid(t)] for t in TARGETS])
        self._knees = np.array([jid(f"{leg}.knee") for leg in LEGS])
        self._act = {t: m.actuator(t).id for t in TARGETS if "knee" not in t}
        self._gyro = m.sensor("gyro").adr[0]

    def _place(self):
        """The start pose: the robot standing with its lowest foot 1 mm above the ground under
        the hips (the MJCF's build pose is that over z = 0), plus `start.height`, rotated by
        `start.yaw` (the ODE plant's start_height)."""
        p, m, d = self.parameters, self.model, self.data
        yaw = float(p["start.yaw"])
        x0, y0 = float(p["start.x"]), float(p["start.y"])
        (xlo, xhi), (ylo, yhi) = self.terrain.extent()
        if not (xlo + 0.5 <= x0 <= xhi - 0.5 and ylo + 0.5 <= y0 <= yhi - 0.5):
            raise ValueError(f"start ({x0}, {y0}) is off this terrain's ground (at least 0.5 m inside it)")
        c, s = math.cos(yaw), math.sin(yaw)
        ground = max(
            self.terrain.height_at(x0 + c * hx - s * hy, y0 + s * hx + c * hy)
            for hx, hy in (m.body_pos[m.body(f"{leg}.femur").id][:2] for leg in LEGS)
        )
        q = d.qpos
        q[self._free : self._free + 3] = [x0, y0, m.qpos0[self._free + 2] + ground + float(p["start.height"])]
        q[self._free + 3 : self._free + 7] = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        self.start_x = x0
        knee_min = self._numbers["knee_min"]
        self._cable = np.full(4, knee_min)
        self._set_cable()

    # --- the interface of OncillaPlant.fmu --------------------------------------------------

    def set(self, name, value):
        """Sets input `name` (a joint target, leg-major, in the controller's convention)."""
        self.targets[TARGETS.index(name)] = float(value)

    def set_targets(self, values):
        """Sets the 12 joint targets (leg-major LF, RF, LH, RH; hip rad, knee u, abduction rad)."""
        self.targets[:] = values

    def get(self, name):
        """Output or parameter `name`."""
        return self.outputs()[name] if name not in self.parameters else self.parameters[name]

    def do_step(self, h):
        """Advances by `h` seconds in whole physics steps (stopping at an episode's end)."""
        n = max(0, round(h / self.model.opt.timestep))
        for _ in range(n):
            if self.status != RUNNING:
                break
            self._physics_step()
        self._sense()

    def outputs(self):
        """Every output by its plant FMU name."""
        return dict(self._out)

    # --- one physics step -----------------------------------------------------------------

    def _physics_step(self):
        m, d, n = self.model, self.data, self._numbers
        if not np.all(np.isfinite(self.targets)):
            self._fall(3)  # non-finite joint target
            return
        t = self.targets.reshape(4, 3)
        q = d.qpos[self._q].reshape(4, 3)
        for i, leg in enumerate(LEGS):
            for j, (rng, gain, speed) in (
                (0, (n["hip_range"], n["hip_gain"], n["hip_speed"])),
                (2, (n["abd_range"], n["abd_gain"], n["abd_speed"])),
            ):
                # Clamped to the joint's range; the control within speed / gain of the joint,
                # so the commanded speed gain x error is clamped at the speed limit.
                goal = min(max(t[i, j], -rng), rng)
                lim = speed / gain
                d.ctrl[self._act[TARGETS[3 * i + j]]] = q[i, j] + min(max(goal - q[i, j], -lim), lim)
        # The knee cable, wound towards the commanded flexion at its speed limit.
        goal = n["knee_min"] + np.clip(t[:, 1], 0.0, 1.0) * (n["knee_max"] - n["knee_min"])
        step = n["knee_speed"] * m.opt.timestep
        self._cable += np.clip(goal - self._cable, -step, step)
        self._set_cable()
        mujoco.mj_step(m, d)
        self._read_contacts()
        self._check()

    def _set_cable(self):
        """The cable's end point as the knee's lower range bound (rad above full extension)."""
        self.model.jnt_range[self._knees, 0] = self._cable - self._numbers["knee_min"]

    def _read_contacts(self):
        m, d = self.model, self.data
        self._contacts[:] = False
        self._forces[:] = 0.0
        self._trunk_touch = False
        f6 = np.zeros(6)
        for k in range(d.ncon):
            c = d.contact[k]
            g1, g2 = c.geom1, c.geom2
            if self._trunk_geom in (g1, g2):
                self._trunk_touch = True
                continue
            for i, foot in enumerate(self._feet):
                if foot in (g1, g2):
                    mujoco.mj_contactForce(m, d, k, f6)
                    # In the contact frame (normal first, pointing from geom1 to geom2): the
                    # force on geom2; the foot's is its negative when the foot is geom1.
                    world = c.frame.reshape(3, 3).T @ f6[:3]
                    self._forces[i] += world[2] if foot == g2 else -world[2]
                    self._contacts[i] = True

    def _check(self):
        m, d = self.model, self.data
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            self._fall(NON_FINITE_STATE)
            return
        v6 = np.zeros(6)
        vmax = wmax = 0.0
        for b in range(1, m.nbody):
            mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, b, v6, 0)
            wmax = max(wmax, np.linalg.norm(v6[:3]))
            vmax = max(vmax, np.linalg.norm(v6[3:]))
        if vmax > MAX_SPEED or wmax > MAX_ANGULAR_SPEED:
            self._fall(EXPLODED)
            return
        x, y, z = d.xpos[self._trunk]
        (xlo, xhi), (ylo, yhi) = self.terrain.extent()
        if not (xlo <= x <= xhi and ylo <= y <= yhi):
            self._fall(LEFT_TERRAIN)
            return
        if z < self.terrain.height_at(x, y) - 0.5:
            self._fall(FELL_THROUGH)
            return
        if self._trunk_touch:
            self._fall(TRUNK_CONTACT)
            return
        up = d.xmat[self._trunk].reshape(3, 3)[:, 2]
        tilt = math.acos(min(1.0, max(-1.0, float(up @ self.terrain.reference_normal(x)))))
        if tilt > FALL_TILT:
            self._fall(TILT)
            return
        if self.terrain.finish is not None and x >= self.terrain.finish:
            self.status = FINISHED

    def _fall(self, code):
        self.status, self.fall_reason = FALLEN, code

    # --- sensing ----------------------------------------------------------------------------

    def _sense(self):
        """The outputs now; fresh gyro noise at every call (once per communication step, as the
        plant FMU observes once per step)."""
        m, d, n = self.model, self.data, self._numbers
        out = {}
        gyro = np.array(d.sensordata[self._gyro : self._gyro + 3])
        sigma = float(self.parameters["sensors.gyro_noise"])
        if sigma > 0:
            gyro += sigma * self._noise.standard_normal(3)
        for a, g in zip("xyz", gyro):
            out[f"gyro_{a}"] = float(g)
        for f in FLOW:
            out[f] = 0.0
        pos = d.xpos[self._trunk]
        for a, v in zip("xyz", pos):
            out[f"trunk.{a}"] = float(v)
        for a, v in zip(["roll", "pitch", "yaw"], roll_pitch_yaw(d.xmat[self._trunk].reshape(3, 3))):
            out[f"trunk.{a}"] = v
        # The free joint's linear velocity is the trunk centre's (its centre of mass), world.
        for a, v in zip(["vx", "vy", "vz"], d.qvel[self._free_v : self._free_v + 3]):
            out[f"trunk.{a}"] = float(v)
        q = d.qpos[self._q]
        span = n["knee_max"] - n["knee_min"]
        for k, name in enumerate(TARGETS):
            out[f"measured.{name}"] = float(q[k] / span if name.endswith("knee") else q[k])
        for i, leg in enumerate(LEGS):
            out[f"{leg}.contact"] = bool(self._contacts[i])
            out[f"{leg}.force"] = float(self._forces[i])
        out["distance"] = float(pos[0] - self.start_x)
        out["physics.time"] = float(d.time)
        out["status"] = self.status
        out["fall_reason"] = self.fall_reason
        for name in TARGETS:
            out[name] = float(self.targets[TARGETS.index(name)])
        self._out = out


def roll_pitch_yaw(r):
    """Roll, pitch, yaw (rad, Z-Y-X Euler angles) of the body-to-world rotation `r`, as the
    plant FMU's (geometry::roll_pitch_yaw)."""
    pitch = math.asin(min(1.0, max(-1.0, -r[2, 0])))
    return math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0])


def _has_geom(m, name):
    return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name) >= 0
