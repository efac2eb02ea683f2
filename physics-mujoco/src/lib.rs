//! The Oncilla quadruped in MuJoCo: the plant of `physics-ode` in a second physics engine.
//!
//! [`MujocoPlant`] is built like [`physics_ode::Plant`] (a [`RobotSpec`], a [`TerrainSpec`], a
//! [`PlantConfig`]), is stepped with the same 12 joint targets and reports the same
//! [`physics_ode::Observation`], so a co-simulation can put either behind one trait. The robot
//! is the MJCF of the same model table ([`physics_ode::mjcf::mjcf`], whose doc says how each
//! part of the ODE model maps); the terrain's heights, extent, reference normal and finish line
//! are `physics_ode`'s [`physics_ode::Terrain`], so the fall rules read the same ground.
//!
//! - [`plant`]: [`MujocoPlant`], what it models beyond the static MJCF (the knee cable as a
//!   moving joint stop, the servos' speed limits) and its fall rules;
//! - `mujoco` (private): the thin safe layer over the bindings (model and data as one owned
//!   value); `sys` (private): the raw bindgen output of the `mujoco` wheel's `mujoco.h`.
//!
//! Building needs the `mujoco` wheel (`make venv`; see `build.rs` for how the library is found
//! and linked, and `MUJOCO_DIR`).
//!
//! [`RobotSpec`]: physics_ode::RobotSpec
//! [`TerrainSpec`]: physics_ode::TerrainSpec
//! [`PlantConfig`]: physics_ode::PlantConfig

#![warn(missing_docs)]

mod mujoco;
pub mod plant;
mod sys;

pub use mujoco::version;
pub use plant::MujocoPlant;

/// Why a MuJoCo plant cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum MujocoError {
    /// Bad terrain spec.
    #[error(transparent)]
    Terrain(#[from] physics_ode::TerrainError),
    /// Bad robot spec.
    #[error(transparent)]
    Robot(#[from] physics_ode::model::RobotError),
    /// A plant setting out of range, or a start off the terrain (the setting named).
    #[error("invalid plant config: {0}")]
    Config(String),
    /// Something the ODE plant has that the MuJoCo plant does not model (named).
    #[error("the MuJoCo plant does not model {0}")]
    Unsupported(String),
    /// MuJoCo rejected the model (its message).
    #[error("{0}")]
    Compile(String),
    /// The compiled model lacks an object the plant needs (the MJCF generator changed).
    #[error("the MuJoCo model has no {kind} named {name:?}")]
    MissingName {
        /// Object kind (body, joint, geom, actuator, sensor).
        kind: String,
        /// Its name.
        name: String,
    },
}
