//! The plant as an FMI 2.0 Co-Simulation FMU (`OncillaPlant`): the Oncilla in its ODE world
//! (crate `physics-ode`) over the shared FMI layer (`fmi-export`). Its inputs are the
//! controller FMU's outputs and its sensor outputs the controller FMU's inputs, name to name,
//! so the two close the loop in any FMI master.
//!
//! - [`plant_api`]: the only module that uses physics-ode's API ([`plant_api::Episode`]).
//! - [`variables`]: the plant's table of FMI variables.
//! - [`model`]: the plant model ([`PlantModel`], implementing `fmi_export::Model`), generic
//!   over the physics engine ([`EngineModel`], [`Engine`]) for a second engine's FMU.
//! - [`package`]: writing `OncillaPlant.fmu` with the libraries the binary needs.
//!
//! The shared library itself is built by the package `plant-fmu-binary` (`binary/`), so that
//! this crate can be a library of other programs.

#![warn(missing_docs)]

pub mod model;
pub mod package;
pub mod plant_api;
pub mod variables;

pub use model::{Engine, EngineModel, Ode, PlantModel, MODEL_IDENTIFIER};
