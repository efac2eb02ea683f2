//! The co-simulation master: the controller (the packaged FMU, or the same controller
//! in-process) coupled with the physics-ode plant, behind [`crate::episode::Backend`].
//!
//! One episode, with control step `h` (6 ms, 167 Hz) and the plant's physics step inside it:
//!
//! ```text
//! t_0 = 0: observe the plant (gyro, pose)
//! for each control step k (t_k = k h), until the time limit, a fall or the finish line:
//!     inputs  <- gyro of the last observation (every step);
//!                optical flow of the last camera frame (a new frame every 20 ms, held between)
//!     targets <- controller outputs at t_k          (fmi2GetReal)
//!     controller: inputs, step t_k -> t_k + h         (fmi2SetReal, fmi2DoStep)
//!     plant: targets, step t_k -> t_k + h            (physics sub-steps)
//!     observe the plant; record distance, |pitch|, |roll| for Eq. (19)-(21)
//! ```
//!
//! This is a Jacobi (parallel) coupling: both sides step over `[t_k, t_k + h]` with the other's
//! values at `t_k`, as an FMI master does with two slaves; the sensor value therefore acts on the
//! joints one control step later, like on the robot's 167 Hz controller.
//!
//! Randomness of an episode derives from the spec only, never from the worker, so results do not
//! depend on the number of workers: the start offset from [`EpisodeSpec::seed`], the plant's own
//! (solver shuffle, sensor noise, camera texture) from [`EpisodeSpec::plant_seed`]. The FMU and
//! the native controller give bit-identical episodes (the FMU embeds smaller networks with zero
//! weights, which adds exactly nothing).
//!
//! - [`controller`] — the controller side: [`CosimController`], the FMU instance or
//!   [`NativeController`];
//! - [`fmu`] — the controller FMU as this master loads and checks it;
//! - [`plant`] — the ODE plant of an episode: terrain, camera, start;
//! - [`episode`] — one episode: set up, stepped (the loop above), scored; the plant behind
//!   [`CosimPlant`], so a plant FMU can take the ODE plant's place.

pub mod controller;
pub mod episode;
pub mod fmu;
pub mod plant;
pub mod plant_fmu;

use std::path::{Path, PathBuf};

use physics_ode::{Observation, Plant, PlantConfig, RobotSpec};
use serde::{Deserialize, Serialize};

use crate::config::RunConfig;
use crate::episode::{Backend, EpisodeOutcome, EpisodeRunner, EpisodeSpec};
use crate::world::World;
pub use controller::{CosimController, NativeController, StepFailure};
pub use episode::{CosimPlant, Episode, StepResult};
use fmu::{ControllerFmu, FmuError};
pub use plant::{camera_for, terrain_for};

/// Where `make fmu` puts the packaged controller FMU, relative to the workspace root.
pub const DEFAULT_FMU_PATH: &str = "target/fmu/CpgFeedbackController.fmu";

/// Which controller implementation runs in the loop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// The packaged FMI 2.0 Co-Simulation FMU, loaded with the `fmi` crate.
    Fmu,
    /// The same controller crate, in-process (no FMI calls).
    Native,
}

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
    /// The parameter vector does not fit the controller of the configuration.
    #[error("parameter vector: {0}")]
    Params(::controller::ConfigError),
}

/// Where the controller comes from.
enum Source {
    Fmu(Box<ControllerFmu>),
    Native,
}

/// The simulation backend: controller + plant.
pub struct CosimBackend {
    source: Source,
    /// The plant FMU, if the plant runs as one (`--plant fmu`); else the in-process plant.
    plant_fmu: Option<plant_fmu::PlantFmu>,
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
            robot: RobotSpec::default(),
            plant: PlantConfig::default(),
        }
    }

    /// With the controller FMU at `path` (checked and unpacked here).
    pub fn with_fmu(path: &Path) -> Result<Self, FmuError> {
        Ok(CosimBackend {
            source: Source::Fmu(Box::new(ControllerFmu::load(path)?)),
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
            plant_fmu: Some(plant_fmu::PlantFmu::load(path)?),
            ..self
        })
    }

    /// Which controller and plant run, for logs.
    pub fn describe(&self) -> String {
        let controller = match &self.source {
            Source::Fmu(f) => format!("controller FMU {}", f.path().display()),
            Source::Native => "native controller".into(),
        };
        match &self.plant_fmu {
            Some(p) => format!("{controller} and plant FMU {}", p.path().display()),
            None => controller,
        }
    }

    /// Checks, before anything runs, that `config` can be simulated (camera settings valid,
    /// network fits the FMU).
    pub fn check(&self, config: &RunConfig) -> anyhow::Result<()> {
        camera_for(
            config.sensor,
            config.episode.camera_period_s,
            config.network.flow_regions,
        )?;
        if config.sensor.uses_camera() && config.network.flow_regions != 4 {
            // The loop's input vector is the FMU's: its flow inputs are the 4 image quadrants.
            anyhow::bail!(
                "network.flow_regions is {}; the co-simulation feeds the flow of the 4 image quadrants (set it to 4)",
                config.network.flow_regions
            );
        }
        if let Source::Fmu(f) = &self.source {
            cpg_feedback_controller::variables::embed(&config.base_controller()).map_err(
                |cause| FmuError::Embed {
                    path: f.path().to_path_buf(),
                    cause,
                },
            )?;
        }
        Ok(())
    }

    /// A runner on this thread (see [`Backend::make_runner`]).
    pub fn runner(&self, worker: usize, config: &RunConfig) -> anyhow::Result<CosimRunner<'_>> {
        self.check(config)?;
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
        let Some(plant) = self.plant_fmu.as_mut() else {
            return self.run_inspected(params, world, spec, &mut |_, obs| on_obs(obs));
        };
        let config = spec
            .base_controller()
            .with_param_vector(params)
            .map_err(CosimError::Params)?;
        plant.start(&plant_fmu::plant_fmu_parameters(
            &self.backend.plant,
            world,
            spec,
        )?)?;
        let mut episode = Episode::start(plant, &mut *self.controller, &config, world, spec)?;
        on_obs(episode.observation());
        while !episode.is_over() {
            if episode.step()? == StepResult::Moved {
                on_obs(episode.observation());
            }
        }
        Ok(episode.finish())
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
            self.plant_fmu.is_none(),
            "inspecting the plant's bodies (the 3-D replay) needs the in-process plant: run with --plant native"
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

impl Backend for CosimBackend {
    type Runner<'a> = CosimRunner<'a>;

    fn search_space(&self, config: &RunConfig) -> anyhow::Result<pso::SearchSpace> {
        let specs = config.base_controller().param_specs();
        let (lo, hi): (Vec<f64>, Vec<f64>) = specs.iter().map(|s| (s.lower, s.upper)).unzip();
        let (ilo, ihi): (Vec<f64>, Vec<f64>) = specs.iter().map(|s| s.init_range).unzip();
        Ok(pso::SearchSpace::new(lo, hi)?.with_init_range(ilo, ihi)?)
    }

    fn make_runner(&self, worker: usize, config: &RunConfig) -> anyhow::Result<CosimRunner<'_>> {
        self.runner(worker, config)
    }

    fn open_loop_params(&self, config: &RunConfig) -> Vec<f64> {
        config.base_controller().param_vector()
    }

    /// A `controller::ControllerConfig` (the FMU's parameter file format: package it with
    /// `package --params best_params.json`); the fitness is in `summary.txt`.
    fn best_params_document(
        &self,
        config: &RunConfig,
        params: &[f64],
        fitness: f64,
    ) -> serde_json::Value {
        log::debug!("best fitness {fitness}");
        let cfg = config
            .controller_for(params)
            .expect("the PSO's vector has the search space's dimension");
        serde_json::to_value(cfg).expect("plain data serializes")
    }
}
