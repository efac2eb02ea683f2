"""Cross-check of the camera sensor's optical flow against OpenCV.

The Rust example `dump_frames` renders 51 frames along a walking camera path
(0.35 m/s forward, 2.5 Hz height/pitch/roll bobbing) over a random height
map and writes them as PNG with our per-quadrant flow (pixels per frame,
x right, y down, quadrants row-major from the top left). Here OpenCV's
Farneback dense flow is computed on the same 50 frame pairs, averaged over
the same quadrants, and the two series must correlate (>= 0.9 for each of
the x and y components, pooled over the quadrants, and for each quadrant's
component on its own).
"""

import csv
import json
import pathlib
import subprocess

import cv2
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def dump_frames(out: pathlib.Path, *extra: str) -> dict:
    cmd = ["cargo", "run", "--release", "-q", "-p", "vision", "--example", "dump_frames", "--",
           "--out", str(out), *extra]
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    if res.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed:\n{res.stderr}")
    return json.loads((out / "meta.json").read_text())


def part_means(flow: np.ndarray, n: int) -> np.ndarray:
    """Mean (x, y) per part of an n x n grid, in the sensor's layout."""
    h, w = flow.shape[:2]
    xs = [i * w // n for i in range(n + 1)]
    ys = [i * h // n for i in range(n + 1)]
    out = []
    for r in range(n):
        for c in range(n):
            block = flow[ys[r]:ys[r + 1], xs[c]:xs[c + 1]]
            out.extend([block[..., 0].mean(), block[..., 1].mean()])
    return np.array(out)


def farneback(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    # Parameters for a 64x48 image: 3 levels (64 -> 16 px), a 9-pixel window.
    return cv2.calcOpticalFlowFarneback(a, b, None, pyr_scale=0.5, levels=3, winsize=9,
                                        iterations=3, poly_n=5, poly_sigma=1.1, flags=0)


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    out = tmp_path_factory.mktemp("vision_walk")
    meta = dump_frames(out, "--frames", "51", "--terrain", "grid", "--seed", "3")
    with open(out / "flow_parts.csv") as f:
        rows = list(csv.reader(f))
    ours = np.array([[float(v) for v in r[1:]] for r in rows[1:]])
    frames = [cv2.imread(str(out / f"frame_{i:05d}.png"), cv2.IMREAD_GRAYSCALE) for i in range(meta["frames"])]
    return meta, ours, frames, out


def test_frames_are_written_as_described(walk):
    meta, ours, frames, out = walk
    assert meta["width"] == 64 and meta["height"] == 48 and meta["parts"] == 4
    assert all(f is not None and f.shape == (48, 64) for f in frames)
    raw = np.fromfile(out / "frames.f32", dtype="<f4").reshape(meta["frames"], 48, 64)
    # The PNGs are the raw frames rounded to 8 bits.
    assert np.abs(raw[7] * 255 - frames[7].astype(np.float32)).max() <= 0.5 + 1e-3
    assert ours.shape == (51, 8)
    assert np.all(ours[0] == 0.0), "first frame has no predecessor: zeros"
    assert (out / "flow_00001.png").exists() and (out / "view_00000.png").exists()
    # Textured: enough contrast for flow everywhere.
    assert all(f.std() > 15 for f in frames)


def test_quadrant_flow_correlates_with_opencv_farneback(walk):
    meta, ours, frames, _ = walk
    n = int(round(meta["parts"] ** 0.5))
    cv = np.array([part_means(farneback(frames[i - 1], frames[i]), n) for i in range(1, len(frames))])
    mine = ours[1:]
    report = []
    for comp, name in ((0, "x"), (1, "y")):
        a, b = mine[:, comp::2].ravel(), cv[:, comp::2].ravel()
        r = np.corrcoef(a, b)[0, 1]
        report.append(f"{name} pooled over quadrants: r = {r:.4f}, rms diff {np.sqrt(np.mean((a - b) ** 2)):.3f} px")
        assert r >= 0.9, report[-1]
        for q in range(meta["parts"]):
            rq = np.corrcoef(mine[:, 2 * q + comp], cv[:, 2 * q + comp])[0, 1]
            report.append(f"  quadrant {q} {name}: r = {rq:.4f}")
            assert rq >= 0.9, report[-1]
    print("\n".join(report))


def test_forward_walk_expands_like_opencv(walk):
    """Both estimators see the expansion of forward motion: lower quadrants
    flow down, left ones left, right ones right (means over the walk)."""
    meta, ours, frames, _ = walk
    cv = np.array([part_means(farneback(frames[i - 1], frames[i]), 2) for i in range(1, len(frames))])
    for est in (ours[1:].mean(axis=0), cv.mean(axis=0)):
        assert est[5] > 0.3 and est[7] > 0.3, est  # bottom-left, bottom-right: down
        assert est[4] < 0 < est[6], est  # bottom-left x < 0 < bottom-right x
