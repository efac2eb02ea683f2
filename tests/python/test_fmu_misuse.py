"""Every misuse of the FMI API gets fmi2Error (or NULL) and a log line; the process survives and
the instance stays usable."""

import ctypes
import math
import pathlib

import pytest
from fmpy.fmi2 import fmi2CoSimulation, fmi2ModelExchange

from conftest import Log, initialized, make_slave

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
        ("missing parameter file", dict(resources=b"file:///nonexistent/resources"), "cannot read the parameter file"),
    ],
)
def test_instantiate_refuses_bad_arguments(model_description, unzipdir, case, kwargs, needle):
    log = Log()
    s = make_slave(model_description, unzipdir)
    if "guid" not in kwargs:
        kwargs["guid"] = model_description.guid.encode()
    c = raw_instantiate(s, log, unzipdir=unzipdir, **kwargs)
    assert not c, case
    assert needle in log.last_error(), (case, log.messages)


def test_illegal_call_sequences(slave, vr):
    s, log = slave
    with pytest.raises(Exception):
        s.doStep(0.0, 0.006)
    assert "fmi2DoStep is not allowed in state Instantiated" in log.last_error()
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert "not allowed in state Instantiated" in log.last_error()
    with pytest.raises(Exception):
        s.getReal([vr["LF.hip"]])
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


def test_bad_values_and_references(slave, vr):
    s, log = slave
    initialized(s)
    with pytest.raises(Exception):
        s.getReal([99999])
    assert "unknown value reference 99999" in log.last_error()
    with pytest.raises(Exception):
        s.getReal([vr["feedback_on"]])
    assert "is a Boolean variable" in log.last_error()
    for bad in (math.nan, math.inf):
        with pytest.raises(Exception):
            s.setReal([vr["gyro_x"]], [bad])
        assert "not finite" in log.last_error() and "gyro_x" in log.last_error()
    assert s.getReal([vr["gyro_x"]]) == [0.0]
    with pytest.raises(Exception):
        s.setReal([vr["gait.duty"]], [0.5])
    assert "`gait.duty` is a fixed parameter" in log.last_error()
    with pytest.raises(Exception):
        s.setReal([vr["LF.hip"]], [0.1])
    assert "is an output" in log.last_error()
    with pytest.raises(Exception):
        s.setInteger([vr["gait.pattern"]], [1])
    assert "fixed parameter" in log.last_error()
    with pytest.raises(Exception):
        s.getString([0])
    # a step still works after all that
    s.doStep(0.0, 0.006)


def test_bad_steps(slave):
    s, log = slave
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


def test_invalid_parameter_is_named_at_initialization(slave, vr):
    s, log = slave
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["gait.duty"]], [1.5])
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert "gait.duty" in log.last_error()
    s.setReal([vr["gait.duty"]], [0.6])
    s.exitInitializationMode()
    with pytest.raises(Exception):
        s.setInteger([vr["gait.pattern"]], [9])


def test_null_component_and_unsupported_functions(slave, vr):
    s, log = slave
    # raw calls with a NULL instance: an error code, no crash
    assert s.dll.fmi2DoStep(None, ctypes.c_double(0.0), ctypes.c_double(0.006), 1) == ERROR
    assert s.dll.fmi2Reset(None) == ERROR
    s.dll.fmi2FreeInstance(None)
    initialized(s)
    with pytest.raises(Exception):
        s.getDirectionalDerivative([vr["LF.hip"]], [vr["gyro_x"]], [1.0])
    assert "not supported" in log.last_error()
    with pytest.raises(Exception):
        s.setRealInputDerivatives([vr["gyro_x"]], [1], [0.0])
    with pytest.raises(Exception):
        s.getRealOutputDerivatives([vr["LF.hip"]], [1])
    with pytest.raises(Exception):
        s.cancelStep()
    assert s.getRealStatus(2) == 0.0  # fmi2LastSuccessfulTime
    with pytest.raises(Exception):
        s.setDebugLogging(True, ["noSuchCategory"])
    assert "unknown log category `noSuchCategory`" in log.last_error()


def test_logging_categories_are_honoured(slave):
    s, log = slave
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
