"""The open loop's gait from `orchestrate evaluate --csv` trajectories, one per engine: speed,
duty factor per leg, heading and sideways drift. Usage: gait.py ODE.csv MUJOCO.csv > gait.md

The first 2 s (the gait settling from the standing start) are left out of speed and duty factor.
"""
import csv
import sys

LEGS = ["LF", "RF", "LH", "RH"]
SETTLE_S = 2.0


def gait(path):
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(path))]
    walked = [r for r in rows if r["time"] >= SETTLE_S]
    first, last = walked[0], walked[-1]
    duty = {leg: sum(r[f"contact_{leg}"] > 0.5 for r in walked) / len(walked) for leg in LEGS}
    return {
        "duration": last["time"],
        "speed": (last["x"] - first["x"]) / (last["time"] - first["time"]),
        "duty": duty,
        "yaw": last["yaw"],
        "drift": last["y"] - rows[0]["y"],
    }


def main(paths):
    print("| engine | time walked | speed (m/s, after 2 s) | duty factor LF / RF / LH / RH | heading after | sideways drift |")
    print("|---|---|---|---|---|---|")
    for name, path in zip(["ODE", "MuJoCo"], paths):
        g = gait(path)
        duty = " / ".join(f"{g['duty'][leg]:.2f}" for leg in LEGS)
        print(
            f"| {name} | {g['duration']:.1f} s | {g['speed']:.3f} | {duty} | "
            f"{g['yaw']:+.3f} rad | {g['drift']:+.3f} m |"
        )


if __name__ == "__main__":
    main(sys.argv[1:3])
