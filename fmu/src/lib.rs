//! The CPG feedback controller as an FMI 2.0 Co-Simulation FMU (`CpgFeedbackController`).
//!
//! - [`variables`]: the one table of FMI variables, source of the value references, the model
//!   description and the getters/setters.
//! - [`model_description`]: `modelDescription.xml` generated from the table.
//! - [`instance`]: the FMI state machine over the controller model.
//! - [`snapshot`]: saved FMU states and their versioned serialized form.
//! - [`resources`]: `fmuResourceLocation` URIs and the parameter file.
//! - [`exports`]: the C ABI (every FMI 2.0 common and Co-Simulation function).
//! - [`package`]: writing the `.fmu` archive.
//! - [`fmi2`]: the FMI 2.0 C types.

pub mod exports;
pub mod fmi2;
pub mod instance;
pub mod model_description;
pub mod package;
pub mod resources;
pub mod snapshot;
pub mod variables;
