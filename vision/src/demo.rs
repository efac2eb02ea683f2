//! A plausible walking trajectory of the trunk and a demo height map, for the
//! examples (frame dumps, benchmark) and the OpenCV cross-check, where the
//! real plant is not at hand. Not used by the sensor itself.

use crate::pose::TrunkPose;
use crate::surface::HeightGrid;
use crate::VisionError;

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
    pub fn pose(&self, t: f64) -> TrunkPose {
        let w = std::f64::consts::TAU * self.freq;
        TrunkPose::from_rpy(
            [
                self.speed * t,
                self.sway * (0.5 * w * t).sin(),
                self.height + self.bob * (w * t).sin(),
            ],
            self.roll * (w * t + 1.0).sin(),
            self.pitch * (w * t + 0.5).sin(),
            self.yaw * (0.5 * w * t + 2.0).sin(),
        )
    }
}

/// The training-like height map: 10 cm cells, 60 x 20 cells from x = -0.5 m
/// (so the camera's whole view is over it from the start), y from -1 to 1 m,
/// uniform random heights up to `max_height`.
pub fn demo_height_grid(max_height: f64, seed: u64) -> Result<HeightGrid, VisionError> {
    HeightGrid::random_uniform((-0.5, -1.0), 0.1, 61, 21, max_height, seed)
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
    HeightGrid::new(g.origin(), g.spacing(), nx, ny, heights)
}
