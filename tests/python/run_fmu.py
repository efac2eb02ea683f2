"""Simulate the packaged controller FMU in fmpy for 10 s and write the outputs (CSV) and a plot."""

import pathlib
import sys

import numpy as np
from fmpy import simulate_fmu


def main(fmu: str, out_dir: str) -> None:
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result = simulate_fmu(fmu, stop_time=10.0, output_interval=0.006)
    names = result.dtype.names
    csv = out / "fmu_outputs.csv"
    np.savetxt(csv, np.column_stack([result[n] for n in names]), delimiter=",", header=",".join(names), comments="")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
        for leg in ["LF", "RF"]:
            axes[0].plot(result["time"], result[f"{leg}.hip"], label=f"{leg} hip [rad]")
            axes[1].plot(result["time"], result[f"{leg}.knee"], label=f"{leg} knee [flexion]")
        axes[1].set_xlim(0, 2)
        axes[1].set_xlabel("time [s]")
        for a in axes:
            a.legend(loc="upper right")
        fig.savefig(out / "fmu_outputs.png", dpi=100)
        print(f"plot: {out / 'fmu_outputs.png'}")
    except ImportError:
        pass
    hip = result["LF.hip"]
    print(f"simulated {result['time'][-1]:.1f} s in {len(result) - 1} steps of 6 ms")
    print(f"LF hip amplitude {np.degrees(hip.max() - hip.min()) / 2:.2f} deg (paper: 15 deg)")
    print(f"outputs: {csv}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
