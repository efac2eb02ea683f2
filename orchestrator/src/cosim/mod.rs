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
//! (solver shuffle, sensor noise, camera texture) from [`EpisodeSpec::plant_seed`]. The FMU and the native controller give bit-identical episodes (the FMU embeds
//! smaller networks with zero weights, which adds exactly nothing).

pub mod fmu;
pub mod plant_fmu;

use std::ops::Range;
use std::path::{Path, PathBuf};

use controller::{Controller, ControllerConfig, InputSet, NetworkConfig};
use cpg_feedback_controller::variables::FMU_INPUTS;
use physics_ode::{CameraSpec, Observation, Plant, PlantConfig, RobotSpec, Status, TerrainSpec};
use serde::{Deserialize, Serialize};

use crate::config::{RunConfig, Sensor};
use crate::episode::{Backend, EpisodeOutcome, EpisodeRunner, EpisodeSpec};
use crate::fitness::EpisodeRecorder;
use crate::world::World;
use fmu::{ControllerFmu, FmuError};

/// Where `make fmu` puts the packaged controller FMU, relative to the workspace root.
pub const DEFAULT_FMU_PATH: &str = "target/fmu/CpgFeedbackController.fmu";

/// Purpose tag of an episode's start-offset stream (ASCII "ep.start").
const START_TAG: u64 = u64::from_be_bytes(*b"ep.start");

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
    Params(controller::ConfigError),
}

/// A controller in the co-simulation loop: the FMU instance or the in-process controller.
pub trait CosimController {
    /// Starts a new episode with controller configuration `cfg` (its time is 0). `Err`: the
    /// controller is broken.
    fn start(&mut self, cfg: &ControllerConfig) -> anyhow::Result<()>;
    /// The joint targets at the current communication point.
    fn targets(&mut self) -> anyhow::Result<[f64; 12]>;
    /// Advances from `t` by `h` with `inputs` (the FMU's 11: gyro x, y, z, then flow (x, y) of
    /// the 4 image quadrants) held over the step.
    fn step(&mut self, t: f64, h: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure>;
}

/// A failed controller step.
#[derive(Debug)]
pub enum StepFailure {
    /// The controller diverged (its state turned non-finite): the episode ends as fallen.
    Diverged(String),
    /// The controller is broken: the run stops.
    Broken(anyhow::Error),
}

/// The controller crate in-process, fed with the inputs of its own input set.
#[derive(Default)]
pub struct NativeController {
    controller: Option<Controller>,
    inputs: Range<usize>,
}

impl NativeController {
    /// A controller that is started by [`CosimController::start`].
    pub fn new() -> Self {
        Self::default()
    }
}

/// Which of the FMU's 11 inputs an input set reads: gyro 0..3, flow 3..3+2K.
fn input_range(inputs: InputSet) -> Range<usize> {
    let start = if inputs.gyro { 0 } else { 3 };
    start..3 + 2 * inputs.flow_parts
}

impl CosimController for NativeController {
    fn start(&mut self, cfg: &ControllerConfig) -> anyhow::Result<()> {
        self.controller = Some(Controller::new(cfg)?);
        self.inputs = input_range(cfg.network.inputs);
        Ok(())
    }

    fn targets(&mut self) -> anyhow::Result<[f64; 12]> {
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| anyhow::anyhow!("native controller stepped before start"))?;
        Ok(c.targets())
    }

    fn step(&mut self, t: f64, h: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure> {
        let c = self.controller.as_mut().ok_or_else(|| {
            StepFailure::Broken(anyhow::anyhow!("native controller stepped before start"))
        })?;
        match c.step(h, &inputs[self.inputs.clone()], true) {
            Ok(_) => Ok(()),
            Err(e @ controller::StepError::Diverged(_)) => Err(StepFailure::Diverged(format!(
                "native controller at t = {t:.3} s: {e}"
            ))),
            Err(e) => Err(StepFailure::Broken(e.into())),
        }
    }
}

/// The plant's camera for `sensor`: none for the gyro, else the default trunk camera (64x48,
/// see `vision::CameraSpec`) at `camera_period_s`, its flow averaged over `flow_regions` parts.
///
/// The plant renders a frame every camera period of simulated time and holds the flow in
/// between; the loop reads the held values every control step (zero-order hold).
pub fn camera_for(
    sensor: Sensor,
    camera_period_s: f64,
    flow_regions: usize,
) -> Result<Option<CameraSpec>, CosimError> {
    if sensor == Sensor::Gyro {
        return Ok(None);
    }
    let spec = CameraSpec {
        rate_hz: 1.0 / camera_period_s,
        parts: u32::try_from(flow_regions).unwrap_or(u32::MAX),
        ..CameraSpec::default()
    };
    spec.validate().map_err(CosimError::Camera)?;
    Ok(Some(spec))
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

    /// The controller configuration whose learned vector the PSO searches for `config`: the
    /// paper's open-loop gait and default gains, the network of `config` (sensor, hidden).
    pub fn base_controller(config: &RunConfig) -> ControllerConfig {
        base_controller(
            config.sensor,
            config.network.hidden,
            config.network.flow_regions,
        )
    }

    /// The controller configuration of parameter vector `params` for `config`.
    pub fn controller_config(
        config: &RunConfig,
        params: &[f64],
    ) -> Result<ControllerConfig, CosimError> {
        Self::base_controller(config)
            .with_param_vector(params)
            .map_err(CosimError::Params)
    }

    /// Checks, before anything runs, that `config` can be simulated (camera settings valid,
    /// network fits the FMU).
    pub fn check(&self, config: &RunConfig) -> anyhow::Result<()> {
        camera_for(
            config.sensor,
            config.episode.camera_period_s,
            config.network.flow_regions,
        )?;
        if config.sensor != Sensor::Gyro && config.network.flow_regions != 4 {
            // The loop's input vector is the FMU's: gyro 3 + the flow of 4 image quadrants.
            anyhow::bail!(
                "network.flow_regions is {}; the co-simulation feeds the flow of the 4 image quadrants (set it to 4)",
                config.network.flow_regions
            );
        }
        if let Source::Fmu(f) = &self.source {
            cpg_feedback_controller::variables::embed(&Self::base_controller(config)).map_err(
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

/// The plant's terrain for `world`, with the robot starting at `start_x`.
///
/// Slopes keep the paper's layout (1 m flat run-up, the slope, a flat run-out): the training
/// slope (3.9 m course, 1.5 m long) and the test slope (5 m, 2.5 m long) of physics-ode, else a
/// slope ending 1.4 m before the finish. The finish line itself is the master's business (it
/// is `course_m` beyond the start, see [`CosimRunner::run_observed`]), so the plant's is put
/// out of reach.
pub fn terrain_for(world: &World, start_x: f64) -> TerrainSpec {
    match *world {
        World::Flat { .. } => TerrainSpec::Flat,
        World::Slope {
            angle_rad,
            course_m,
        } => {
            let length = if course_m == 3.9 {
                1.5
            } else if course_m == 5.0 {
                2.5
            } else {
                (course_m - 2.4).max(0.3)
            };
            TerrainSpec::Slope {
                angle: angle_rad,
                run_up: 1.0,
                length,
                finish: start_x + course_m + 10.0,
            }
        }
        World::HeightMap {
            h_max_m,
            seed,
            course_m,
        } => {
            let mut spec = TerrainSpec::heightmap(h_max_m, seed);
            if let TerrainSpec::Heightmap { length, .. } = &mut spec {
                // The grid starts 0.5 m behind the start; keep 1.5 m of it beyond the finish
                // (up to physics-ode's largest grid, 100 m; flat ground continues after it).
                *length = length.max(course_m + start_x.max(0.0) + 2.0).min(100.0);
            }
            spec
        }
    }
}

/// The world and the plant settings of an episode: `base` with the spec's camera, seed and
/// gyro noise, and the start offset drawn from the spec's seed.
pub fn episode_plant(
    base: &PlantConfig,
    world: &World,
    spec: &EpisodeSpec,
) -> Result<(TerrainSpec, PlantConfig), CosimError> {
    let mut rng = pso::seed::rng(&[spec.seed, START_TAG]);
    let start_x = if spec.start_offset_m > 0.0 {
        spec.start_offset_m * (2.0 * pso::seed::unit(&mut rng) - 1.0)
    } else {
        0.0
    };
    let pc = PlantConfig {
        camera: camera_for(spec.sensor, spec.camera_period_s, spec.flow_regions)?,
        seed: spec.plant_seed,
        gyro_noise: spec.gyro_noise_rad_s,
        start_x,
        ..base.clone()
    };
    Ok((terrain_for(world, start_x), pc))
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
        let cfg = controller_config_for(spec, params)?;
        plant.start(&plant_fmu::plant_fmu_parameters(
            &self.backend.plant,
            world,
            spec,
        )?)?;
        self.controller.start(&cfg)?;
        closed_loop(self.controller.as_mut(), plant, world, spec, &mut |_, o| {
            on_obs(o)
        })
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
        let cfg = controller_config_for(spec, params)?;
        let (terrain, pc) = episode_plant(&self.backend.plant, world, spec)?;
        let mut plant =
            Plant::new(&self.backend.robot, &terrain, &pc).map_err(|cause| CosimError::Plant {
                world: world.to_string(),
                cause,
            })?;
        self.controller.start(&cfg)?;

        closed_loop(self.controller.as_mut(), &mut plant, world, spec, on_obs)
    }
}

/// The plant side of the loop: the in-process [`Plant`] or a plant FMU instance
/// ([`plant_fmu::PlantFmuInstance`]).
pub trait LoopPlant {
    /// The sensors now (the in-process plant draws fresh gyro noise: once per control step).
    fn observe(&mut self) -> anyhow::Result<Observation>;
    /// The camera's latest optical flow, held between frames; `None` without a camera.
    fn flow(&self) -> Option<&[f64]>;
    /// Sets the joint targets held over the next [`Self::advance`].
    fn set_targets(&mut self, targets: &[f64; 12]);
    /// Steps `h` seconds of physics.
    fn advance(&mut self, h: f64) -> anyhow::Result<()>;
}

impl LoopPlant for Plant {
    fn observe(&mut self) -> anyhow::Result<Observation> {
        Ok(Plant::observe(self))
    }

    fn flow(&self) -> Option<&[f64]> {
        Plant::flow(self)
    }

    fn set_targets(&mut self, targets: &[f64; 12]) {
        Plant::set_targets(self, targets);
    }

    fn advance(&mut self, h: f64) -> anyhow::Result<()> {
        Plant::advance(self, h);
        Ok(())
    }
}

/// One episode of the loop in the module docs, with the controller started; `on_obs` sees every
/// observation (the start, then one per control step).
fn closed_loop<P: LoopPlant>(
    controller: &mut dyn CosimController,
    plant: &mut P,
    world: &World,
    spec: &EpisodeSpec,
    on_obs: &mut dyn FnMut(&P, &Observation),
) -> anyhow::Result<EpisodeOutcome> {
    let h = spec.control_step_s;
    let steps = (spec.duration_s / h).round().max(1.0) as usize;
    let finish = world.finish_m();
    let mut obs = plant.observe()?;
    on_obs(plant, &obs);
    let x0 = obs.position[0];
    let mut recording = EpisodeRecorder::new();
    let mut inputs = [0.0; FMU_INPUTS];
    let mut note = None;
    for k in 0..steps {
        let t = k as f64 * h;
        inputs[..3].copy_from_slice(&obs.gyro);
        if let Some(flow) = plant.flow() {
            // the plant's latest frame, held between frames
            inputs[3..3 + flow.len()].copy_from_slice(flow);
        }
        let targets = controller.targets()?;
        match controller.step(t, h, &inputs) {
            Ok(()) => {}
            Err(StepFailure::Diverged(msg)) => {
                log::warn!("{msg}; episode in {world} scored as fallen at t = {t:.3} s");
                note = Some(msg);
                break;
            }
            Err(StepFailure::Broken(e)) => return Err(e),
        }
        plant.set_targets(&targets);
        let before = obs.time;
        plant.advance(h)?;
        obs = plant.observe()?;
        on_obs(plant, &obs);
        recording.record(
            obs.time - before,
            obs.position[0] - x0,
            obs.rpy[1],
            obs.rpy[0],
        );
        if recording.diverged {
            note = Some(format!("non-finite plant state at t = {:.3} s", obs.time));
            break;
        }
        match &obs.status {
            Status::Running => {}
            Status::Fallen(reason) => {
                note = Some(format!("{reason} at t = {:.3} s", obs.time));
                break;
            }
            Status::Finished => break,
        }
        if finish.is_some_and(|f| recording.distance_m >= f) {
            break;
        }
    }
    Ok(EpisodeOutcome {
        fallen: note.is_some(),
        recording,
        note,
    })
}

/// The paper's open-loop gait and default gains with a network reading `sensor` (`flow_regions`
/// image parts) through `hidden` neurons: the configuration whose learned vector the PSO searches.
pub fn base_controller(sensor: Sensor, hidden: usize, flow_regions: usize) -> ControllerConfig {
    let inputs = match sensor {
        Sensor::Gyro => InputSet::GYRO,
        Sensor::Camera => InputSet {
            gyro: false,
            flow_parts: flow_regions,
        },
        Sensor::Both => InputSet {
            gyro: true,
            flow_parts: flow_regions,
        },
    };
    ControllerConfig {
        network: NetworkConfig { inputs, hidden },
        ..ControllerConfig::paper_open_loop()
    }
}

/// The controller configuration of an episode: the paper's gait, the spec's network.
fn controller_config_for(
    spec: &EpisodeSpec,
    params: &[f64],
) -> Result<ControllerConfig, CosimError> {
    base_controller(spec.sensor, spec.hidden, spec.flow_regions)
        .with_param_vector(params)
        .map_err(CosimError::Params)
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
        let specs = Self::base_controller(config).param_specs();
        let (lo, hi): (Vec<f64>, Vec<f64>) = specs.iter().map(|s| (s.lower, s.upper)).unzip();
        let (ilo, ihi): (Vec<f64>, Vec<f64>) = specs.iter().map(|s| s.init_range).unzip();
        Ok(pso::SearchSpace::new(lo, hi)?.with_init_range(ilo, ihi)?)
    }

    fn make_runner(&self, worker: usize, config: &RunConfig) -> anyhow::Result<CosimRunner<'_>> {
        self.runner(worker, config)
    }

    fn open_loop_params(&self, config: &RunConfig) -> Vec<f64> {
        Self::base_controller(config).param_vector()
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
        let cfg = Self::controller_config(config, params)
            .expect("the PSO's vector has the search space's dimension");
        serde_json::to_value(cfg).expect("plain data serializes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn input_ranges_pick_the_fmu_columns() {
        assert_eq!(input_range(InputSet::GYRO), 0..3);
        assert_eq!(input_range(InputSet::FLOW4), 3..11);
        assert_eq!(input_range(InputSet::BOTH4), 0..11);
    }

    #[test]
    fn terrains_keep_the_papers_courses() {
        assert_eq!(
            terrain_for(
                &World::Slope {
                    angle_rad: 0.4,
                    course_m: 3.9
                },
                0.0
            ),
            TerrainSpec::Slope {
                angle: 0.4,
                run_up: 1.0,
                length: 1.5,
                finish: 13.9
            }
        );
        let TerrainSpec::Heightmap { length, .. } = terrain_for(
            &World::HeightMap {
                h_max_m: 0.05,
                seed: 3,
                course_m: 6.0,
            },
            0.1,
        ) else {
            panic!()
        };
        assert!(length - 0.5 >= 6.1 + 1.5, "{length}");
    }

    #[test]
    fn the_camera_follows_the_sensor_and_bad_settings_are_named() {
        assert!(camera_for(Sensor::Gyro, 0.02, 4).unwrap().is_none());
        let spec = camera_for(Sensor::Both, 0.02, 4).unwrap().unwrap();
        assert_eq!((spec.parts, spec.rate_hz), (4, 50.0));
        let e = camera_for(Sensor::Camera, 0.02, 3).unwrap_err();
        assert!(e.to_string().contains("camera"), "{e}");
    }
}
