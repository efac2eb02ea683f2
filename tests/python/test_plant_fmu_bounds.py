"""The plant FMU's ranges and bounds, through fmpy: the values of issue 20 that once crashed or
hung a master (start.x = 1e308, physics.dt = 1e-300, start.x = 1e6, a joint target of 1e6 rad)
each get a named error and leave the instance usable; targets past a joint's range are clamped;
a step that would take unbounded work is refused; a start off the terrain is named."""

import pytest

from conftest import Log, initialized, make_slave

TARGET = "LF.hip"


@pytest.fixture()
def logged(plant):
    log = Log()
    s = make_slave(plant.md, plant.unzipdir, name="bounds")
    s.instantiate(loggingOn=True, callbacks=log.callbacks)
    yield s, log, plant.vr
    s.freeInstance()


@pytest.mark.parametrize("name, value, needle", [
    ("start.x", 1e308, "`start.x` = 1e308 is outside its range [-999.5, 999.5]"),
    ("start.x", 1e6, "`start.x` = 1000000.0 is outside its range [-999.5, 999.5]"),
    ("physics.dt", 1e-300, "`physics.dt` = 1e-300 is outside its range [1e-5, 0.01]"),
    ("start.yaw", -1e9, "`start.yaw` = -1000000000.0 is outside its range"),
])
def test_parameters_outside_their_range_are_refused_by_name_and_the_episode_runs(logged, name, value, needle):
    s, log, vr = logged
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    with pytest.raises(Exception):
        s.setReal([vr[name]], [value])
    assert needle in log.last_error()
    s.exitInitializationMode()
    # The refused value was not stored: two steps of the default episode.
    s.doStep(0.0, 0.006)
    s.doStep(0.006, 0.006)
    assert s.getInteger([vr["status"]]) == [0]


def test_a_joint_target_of_1e6_rad_is_refused_and_one_past_the_joint_is_clamped(logged):
    s, log, vr = logged
    initialized(s)
    with pytest.raises(Exception):
        s.setReal([vr[TARGET]], [1e6])
    assert f"`{TARGET}` = 1000000.0 is outside its range [-6.283185307179586, 6.283185307179586]" in log.last_error()
    # 3 rad is inside the declared range but past the hip's stop: the servo stops at its range.
    s.setReal([vr[TARGET]], [3.0])
    for k in range(100):
        s.doStep(k * 0.006, 0.006)
    hip = s.getReal([vr["measured." + TARGET]])[0]
    assert 0.5 < hip < 1.1, hip  # the hip range of physics-ode's RobotSpec (0.9 rad), and its stop's give


def test_a_step_of_unbounded_work_is_refused_and_the_instance_steps_on(logged):
    s, log, vr = logged
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["physics.dt"]], [1e-5])
    s.exitInitializationMode()
    with pytest.raises(Exception):
        s.doStep(0.0, 100.0)
    assert "a step of 100 s is 10000000 physics steps" in log.last_error()
    assert "make the step shorter" in log.last_error()
    s.doStep(0.0, 0.006)
    assert s.getReal([vr["physics.time"]])[0] == pytest.approx(0.006)


def test_a_start_off_the_chosen_terrain_is_named_at_initialization(logged):
    s, log, vr = logged
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr["terrain.kind"]], [1])
    s.setReal([vr["start.y"]], [10.0])
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert "start_y = 10 m" in log.last_error() and "off this terrain" in log.last_error()
    s.setReal([vr["start.y"]], [0.0])
    s.exitInitializationMode()
    s.doStep(0.0, 0.006)
