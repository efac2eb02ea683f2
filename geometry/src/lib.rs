//! The geometry every crate above this one shares, on nalgebra: one vocabulary for vectors,
//! points, rotations and poses, the trunk's attitude angles, and the one definition of the
//! terrain surface that the ODE plant collides with and the camera images.
//!
//! Table of contents:
//! - [`math`]: the type aliases ([`Vector`], [`Point`], [`Rotation`], [`Orientation`], [`Pose`],
//!   [`Isometry`]), after rapier's `math` module; frames and conventions.
//! - [`attitude`]: roll, pitch and yaw of a rotation (Z-Y-X) and back, and the body-frame rate
//!   of changing angles (what a trunk gyro reads).
//! - [`ground`]: the terrain surface: [`Plane`], [`Profile`] (flat and slope worlds),
//!   [`HeightGrid`] (height maps: nodes, the one triangulation, [`TriangleMesh`]) and
//!   [`Ground`], the enum of the three; [`SurfaceError`].
//!
//! No ODE, no camera: `physics-ode` builds its collision geometry from a [`Ground`] and
//! `vision` ray casts the same [`Ground`], so the two cannot disagree about the terrain.

#![warn(missing_docs)]

pub mod attitude;
pub mod ground;
pub mod math;

pub use attitude::{
    body_rate, pose_from_roll_pitch_yaw, roll_pitch_yaw, rotation_from_roll_pitch_yaw,
};
pub use ground::{Ground, HeightGrid, Plane, Profile, SurfaceError, TriangleMesh};
pub use math::{Isometry, Orientation, Point, Pose, Real, Rotation, Vector};
/// nalgebra itself, for what the aliases do not name (`Unit`, `Translation3`, ...).
pub use nalgebra;
