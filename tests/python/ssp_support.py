"""The closed loop of ssp/ as third-party masters see it: the parameter set of an
`orchestrate evaluate` episode (from the orchestrator itself), the SSP archive, and the
trajectory `orchestrate evaluate --csv` writes for the same episode."""

import json
import pathlib
import subprocess
import xml.sax.saxutils
import zipfile

import numpy as np

from conftest import FMU, PLANT_FMU, RELEASE, ROOT, need

SSD = ROOT / "ssp" / "SystemStructure.ssd"
SSV = ROOT / "ssp" / "plant.ssv"
# The learned slope controller of the reference campaign (gyro feedback): the SSP's controller.
LEARNED = ROOT / "docs" / "results" / "reference" / "runs" / "slope-gyro-r0" / "best_params.json"
STEP = 0.006
LEGS = ["LF", "RF", "LH", "RH"]
TARGETS = [f"{leg}.{j}" for leg in LEGS for j in ["hip", "knee", "abduction"]]
SENSORS = ["gyro_x", "gyro_y", "gyro_z"] + [f"flow[{p}].{a}" for p in range(1, 5) for a in "xy"] + [f"{leg}.contact" for leg in LEGS] + [f"{leg}.force" for leg in LEGS]
# orchestrate's CSV column of each FMU variable
CSV_COLUMN = {f"{leg}.{j}": f"target_{leg}_{c}" for leg in LEGS for j, c in [("hip", "hip"), ("knee", "knee"), ("abduction", "abd")]}
CSV_COLUMN.update({g: g for g in ["gyro_x", "gyro_y", "gyro_z"]})
CSV_COLUMN.update({"trunk.x": "x", "trunk.y": "y", "trunk.z": "z", "trunk.pitch": "pitch", "trunk.roll": "roll"})


def episode(world, seed=0, config=None):
    """The plant FMU's parameters (name -> value), control step and duration of the episode
    `orchestrate evaluate --world WORLD --seed SEED [--config CONFIG]` runs."""
    exe = need(RELEASE / "examples" / "plant_fmu_parameters", "run `cargo build --release -p experiments --example plant_fmu_parameters`")
    args = [str(exe), world, str(seed)] + ([str(config)] if config else [])
    return json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout)


def ssv_text(parameters, name="plant"):
    """An SSP 1.0 parameter set of typed values (reals in shortest round-trip form)."""
    rows = []
    for k, v in parameters.items():
        if isinstance(v, bool):
            kind, text = "Boolean", "true" if v else "false"
        elif isinstance(v, int):
            kind, text = "Integer", str(v)
        else:
            kind, text = "Real", repr(float(v))
        rows.append(f'    <ssv:Parameter name={xml.sax.saxutils.quoteattr(k)}><ssv:{kind} value="{text}"/></ssv:Parameter>')
    return "\n".join(
        [
            '<?xml version="1.0" encoding="UTF-8"?>',
            f'<ssv:ParameterSet version="1.0" name="{name}" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">',
            "  <ssv:Parameters>",
            *rows,
            "  </ssv:Parameters>",
            "</ssv:ParameterSet>",
            "",
        ]
    )


def read_ssv(path):
    import xml.etree.ElementTree as ET

    ns = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    out = {}
    for p in ET.parse(path).getroot().iter(f"{ns}Parameter"):
        (typed,) = list(p)
        value = typed.get("value")
        kind = typed.tag[len(ns):]
        out[p.get("name")] = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true"}[kind](value)
    return out


def build_ssp(out, controller_fmu, parameters=None):
    """Zips the checked-in SSD with the FMUs and a plant parameter set (default: ssp/plant.ssv)."""
    ssv = SSV.read_text() if parameters is None else ssv_text(parameters)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(SSD, "SystemStructure.ssd")
        z.write(controller_fmu, "resources/CpgFeedbackController.fmu")
        z.write(PLANT_FMU, "resources/OncillaPlant.fmu")
        z.writestr("resources/plant.ssv", ssv)
    return out


def package_controller(params, out):
    exe = need(RELEASE / "package", "run `make fmu`")
    subprocess.run([str(exe), "--params", str(params), "--out", str(out)], check=True, capture_output=True)
    return out


def evaluate_csv(params, world, seed, config, out):
    """`orchestrate evaluate --csv`: row 0 at t = 0, then one row per control step."""
    exe = need(RELEASE / "orchestrate", "run `make fmu` and `cargo build --release -p orchestrate`")
    args = [str(exe), "evaluate", str(params), "--world", world, "--seed", str(seed), "--csv", str(out), "--controller", "fmu", "--fmu", str(FMU)]
    if config:
        args += ["--config", str(config)]
    subprocess.run(args, check=True, capture_output=True, text=True)
    return np.genfromtxt(out, delimiter=",", names=True)


def formatted(values):
    """Values as orchestrate's CSV prints them (6 decimals), for exact comparison."""
    return [f"{v:.6f}" for v in values]
