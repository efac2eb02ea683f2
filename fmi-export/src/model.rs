//! What a model gives the FMI layer: the [`Model`] trait and its static facts, [`ModelInfo`].

use crate::logger::Logger;
use crate::variable::Variable;
use std::path::Path;

/// Whether a model's FMU states can be saved, restored and serialized.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateSupport {
    /// Supported: serialized blobs start with `magic`.
    Serializable {
        /// The first 8 bytes of every serialized state.
        magic: [u8; 8],
    },
    /// Not supported (`canGetAndSetFMUstate="false"`); the state functions fail naming `reason`.
    Unsupported {
        /// Why, for the error message.
        reason: &'static str,
    },
}

/// The static facts of a model: identity, capabilities, units, default experiment.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// The FMI model identifier (binary name and `modelName`).
    pub identifier: &'static str,
    /// The `description` attribute.
    pub description: &'static str,
    /// The `version` attribute.
    pub version: &'static str,
    /// The `generationTool` attribute.
    pub generation_tool: &'static str,
    /// Units with their SI base-unit exponents (for `UnitDefinitions`).
    pub units: &'static [(&'static str, &'static [(&'static str, i32)])],
    /// `DefaultExperiment`: start time, stop time, step size (s).
    pub default_experiment: (f64, f64, f64),
    /// Saved states.
    pub state: StateSupport,
}

/// A model behind the FMI layer (the Reference FMUs' `model.c`): its parameters, inputs and
/// outputs live in the implementing type and are reached through its variable table. The
/// instance (see [`crate::Instance`]) enforces the FMI state machine and every rule on values
/// before calling these methods, so a model only checks what is its own (parameter ranges,
/// numerical failure).
pub trait Model: Sized + 'static {
    /// The model's errors (each message names the problem and the fix).
    type Error: std::error::Error + Send + Sync + 'static;
    /// What a variable means to masters that look variables up by role.
    type Role: Copy + std::fmt::Debug + PartialEq;

    /// The static facts.
    fn info() -> &'static ModelInfo;

    /// The model with its built-in start values, as the GUID is computed from its table.
    fn reference() -> Self;

    /// `fmi2Instantiate`: the model with the start values of its `resources/` folder (`None`:
    /// the master gave no resource location).
    fn instantiate(resources: Option<&Path>, logger: &Logger) -> Result<Self, Self::Error>;

    /// The variable table; the start value of an input or parameter is what its getter reads
    /// from the model this table describes.
    fn variables(&self) -> Vec<Variable<Self>>;

    /// Called after a parameter was set (e.g. to drop what was built from the old values).
    fn parameters_changed(&mut self) {}

    /// `fmi2ExitInitializationMode`: check the parameters and build the model's dynamics.
    fn initialize(&mut self) -> Result<(), Self::Error>;

    /// Called before outputs are read (once per getter call), so getters can stay plain reads.
    fn update_outputs(&mut self) -> Result<(), Self::Error> {
        Ok(())
    }

    /// Whether a step of `h` seconds (positive, finite) can be taken; an error refuses the
    /// `fmi2DoStep` and changes nothing (e.g. a step that would take too long).
    fn check_step(&self, _h: f64) -> Result<(), Self::Error> {
        Ok(())
    }

    /// `fmi2DoStep` from the FMU's time by `h` seconds with the inputs held. An error puts the
    /// instance into the error state.
    fn do_step(&mut self, h: f64) -> Result<(), Self::Error>;

    /// `fmi2Reset`: back to the start values of instantiation.
    fn reset(&mut self);

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: the model wants the simulation to end.
    fn terminated(&self) -> bool {
        false
    }

    /// The dynamic state to save with the values of the table (`None` before initialization).
    /// Only called when [`ModelInfo::state`] is [`StateSupport::Serializable`].
    fn save_dynamics(&self) -> Option<Vec<u8>> {
        None
    }

    /// Restores what [`Self::save_dynamics`] saved, after the table's values were restored.
    fn restore_dynamics(&mut self, _dynamics: Option<&[u8]>) -> Result<(), Self::Error> {
        Ok(())
    }
}
