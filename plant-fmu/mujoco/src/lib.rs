//! The MuJoCo plant as an FMI 2.0 Co-Simulation FMU (`OncillaMujoco`): plant-fmu's model
//! ([`oncilla_plant::EngineModel`]: the one variable table of `OncillaPlant.fmu`, its
//! parameters, ranges and step bounds) over the MuJoCo engine ([`Mujoco`]: crate
//! `physics-mujoco`), on the shared FMI layer (`fmi-export`: its state machine, argument checks
//! and caught panics). Same variable names, types, units and start values as
//! `OncillaPlant.fmu`, every world (height maps as MuJoCo height fields); the camera is refused
//! at `fmi2ExitInitializationMode`, naming why; `physics.iterations` is accepted and unused
//! (MuJoCo's Newton solver iterates to its tolerance).
//!
//! - [`MujocoModel`] and [`Mujoco`]: the model and its engine;
//! - [`package`]: writing `OncillaMujoco.fmu` with libmujoco beside the binary.
//!
//! The shared library is built by the package `plant-mujoco-fmu-binary` (`binary/`).

#![warn(missing_docs)]

pub mod package;

use fmi_export::{ModelInfo, StateSupport};
use oncilla_plant::plant_api::{ParamsError, SimPlant};
use oncilla_plant::variables::UNITS;
use oncilla_plant::{Engine, EngineModel};
use physics_mujoco::MujocoPlant;
use physics_ode::{Joints, Observation, PlantConfig, RobotSpec, Status, TerrainSpec};

/// The FMI model identifier.
pub const MODEL_IDENTIFIER: &str = oncilla_plant::model::MUJOCO_MODEL_IDENTIFIER;

/// Why FMU states are not offered.
pub const NO_STATE_REASON: &str = "canGetAndSetFMUstate=\"false\": the MuJoCo plant's state (MuJoCo's data, the knee cables, the noise stream) is not saved through the plant's API; start over with fmi2Reset instead";

static INFO: ModelInfo = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    description: "The Oncilla quadruped (5.1 kg, compliant pantograph legs, servos with torque and speed limits) on a flat, slope or height-map terrain in MuJoCo, the model of OncillaPlant.fmu's table, with its gyro, pose and foot contacts (no camera)",
    version: env!("CARGO_PKG_VERSION"),
    generation_tool: concat!("cpg-feedback plant-mujoco-fmu package ", env!("CARGO_PKG_VERSION")),
    units: &UNITS,
    default_experiment: (0.0, 10.0, 0.006),
    state: StateSupport::Unsupported {
        reason: NO_STATE_REASON,
    },
};

/// The MuJoCo engine (crate `physics-mujoco`).
pub struct Mujoco;

/// The MuJoCo plant FMU's model.
pub type MujocoModel = EngineModel<Mujoco>;

/// The MuJoCo plant behind plant-fmu's [`SimPlant`].
struct Plant(MujocoPlant);

impl SimPlant for Plant {
    fn set_targets(&mut self, targets: Joints) {
        self.0.set_targets(targets);
    }

    fn advance(&mut self, h: f64) {
        self.0.advance(h);
    }

    fn observe(&mut self) -> Observation {
        self.0.observe()
    }

    fn flow(&self) -> Option<&[f64]> {
        None
    }

    fn distance(&self) -> f64 {
        self.0.distance()
    }

    fn status(&self) -> &Status {
        self.0.status()
    }
}

impl Engine for Mujoco {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn build(
        spec: &RobotSpec,
        terrain: &TerrainSpec,
        cfg: &PlantConfig,
    ) -> Result<Box<dyn SimPlant>, ParamsError> {
        match MujocoPlant::new(spec, terrain, cfg) {
            Ok(p) => Ok(Box::new(Plant(p))),
            Err(e) => Err(ParamsError::Engine(Box::new(e))),
        }
    }
}
