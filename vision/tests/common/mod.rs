//! Helpers shared by the integration tests: ground-truth flow, poses, statistics.

#![allow(dead_code)]

pub use vision::demo::true_flow;
use vision::geometry::{Pose, Rotation, Vector};
use vision::sensor::Parts;
use vision::{Camera, FlowField};

/// Part means of a field (sensor layout).
pub fn part_means(parts: &Parts, f: &FlowField) -> Vec<f64> {
    let mut out = Vec::new();
    parts.average(f, &mut out);
    out
}

/// The pose after rotating the whole trunk by `r` about the camera centre
/// (so the camera turns in place: pure rotation, no translation).
pub fn rotate_about_camera(cam: &Camera, pose: &Pose, r: &Rotation) -> Pose {
    let c = cam.center(pose);
    let rotation = r * pose.rotation;
    let position = c - rotation * Vector::from(cam.spec().mount_offset);
    Pose::from_parts(position.coords.into(), rotation)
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
