"""Third-party verdicts on the packaged FMUs: fmpy validate and fmutool -check."""

import subprocess
import sys
import pathlib

from fmpy.validation import validate_fmu

BIN = pathlib.Path(sys.executable).parent


def test_fmpy_validate_reports_no_problem(fut):
    fmu_path = fut.path
    problems = validate_fmu(str(fmu_path))
    assert problems == [], problems
    # the command-line form exits with the number of problems
    r = subprocess.run([str(BIN / "fmpy"), "validate", str(fmu_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_fmutool_check_passes(fut):
    fmu_path = fut.path
    r = subprocess.run([str(BIN / "fmutool"), "-input", str(fmu_path), "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out


def test_model_description_declares_what_the_readme_promises(model_description):
    md = model_description
    cs = md.coSimulation
    assert cs.modelIdentifier == "CpgFeedbackController"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    names = {v.name: v for v in md.modelVariables}
    for leg in ["LF", "RF", "LH", "RH"]:
        assert names[f"{leg}.hip"].unit == "rad" and names[f"{leg}.hip"].causality == "output"
        assert names[f"{leg}.phase"].causality == "output"
    assert names["gyro_x"].unit == "rad/s" and names["gyro_x"].causality == "input"
    assert names["feedback_on"].type == "Boolean"
    assert names["nn.W1[12,11]"].causality == "parameter"
    assert names["nn.W2[28,12]"].causality == "parameter"
    assert {c.name for c in md.logCategories} >= {"logStatusError", "logStatusWarning", "logCalls"}
