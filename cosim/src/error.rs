//! The co-simulation's errors that are not an FMU's (those are [`crate::fmu::FmuError`] and
//! [`crate::plant_fmu::PlantFmuError`]).

/// The co-simulation's errors that are not an FMU's.
#[derive(Debug, thiserror::Error)]
pub enum CosimError {
    /// The camera settings are invalid.
    #[error("camera: {0}")]
    Camera(physics_ode::vision::VisionError),
    /// The plant refused the world or its settings.
    #[error("cannot build the plant for world {world}: {cause}")]
    Plant {
        /// The world.
        world: String,
        /// The plant's error.
        cause: physics_ode::PlantError,
    },
    /// The MuJoCo plant refused the world or its settings (feature `mujoco`).
    #[cfg(feature = "mujoco")]
    #[error("cannot build the MuJoCo plant for world {world}: {cause}")]
    MujocoPlant {
        /// The world.
        world: String,
        /// The plant's error.
        cause: physics_mujoco::MujocoError,
    },
    /// The parameter vector does not fit the controller of the configuration.
    #[error("parameter vector: {0}")]
    Params(::controller::ConfigError),
}
