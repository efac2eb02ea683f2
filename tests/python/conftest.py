"""Shared fixtures: the packaged FMU, fmpy slaves with a capturing logger, the Rust helpers."""

import pathlib
import shutil
import subprocess
import tempfile

import pytest
from fmpy import extract, read_model_description
from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2StepFinishedTYPE,
)

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "CpgFeedbackController.fmu"
PLANT_FMU = ROOT / "target" / "fmu" / "OncillaPlant.fmu"
MUJOCO_FMU = ROOT / "target" / "fmu" / "OncillaMujoco.fmu"
RELEASE = ROOT / "target" / "release"


def need(path: pathlib.Path, how: str) -> pathlib.Path:
    if not path.exists():
        pytest.fail(f"{path.relative_to(ROOT)} is missing; {how}")
    return path


@pytest.fixture(scope="session")
def fmu_path() -> pathlib.Path:
    return need(FMU, "run `make fmu` (make test does it) to package the FMU")


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def unzipdir(fmu_path):
    d = extract(str(fmu_path))
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def vr(model_description):
    """Variable name -> value reference."""
    return {v.name: v.valueReference for v in model_description.modelVariables}


class FmuUnderTest:
    """One of the project's FMUs with what the shared misuse and concurrency tests need of it:
    example variables of each kind, and an invalid parameter value with the word its error names."""

    def __init__(self, path, **names):
        self.path = path
        self.md = read_model_description(str(path))
        self.unzipdir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.__dict__.update(names)


# The example variable of each kind an FMU under test names, in this order.
KINDS = ("output", "input", "fixed_real", "fixed_integer", "boolean")

FMUS = {
    "controller": dict(
        path=FMU,
        **dict(zip(KINDS, ["LF.hip", "gyro_x", "gait.duty", "gait.pattern", "feedback_on"])),
        invalid=("gait.duty", 1.5, 0.6, "gait.duty"),
    ),
    "plant": dict(
        path=PLANT_FMU,
        **dict(zip(KINDS, ["trunk.x", "LF.hip", "physics.dt", "terrain.kind", "LF.contact"])),
        # In its declared range but off the height map's ground: refused when the plant is built.
        invalid=("start.x", 60.0, 0.0, "off this terrain"),
        before_invalid={"terrain.kind": 2},
    ),
    # The MuJoCo plant over the same FMI layer and table (make mujoco-fmu).
    "mujoco": dict(
        path=MUJOCO_FMU,
        **dict(zip(KINDS, ["trunk.x", "LF.hip", "physics.dt", "terrain.kind", "LF.contact"])),
        # In its declared range but off the slope's ground (MuJoCo has no height maps).
        invalid=("start.x", 60.0, 0.0, "off this terrain"),
        before_invalid={"terrain.kind": 1},
    ),
}


@pytest.fixture(scope="session")
def plant_path() -> pathlib.Path:
    return need(PLANT_FMU, "run `make fmu` (make test does it) to package the plant FMU")


@pytest.fixture(scope="session")
def plant(plant_path):
    """The plant FMU under test."""
    f = FmuUnderTest(**FMUS["plant"])
    yield f
    shutil.rmtree(f.unzipdir, ignore_errors=True)


@pytest.fixture(scope="session", params=sorted(FMUS))
def fut(request):
    """Each of the project's FMUs in turn."""
    spec = FMUS[request.param]
    need(spec["path"], "run `make fmu` (make test does it) to package both FMUs")
    f = FmuUnderTest(**spec)
    yield f
    shutil.rmtree(f.unzipdir, ignore_errors=True)


@pytest.fixture()
def fut_slave(fut):
    """An instantiated slave of each FMU with logging on and a capturing logger: (slave, log)."""
    log = Log()
    s = make_slave(fut.md, fut.unzipdir)
    s.instantiate(loggingOn=True, callbacks=log.callbacks)
    yield s, log
    s.freeInstance()


@pytest.fixture()
def tmp(tmp_path):
    return tmp_path


def rust_example(name: str) -> pathlib.Path:
    return need(RELEASE / "examples" / name, "run `make fmu` (it builds the Rust examples the tests use)")


class Log:
    """Captures the FMU's log messages: list of (instance, status, category, message)."""

    def __init__(self):
        self.messages = []

        def logger(env, instance, status, category, message):
            self.messages.append(
                (
                    (instance or b"").decode(),
                    status,
                    (category or b"").decode(),
                    (message or b"").decode(),
                )
            )

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.callbacks.stepFinished = fmi2StepFinishedTYPE()
        self.callbacks.componentEnvironment = None

    def errors(self):
        return [m for m in self.messages if m[2] == "logStatusError"]

    def last_error(self):
        errs = self.errors()
        return errs[-1][3] if errs else ""


def make_slave(model_description, unzipdir, name="ctl", guid=None):
    return FMU2Slave(
        guid=model_description.guid if guid is None else guid,
        unzipDirectory=unzipdir,
        modelIdentifier=model_description.coSimulation.modelIdentifier,
        instanceName=name,
    )


@pytest.fixture()
def slave(model_description, unzipdir):
    """An instantiated slave with logging on and a capturing logger: (slave, log)."""
    log = Log()
    s = make_slave(model_description, unzipdir)
    s.instantiate(loggingOn=True, callbacks=log.callbacks)
    yield s, log
    s.freeInstance()


def in_threads(work, n):
    """work(k) for k < n, each in its own thread at once; their results, in order."""
    import threading

    results, errors = [None] * n, []

    def run(k):
        try:
            results[k] = work(k)
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=run, args=(k,)) for k in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return results


def initialized(s, start=0.0, stop=None):
    s.setupExperiment(startTime=start, stopTime=stop)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s
