//! The Oncilla's trunk camera (paper Section II-C): it images the textured
//! terrain, computes dense optical flow between consecutive frames and
//! averages it over K image parts into the 2K values the feedback network
//! reads.
//!
//! Pure Rust, no ODE: the plant hands over the trunk pose (a [`geometry::Pose`]) and its
//! ground (a [`geometry::Ground`], the same surface its ODE geometry is built from); this
//! crate does the rest. Vectors, points, rotations and the terrain shapes are the `geometry`
//! crate's (re-exported as [`geometry`]).
//!
//! Table of contents:
//! - [`surface`] — the [`Surface`] trait, implemented for the terrain shapes of `geometry`
//!   ([`geometry::Plane`], [`geometry::Profile`], [`geometry::HeightGrid`] — exact 2D-DDA ray
//!   casting over its triangles — and the [`geometry::Ground`] enum).
//! - [`texture`] — the seeded procedural ground albedo, band-limited per pixel, and its
//!   lazily baked mip pyramid the renderer reads.
//! - [`camera`] — [`CameraSpec`] (serde, with defaults), the ray-casting renderer
//!   [`Camera`] and [`camera::validate_pose`]; a height grid without walls (border nodes at
//!   0, as the plant builds them) is rasterized instead (module `raster`): the same hits,
//!   several times cheaper; flat ground ([`Surface::as_flat`]) is intersected directly,
//!   without a `raycast` call per pixel.
//! - [`image`] — [`Image`] and [`FlowField`] buffers.
//! - [`flow`] — [`DenseFlow`], pyramidal iterative Lucas-Kanade.
//! - [`sensor`] — [`FlowSensor`], the sensor as sampled at 50 Hz, and the
//!   [`Parts`] grid; the output layout and units are documented there.
//! - [`dump`] — PNG frames and flow visualisations for people ([`dump::FrameDumper`]
//!   backs a `--dump-frames DIR` option).
//! - [`demo`] — a walking trunk trajectory, demo height maps and geometric ground-truth flow
//!   ([`demo::true_flow`]) for examples and tests.
//! - [`error`] — [`VisionError`].
//!
//! What a frame costs, and what each speed round bought, is in the crate's README.md and
//! printed by the `camera_bench` example.
//!
//! Quick use:
//! ```
//! use vision::geometry::{Plane, Pose};
//! use vision::{CameraSpec, FlowSensor, Texture, TextureSpec};
//! let mut sensor = FlowSensor::new(CameraSpec::default(), 1).unwrap();
//! let texture = Texture::new(TextureSpec::default()).unwrap();
//! let ground = Plane::default();
//! let first = sensor.sample(&ground, &texture, &Pose::translation(0.0, 0.0, 0.17)).unwrap();
//! assert_eq!(first, &[0.0; 8]);
//! let values = sensor.sample(&ground, &texture, &Pose::translation(0.007, 0.0, 0.17)).unwrap();
//! assert!(values[3] > 0.0); // top-left part: ground moves down the image
//! ```

#![warn(missing_docs)]

pub mod camera;
pub mod demo;
pub mod dump;
pub mod error;
pub mod flow;
pub mod image;
mod raster;
pub mod sensor;
pub mod surface;
pub mod texture;

pub use camera::{Camera, CameraSpec};
pub use error::VisionError;
pub use flow::{DenseFlow, FlowParams};
/// The geometry crate: poses, vectors and the terrain shapes the camera images.
pub use geometry;
pub use image::{FlowField, Image};
pub use sensor::{FlowSensor, Parts};
pub use surface::{RayHit, Surface};
pub use texture::{BakedTexture, Texture, TextureSpec};
