//! The plant of the project: the Oncilla quadruped in an ODE 0.16 world.
//!
//! Table of contents:
//! - [`plant`]: the [`Plant`] API (build from a [`RobotSpec`] and a [`TerrainSpec`], set 12
//!   joint targets, step, observe), fall and explosion detection, [`PlantConfig`].
//! - [`bodies`]: the robot's rigid bodies for drawing: shapes in body frames
//!   ([`Plant::body_shapes`]) and poses at any step ([`Plant::body_poses`]).
//! - [`model`]: the Oncilla model and its numbers ([`RobotSpec`], table in README.md).
//! - [`terrain`]: flat, slope and height-map worlds as exact, ODE-free geometry.
//! - [`camera`]: the trunk camera (crate `vision`) as a plant sensor: the terrain as a ray-cast
//!   surface, frames every camera period, 2K optical-flow values ([`Plant::flow`]).
//! - [`episode`]: running a policy for N seconds, summary figures, trajectory CSV.
//! - [`hold`]: a trunk held on a prescribed trajectory ([`Plant::hold_trunk`]), e.g. the robot
//!   actuated in the air (paper Fig. 8).
//! - `ode` (private): the thin RAII layer over the bindings; `sys`: the raw bindgen output.
//! - [`math`]: the `static inline` helpers of ODE's odemath.h, rewritten in Rust.
//! - [`rng`]: a per-thread replacement for ODE's random generator (reproducible QuickStep).
//!
//! Joint targets are ordered leg-major (LF, RF, LH, RH), each `[hip, knee, abduction]`:
//! hip in rad (positive = protraction, foot forward), knee a flexion command u in [0, 1]
//! (0 = extended), abduction in rad (positive = outward on both sides). The robot starts at
//! x = 0 heading +x; +y is left, +z up.

#![warn(missing_docs)]

pub mod bodies;
pub mod camera;
pub mod episode;
pub mod hold;
pub mod math;
pub mod model;
mod ode;
pub mod plant;
pub mod rng;
pub mod sys;
pub mod terrain;

pub use bodies::{BodyPart, BodyPose, BodyShape, Primitive};
pub use camera::{CameraSensor, TerrainSurface};
pub use episode::{run_episode, run_episode_with, EpisodeStats, TrajectoryWriter};
pub use hold::{HeldPose, TrunkHold};
pub use model::RobotSpec;
/// Makes ODE's per-thread data for the calling thread (done by [`Plant::new`]; call it before
/// stepping a plant on a thread that built none, as an FMU stepped from a master's thread pool).
pub use ode::ensure_thread;
pub use plant::{FallReason, Observation, Plant, PlantConfig, PlantError, Status};
pub use terrain::{HeightGrid, Terrain, TerrainError, TerrainSpec};
/// The camera crate itself (dumps, flow fields, images).
pub use vision;
/// The camera's spec and texture types, so users of the plant need not depend on `vision`.
pub use vision::{CameraSpec, TextureSpec};
