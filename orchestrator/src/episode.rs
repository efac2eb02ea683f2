//! The seam between the optimizer and the simulation: the co-simulation master (the controller
//! FMU with the plant) implements [`Backend`] and [`EpisodeRunner`]; everything else in this
//! crate only sees these traits.

use serde::{Deserialize, Serialize};

use crate::config::{EpisodeSettings, NetworkSettings, RunConfig, Sensor};
use crate::fitness::{EpisodeRecorder, EpisodeScore};
use crate::world::World;

/// Purpose tag of the plant's seed (ASCII "ep.plant").
const PLANT_TAG: u64 = u64::from_be_bytes(*b"ep.plant");

/// What one episode is asked to be.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeSpec {
    /// The only source of the episode's randomness (sensor noise, start offset, ...): a hash of
    /// (run seed, iteration, particle, world), so it does not depend on the worker.
    pub seed: u64,
    /// Seed of the simulator itself (solver order, plant sensor noise): per evaluation from
    /// `seed` if `episode.resample_solver`, else from the run seed alone.
    pub plant_seed: u64,
    /// The episode's timing, start offset and sensor noise (its `resample_solver` is already
    /// in `plant_seed`).
    pub episode: EpisodeSettings,
    /// The network's input.
    pub sensor: Sensor,
    /// The network's shape.
    pub network: NetworkSettings,
}

impl EpisodeSpec {
    /// The spec of an episode of `config` with randomness `seed`.
    pub fn from_config(config: &RunConfig, seed: u64) -> Self {
        let plant_seed = if config.episode.resample_solver {
            pso::seed::mix(&[seed, PLANT_TAG])
        } else {
            pso::seed::mix(&[config.pso.seed, PLANT_TAG])
        };
        EpisodeSpec {
            seed,
            plant_seed,
            episode: config.episode.clone(),
            sensor: config.sensor,
            network: config.network.clone(),
        }
    }

    /// The controller configuration whose learned vector the episode runs (see
    /// [`Sensor::base_controller`]).
    pub fn base_controller(&self) -> controller::ControllerConfig {
        self.sensor
            .base_controller(self.network.hidden, self.network.flow_regions)
    }
}

/// What an episode produced.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EpisodeOutcome {
    /// The samples the fitness is computed from (up to the fall, if any).
    pub recording: EpisodeRecorder,
    /// The robot fell (or the simulation blew up) and the episode ended early.
    pub fallen: bool,
    /// Why it fell, for the log (e.g. "trunk touched the ground at t = 3.2 s").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// One episode scored: its world and seed, whether the robot fell, Eq. (19) and its factors
/// (a row of a validation, a held-out test, `evaluate --json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorldResult {
    /// The world.
    pub world: World,
    /// The episode's seed.
    pub seed: u64,
    /// The robot fell.
    pub fallen: bool,
    /// Eq. (19) and its factors.
    pub score: EpisodeScore,
}

/// Runs episodes; one per worker thread, created on that thread and kept for the whole run (so
/// it may hold an FMU instance and a physics world, and need not be `Send`).
pub trait EpisodeRunner {
    /// Runs parameter vector `params` in `world`.
    ///
    /// A robot that falls or a simulation that turns non-finite is an outcome (`fallen: true`,
    /// with the samples up to then), not an error. `Err` means this runner is broken (the FMU
    /// refused a call, a file is missing) and stops the training run with that error.
    fn run(
        &mut self,
        params: &[f64],
        world: &World,
        spec: &EpisodeSpec,
    ) -> anyhow::Result<EpisodeOutcome>;
}

/// Provides what the optimizer needs from the simulation side.
pub trait Backend: Sync {
    /// The per-thread episode runner; it may borrow the backend (e.g. a loaded FMU library).
    type Runner<'a>: EpisodeRunner
    where
        Self: 'a;

    /// The search space for `config`: one dimension per parameter, with bounds and initial
    /// ranges (network weights start near 0). Its layout is the controller's.
    fn search_space(&self, config: &RunConfig) -> anyhow::Result<pso::SearchSpace>;

    /// Creates the runner of worker thread `worker`.
    fn make_runner(&self, worker: usize, config: &RunConfig) -> anyhow::Result<Self::Runner<'_>>;

    /// The open-loop parameter vector of `config` (all network weights 0, default gains): the
    /// baseline `generalize` compares a learned vector with.
    fn open_loop_params(&self, config: &RunConfig) -> Vec<f64>;

    /// The document written as `best_params.json` (default: fitness and the raw vector).
    fn best_params_document(
        &self,
        config: &RunConfig,
        params: &[f64],
        fitness: f64,
    ) -> serde_json::Value {
        serde_json::json!({
            "experiment": config.experiment,
            "sensor": config.sensor,
            "hidden": config.network.hidden,
            "fitness": fitness,
            "params": params,
        })
    }
}
