//! What one episode is asked to be ([`EpisodeSpec`]) and what it produced ([`EpisodeOutcome`]),
//! and the runner of episodes on one worker thread ([`EpisodeRunner`]), which
//! [`crate::CosimRunner`] implements and a test double may too.

use serde::{Deserialize, Serialize};

use crate::recorder::EpisodeRecorder;
use crate::settings::{EpisodeSettings, NetworkSettings, Sensor};
use crate::world::World;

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
    /// The controller configuration whose learned vector the episode runs (see
    /// [`Sensor::base_controller`]).
    pub fn base_controller(&self) -> controller::ControllerConfig {
        self.sensor.base_controller(&self.network)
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
