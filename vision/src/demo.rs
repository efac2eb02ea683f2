//! A plausible walking trajectory of the trunk, demo height maps and the geometric
//! ground-truth flow, for the examples (frame dumps, benchmark, flow tuning), the tests and
//! the OpenCV cross-check, where the real plant is not at hand. Not used by the sensor itself.

use crate::image::FlowField;
use crate::{Camera, Surface, VisionError};
use geometry::{pose_from_roll_pitch_yaw, HeightGrid, Point, Pose, Vector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The trunk moving forward at constant speed with trot-like bobbing:
/// height, pitch and roll oscillate at the gait frequency, yaw and lateral
/// sway at half of it (one stride swings the trunk left and right once).
#[derive(Debug, Clone, PartialEq)]
pub struct WalkingPath {
    /// Forward speed, m/s.
    pub speed: f64,
    /// Gait frequency, Hz.
    pub freq: f64,
    /// Mean trunk height above z = 0, metres.
    pub height: f64,
    /// Height bobbing amplitude, metres.
    pub bob: f64,
    /// Pitch amplitude, radians.
    pub pitch: f64,
    /// Roll amplitude, radians.
    pub roll: f64,
    /// Yaw amplitude, radians.
    pub yaw: f64,
    /// Lateral sway amplitude, metres.
    pub sway: f64,
}

impl Default for WalkingPath {
    fn default() -> Self {
        Self {
            speed: 0.35,
            freq: 2.5,
            height: 0.17,
            bob: 0.008,
            pitch: 0.04,
            roll: 0.03,
            yaw: 0.03,
            sway: 0.005,
        }
    }
}

impl WalkingPath {
    /// The trunk pose at time `t` (seconds); starts at x = 0 heading +x.
    pub fn pose(&self, t: f64) -> Pose {
        let w = std::f64::consts::TAU * self.freq;
        pose_from_roll_pitch_yaw(
            &Point::new(
                self.speed * t,
                self.sway * (0.5 * w * t).sin(),
                self.height + self.bob * (w * t).sin(),
            ),
            &Vector::new(
                self.roll * (w * t + 1.0).sin(),
                self.pitch * (w * t + 0.5).sin(),
                self.yaw * (0.5 * w * t + 2.0).sin(),
            ),
        )
    }
}

/// The training-like height map: 10 cm cells, 60 x 20 cells from x = -0.5 m
/// (so the camera's whole view is over it from the start), y from -1 to 1 m,
/// uniform random heights up to `max_height`, drawn in index order from
/// `ChaCha8Rng::seed_from_u64(seed)`. Its border is not at 0, so it stands on the plane
/// z = 0 as a block with walls.
pub fn demo_height_grid(max_height: f64, seed: u64) -> Result<HeightGrid, VisionError> {
    let (nx, ny) = (61, 21);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let heights = (0..nx * ny)
        .map(|_| rng.gen::<f64>() * max_height)
        .collect();
    Ok(HeightGrid::new((-0.5, -1.0), 0.1, nx, ny, heights)?)
}

/// As [`demo_height_grid`] but with the border nodes at 0, as the plant builds its height
/// maps: the grid meets the plane around it without walls, so the camera rasterizes it.
pub fn plant_like_height_grid(max_height: f64, seed: u64) -> Result<HeightGrid, VisionError> {
    let g = demo_height_grid(max_height, seed)?;
    let (nx, ny) = (g.nx(), g.ny());
    let heights = g
        .heights()
        .iter()
        .enumerate()
        .map(|(i, &h)| {
            let (ix, iy) = (i % nx, i / nx);
            let border = ix == 0 || iy == 0 || ix == nx - 1 || iy == ny - 1;
            if border {
                0.0
            } else {
                h
            }
        })
        .collect();
    Ok(HeightGrid::new(g.origin(), g.spacing(), nx, ny, heights)?)
}

/// The true displacement of every pixel between two poses: cast the pixel's ray from `a`,
/// project the hit point into `b`. Pixels that see the sky (or a point behind the camera at
/// `b`) get zero, as the estimator gives on an untextured sky.
pub fn true_flow(cam: &Camera, surface: &dyn Surface, a: &Pose, b: &Pose) -> FlowField {
    let (w, h) = (cam.width(), cam.height());
    let mut f = FlowField::zeros(w, h);
    for y in 0..h {
        for x in 0..w {
            let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
            let (o, d) = cam.ray(a, px, py);
            if let Some(q) = surface
                .raycast(o, d, cam.spec().max_range)
                .and_then(|hit| cam.project(b, hit.point))
            {
                f.u[y * w + x] = (q[0] - px) as f32;
                f.v[y * w + x] = (q[1] - py) as f32;
            }
        }
    }
    f
}
