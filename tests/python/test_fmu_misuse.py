"""Every misuse of the FMI API gets fmi2Error (or NULL) and a log line; the process survives and
the instance stays usable. Each test runs on both FMUs (the controller and the plant): they share
one FMI layer, and these are its rules."""

import ctypes
import math
import pathlib

import pytest
from fmpy.fmi2 import fmi2CoSimulation, fmi2ModelExchange

from conftest import FMUS, Log, initialized, make_slave

ERROR = 3


def resource_uri(unzipdir):
    return pathlib.Path(unzipdir, "resources").as_uri().encode()


def raw_instantiate(slave, log, name=b"x", kind=fmi2CoSimulation, guid=None, resources=None, unzipdir=None):
    return slave.fmi2Instantiate(
        name,
        kind,
        guid,
        resources if resources is not None else resource_uri(unzipdir),
        ctypes.byref(log.callbacks),
        0,
        1,
    )


@pytest.mark.parametrize(
    "case, kwargs, needle",
    [
        ("wrong GUID", dict(guid=b"{00000000-0000-0000-0000-000000000000}"), "GUID"),
        ("NULL GUID", dict(guid=None), "fmuGUID is NULL"),
        ("NULL name", dict(name=None), "instanceName is NULL"),
        ("empty name", dict(name=b""), "instance name is empty"),
        ("model exchange", dict(kind=fmi2ModelExchange), "Co-Simulation only"),
        ("bad resource URI", dict(resources=b"http://example.org/r"), "not a file: URI"),
    ],
)
def test_instantiate_refuses_bad_arguments(fut, case, kwargs, needle):
    log = Log()
    s = make_slave(fut.md, fut.unzipdir)
    kwargs = dict(kwargs)  # the parameter sets are shared by both FMUs
    if "guid" not in kwargs:
        kwargs["guid"] = fut.md.guid.encode()
    c = raw_instantiate(s, log, unzipdir=fut.unzipdir, **kwargs)
    assert not c, case
    assert needle in log.last_error(), (case, log.messages)


def test_controller_needs_its_parameter_file(model_description, unzipdir):
    log = Log()
    s = make_slave(model_description, unzipdir)
    c = raw_instantiate(s, log, guid=model_description.guid.encode(), resources=b"file:///nonexistent/resources")
    assert not c
    assert "cannot read the parameter file" in log.last_error(), log.messages


def test_illegal_call_sequences(fut, fut_slave):
    s, log = fut_slave
    vr = fut.vr
    with pytest.raises(Exception):
        s.doStep(0.0, 0.006)
    assert "fmi2DoStep is not allowed in state Instantiated" in log.last_error()
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert "not allowed in state Instantiated" in log.last_error()
    with pytest.raises(Exception):
        s.getReal([vr[fut.output]])
    assert "fmi2GetReal is not allowed" in log.last_error()
    initialized(s)
    with pytest.raises(Exception):
        s.setupExperiment(startTime=0.0)
    assert "fmi2SetupExperiment is not allowed in state StepComplete" in log.last_error()
    with pytest.raises(Exception):
        s.enterInitializationMode()
    s.terminate()
    with pytest.raises(Exception):
        s.doStep(0.0, 0.006)
    assert "terminated" in log.last_error()
    # reset brings it back
    s.reset()
    initialized(s)
    s.doStep(0.0, 0.006)


def test_bad_values_and_references(fut, fut_slave):
    s, log = fut_slave
    vr = fut.vr
    initialized(s)
    with pytest.raises(Exception):
        s.getReal([99999])
    assert "unknown value reference 99999" in log.last_error()
    with pytest.raises(Exception):
        s.getReal([vr[fut.boolean]])
    assert "is a Boolean variable" in log.last_error()
    for bad in (math.nan, math.inf):
        with pytest.raises(Exception):
            s.setReal([vr[fut.input]], [bad])
        assert "not finite" in log.last_error() and fut.input in log.last_error()
    assert s.getReal([vr[fut.input]]) == [0.0]
    with pytest.raises(Exception):
        s.setReal([vr[fut.fixed_real]], [0.5])
    assert f"`{fut.fixed_real}` is a fixed parameter" in log.last_error()
    with pytest.raises(Exception):
        s.setReal([vr[fut.output]], [0.1])
    assert "is an output" in log.last_error()
    with pytest.raises(Exception):
        s.setInteger([vr[fut.fixed_integer]], [1])
    assert "fixed parameter" in log.last_error()
    with pytest.raises(Exception):
        s.getString([0])
    # a step still works after all that
    s.doStep(0.0, 0.006)


def test_bad_steps(fut_slave):
    s, log = fut_slave
    initialized(s, stop=1.0)
    for h in (0.0, -0.006, math.nan):
        with pytest.raises(Exception):
            s.doStep(0.0, h)
        assert "communicationStepSize" in log.last_error()
    with pytest.raises(Exception):
        s.doStep(5.0, 0.006)
    assert "currentCommunicationPoint 5 does not match the FMU's time 0" in log.last_error()
    with pytest.raises(Exception):
        s.doStep(0.0, 2.0)
    assert "past stopTime" in log.last_error()
    s.doStep(0.0, 0.006)
    s.doStep(0.006, 0.006)


def test_a_step_of_unbounded_work_is_refused_and_the_instance_steps_on(fut_slave):
    s, log = fut_slave
    initialized(s)
    for h in (1e6, 1e300):
        with pytest.raises(Exception):
            s.doStep(0.0, h)
        assert "make the step shorter" in log.last_error()
    s.doStep(0.0, 0.006)
    s.doStep(0.006, 0.006)


def test_invalid_parameter_is_named_at_initialization(fut, fut_slave):
    s, log = fut_slave
    vr = fut.vr
    name, bad, good, needle = fut.invalid
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for other, value in getattr(fut, "before_invalid", {}).items():
        s.setInteger([vr[other]], [value])
    s.setReal([vr[name]], [bad])
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert needle in log.last_error()
    s.setReal([vr[name]], [good])
    s.exitInitializationMode()
    with pytest.raises(Exception):
        s.setInteger([vr[fut.fixed_integer]], [9])


def test_integer_parameters_keep_their_declared_range(fut, fut_slave):
    s, log = fut_slave
    v = next(v for v in fut.md.modelVariables if v.name == fut.fixed_integer)
    with pytest.raises(Exception):
        s.setInteger([v.valueReference], [int(v.max) + 1])
    assert f"`{fut.fixed_integer}` = {int(v.max) + 1} is outside" in log.last_error()


def test_null_component_and_unsupported_functions(fut, fut_slave):
    s, log = fut_slave
    vr = fut.vr
    # raw calls with a NULL instance: an error code, no crash
    assert s.dll.fmi2DoStep(None, ctypes.c_double(0.0), ctypes.c_double(0.006), 1) == ERROR
    assert s.dll.fmi2Reset(None) == ERROR
    s.dll.fmi2FreeInstance(None)
    initialized(s)
    with pytest.raises(Exception):
        s.getDirectionalDerivative([vr[fut.output]], [vr[fut.input]], [1.0])
    assert "not supported" in log.last_error()
    with pytest.raises(Exception):
        s.setRealInputDerivatives([vr[fut.input]], [1], [0.0])
    with pytest.raises(Exception):
        s.getRealOutputDerivatives([vr[fut.output]], [1])
    with pytest.raises(Exception):
        s.cancelStep()
    assert s.getRealStatus(2) == 0.0  # fmi2LastSuccessfulTime
    with pytest.raises(Exception):
        s.setDebugLogging(True, ["noSuchCategory"])
    assert "unknown log category `noSuchCategory`" in log.last_error()


def test_logging_categories_are_honoured(fut_slave):
    s, log = fut_slave
    s.setDebugLogging(True, ["logCalls"])
    n = len(log.messages)
    initialized(s)
    calls = [m for m in log.messages[n:] if m[2] == "logCalls"]
    assert [m[3] for m in calls] == ["fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode"]
    s.setDebugLogging(False, ["logCalls"])
    n = len(log.messages)
    s.doStep(0.0, 0.006)
    assert not [m for m in log.messages[n:] if m[2] == "logCalls"]
    # errors stay on unless switched off explicitly
    with pytest.raises(Exception):
        s.doStep(1.0, 0.006)
    assert log.errors()
    s.setDebugLogging(False, [])
    n = len(log.messages)
    with pytest.raises(Exception):
        s.doStep(1.0, 0.006)
    assert len(log.messages) == n


def test_plant_refuses_fmu_states_naming_why(plant):
    """The plant declares canGetAndSetFMUstate="false"; the state functions say why."""
    assert not plant.md.coSimulation.canGetAndSetFMUstate
    assert not plant.md.coSimulation.canSerializeFMUstate
    log = Log()
    s = make_slave(plant.md, plant.unzipdir)
    s.instantiate(loggingOn=True, callbacks=log.callbacks)
    initialized(s)
    with pytest.raises(Exception):
        s.getFMUstate()
    assert "fmi2GetFMUstate is not supported" in log.last_error()
    assert "cannot be saved and restored bit-exactly" in log.last_error()
    s.doStep(0.0, 0.006)
    s.freeInstance()
