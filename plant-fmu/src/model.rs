//! The plant as an FMI model: the Oncilla in its ODE world behind [`fmi_export::Model`].

use crate::plant_api::{Episode, Outputs, ParamsError, PlantParams};
use crate::variables::{table, Role, Variable, UNITS};
use fmi_export::{Causality, Logger, Model, ModelInfo, StateSupport, Value};
use std::path::Path;

/// The FMI model identifier (binary and function-prefix name).
pub const MODEL_IDENTIFIER: &str = "OncillaPlant";

/// Why FMU states are not offered.
pub const NO_STATE_REASON: &str = "canGetAndSetFMUstate=\"false\": the ODE world (bodies, joint motors, contact caches) and the camera's previous frame cannot be saved and restored bit-exactly through the plant's API; start over with fmi2Reset instead";

static INFO: ModelInfo = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    description: "The Oncilla quadruped (5.1 kg, compliant pantograph legs, servos with torque and speed limits) on a flat, slope or height-map terrain in ODE 0.16, with its gyro, trunk camera (optical flow), pose and foot contacts",
    version: env!("CARGO_PKG_VERSION"),
    generation_tool: concat!("cpg-feedback plant-fmu package ", env!("CARGO_PKG_VERSION")),
    units: &UNITS,
    default_experiment: (0.0, 10.0, 0.006),
    state: StateSupport::Unsupported {
        reason: NO_STATE_REASON,
    },
};

/// The plant FMU's model.
pub struct PlantModel {
    pub(crate) params: PlantParams,
    pub(crate) targets: [f64; 12],
    episode: Option<Episode>,
}

static NO_OUTPUTS: Outputs = Outputs {
    gyro: [0.0; 3],
    flow: [0.0; 8],
    position: [0.0; 3],
    rpy: [0.0; 3],
    velocity: [0.0; 3],
    joints: [0.0; 12],
    contacts: [false; 4],
    foot_forces: [0.0; 4],
    distance: 0.0,
    physics_time: 0.0,
    status: 0,
    fall_reason: 0,
};

impl PlantModel {
    /// The model with `params` as start values.
    pub fn with_params(params: PlantParams) -> Self {
        PlantModel {
            params,
            targets: [0.0; 12],
            episode: None,
        }
    }

    /// The outputs of the current episode (zeros before there is one).
    pub(crate) fn outputs(&self) -> &Outputs {
        self.episode.as_ref().map_or(&NO_OUTPUTS, Episode::outputs)
    }

    /// The variable table (see [`crate::variables`]).
    pub fn table(&self) -> Vec<Variable> {
        table()
    }

    fn episode(&mut self) -> Result<&mut Episode, ParamsError> {
        if self.episode.is_none() {
            self.episode = Some(Episode::new(&self.params)?);
        }
        Ok(self.episode.as_mut().expect("built above"))
    }
}

impl Model for PlantModel {
    type Error = ParamsError;
    type Role = Role;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn reference() -> Self {
        Self::with_params(PlantParams::default())
    }

    /// The plant needs no resources: every start value is in the model description.
    fn instantiate(_resources: Option<&Path>, _logger: &Logger) -> Result<Self, Self::Error> {
        Ok(Self::reference())
    }

    fn variables(&self) -> Vec<Variable> {
        table()
    }

    fn parameters_changed(&mut self) {
        self.episode = None;
    }

    /// Builds the plant: the robot standing at its start, observed at t = 0.
    fn initialize(&mut self) -> Result<(), Self::Error> {
        self.episode().map(|_| ())
    }

    fn update_outputs(&mut self) -> Result<(), Self::Error> {
        self.episode().map(|_| ())
    }

    /// Refuses a step that would take more work than one call may (see
    /// [`PlantParams::check_step`]).
    fn check_step(&self, h: f64) -> Result<(), Self::Error> {
        self.params.check_step(h)
    }

    fn do_step(&mut self, h: f64) -> Result<(), Self::Error> {
        let targets = self.targets;
        self.episode()?.step(&targets, h)
    }

    fn reset(&mut self) {
        *self = Self::reference();
    }

    /// The episode has ended: the robot fell or crossed the finish line.
    fn terminated(&self) -> bool {
        self.episode.as_ref().is_some_and(Episode::ended)
    }
}
/// The parameter values that make the FMU simulate `params`, by variable name (what a master
/// sets before `fmi2ExitInitializationMode`, or writes into an SSD's parameter bindings).
pub fn parameter_values(params: &PlantParams) -> Vec<(String, Value)> {
    let model = PlantModel::with_params(params.clone());
    table()
        .into_iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| {
            let value = v.get(&model);
            (v.name, value)
        })
        .collect()
}
