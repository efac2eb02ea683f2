//! The seam between the learning problems and the simulation: what an experiment needs from a
//! backend ([`Backend`]: search space, runners, the open loop, the parameter document), the
//! co-simulation's implementation of it, an episode's spec from a run configuration
//! ([`episode_spec`]), and an episode scored ([`WorldResult`]).

use cosim::{CosimBackend, CosimRunner, EpisodeRunner, EpisodeSpec, World};
use serde::{Deserialize, Serialize};

use crate::config::RunConfig;
use crate::fitness::EpisodeScore;

/// Purpose tag of the plant's seed (ASCII "ep.plant").
const PLANT_TAG: u64 = u64::from_be_bytes(*b"ep.plant");

/// The spec of an episode of `config` with randomness `seed`: the simulator's own seed is
/// drawn per episode from `seed` with `episode.resample_solver`, else fixed by the run seed.
pub fn episode_spec(config: &RunConfig, seed: u64) -> EpisodeSpec {
    let plant_seed = if config.episode.resample_solver {
        seeds::mix(&[seed, PLANT_TAG])
    } else {
        seeds::mix(&[config.pso.seed, PLANT_TAG])
    };
    EpisodeSpec {
        seed,
        plant_seed,
        episode: config.episode.clone(),
        sensor: config.sensor,
        network: config.network.clone(),
    }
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

/// Provides what the optimizer needs from the simulation side.
pub trait Backend: Sync {
    /// The per-thread episode runner; it may borrow the backend (e.g. a loaded FMU library).
    type Runner<'a>: EpisodeRunner
    where
        Self: 'a;

    /// The search space for `config`: one dimension per parameter, with bounds and initial
    /// ranges (network weights start near 0). Its layout is the controller's.
    fn search_space(&self, config: &RunConfig) -> anyhow::Result<optim::SearchSpace>;

    /// The physics engine the episodes run in, when it is not ODE's (default: none). A
    /// training run's checkpoint names it, so that a run is not resumed in another engine.
    fn other_engine(&self) -> Option<&'static str> {
        None
    }

    /// Checks, before anything runs, that `config` can be simulated (default: nothing to check).
    fn check(&self, _config: &RunConfig) -> anyhow::Result<()> {
        Ok(())
    }

    /// Creates the runner of worker thread `worker`.
    fn make_runner(&self, worker: usize, config: &RunConfig) -> anyhow::Result<Self::Runner<'_>>;

    /// The open-loop parameter vector of `config` (all network weights 0, default gains): the
    /// baseline `generalize` compares a learned vector with.
    fn open_loop_params(&self, config: &RunConfig) -> Vec<f64>;

    /// Runs one episode of `params` in `world` with randomness `seed`, showing `on_inputs` what
    /// the network read at every control step (to measure the input normalization). Default:
    /// refused, for backends whose network cannot be watched.
    fn run_showing_network_inputs(
        &self,
        _config: &RunConfig,
        _params: &[f64],
        _world: &World,
        _seed: u64,
        _on_inputs: &mut dyn FnMut(&[f64]),
    ) -> anyhow::Result<()> {
        anyhow::bail!(
            "this backend cannot show the network's inputs; network.normalize_inputs needs the co-simulation"
        )
    }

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

impl Backend for CosimBackend {
    type Runner<'a> = CosimRunner<'a>;

    fn other_engine(&self) -> Option<&'static str> {
        self.is_mujoco().then_some("MuJoCo")
    }

    fn check(&self, config: &RunConfig) -> anyhow::Result<()> {
        self.check_settings(
            config.sensor,
            &config.network,
            config.episode.camera_period_s,
        )
    }

    fn search_space(&self, config: &RunConfig) -> anyhow::Result<optim::SearchSpace> {
        let specs = config.base_controller().param_specs();
        let (lo, hi): (Vec<f64>, Vec<f64>) = specs.iter().map(|s| (s.lower, s.upper)).unzip();
        let (ilo, ihi): (Vec<f64>, Vec<f64>) = specs.iter().map(|s| s.init_range).unzip();
        Ok(optim::SearchSpace::new(lo, hi)?.with_init_range(ilo, ihi)?)
    }

    fn make_runner(&self, worker: usize, config: &RunConfig) -> anyhow::Result<CosimRunner<'_>> {
        self.check(config)?;
        self.runner(worker)
    }

    fn open_loop_params(&self, config: &RunConfig) -> Vec<f64> {
        config.base_controller().param_vector()
    }

    fn run_showing_network_inputs(
        &self,
        config: &RunConfig,
        params: &[f64],
        world: &World,
        seed: u64,
        on_inputs: &mut dyn FnMut(&[f64]),
    ) -> anyhow::Result<()> {
        let spec = episode_spec(config, seed);
        CosimBackend::run_showing_network_inputs(self, params, world, &spec, on_inputs).map(|_| ())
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
