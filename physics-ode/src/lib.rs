//! The plant of the project: the Oncilla quadruped in an ODE 0.16 world.
//!
//! Table of contents:
//! - [`plant`]: the [`Plant`] API (build from a [`RobotSpec`] and a [`TerrainSpec`], set the
//!   12 joint targets ([`Joints`]), step, observe), fall and explosion detection,
//!   [`PlantConfig`].
//! - [`joints`]: [`Joints`], the twelve joint values (targets and measured positions).
//! - [`bodies`]: the robot's rigid bodies for drawing: shapes in body frames
//!   ([`Plant::body_shapes`]) and poses at any step ([`Plant::body_poses`]).
//! - [`mjcf`]: the same model as MuJoCo XML ([`mjcf::mjcf`]), for a MuJoCo plant.
//! - [`rules`]: what every plant follows whatever its engine: valid settings, the knee cable's
//!   motion, the gyro's noise, when an episode ends.
//! - [`model`]: the Oncilla model and its numbers ([`RobotSpec`], table in README.md).
//! - [`terrain`]: flat, slope and height-map worlds ([`TerrainSpec`] -> [`Terrain`]), their
//!   ground a `geometry` [`geometry::Ground`]: the one surface ODE collides with and the
//!   camera images.
//! - [`camera`]: the trunk camera (crate `vision`) as a plant sensor: the terrain's ground
//!   ray cast, frames every camera period, 2K optical-flow values ([`Plant::flow`]).
//! - [`episode`]: the paper's attitude measure ([`AttitudeIntegral`], Eq. 20-21), running a
//!   policy for N seconds, summary figures, trajectory CSV.
//! - [`hold`]: a trunk held on a prescribed trajectory ([`Plant::hold_trunk`]), e.g. the robot
//!   actuated in the air (paper Fig. 8).
//! - `ode` (private): the thin RAII layer over the bindings, and the one place that converts
//!   ODE's vectors, 3x4 rotation matrices and quaternions to `geometry`'s nalgebra types;
//!   `sys` (private): the raw bindgen output, called from `ode` only.
//! - [`rng`]: a per-thread replacement for ODE's random generator (reproducible QuickStep).
//!
//! Vectors, points, rotations and poses are the `geometry` crate's ([`geometry::Vector`],
//! [`geometry::Point`], [`geometry::Rotation`], [`geometry::Pose`]; re-exported as
//! [`geometry`]).
//!
//! Test support: with the feature `test-support` (which the crate's own tests and examples
//! turn on), [`Plant`] also has `set_trunk_velocity` and `step_physics_only`, hooks for
//! tests and benchmarks that are no part of the plant's API.
//!
//! Joint values ([`Joints`]) are ordered and signed as [`joints`] says. The robot starts at
//! x = 0 heading +x; +y is left, +z up.

#![warn(missing_docs)]

pub mod bodies;
pub mod camera;
pub mod episode;
pub mod hold;
pub mod joints;
pub mod mjcf;
pub mod model;
mod ode;
pub mod plant;
pub mod rng;
pub mod rules;
mod sys;
pub mod terrain;

pub use bodies::{BodyPart, BodyPose, BodyShape, Primitive};
pub use camera::CameraSensor;
pub use episode::{
    run_episode, run_episode_with, AttitudeIntegral, EpisodeStats, TrajectoryWriter,
};
/// The geometry crate: vectors, poses and the terrain's ground.
pub use geometry;
/// The height maps' grid (from `geometry`).
pub use geometry::HeightGrid;
pub use hold::{HeldPose, TrunkHold};
pub use joints::Joints;
pub use model::RobotSpec;
/// Makes ODE's per-thread data for the calling thread (done by [`Plant::new`]; call it before
/// stepping a plant on a thread that built none, as an FMU stepped from a master's thread pool).
pub use ode::ensure_thread;
pub use plant::{FallReason, Observation, Plant, PlantConfig, PlantError, Status};
pub use terrain::{Extent, Terrain, TerrainError, TerrainSpec, FLAT_HALF_EXTENT};
/// The camera crate itself (dumps, flow fields, images).
pub use vision;
/// The camera's spec and texture types, so users of the plant need not depend on `vision`.
pub use vision::{CameraSpec, TextureSpec};
