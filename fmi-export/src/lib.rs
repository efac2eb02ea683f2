//! The FMI 2.0 Co-Simulation layer shared by this project's FMUs; it knows no model. As the
//! Modelica Reference FMUs keep `fmi2Functions.c` and `cosimulation.c` apart from each
//! `model.c`, a model crate implements [`Model`], lists its variables as a table of
//! [`Variable`] rows, and invokes [`export_fmi2!`] once in its `cdylib`.
//!
//! - [`model`]: the [`Model`] trait and the model's static facts ([`ModelInfo`]).
//! - [`variable`]: table rows that carry how to read and write their value; the GUID.
//! - [`instance`]: the FMI state machine and the rules on values ([`Instance`]).
//! - [`abi`]: the C ABI, generic in the model, and the [`export_fmi2!`] macro.
//! - [`snapshot`]: saved FMU states and their versioned serialized form.
//! - [`logger`]: the master's logger and the log categories.
//! - [`resources`]: `fmuResourceLocation` URIs.
//! - [`model_description`]: `modelDescription.xml` from the table.
//! - [`package`]: the `.fmu` archive; [`packager`] (feature `packager`): the packagers' command
//!   line.
//! - [`error`]: why a call was refused ([`FmiError`]).
//! - [`fmi2`]: the FMI 2.0 C types.

#![warn(missing_docs)]

pub mod abi;
pub mod error;
pub mod fmi2;
pub mod instance;
pub mod logger;
pub mod model;
pub mod model_description;
pub mod package;
#[cfg(feature = "packager")]
pub mod packager;
pub mod resources;
pub mod snapshot;
pub mod variable;

pub use error::FmiError;
pub use instance::{guid, Instance, Mode};
pub use logger::Logger;
pub use model::{Model, ModelInfo, StateSupport};
pub use variable::{Access, Causality, Kind, Value, Variable};
