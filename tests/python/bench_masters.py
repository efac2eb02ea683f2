"""Report (no target): the cost of the closed loop (ssp/SystemStructure.ssd: controller FMU +
plant FMU, the learned slope controller on the 0.4 rad slope) in each third-party master, as CPU
and wall milliseconds per simulated second. Usage: bench_masters.py [SECONDS] (after make fmu)."""

import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import ssp_support as S  # noqa: E402
from test_ssp import PLANT_OUT, libcosim_run, ssd_connectors  # noqa: E402

BIN = pathlib.Path(sys.executable).parent


def timed(run):
    wall, cpu = time.perf_counter(), time.process_time()
    run()
    return time.perf_counter() - wall, time.process_time() - cpu


def main():
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 5.0
    steps = round(seconds / S.STEP)
    d = pathlib.Path(tempfile.mkdtemp(prefix="bench-masters-"))
    try:
        ep = S.episode("slope:0.4:5", 0)
        controller = S.package_controller(S.LEARNED, d / "CpgFeedbackController.fmu")
        ssp = S.build_ssp(d / "loop.ssp", controller, ep["parameters"])
        from fmpy import simulate_fmu
        from fmpy.ssp.simulation import simulate_ssp
        from fmpy.ssp.ssd import Parameter, ParameterSet

        _, conns = ssd_connectors()
        shutil.copy(controller, d / "controller.fmu")
        shutil.copy(S.PLANT_FMU, d / "plant.fmu")
        fmus = {"controller": "controller.fmu", "plant": "plant.fmu"}
        spec = {
            "name": "loop.fmu", "step_size": S.STEP, "auto_link": False, "auto_input": False, "auto_output": False,
            "fmu": list(fmus.values()), "link": [[fmus[a], p, fmus[b], q] for a, p, b, q in conns],
            "output": [["plant.fmu", "trunk.x", "trunk.x"]],
            "start": [["plant.fmu", k, json.dumps(v)] for k, v in ep["parameters"].items()],
        }
        (d / "loop.json").write_text(json.dumps(spec))
        subprocess.run([str(BIN / "fmucontainer"), "-fmu-directory", str(d), "-container", "loop.json"], check=True, capture_output=True)
        ps = ParameterSet(parameters=[Parameter(name=f"plant.{k}", value=v) for k, v in ep["parameters"].items()])
        cases = {
            "libcosim (libcosimpy)": lambda: libcosim_run(ssp, steps, PLANT_OUT[:1], []),
            "fmucontainer (in fmpy)": lambda: simulate_fmu(str(d / "loop.fmu"), stop_time=steps * S.STEP, output_interval=S.STEP, output=["trunk.x"]),
            "fmpy simulate_ssp": lambda: simulate_ssp(str(ssp), stop_time=steps * S.STEP - 1e-9, step_size=S.STEP, parameter_set=ps),
        }
        print(f"closed loop, {seconds} s simulated per run, best of 3 (process CPU includes the master)")
        print(f"{'master':<24} {'wall ms / sim s':>16} {'CPU ms / sim s':>15}")
        for name, run in cases.items():
            wall, cpu = min(timed(run) for _ in range(3))
            print(f"{name:<24} {1e3 * wall / seconds:>16.1f} {1e3 * cpu / seconds:>15.1f}")
    finally:
        shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    main()
