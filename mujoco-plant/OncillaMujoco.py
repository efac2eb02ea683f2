"""OncillaMujoco.fmu: the MuJoCo plant (oncilla_mujoco.py) as an FMI 2.0 Co-Simulation FMU, by
pythonfmu, with the variable names, types and units of OncillaPlant.fmu for what it models: the
12 joint targets in; gyro, optical flow (0: no camera), trunk pose and velocity, measured
joints, foot contacts and forces, distance, physics time, status and fall reason out; the world
parameters of flat ground and slopes, the start pose, the physics step and seed, the gyro
noise. Height maps and the camera are not modelled, so their parameters are not offered.

Built by `python mujoco-plant/build_fmu.py --out target/fmu/OncillaMujoco.fmu` (`make fmu`
calls it); it needs Python with `mujoco` (tests/python/requirements.txt) where it runs.
"""

from xml.etree.ElementTree import Element, SubElement

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

import oncilla_mujoco as om

# Units of the variables (the plant FMU's: plant-fmu/src/variables.rs), by SI base units.
UNITS = {
    "m": {"m": "1"},
    "rad": {"rad": "1"},
    "rad/s": {"rad": "1", "s": "-1"},
    "m/s": {"m": "1", "s": "-1"},
    "N": {"kg": "1", "m": "1", "s": "-2"},
    "s": {"s": "1"},
}

REAL_PARAMETERS = {
    "terrain.slope.angle": ("rad", "slope angle, > 0 going down in +x"),
    "terrain.slope.run_up": ("m", "x where the slope starts (the robot starts at x = 0)"),
    "terrain.slope.length": ("m", "horizontal length of the slope"),
    "terrain.slope.finish": ("m", "x of the finish line (status 2 when the trunk crosses it)"),
    "start.x": ("m", "start position of the trunk centre in x, at least 0.5 m inside the terrain's ground"),
    "start.y": ("m", "start position in y"),
    "start.yaw": ("rad", "start heading about +z"),
    "start.height": ("m", "extra start height above the standing pose"),
    "physics.dt": ("s", "physics step of MuJoCo"),
    "sensors.gyro_noise": ("rad/s", "standard deviation of white Gaussian noise on each gyro axis"),
}
INTEGER_PARAMETERS = {
    "terrain.kind": "the world: 0 flat, 1 slope (height maps, 2, are not modelled in MuJoCo)",
    "physics.iterations": "accepted for OncillaPlant.fmu's interface; MuJoCo's solver iterates to its tolerance",
    "physics.seed": "seed of the gyro noise, low 32 bits",
    "physics.seed_high": "that seed's high 32 bits",
}


def real_outputs():
    """(name, unit, description) of every Real output."""
    rows = [(f"gyro_{a}", "rad/s", f"gyro: trunk angular rate about its {a} axis, with the configured noise") for a in "xyz"]
    rows += [(f, None, "optical flow: 0, no camera in the MuJoCo plant") for f in om.FLOW]
    rows += [(f"trunk.{a}", "m", f"trunk centre {a} (world)") for a in "xyz"]
    rows += [(f"trunk.{a}", "rad", f"trunk {a}, Z-Y-X Euler angles") for a in ("roll", "pitch", "yaw")]
    rows += [(f"trunk.{a}", "m/s", f"trunk velocity along world {a[1]}") for a in ("vx", "vy", "vz")]
    rows += [
        (f"measured.{t}", None if t.endswith("knee") else "rad", f"{t} joint as measured, in its target's convention")
        for t in om.TARGETS
    ]
    rows += [(f"{leg}.force", "N", f"{leg} foot vertical ground reaction during the last physics step") for leg in om.LEGS]
    rows += [("distance", "m", "forward distance travelled in x since the start"), ("physics.time", "s", "the physics' own time")]
    return rows


class OncillaMujoco(Fmi2Slave):
    """The Oncilla in MuJoCo; the plant is built at fmi2ExitInitializationMode from the
    parameters set until then."""

    author = "cpg-feedback"
    description = "The Oncilla quadruped in MuJoCo, with OncillaPlant.fmu's variables (flat ground and slopes)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.params = dict(om.PARAMETERS)
        self.targets = [0.0] * 12
        self.plant = None
        self._preview = None
        self._units = {}
        for i, name in enumerate(om.TARGETS):
            unit = None if name.endswith("knee") else "rad"
            self._register(
                Real(name, causality=Fmi2Causality.input, variability=Fmi2Variability.continuous, start=0.0,
                     description=f"{name} joint target (held over each step; clamped to the joint's range)",
                     getter=lambda i=i: self.targets[i], setter=lambda v, i=i: self._set_target(i, v)),
                unit,
            )
        for name, unit, what in real_outputs():
            self._register(Real(name, causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                                description=what, getter=lambda n=name: float(self._out(n))), unit)
        for leg in om.LEGS:
            name = f"{leg}.contact"
            self._register(Boolean(name, causality=Fmi2Causality.output, variability=Fmi2Variability.discrete,
                                   description=f"{leg} foot touched the ground during the last physics step",
                                   getter=lambda n=name: bool(self._out(n))), None)
        for name, what in [("status", "episode status: 0 running, 1 fallen, 2 finished"),
                           ("fall_reason", "why the episode ended early, OncillaPlant.fmu's codes")]:
            self._register(Integer(name, causality=Fmi2Causality.output, variability=Fmi2Variability.discrete,
                                   description=what, getter=lambda n=name: int(self._out(n))), None)
        for name, what in INTEGER_PARAMETERS.items():
            self._register(Integer(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                                   start=int(om.PARAMETERS[name]), description=what,
                                   getter=lambda n=name: int(self.params[n]),
                                   setter=lambda v, n=name: self._set_parameter(n, int(v))), None)
        for name, (unit, what) in REAL_PARAMETERS.items():
            self._register(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                                start=float(om.PARAMETERS[name]), description=what,
                                getter=lambda n=name: float(self.params[n]),
                                setter=lambda v, n=name: self._set_parameter(n, float(v))), unit)

    def _register(self, var, unit):
        # Names contain dots: the getters and setters are given, not looked up as attributes.
        self.register_variable(var, nested=False)
        if unit is not None:
            self._units[var.name] = unit

    def _set_target(self, i, v):
        self.targets[i] = float(v)

    def _set_parameter(self, name, v):
        if self.plant is not None:
            raise RuntimeError(f"{name} is a parameter: set it before fmi2ExitInitializationMode")
        self.params[name] = v

    def _out(self, name):
        if self.plant is not None:
            return self.plant.get(name)
        # Outputs read before initialization: those of the plant of the parameters so far
        # (kept while they stay the same: building one reads and compiles the MJCF).
        if self._preview is None or self._preview.parameters != {**om.PARAMETERS, **self.params}:
            self._preview = om.MujocoPlant(self.params)
        return self._preview.get(name)

    def exit_initialization_mode(self):
        self.plant = om.MujocoPlant(self.params)

    def do_step(self, current_time, step_size):
        self.plant.set_targets(self.targets)
        self.plant.do_step(step_size)
        return True

    def to_xml(self, model_options=dict()):
        """pythonfmu's model description with the units of OncillaPlant.fmu: `UnitDefinitions`,
        each Real's `unit`, outputs without direct feedthrough (`dependencies=""`: every output
        is the state after the last step, as the plant FMU's), and the outputs as the initial
        unknowns."""
        root = super().to_xml(model_options)
        units = Element("UnitDefinitions")
        for name, base in UNITS.items():
            SubElement(SubElement(units, "Unit", name=name), "BaseUnit", base)
        # UnitDefinitions come right after the CoSimulation element (FMI 2.0 schema order).
        root.insert(list(root).index(root.find("CoSimulation")) + 1, units)
        for sv in root.find("ModelVariables"):
            unit = self._units.get(sv.get("name"))
            if unit is not None:
                sv.find("Real").set("unit", unit)
        structure = root.find("ModelStructure")
        initial = SubElement(structure, "InitialUnknowns")
        for unknown in structure.find("Outputs"):
            unknown.set("dependencies", "")
            # Outputs are calculated at initialization (from the parameters), as the plant FMU's.
            SubElement(initial, "Unknown", index=unknown.get("index"))
        return root
