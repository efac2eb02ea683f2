"""The checked-in SSP system (ssp/SystemStructure.ssd: the controller FMU and the plant FMU,
connected name to name) run closed loop in three third-party masters, each against
`orchestrate evaluate --csv` on the same world, seed and parameters (the learned slope
controller of the reference campaign on the 0.4 rad test slope).

Which master couples as we do:
- libcosim (libcosimpy) and fmucontainer (parallel mode) are Jacobi masters that start from the
  FMUs' initial outputs, exactly like the orchestrator (both FMUs step over [t_k, t_k + h] with
  the other's outputs at t_k): their trajectories equal the CSV in every printed digit.
- fmpy's simulate_ssp is Jacobi too, but its connectors start at 0, not at the initial outputs:
  during the first 6 ms the plant gets zero joint targets (instead of the controller's targets at
  t = 0) and the controller a zero gyro. From then on the coupling is ours, but the robot's
  contacts amplify that first difference, so fmpy is compared statistically: the controller's
  targets (CPG-dominated) within 0.06 rad at every step, the gyro's RMS per axis within 30 %."""

import json
import shutil
import subprocess
import sys
import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import ssp_support as S

WORLD = "slope:0.4:5"
SEED = 0
BIN = pathlib.Path(sys.executable).parent
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription", "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}


@pytest.fixture(scope="module")
def loop(tmp_path_factory, fmu_path, plant_path):
    """The episode's parameters, its SSP (learned controller, episode's plant parameters) and
    the orchestrator's trajectory of it (2 s)."""
    d = tmp_path_factory.mktemp("ssp")
    config = d / "episode.toml"
    config.write_text("[episode]\nduration_s = 2.0\n")
    ep = S.episode(WORLD, SEED, config)
    controller = S.package_controller(S.LEARNED, d / "CpgFeedbackController.fmu")
    ssp = S.build_ssp(d / "loop.ssp", controller, ep["parameters"])
    csv = S.evaluate_csv(S.LEARNED, WORLD, SEED, config, d / "evaluate.csv")
    steps = len(csv) - 1
    assert steps == round(ep["duration_s"] / ep["control_step_s"]) == 333
    return dict(dir=d, ep=ep, ssp=ssp, controller=controller, csv=csv, steps=steps)


def ssd_connectors():
    root = ET.parse(S.SSD).getroot()
    out = {}
    for comp in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        out[comp.get("name")] = {c.get("name"): (c.get("kind"), [t.tag.split("}")[1] for t in c]) for c in comp.iterfind("ssd:Connectors/ssd:Connector", NS)}
    conns = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector")) for c in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS)]
    return out, conns


def test_ssd_connectors_are_the_fmus_variables(model_description, plant):
    comps, conns = ssd_connectors()
    for name, md in (("controller", model_description), ("plant", plant.md)):
        variables = {v.name: v for v in md.modelVariables}
        for conn, (kind, types) in comps[name].items():
            assert variables[conn].causality == kind and types == [variables[conn].type], (name, conn)
    # every controller output drives the plant input of the same name and every plant sensor the
    # controller input of the same name; nothing is left unconnected (fmpy fails on that)
    assert sorted(conns) == sorted([("controller", n, "plant", n) for n in S.TARGETS] + [("plant", n, "controller", n) for n in S.SENSORS])
    assert sum(len(c) for c in comps.values()) == 2 * len(conns)


def test_checked_in_bindings_are_the_orchestrators_episode():
    """ssp/plant.ssv is the plant of `orchestrate evaluate --world slope:0.4:5 --seed 0`."""
    assert S.read_ssv(S.SSV) == S.episode(WORLD, SEED)["parameters"], "regenerate ssp/plant.ssv (see ssp/README.md)"


def libcosim_run(ssp, steps, plant_names, controller_names):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=int(round(S.STEP * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = {k: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for k, i in idx.items()}
    rows = []
    for _ in range(steps):
        assert ex.step()
        rows.append(
            obs.last_real_values(idx["plant"], [refs["plant"][n] for n in plant_names])
            + obs.last_real_values(idx["controller"], [refs["controller"][n] for n in controller_names])
        )
    return np.array(rows)


PLANT_OUT = ["trunk.x", "trunk.y", "trunk.z", "trunk.pitch", "trunk.roll", "gyro_x", "gyro_y", "gyro_z"]


def assert_same_digits(rows, csv, names, shift):
    """rows[k] (after step k+1, t = (k+1) h) against the CSV printed with 6 decimals: plant
    outputs at row k+1; controller targets at row k+2 (the CSV prints the targets applied during
    the step that ends at its row)."""
    for j, name in enumerate(names):
        col = csv[S.CSV_COLUMN[name]]
        lag = shift.get(name, 1)
        mine = S.formatted(rows[: len(col) - lag, j])
        theirs = S.formatted(col[lag:])
        first = next((k for k, (a, b) in enumerate(zip(mine, theirs)) if a != b), None)
        assert first is None, f"{name} differs from step {first + 1}: {mine[first]} vs {theirs[first]}"


def test_libcosim_matches_the_orchestrator_digit_for_digit(loop):
    rows = libcosim_run(loop["ssp"], loop["steps"], PLANT_OUT, S.TARGETS)
    names = PLANT_OUT + S.TARGETS
    assert_same_digits(rows, loop["csv"], names, {n: 2 for n in S.TARGETS})
    # it walked: the robot moved forward and stood
    assert rows[-1, 0] - loop["csv"]["x"][0] > 0.1 and np.all(rows[:, 2] > 0.1)


def test_libcosim_runs_the_checked_in_ssp_with_its_bindings(loop, tmp_path):
    """The SSP as `make ssp` builds it (ssp/plant.ssv bound): libcosim applies the bindings, so the
    plant starts where the orchestrator's episode starts (start.x drawn from the seed)."""
    ssp = S.build_ssp(tmp_path / "checked_in.ssp", loop["controller"])
    rows = libcosim_run(ssp, 5, ["trunk.x"], [])
    assert abs(rows[0, 0] - S.read_ssv(S.SSV)["start.x"]) < 0.01
    assert S.read_ssv(S.SSV)["start.x"] != 0.0


@pytest.mark.parametrize("mt", [False, True])
def test_fmucontainer_matches_the_orchestrator_digit_for_digit(loop, mt):
    d = loop["dir"] / ("container-mt" if mt else "container")
    d.mkdir()
    shutil.copy(loop["controller"], d / "controller.fmu")
    shutil.copy(S.PLANT_FMU, d / "plant.fmu")
    fmus = {"controller": "controller.fmu", "plant": "plant.fmu"}
    _, conns = ssd_connectors()
    spec = {
        "name": "loop.fmu",
        "mt": mt,
        "step_size": S.STEP,
        "auto_link": False,
        "auto_input": False,
        "auto_output": False,
        "fmu": list(fmus.values()),
        "link": [[fmus[a], p, fmus[b], q] for a, p, b, q in conns],
        "output": [["plant.fmu", n, n] for n in PLANT_OUT] + [["controller.fmu", n, n] for n in S.TARGETS],
        "start": [["plant.fmu", k, json.dumps(v)] for k, v in loop["ep"]["parameters"].items()],
    }
    (d / "loop.json").write_text(json.dumps(spec, indent=1))
    r = subprocess.run([str(BIN / "fmucontainer"), "-fmu-directory", str(d), "-container", "loop.json"], capture_output=True, text=True)
    assert r.returncode == 0 and (d / "loop.fmu").exists(), r.stdout + r.stderr
    out = simulate_fmu(str(d / "loop.fmu"), stop_time=loop["steps"] * S.STEP, output_interval=S.STEP, output=PLANT_OUT + S.TARGETS)
    # fmpy records the container's outputs at t = 0 too: drop that row
    assert np.isclose(out["time"][0], 0.0)
    rows = np.array([[row[n] for n in PLANT_OUT + S.TARGETS] for row in out[1:]])
    assert len(rows) == loop["steps"]
    assert_same_digits(rows, loop["csv"], PLANT_OUT + S.TARGETS, {n: 2 for n in S.TARGETS})


def test_fmpy_simulate_ssp_matches_the_orchestrator_statistically(loop):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    # fmpy ignores the SSD's parameter bindings: the same values as a parameter set
    ps = ParameterSet(parameters=[Parameter(name=f"plant.{k}", value=v) for k, v in loop["ep"]["parameters"].items()])
    r = simulate_ssp(str(loop["ssp"]), stop_time=loop["steps"] * S.STEP - 1e-9, step_size=S.STEP, parameter_set=ps)
    assert len(r) == loop["steps"]
    csv = loop["csv"]
    # r[k] holds the connector values after step k+1 (its time column is the step's start)
    for n in S.TARGETS:
        d = np.abs(r[f"controller.{n}"][:-1] - csv[S.CSV_COLUMN[n]][2:])
        assert d.max() < 0.06, (n, d.max())
    for axis in ["gyro_x", "gyro_y", "gyro_z"]:
        ours = np.sqrt(np.mean(csv[axis][1:] ** 2))
        theirs = np.sqrt(np.mean(r[f"plant.{axis}"] ** 2))
        assert abs(theirs / ours - 1) < 0.30, (axis, ours, theirs)
    # the very first step is where fmpy differs: zero targets reach the plant
    first_target = csv["target_LF_hip"][1]
    assert first_target != 0.0
