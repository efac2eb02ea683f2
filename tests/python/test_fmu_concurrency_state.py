"""Many instances in parallel threads; FMU state get/set/serialize round trips."""

import numpy as np

from conftest import Log, in_threads, initialized, make_slave

STEP = 0.006


def drive(s, vr, seed, steps=800, start=0.0):
    """Step with seed-dependent gyro inputs; return all 16 outputs after every step."""
    outs = [vr[f"{leg}.{j}"] for leg in ["LF", "RF", "LH", "RH"] for j in ["hip", "knee", "abduction", "phase"]]
    rng = np.random.default_rng(seed)
    gyro = [vr["gyro_x"], vr["gyro_y"], vr["gyro_z"]]
    rows = []
    t = start
    for _ in range(steps):
        s.setReal(gyro, list(rng.uniform(-1, 1, 3)))
        s.doStep(t, STEP)
        t += STEP
        rows.append(s.getReal(outs))
    return np.array(rows)


def with_weights(s, vr, seed):
    rng = np.random.default_rng(1000 + seed)
    names = [f"nn.W1[{h},{i}]" for h in range(1, 13) for i in range(1, 4)] + [f"nn.W2[{o},{h}]" for o in range(1, 29) for h in range(1, 13)]
    s.setReal([vr[n] for n in names], list(rng.uniform(-1, 1, len(names))))


def new_instance(model_description, unzipdir, vr, k):
    log = Log()
    s = make_slave(model_description, unzipdir, name=f"ctl{k}")
    s.instantiate(loggingOn=False, callbacks=log.callbacks)
    with_weights(s, vr, k)
    initialized(s)
    return s, log


def test_sixteen_threads_equal_sixteen_serial_runs(model_description, unzipdir, vr):
    n = 16
    serial = []
    for k in range(n):
        s, _ = new_instance(model_description, unzipdir, vr, k)
        serial.append(drive(s, vr, k))
        s.freeInstance()
    slaves = [new_instance(model_description, unzipdir, vr, k) for k in range(n)]
    parallel = in_threads(lambda k: drive(slaves[k][0], vr, k), n)
    for k in range(n):
        assert np.array_equal(serial[k], parallel[k]), f"instance {k} differs"
        slaves[k][0].freeInstance()
    # different weights give different runs, so the comparison above means something
    assert not np.array_equal(serial[0], serial[1])


def test_state_round_trips_exactly_and_across_instances(model_description, unzipdir, vr):
    a, _ = new_instance(model_description, unzipdir, vr, 3)
    drive(a, vr, seed=5, steps=300)
    t0 = 300 * STEP
    state = a.getFMUstate()
    first = drive(a, vr, seed=6, steps=300, start=t0)
    # roll back and redo: identical
    a.setFMUstate(state)
    again = drive(a, vr, seed=6, steps=300, start=t0)
    assert np.array_equal(first, again)
    # serialize, deserialize into a fresh instance with other weights: it continues identically
    blob = a.serializeFMUstate(state)
    assert bytes(blob[:8]) == b"CPGFMUST"
    b, _ = new_instance(model_description, unzipdir, vr, 9)
    restored = b.deSerializeFMUstate(blob)
    b.setFMUstate(restored)
    other = drive(b, vr, seed=6, steps=300, start=t0)
    assert np.array_equal(first, other)
    # a corrupted blob is refused
    bad = bytearray(blob)
    bad[9] ^= 0xFF
    try:
        b.deSerializeFMUstate(bytes(bad))
        raised = False
    except Exception:
        raised = True
    assert raised
    b.freeFMUstate(restored)
    a.freeFMUstate(state)
    a.freeInstance()
    b.freeInstance()


def test_reset_returns_to_start_values(model_description, unzipdir, vr):
    s, _ = new_instance(model_description, unzipdir, vr, 2)
    drive(s, vr, seed=1, steps=50)
    s.reset()
    initialized(s)
    weights = s.getReal([vr["nn.W1[1,1]"], vr["nn.W2[28,12]"]])
    assert weights == [0.0, 0.0]
    fresh, _ = new_instance(model_description, unzipdir, vr, 2)
    s.setReal([vr["gyro_x"]], [0.0])
    # after reset and re-initialization with the same parameters, runs match a fresh instance
    s.reset()
    with_weights(s, vr, 2)
    initialized(s)
    assert np.array_equal(drive(s, vr, seed=4, steps=100), drive(fresh, vr, seed=4, steps=100))
    s.freeInstance()
    fresh.freeInstance()
