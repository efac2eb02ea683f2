//! The plant as an FMI model: the Oncilla in its ODE world behind [`fmi_export::Model`].
//!
//! The model is generic over its physics engine ([`Engine`]): [`Ode`] is this crate's
//! (`OncillaPlant`); another crate can put the same variables, parameters, state machine and
//! checks over another engine's plant (crate `plant-mujoco-fmu`: `OncillaMujoco`) by naming its
//! model info and how it builds a plant ([`crate::plant_api::SimPlant`]).

use crate::plant_api::{Episode, Outputs, ParamsError, PlantParams, SimPlant};
use crate::variables::{table, Role, Variable, UNITS};
use fmi_export::{Causality, Logger, Model, ModelInfo, StateSupport, Value};
use physics_ode::{PlantConfig, RobotSpec, TerrainSpec};
use std::marker::PhantomData;
use std::path::Path;

/// A physics engine under the plant FMU's table: its FMU's identity and how it builds the
/// plant of an episode.
pub trait Engine: 'static {
    /// The FMU's model info (identifier, description, units: [`UNITS`]).
    fn info() -> &'static ModelInfo;
    /// The plant of `spec` on `terrain` with `cfg`, standing at its start.
    fn build(
        spec: &RobotSpec,
        terrain: &TerrainSpec,
        cfg: &PlantConfig,
    ) -> Result<Box<dyn SimPlant>, ParamsError>;
}

/// ODE through physics-ode: `OncillaPlant`.
pub struct Ode;

impl Engine for Ode {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn build(
        spec: &RobotSpec,
        terrain: &TerrainSpec,
        cfg: &PlantConfig,
    ) -> Result<Box<dyn SimPlant>, ParamsError> {
        Ok(Box::new(physics_ode::Plant::new(spec, terrain, cfg)?))
    }
}

/// The FMI model identifier (binary and function-prefix name).
pub const MODEL_IDENTIFIER: &str = "OncillaPlant";

/// The model identifier of the same table over MuJoCo (crate `plant-mujoco-fmu`).
pub const MUJOCO_MODEL_IDENTIFIER: &str = "OncillaMujoco";

/// The GUIDs of this table's FMUs, OncillaPlant's and OncillaMujoco's: the GUID of a model is
/// its identifier's and its variables', and both models have this one table, so a master
/// built with this crate knows both without building the MuJoCo engine.
pub fn table_guids() -> [String; 2] {
    let vars = PlantModel::reference().variables();
    [MODEL_IDENTIFIER, MUJOCO_MODEL_IDENTIFIER].map(|id| {
        fmi_export::variable::guid_of(fmi_export::variable::structure_fingerprint(id, &vars))
    })
}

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

/// The plant FMU's model in ODE (`OncillaPlant`).
pub type PlantModel = EngineModel<Ode>;

/// The plant FMU's model, in the engine `E`.
pub struct EngineModel<E: Engine> {
    pub(crate) params: PlantParams,
    pub(crate) targets: [f64; 12],
    episode: Option<Episode>,
    engine: PhantomData<E>,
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

impl<E: Engine> EngineModel<E> {
    /// The model with `params` as start values.
    pub fn with_params(params: PlantParams) -> Self {
        EngineModel {
            params,
            targets: [0.0; 12],
            episode: None,
            engine: PhantomData,
        }
    }

    /// The outputs of the current episode (zeros before there is one).
    pub(crate) fn outputs(&self) -> &Outputs {
        self.episode.as_ref().map_or(&NO_OUTPUTS, Episode::outputs)
    }

    /// The variable table (see [`crate::variables`]).
    pub fn table(&self) -> Vec<Variable<E>> {
        table()
    }

    fn episode(&mut self) -> Result<&mut Episode, ParamsError> {
        if self.episode.is_none() {
            self.episode = Some(Episode::with_engine(&self.params, E::build)?);
        }
        Ok(self.episode.as_mut().expect("built above"))
    }
}

impl<E: Engine> Model for EngineModel<E> {
    type Error = ParamsError;
    type Role = Role;

    fn info() -> &'static ModelInfo {
        E::info()
    }

    fn reference() -> Self {
        Self::with_params(PlantParams::default())
    }

    /// The plant needs no resources: every start value is in the model description.
    fn instantiate(_resources: Option<&Path>, _logger: &Logger) -> Result<Self, Self::Error> {
        Ok(Self::reference())
    }

    fn variables(&self) -> Vec<Variable<E>> {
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
