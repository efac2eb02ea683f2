//! The CPG feedback controller as an FMI 2.0 Co-Simulation FMU (`CpgFeedbackController`): the
//! model over the shared FMI layer (`fmi-export`), which provides the C ABI, the state machine,
//! logging and saved states.
//!
//! - [`variables`]: the controller's table of FMI variables, source of the value references,
//!   the model description and the getters/setters; embedding smaller networks.
//! - [`model`]: the controller model ([`ControllerModel`], implementing `fmi_export::Model`).
//! - [`package`]: writing the `.fmu` archive.

#![warn(missing_docs)]

pub mod model;
pub mod package;
pub mod variables;

pub use fmi_export::fmi2;
pub use model::{ControllerModel, MODEL_IDENTIFIER};

fmi_export::export_fmi2!(crate::model::ControllerModel);
