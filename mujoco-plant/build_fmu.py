"""Packages the MuJoCo plant as OncillaMujoco.fmu (pythonfmu): the FMU class OncillaMujoco.py,
the plant oncilla_mujoco.py and its MJCF oncilla.xml as resources.

    python mujoco-plant/build_fmu.py --out target/fmu/OncillaMujoco.fmu
"""

import argparse
import pathlib

from pythonfmu.builder import FmuBuilder

HERE = pathlib.Path(__file__).resolve().parent


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="the FMU file to write")
    out = pathlib.Path(parser.parse_args().out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fmu = FmuBuilder.build_FMU(
        HERE / "OncillaMujoco.py",
        dest=out,
        project_files=[HERE / "oncilla_mujoco.py", HERE / "oncilla.xml"],
    )
    print(f"wrote {fmu}")


if __name__ == "__main__":
    main()
