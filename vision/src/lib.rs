//! The Oncilla's trunk camera (paper Section II-C): it images the textured
//! terrain, computes dense optical flow between consecutive frames and
//! averages it over K image parts into the 2K values the feedback network
//! reads.
//!
//! Pure Rust, no ODE: the plant hands over the trunk pose and a [`Surface`]
//! that matches its ODE geometry exactly; this crate does the rest.
//!
//! Table of contents:
//! - [`pose`] — frames, the trunk pose handed over by the plant, 3-vector helpers.
//! - [`surface`] — the [`Surface`] trait and the plant's terrains —
//!   [`FlatGround`], [`Profile`] (flat and slope worlds), [`HeightGrid`] (the
//!   random height map, exact 2D-DDA ray casting over its triangles).
//! - [`texture`] — the seeded procedural ground albedo, band-limited per pixel, and its
//!   lazily baked mip pyramid the renderer reads.
//! - [`camera`] — [`CameraSpec`] (serde, with defaults) and the ray-casting
//!   renderer [`Camera`]; a [`HeightGrid`] without walls (border nodes at 0, as
//!   the plant builds them) is rasterized instead (module `raster`): the same
//!   hits, several times cheaper; flat ground ([`Surface::as_flat`]) is
//!   intersected directly, without a `raycast` call per pixel.
//! - [`image`] — [`Image`] and [`FlowField`] buffers.
//! - [`flow`] — [`DenseFlow`], pyramidal iterative Lucas-Kanade.
//! - [`sensor`] — [`FlowSensor`], the sensor as sampled at 50 Hz, and the
//!   [`Parts`] grid; the output layout and units are documented there.
//! - [`dump`] — PNG frames and flow visualisations for people ([`dump::FrameDumper`]
//!   backs a `--dump-frames DIR` option).
//! - [`demo`] — a walking trunk trajectory and a demo height map for examples.
//! - [`error`] — [`VisionError`].
//!
//! Quick use:
//! ```
//! use vision::{CameraSpec, FlatGround, FlowSensor, Texture, TextureSpec, TrunkPose};
//! let mut sensor = FlowSensor::new(CameraSpec::default(), 1).unwrap();
//! let texture = Texture::new(TextureSpec::default()).unwrap();
//! let ground = FlatGround::default();
//! let first = sensor.sample(&ground, &texture, &TrunkPose::at([0.0, 0.0, 0.17])).unwrap();
//! assert_eq!(first, &[0.0; 8]);
//! let values = sensor.sample(&ground, &texture, &TrunkPose::at([0.007, 0.0, 0.17])).unwrap();
//! assert!(values[3] > 0.0); // top-left part: ground moves down the image
//! ```

//! Cost per 64x48 frame with the default spec (`camera_bench --frames 1500`, this
//! shared 2-core machine): render 0.06 ms on flat ground (the plane is intersected
//! directly; most of it the baked-texture lookups), 0.075-0.08 ms on a rasterized height grid
//! (0.18 ms ray cast; 0.125 ms on a 0.5 rad slope, ray cast), flow 0.043 ms (half-resolution
//! solve). On real plant episodes (physics-ode's `camera_episode_bench`) the camera costs
//! 0.13 ms a frame on flat ground (1.37-1.41x the gyro-only episode) and 0.18-0.19 ms on the
//! height map (1.51-1.55x; the previous version's 1.62-1.66x measured 1.73-1.79x beside it,
//! the machine being slower that day); an episode's frames cost more than the benchmark's
//! (texture baking of the walk, caches after the physics). Under callgrind a height-map frame
//! of an episode is 2.19M instructions (render 1.42M: rasterization 0.57M, baking 0.23M;
//! flow 0.76M), 2.78M before the third speed round (which changed no output bit: see
//! physics-ode's README). Before the speed work (procedural octaves per pixel, ray cast per
//! pixel, full-resolution flow): 0.46 ms (flat) and 0.68 ms (grid) a frame; before the second
//! round (a `raycast` call per flat pixel, a ray cast for every pixel outside the grid's
//! triangles and for whole frames whose top corners see the sky, a full-resolution blur per
//! pyramid level): 0.22 ms (flat) and 0.23 ms (rasterized grid) in `camera_bench`; before the
//! third 0.064 ms (flat), 0.088 ms (rasterized grid), flow 0.059 ms.

#![warn(missing_docs)]

pub mod camera;
pub mod demo;
pub mod dump;
pub mod error;
pub mod flow;
pub mod image;
pub mod pose;
mod raster;
pub mod sensor;
pub mod surface;
pub mod texture;

pub use camera::{Camera, CameraSpec};
pub use error::VisionError;
pub use flow::{DenseFlow, FlowParams};
pub use image::{FlowField, Image};
pub use pose::TrunkPose;
pub use sensor::{FlowSensor, Parts};
pub use surface::{FlatGround, HeightGrid, Profile, RayHit, Surface};
pub use texture::{BakedTexture, Texture, TextureSpec};
