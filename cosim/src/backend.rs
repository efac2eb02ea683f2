//! The simulation backend: the controller (the packaged FMU, or the same controller in-process)
//! and the plant (physics-ode in process, or the plant FMU), loaded and checked once
//! ([`CosimBackend`]); a [`CosimRunner`] per worker thread runs episodes with them.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use physics_ode::{Observation, Plant, PlantConfig, RobotSpec};
use serde::{Deserialize, Serialize};

use crate::controller::{CosimController, NativeController};
use crate::episode::{CosimPlant, Episode, StepResult};
use crate::error::CosimError;
use crate::fmu::{ControllerFmu, FmuError};
use crate::plant::{self, camera_for};
use crate::plant_fmu;
use crate::settings::{NetworkSettings, Sensor};
use crate::spec::{EpisodeOutcome, EpisodeRunner, EpisodeSpec};
use crate::world::World;

/// Where `make fmu` puts the packaged controller FMU, relative to the workspace root.
pub const DEFAULT_FMU_PATH: &str = "target/fmu/CpgFeedbackController.fmu";

/// Which controller implementation runs in the loop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// The packaged FMI 2.0 Co-Simulation FMU, loaded with the `fmi` crate.
    Fmu,
    /// The same controller crate, in-process (no FMI calls).
    Native,
}

/// Where the controller comes from.
#[derive(Clone)]
enum Source {
    Fmu(Arc<ControllerFmu>),
    Native,
}

/// The simulation backend: controller + plant. A clone shares the unpacked FMUs (e.g. one
/// controller FMU with the in-process plant and with the plant FMU, loaded once).
#[derive(Clone)]
pub struct CosimBackend {
    source: Source,
    /// The plant FMU, if the plant runs as one (`--plant fmu`); else the in-process plant.
    plant_fmu: Option<Arc<plant_fmu::PlantFmu>>,
    /// The in-process plant is the MuJoCo one (`--plant mujoco`, feature `mujoco`), not ODE's.
    mujoco: bool,
    /// The robot.
    pub robot: RobotSpec,
    /// The plant's settings; `seed`, `gyro_noise` and `start_x` are set per episode.
    pub plant: PlantConfig,
}

impl std::fmt::Debug for CosimBackend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CosimBackend")
            .field("controller", &self.describe())
            .finish_non_exhaustive()
    }
}

impl CosimBackend {
    /// With the in-process controller.
    pub fn native() -> Self {
        CosimBackend {
            source: Source::Native,
            plant_fmu: None,
            mujoco: false,
            robot: RobotSpec::default(),
            plant: PlantConfig::default(),
        }
    }

    /// With the controller FMU at `path` (checked and unpacked here).
    pub fn with_fmu(path: &Path) -> Result<Self, FmuError> {
        Ok(CosimBackend {
            source: Source::Fmu(Arc::new(ControllerFmu::load(path)?)),
            ..Self::native()
        })
    }

    /// `kind`, with the FMU at `fmu_path` (default [`DEFAULT_FMU_PATH`]) for [`ControllerKind::Fmu`].
    pub fn new(kind: ControllerKind, fmu_path: Option<&Path>) -> Result<Self, FmuError> {
        match kind {
            ControllerKind::Native => Ok(Self::native()),
            ControllerKind::Fmu => {
                let default = PathBuf::from(DEFAULT_FMU_PATH);
                Self::with_fmu(fmu_path.unwrap_or(&default))
            }
        }
    }

    /// With the plant FMU at `path` instead of the in-process plant (same episodes).
    pub fn with_plant_fmu(self, path: &Path) -> Result<Self, plant_fmu::PlantFmuError> {
        Ok(CosimBackend {
            plant_fmu: Some(Arc::new(plant_fmu::PlantFmu::load(path)?)),
            ..self
        })
    }

    /// With the MuJoCo plant (crate `physics-mujoco`) instead of the ODE plant (same episodes:
    /// the same worlds, starts and settings; the camera is refused, naming why). Replaces a
    /// plant FMU.
    #[cfg(feature = "mujoco")]
    pub fn with_mujoco_plant(self) -> Self {
        CosimBackend {
            plant_fmu: None,
            mujoco: true,
            ..self
        }
    }

    /// Whether episodes run in MuJoCo: the in-process MuJoCo plant, or `OncillaMujoco.fmu` as
    /// the plant FMU.
    pub fn is_mujoco(&self) -> bool {
        self.mujoco || self.plant_fmu.as_ref().is_some_and(|p| p.is_mujoco())
    }

    /// Which controller and plant run, for logs.
    pub fn describe(&self) -> String {
        let controller = match &self.source {
            Source::Fmu(f) => format!("controller FMU {}", f.path().display()),
            Source::Native => "native controller".into(),
        };
        match &self.plant_fmu {
            Some(p) => format!("{controller} and plant FMU {}", p.path().display()),
            None if self.mujoco => format!("{controller} and the MuJoCo plant"),
            None => controller,
        }
    }

    /// Checks, before anything runs, that episodes reading `sensor` through a network of shape
    /// `network`, with camera frames every `camera_period_s`, can be simulated (camera settings
    /// valid, network fits the FMU).
    pub fn check_settings(
        &self,
        sensor: Sensor,
        network: &NetworkSettings,
        camera_period_s: f64,
    ) -> anyhow::Result<()> {
        camera_for(sensor, camera_period_s, network.flow_regions)?;
        if self.mujoco && sensor.uses_camera() {
            anyhow::bail!(
                "the MuJoCo plant has no camera: train or test the {sensor:?} sensor's networks with --plant native or fmu, or use the gyro"
            );
        }
        if sensor.uses_camera() && network.flow_regions != 4 {
            // The loop's input vector is the FMU's: its flow inputs are the 4 image quadrants.
            anyhow::bail!(
                "network.flow_regions is {}; the co-simulation feeds the flow of the 4 image quadrants (set it to 4)",
                network.flow_regions
            );
        }
        if let Source::Fmu(f) = &self.source {
            let base = sensor.base_controller(network);
            cpg_feedback_controller::variables::embed(&base).map_err(|cause| FmuError::Embed {
                path: f.path().to_path_buf(),
                cause,
            })?;
        }
        Ok(())
    }

    /// A runner on this thread, worker `worker` (the FMU instances' names); check the
    /// episodes' settings first ([`Self::check_settings`]).
    pub fn runner(&self, worker: usize) -> anyhow::Result<CosimRunner<'_>> {
        let controller: Box<dyn CosimController + '_> = match &self.source {
            Source::Fmu(f) => Box::new(f.instantiate(&format!("worker{worker}"))?),
            Source::Native => Box::new(NativeController::new()),
        };
        let plant_fmu = match &self.plant_fmu {
            Some(p) => Some(p.instantiate(&format!("plant{worker}"))?),
            None => None,
        };
        Ok(CosimRunner {
            backend: self,
            controller,
            plant_fmu,
        })
    }
}

/// Runs episodes on one worker thread with one controller (FMU instance) reused across them.
pub struct CosimRunner<'a> {
    backend: &'a CosimBackend,
    controller: Box<dyn CosimController + 'a>,
    plant_fmu: Option<plant_fmu::PlantFmuInstance<'a>>,
}

impl<'a> CosimRunner<'a> {
    /// A runner of `backend`'s plant with any controller (e.g. one under test, or another
    /// implementation of the paper's controller).
    pub fn with_controller(
        backend: &'a CosimBackend,
        controller: Box<dyn CosimController + 'a>,
    ) -> Self {
        CosimRunner {
            backend,
            controller,
            plant_fmu: None,
        }
    }

    /// Runs one episode as [`EpisodeRunner::run`] does, showing `on_obs` every observation
    /// (the start, then one per control step), e.g. to write a trajectory CSV.
    pub fn run_observed(
        &mut self,
        params: &[f64],
        world: &World,
        spec: &EpisodeSpec,
        on_obs: &mut dyn FnMut(&Observation),
    ) -> anyhow::Result<EpisodeOutcome> {
        let config = spec
            .base_controller()
            .with_param_vector(params)
            .map_err(CosimError::Params)?;
        if let Some(plant) = self.plant_fmu.as_mut() {
            plant.start(&plant_fmu::plant_fmu_parameters(
                &self.backend.plant,
                world,
                spec,
            )?)?;
            return drive(plant, &mut *self.controller, &config, world, spec, on_obs);
        }
        #[cfg(feature = "mujoco")]
        if self.backend.mujoco {
            let b = self.backend;
            let plant = crate::mujoco::mujoco_plant(&b.robot, &b.plant, world, spec)?;
            return drive(plant, &mut *self.controller, &config, world, spec, on_obs);
        }
        self.run_inspected(params, world, spec, &mut |_, obs| on_obs(obs))
    }

    /// As [`Self::run_observed`], also showing the plant itself at every observation (read
    /// only), e.g. to record every body's pose for a 3-D replay (`Plant::body_poses`).
    pub fn run_inspected(
        &mut self,
        params: &[f64],
        world: &World,
        spec: &EpisodeSpec,
        on_obs: &mut dyn FnMut(&Plant, &Observation),
    ) -> anyhow::Result<EpisodeOutcome> {
        anyhow::ensure!(
            self.plant_fmu.is_none() && !self.backend.mujoco,
            "inspecting the plant's bodies (the 3-D replay) needs the in-process ODE plant: run with --plant native"
        );
        let config = spec
            .base_controller()
            .with_param_vector(params)
            .map_err(CosimError::Params)?;
        let plant = plant::ode_plant(&self.backend.robot, &self.backend.plant, world, spec)?;
        let mut episode = Episode::start(plant, &mut *self.controller, &config, world, spec)?;
        on_obs(episode.plant(), episode.observation());
        while !episode.is_over() {
            if episode.step()? == StepResult::Moved {
                on_obs(episode.plant(), episode.observation());
            }
        }
        Ok(episode.finish())
    }
}

/// One episode of `plant` with `controller` started with `config`, showing `on_obs` every
/// observation.
fn drive<P: CosimPlant>(
    plant: P,
    controller: &mut dyn CosimController,
    config: &controller::ControllerConfig,
    world: &World,
    spec: &EpisodeSpec,
    on_obs: &mut dyn FnMut(&Observation),
) -> anyhow::Result<EpisodeOutcome> {
    let mut episode = Episode::start(plant, controller, config, world, spec)?;
    on_obs(episode.observation());
    while !episode.is_over() {
        if episode.step()? == StepResult::Moved {
            on_obs(episode.observation());
        }
    }
    Ok(episode.finish())
}

impl CosimBackend {
    /// Runs one episode of `params` with the controller in-process and the in-process plant of
    /// this backend's engine, showing `on_inputs` what the network read at every control step
    /// ([`controller::Controller::network_inputs`]). Whatever this backend's controller and
    /// plant, the episode is theirs bit for bit (the FMUs run these same crates), so the inputs
    /// seen here are the ones the backend's episodes feed. A MuJoCo plant FMU needs the
    /// `mujoco` feature here, since measuring it in ODE would describe another robot's inputs.
    pub fn run_showing_network_inputs(
        &self,
        params: &[f64],
        world: &World,
        spec: &EpisodeSpec,
        on_inputs: &mut dyn FnMut(&[f64]),
    ) -> anyhow::Result<EpisodeOutcome> {
        let config = spec
            .base_controller()
            .with_param_vector(params)
            .map_err(CosimError::Params)?;
        anyhow::ensure!(
            config.reflex.is_none(),
            "the reflexes have no network whose inputs could be shown"
        );
        let mut native = NativeController::new();
        if self.is_mujoco() {
            #[cfg(feature = "mujoco")]
            {
                let plant = crate::mujoco::mujoco_plant(&self.robot, &self.plant, world, spec)?;
                return show_network_inputs(plant, &mut native, &config, world, spec, on_inputs);
            }
            #[cfg(not(feature = "mujoco"))]
            anyhow::bail!(
                "the network's inputs are measured in process, and this build has no MuJoCo plant for the MuJoCo plant FMU's episodes: build with the `mujoco` feature (cargo build --release -p orchestrate --features mujoco, after make venv) or train without normalize_inputs"
            );
        }
        let plant = plant::ode_plant(&self.robot, &self.plant, world, spec)?;
        show_network_inputs(plant, &mut native, &config, world, spec, on_inputs)
    }
}

/// One episode of `plant` with the in-process `native` controller, showing `on_inputs` the
/// network's inputs at every control step.
fn show_network_inputs<P: CosimPlant>(
    plant: P,
    native: &mut NativeController,
    config: &controller::ControllerConfig,
    world: &World,
    spec: &EpisodeSpec,
    on_inputs: &mut dyn FnMut(&[f64]),
) -> anyhow::Result<EpisodeOutcome> {
    let mut episode = Episode::start(plant, native, config, world, spec)?;
    while !episode.is_over() {
        if episode.step()? == StepResult::Moved {
            let inputs = episode
                .controller()
                .native()
                .and_then(|c| c.network_inputs())
                .expect("an in-process controller with a network");
            on_inputs(inputs);
        }
    }
    Ok(episode.finish())
}

impl EpisodeRunner for CosimRunner<'_> {
    fn run(
        &mut self,
        params: &[f64],
        world: &World,
        spec: &EpisodeSpec,
    ) -> anyhow::Result<EpisodeOutcome> {
        self.run_observed(params, world, spec, &mut |_| {})
    }
}
