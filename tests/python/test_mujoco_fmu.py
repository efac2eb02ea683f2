"""OncillaMujoco.fmu (the Rust MuJoCo plant of physics-mujoco over the plant FMU's table and FMI
layer, plant-fmu/mujoco): fmpy validates it; its variables are OncillaPlant.fmu's (names,
causalities, types, units, start values); and the controller FMU drives it by name in fmpy and
libcosim, giving the trajectory of the Python MuJoCo plant (mujoco-plant/oncilla_mujoco.py)
stepped in process, bit for bit: the two ports of the plant run one libmujoco on one MJCF."""

import subprocess
import sys

import pytest
from fmpy import extract, read_model_description
from fmpy.validation import validate_fmu

from conftest import MUJOCO_FMU, RELEASE, Log, PLANT_FMU, ROOT, initialized, make_slave, need

sys.path.insert(0, str(ROOT / "mujoco-plant"))
import oncilla_mujoco as om  # noqa: E402

STEP = 0.006


@pytest.fixture(scope="module")
def mujoco_fmu():
    path = need(MUJOCO_FMU, "run `make mujoco-fmu` to package OncillaMujoco.fmu")
    return path, read_model_description(str(path))


def test_fmpy_validates_it(mujoco_fmu):
    path, md = mujoco_fmu
    assert validate_fmu(str(path)) == []
    assert md.fmiVersion == "2.0" and md.coSimulation.modelIdentifier == "OncillaMujoco"


def test_same_names_types_and_units_as_the_ode_plant_fmu(mujoco_fmu):
    _, md = mujoco_fmu
    ode = {v.name: v for v in read_model_description(str(need(PLANT_FMU, "run `make fmu`"))).modelVariables}
    mine = {v.name: v for v in md.modelVariables}
    # every variable of the plant FMU (the camera's parameters too: camera.on is refused at
    # initialization), at the same value reference
    assert list(mine) == list(ode)
    for name, v in mine.items():
        o = ode[name]
        assert (v.causality, v.type, v.unit, v.variability, v.valueReference) == (
            o.causality, o.type, o.unit, o.variability, o.valueReference), name
        if v.causality in ("parameter", "input"):
            assert v.start == o.start and (v.min, v.max) == (o.min, o.max), name
    # the controller's inputs and outputs meet it name to name
    assert all(mine[t].causality == "input" for t in om.TARGETS)
    for name in ["gyro_x", "gyro_y", "gyro_z", "LF.contact", "RH.force", "trunk.pitch", "distance", "status"]:
        assert mine[name].causality == "output", name


def test_the_controller_drives_it_by_name_as_the_plant_in_process(mujoco_fmu):
    path, md = mujoco_fmu
    ctl_path = need(ROOT / "target/fmu/CpgFeedbackController.fmu", "run `make fmu`")
    cmd = read_model_description(str(ctl_path))
    c = {v.name: v.valueReference for v in cmd.modelVariables}
    p = {v.name: v.valueReference for v in md.modelVariables}
    sensors = [n for n in c if n in p and p[n] is not None and n not in om.TARGETS]
    reals = [n for n in sensors if n not in ("LF.contact", "RF.contact", "LH.contact", "RH.contact")]
    bools = [n for n in sensors if n not in reals]
    assert len(reals) == 15 and len(bools) == 4

    def run(plant_fmu, noise):
        ctl = make_slave(cmd, extract(str(ctl_path)), name="ctl")
        ctl.instantiate(loggingOn=False, callbacks=Log().callbacks)
        initialized(ctl)
        if plant_fmu:
            s = make_slave(md, extract(str(path)), name="mj")
            s.instantiate(loggingOn=False, callbacks=Log().callbacks)
            s.setReal([p["terrain.slope.angle"], p["sensors.gyro_noise"]], [0.3, noise])
            s.setInteger([p["terrain.kind"], p["physics.seed"]], [1, 7])
            initialized(s)
            get = lambda names: s.getReal([p[n] for n in names])  # noqa: E731
            get_bool = lambda names: s.getBoolean([p[n] for n in names])  # noqa: E731
            put = lambda th: s.setReal([p[n] for n in om.TARGETS], th)  # noqa: E731
            step = lambda t: s.doStep(t, STEP)  # noqa: E731
        else:
            pl = om.MujocoPlant({"terrain.kind": 1, "terrain.slope.angle": 0.3, "sensors.gyro_noise": noise, "physics.seed": 7})
            get = get_bool = lambda names: [pl.get(n) for n in names]  # noqa: E731
            put = pl.set_targets
            step = lambda t: pl.do_step(STEP)  # noqa: E731
        rows = []
        for k in range(300):
            theta = ctl.getReal([c[n] for n in om.TARGETS])
            r, b = get(reals), get_bool(bools)
            put(theta)
            ctl.setReal([c[n] for n in reals], r)
            ctl.setBoolean([c[n] for n in bools], b)
            ctl.doStep(k * STEP, STEP)
            step(k * STEP)
            rows.append(get(["trunk.x", "trunk.z", "trunk.pitch", "gyro_y", "LF.force"]) + [int(x) for x in get_bool(bools)])
        if plant_fmu:
            s.terminate()
            s.freeInstance()
        ctl.terminate()
        ctl.freeInstance()
        return rows

    # Without noise, the Rust plant in the FMU and the Python plant in process are one
    # simulation (the noise streams differ: ChaCha8 as the ODE plant's, numpy's).
    through_fmu, in_process = run(True, 0.0), run(False, 0.0)
    assert through_fmu == in_process
    # it walked (so the comparison above means something)
    assert through_fmu[-1][0] > 0.3 and through_fmu[-1][1] > 0.15
    # the gyro noise is on when set: every reading differs from the noise-free one
    noisy = run(True, 0.02)
    assert all(a[3] != b[3] for a, b in zip(noisy, through_fmu))
    assert len({row[3] for row in noisy}) == len(noisy)


def test_libcosim_runs_the_checked_in_ssd_with_the_mujoco_plant_swapped_in(mujoco_fmu, tmp_path):
    """The checked-in SSD, its plant component's source pointed at OncillaMujoco.fmu, and its
    bindings (ssp/plant.ssv: a 0.4 rad slope, every parameter of the plant FMU): libcosim
    connects the controller FMU to it by name and runs the slope episode as the in-process
    Python MuJoCo plant does under the same coupling, bit for bit."""
    import zipfile

    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    import ssp_support as S
    from conftest import FMU

    path, _ = mujoco_fmu
    ssd = S.SSD.read_text()
    assert ssd.count('source="resources/OncillaPlant.fmu"') == 1
    # the Python plant has no height-map or camera parameters (their values are unused here)
    params = {k: v for k, v in S.read_ssv(S.SSV).items() if not k.startswith(("terrain.heightmap.", "camera."))}
    assert params["terrain.kind"] == 1 and params["terrain.slope.angle"] == 0.4
    ssp = tmp_path / "mujoco.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.writestr("SystemStructure.ssd", ssd.replace("resources/OncillaPlant.fmu", "resources/OncillaMujoco.fmu"))
        z.write(FMU, "resources/CpgFeedbackController.fmu")
        z.write(path, "resources/OncillaMujoco.fmu")
        z.write(S.SSV, "resources/plant.ssv")
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=int(round(STEP * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(idx["plant"])}
    names = ["trunk.x", "trunk.z", "trunk.pitch", "gyro_y"]
    cosim = []
    for _ in range(333):
        assert ex.step()
        cosim.append(obs.last_real_values(idx["plant"], [refs[n] for n in names]))

    # the same coupling in process: both step with the other's outputs at t_k, and the step
    # size as libcosim gives it (the difference of the step's ends in integer nanoseconds
    # converted to seconds, which is not always 0.006 to the last bit; the controller's RK4
    # integrates over it)
    cmd = read_model_description(str(FMU))
    c = {v.name: v.valueReference for v in cmd.modelVariables}
    ctl = make_slave(cmd, extract(str(FMU)), name="ctl")
    ctl.instantiate(loggingOn=False, callbacks=Log().callbacks)
    initialized(ctl)
    plant = om.MujocoPlant(params)
    sensors = ["gyro_x", "gyro_y", "gyro_z"] + om.FLOW + [f"{leg}.force" for leg in om.LEGS]
    contacts = [f"{leg}.contact" for leg in om.LEGS]
    local = []
    for k in range(333):
        theta = ctl.getReal([c[n] for n in om.TARGETS])
        r, b = [plant.get(n) for n in sensors], [plant.get(n) for n in contacts]
        plant.set_targets(theta)
        ctl.setReal([c[n] for n in sensors], r)
        ctl.setBoolean([c[n] for n in contacts], b)
        ns = round(STEP * 1e9)
        ctl.doStep(k * ns / 1e9, (k + 1) * ns / 1e9 - k * ns / 1e9)
        plant.do_step(STEP)
        local.append([plant.get(n) for n in names])
    ctl.terminate()
    ctl.freeInstance()
    assert cosim == local
    # it walked onto the slope's start, 1 m ahead, in those 2 s
    assert cosim[-1][0] > 0.8 + params["start.x"]


@pytest.mark.parametrize(
    "integers, reals, needle",
    [
        ({"terrain.kind": 1}, {"start.x": 60.0}, "off this terrain's ground"),
        ({"terrain.kind": 2}, {"start.x": 60.0}, "off this terrain's ground"),
    ],
)
def test_a_world_it_cannot_build_is_refused_at_initialization_naming_why(mujoco_fmu, integers, reals, needle):
    """As the plant FMU refuses a start off the terrain at fmi2ExitInitializationMode, with
    fmi2Error and the reason in its log; the instance stays usable."""
    path, md = mujoco_fmu
    vr = {v.name: v.valueReference for v in md.modelVariables}
    log = Log()
    s = make_slave(md, extract(str(path)), name="bad")
    s.instantiate(loggingOn=True, callbacks=log.callbacks)
    s.setInteger([vr[n] for n in integers], list(integers.values()))
    if reals:
        s.setReal([vr[n] for n in reals], list(reals.values()))
    s.setupExperiment(startTime=0)
    s.enterInitializationMode()
    with pytest.raises(Exception, match="fmi2ExitInitializationMode failed"):
        s.exitInitializationMode()
    assert any(needle in m[3] for m in log.messages), log.messages
    # a world it can build, and it steps
    s.setInteger([vr["terrain.kind"]], [0])
    s.setReal([vr["start.x"]], [0.0])
    s.exitInitializationMode()
    s.doStep(0.0, STEP)
    assert s.getInteger([vr["status"]]) == [0]
    s.terminate()
    s.freeInstance()


def test_the_camera_is_refused_at_initialization_naming_why(mujoco_fmu):
    path, md = mujoco_fmu
    vr = {v.name: v.valueReference for v in md.modelVariables}
    log = Log()
    s = make_slave(md, extract(str(path)), name="camera")
    s.instantiate(loggingOn=True, callbacks=log.callbacks)
    s.setBoolean([vr["camera.on"]], [True])
    s.setupExperiment(startTime=0)
    s.enterInitializationMode()
    with pytest.raises(Exception, match="fmi2ExitInitializationMode failed"):
        s.exitInitializationMode()
    assert any("does not model the trunk camera" in m[3] for m in log.messages), log.messages
    s.freeInstance()


def test_it_ships_libmujoco_and_runs_without_the_python_package(mujoco_fmu, tmp_path):
    """binaries/linux64/ holds the model's binary and the libmujoco it needs, found through its
    $ORIGIN run path; in a Python without `mujoco` imported, the library loaded is that copy."""
    import subprocess
    import zipfile

    from test_plant_fmu_selfcontained import SYSTEM, dynamic

    path, _ = mujoco_fmu
    with zipfile.ZipFile(path) as z:
        z.extractall(tmp_path)
    binaries = tmp_path / "binaries" / "linux64"
    shipped = {p.name for p in binaries.iterdir()} - {"OncillaMujoco.so"}
    assert len(shipped) == 1 and next(iter(shipped)).startswith("libmujoco.so.")
    needed = set(dynamic(binaries / "OncillaMujoco.so", "NEEDED"))
    assert shipped <= needed and needed <= SYSTEM | shipped, needed
    assert dynamic(binaries / "OncillaMujoco.so", "RUNPATH") == ["$ORIGIN"]
    script = (
        "import sys, math\n"
        "from fmpy import extract, read_model_description\n"
        "from fmpy.fmi2 import FMU2Slave\n"
        "md = read_model_description(sys.argv[1])\n"
        "s = FMU2Slave(guid=md.guid, unzipDirectory=extract(sys.argv[1]), modelIdentifier='OncillaMujoco', instanceName='p')\n"
        "s.instantiate(); s.setupExperiment(startTime=0); s.enterInitializationMode(); s.exitInitializationMode()\n"
        "for k in range(200): s.doStep(k * 0.006, 0.006)\n"
        "z = s.getReal([v.valueReference for v in md.modelVariables if v.name == 'trunk.z'])[0]\n"
        "assert 'mujoco' not in sys.modules and math.isfinite(z) and z > 0.1, z\n"
        "print([l.split()[-1] for l in open('/proc/self/maps') if 'libmujoco' in l][0])\n"
    )
    out = subprocess.run([sys.executable, "-c", script, str(path)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    loaded = out.stdout.strip()
    assert "site-packages" not in loaded and loaded.endswith(next(iter(shipped))), loaded


def test_normalized_inputs_are_not_measured_in_ode_for_mujoco_episodes(mujoco_fmu, tmp_path):
    """Input normalization measures the network's inputs in process. An orchestrate built
    without the `mujoco` feature (as `make python-test` builds it) has only ODE in process, so
    with OncillaMujoco.fmu as the plant it refuses, naming the fix, instead of measuring another
    engine's robot."""
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "orchestrate"], cwd=ROOT, check=True)
    orchestrate = need(RELEASE / "orchestrate", "cargo build --release -p orchestrate")
    (tmp_path / "short.toml").write_text("[episode]\nduration_s = 0.5\n")
    run = subprocess.run(
        [str(orchestrate), "--pso", "--experiment", "slope", "--particles", "2", "--iterations", "1",
         "--normalize-inputs", "--controller", "native", "--plant-fmu", str(mujoco_fmu[0]),
         "--config", str(tmp_path / "short.toml"), "--out", str(tmp_path / "run")],
        cwd=tmp_path, capture_output=True, text=True,
    )
    assert run.returncode == 1, run.stderr
    for needle in ("MuJoCo", "mujoco` feature", "normalize_inputs"):
        assert needle in run.stderr, run.stderr
    assert not (tmp_path / "run" / "best_params.json").exists()
