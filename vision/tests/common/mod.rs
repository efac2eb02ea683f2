//! Helpers shared by the integration tests: geometric ground-truth flow.

#![allow(dead_code)]

use vision::sensor::Parts;
use vision::{Camera, FlowField, Surface, TrunkPose};

/// The true displacement of every pixel between two poses: cast the pixel's
/// ray from `a`, project the hit point into `b`. Pixels that see the sky
/// get zero (as the estimator gives on an untextured sky).
pub fn true_flow(cam: &Camera, surface: &dyn Surface, a: &TrunkPose, b: &TrunkPose) -> FlowField {
    let (w, h) = (cam.width(), cam.height());
    let mut f = FlowField::zeros(w, h);
    for y in 0..h {
        for x in 0..w {
            let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
            let (o, d) = cam.ray(a, px, py);
            if let Some(hit) = surface.raycast(o, d, cam.spec().max_range) {
                if let Some(q) = cam.project(b, hit.point) {
                    f.u[y * w + x] = (q[0] - px) as f32;
                    f.v[y * w + x] = (q[1] - py) as f32;
                }
            }
        }
    }
    f
}

/// Part means of a field (sensor layout).
pub fn part_means(parts: &Parts, f: &FlowField) -> Vec<f64> {
    let mut out = Vec::new();
    parts.average(f, &mut out);
    out
}

/// Rotation matrix about a unit axis by `angle` (Rodrigues).
pub fn axis_angle(axis: [f64; 3], angle: f64) -> [[f64; 3]; 3] {
    let (s, c) = angle.sin_cos();
    let [x, y, z] = axis;
    let t = 1.0 - c;
    [
        [c + x * x * t, x * y * t - z * s, x * z * t + y * s],
        [y * x * t + z * s, c + y * y * t, y * z * t - x * s],
        [z * x * t - y * s, z * y * t + x * s, c + z * z * t],
    ]
}

/// The pose after rotating the whole trunk by `r` about the camera centre
/// (so the camera turns in place: pure rotation, no translation).
pub fn rotate_about_camera(cam: &Camera, pose: &TrunkPose, r: &[[f64; 3]; 3]) -> TrunkPose {
    let c = cam.center(pose);
    let mut rot = [[0.0; 3]; 3];
    for (i, row) in rot.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| r[i][k] * pose.rotation[k][j]).sum();
        }
    }
    let off = cam.spec().mount_offset;
    let ro: Vec<f64> = (0..3)
        .map(|i| (0..3).map(|k| rot[i][k] * off[k]).sum())
        .collect();
    TrunkPose {
        position: [c[0] - ro[0], c[1] - ro[1], c[2] - ro[2]],
        rotation: rot,
    }
}

/// Pearson correlation.
pub fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma) * (x - ma)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb) * (y - mb)).sum();
    cov / (va * vb).sqrt()
}
