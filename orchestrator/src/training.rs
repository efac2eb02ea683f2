//! Training: the PSO problem made of episodes in a list of worlds, and the run that writes a
//! run directory. Also the one-parameter-vector evaluations (`evaluate`, `generalize`).

use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context;
use pso::{EvalContext, Problem, RunStatus, Solver};
use rand_chacha::rand_core::RngCore;
use serde::{Deserialize, Serialize};

use crate::config::{Experiment, RunConfig};
use crate::episode::{Backend, EpisodeOutcome, EpisodeRunner, EpisodeSpec};
use crate::fitness::{mean_fitness, score, EpisodeScore};
use crate::progress::ProgressReporter;
use crate::report::{best_iteration, FitnessPlot, HistoryCsv, Summary};
use crate::rundir::{serde_name, RunDir};
use crate::world::World;

/// An episode runner failed (wraps its `anyhow` error for the `pso` crate).
#[derive(Debug, thiserror::Error)]
#[error("{0:#}")]
pub struct RunnerError(pub anyhow::Error);

/// Fitness of a parameter vector = mean of Eq. (19) over the configured worlds.
pub struct TrainingProblem<'a, B> {
    backend: &'a B,
    config: &'a RunConfig,
}

impl<'a, B: Backend> TrainingProblem<'a, B> {
    /// The problem of `config` simulated by `backend`.
    pub fn new(backend: &'a B, config: &'a RunConfig) -> Self {
        TrainingProblem { backend, config }
    }
}

/// Runs `params` in every world of `worlds`, episode `w` with randomness `seed_of(w)`.
fn run_worlds<R: EpisodeRunner>(
    runner: &mut R,
    config: &RunConfig,
    params: &[f64],
    worlds: &[World],
    seed_of: impl Fn(u64) -> u64,
) -> anyhow::Result<Vec<(EpisodeOutcome, EpisodeScore)>> {
    worlds
        .iter()
        .enumerate()
        .map(|(w, world)| {
            let spec = EpisodeSpec::from_config(config, seed_of(w as u64));
            let outcome = runner
                .run(params, world, &spec)
                .with_context(|| format!("episode in world {w} ({world})"))?;
            if outcome.fallen || outcome.recording.diverged {
                log::debug!(
                    "world {w} ({world}): fell ({})",
                    outcome.note.as_deref().unwrap_or("no detail")
                );
            }
            let s = score(&outcome.recording, world.finish_m(), config.fitness);
            Ok((outcome, s))
        })
        .collect()
}

impl<'a, B: Backend> Problem for TrainingProblem<'a, B> {
    type Worker = B::Runner<'a>;
    type Error = RunnerError;

    fn make_worker(&self, index: usize) -> Result<B::Runner<'a>, RunnerError> {
        self.backend
            .make_runner(index, self.config)
            .map_err(RunnerError)
    }

    fn evaluate(
        &self,
        runner: &mut B::Runner<'a>,
        x: &[f64],
        ctx: EvalContext,
    ) -> Result<f64, RunnerError> {
        let episodes = run_worlds(runner, self.config, x, &self.config.worlds, |w| {
            ctx.seed_for(w)
        })
        .map_err(RunnerError)?;
        let scores: Vec<EpisodeScore> = episodes.into_iter().map(|(_, s)| s).collect();
        Ok(mean_fitness(&scores))
    }
}

/// What a training session did.
#[derive(Debug, Clone)]
pub struct TrainingReport {
    /// Finished or stopped.
    pub status: RunStatus,
    /// Best fitness.
    pub best_fitness: f64,
    /// Best parameters.
    pub best_params: Vec<f64>,
    /// The summary written to `summary.txt`.
    pub summary: Summary,
}

/// How to start: fresh, or from the run directory's checkpoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// A new run (the directory was just created).
    Fresh,
    /// Continue from `checkpoint.json`.
    Resume,
}

/// Runs (or resumes) the PSO of `config` with `backend`, writing everything into `dir`:
/// `config.toml` first, then after every iteration the checkpoint, `history.csv` and
/// `fitness.svg`, and at the end (finished or stopped) `best_params.json` and `summary.txt`.
pub fn train<B: Backend>(
    backend: &B,
    config: &RunConfig,
    dir: &RunDir,
    start: Start,
    stop: Arc<AtomicBool>,
    progress_bar: Option<bool>,
) -> anyhow::Result<TrainingReport> {
    config.validate()?;
    let space = backend
        .search_space(config)
        .context("building the search space")?;
    anyhow::ensure!(
        space.dimension() == config.parameter_count(),
        "the backend's search space has {} dimensions but the configuration implies {} parameters",
        space.dimension(),
        config.parameter_count()
    );
    dir.write_config(config)?;
    let title = format!(
        "{} / {}: fitness per iteration",
        serde_name(&config.experiment),
        serde_name(&config.sensor)
    );
    let particles = config.pso.particles;
    let progress = match progress_bar {
        Some(bar) => ProgressReporter::new(particles, bar),
        None => ProgressReporter::auto(particles),
    };
    let mut solver = Solver::new(config.pso_config(), space)?
        .with_problem_tag(config.problem_tag())
        .with_checkpoint(dir.file(RunDir::CHECKPOINT))
        .with_stop_flag(stop)
        .with_observer(progress)
        .with_observer(HistoryCsv::new(dir.file(RunDir::HISTORY)))
        .with_observer(FitnessPlot::new(dir.file(RunDir::PLOT), title));
    let problem = TrainingProblem::new(backend, config);
    let started = Instant::now();
    let result = match start {
        Start::Fresh => solver.run(&problem)?,
        Start::Resume => solver.resume(&problem, &dir.file(RunDir::CHECKPOINT))?,
    };
    dir.write_best_params(&backend.best_params_document(
        config,
        &result.best_position,
        result.best_fitness,
    ))?;
    let status = match result.status {
        RunStatus::Finished => "finished".to_string(),
        RunStatus::Stopped { next_iteration } => format!(
            "stopped after iteration {} (continue with `orchestrate --pso --resume {}`)",
            next_iteration - 1,
            dir.path().display()
        ),
    };
    let summary = Summary {
        status,
        experiment: format!(
            "{} / {}",
            serde_name(&config.experiment),
            serde_name(&config.sensor)
        ),
        worlds: config.worlds.iter().map(|w| w.to_string()).collect(),
        particles,
        iterations_done: result.history.len(),
        iterations: config.pso.iterations,
        dimension: result.best_position.len(),
        best_fitness: result.best_fitness,
        best_iteration: best_iteration(&result.history),
        evaluations: result.evaluations,
        elapsed_s: started.elapsed().as_secs_f64(),
        seed: config.pso.seed,
    };
    dir.write_summary(&summary.text())?;
    Ok(TrainingReport {
        status: result.status,
        best_fitness: result.best_fitness,
        best_params: result.best_position,
        summary,
    })
}

/// One episode's result in a report of `evaluate` or `generalize`.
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

/// Runs `params` once in each of `worlds` (episode `w` with seed `mix(seed, w)`).
pub fn evaluate_in_worlds<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    worlds: &[World],
    seed: u64,
) -> anyhow::Result<Vec<WorldResult>> {
    let mut runner = backend.make_runner(0, config)?;
    let seed_of = |w: u64| pso::seed::mix(&[seed, w]);
    let episodes = run_worlds(&mut runner, config, params, worlds, seed_of)?;
    Ok(episodes
        .into_iter()
        .zip(worlds)
        .enumerate()
        .map(|(w, ((outcome, score), world))| WorldResult {
            world: world.clone(),
            seed: seed_of(w as u64),
            fallen: outcome.fallen || outcome.recording.diverged,
            score,
        })
        .collect())
}

/// `n` random test worlds of the paper's generalization experiments, drawn from `seed`:
/// slopes of 0.3-0.5 rad with a 5 m course (Section III-C); height maps of 4-6 cm with a
/// 2 m success distance and a random map seed (Section III-D); flat ground for `flat`.
pub fn random_worlds(experiment: Experiment, n: usize, seed: u64) -> Vec<World> {
    let mut rng = pso::seed::rng(&[seed, u64::from_be_bytes(*b"gen.wrld")]);
    (0..n)
        .map(|_| match experiment {
            Experiment::Flat => World::Flat { course_m: None },
            Experiment::Slope => World::Slope {
                angle_rad: 0.3 + 0.2 * pso::seed::unit(&mut rng),
                course_m: 5.0,
            },
            Experiment::HeightMap => World::HeightMap {
                h_max_m: 0.04 + 0.02 * pso::seed::unit(&mut rng),
                // TOML integers are i64: keep the seed below 2^63.
                seed: rng.next_u64() >> 1,
                course_m: 2.0,
            },
        })
        .collect()
}

/// A parameter file as [`load_params`] read it.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamFile {
    /// The learned vector `[weights, gamma, w, kappa_r, kappa_phi, kappa_o, lambda]`.
    pub params: Vec<f64>,
    /// The whole controller configuration, when the file is one (`best_params.json`, the FMU's
    /// parameter file).
    pub controller: Option<controller::ControllerConfig>,
}

/// Reads a parameter vector: a `controller::ControllerConfig` (what `best_params.json` holds,
/// the FMU's parameter file), a JSON array of numbers, or an object with a `params` array.
pub fn load_params(path: &std::path::Path) -> anyhow::Result<Vec<f64>> {
    Ok(load_param_file(path)?.params)
}

/// [`load_params`], keeping the controller configuration when the file is one.
pub fn load_param_file(path: &std::path::Path) -> anyhow::Result<ParamFile> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read parameter file {}", path.display()))?;
    let value: serde_json::Value = serde_json::from_str(&text)
        .with_context(|| format!("parameter file {} is not valid JSON", path.display()))?;
    let array = match &value {
        serde_json::Value::Array(_) => &value,
        serde_json::Value::Object(o) if o.contains_key("params") => &o["params"],
        serde_json::Value::Object(o) if o.contains_key("gains") || o.contains_key("gait") => {
            let cfg: controller::ControllerConfig = serde_json::from_value(value.clone())
                .with_context(|| {
                    format!(
                        "parameter file {} is not a valid controller configuration",
                        path.display()
                    )
                })?;
            cfg.validate().with_context(|| {
                format!("parameter file {}: invalid controller configuration", path.display())
            })?;
            return Ok(ParamFile {
                params: cfg.param_vector(),
                controller: Some(cfg),
            });
        }
        _ => anyhow::bail!(
            "parameter file {} must hold a controller configuration (best_params.json), [..] or {{\"params\": [..]}}",
            path.display()
        ),
    };
    let params = serde_json::from_value::<Vec<f64>>(array.clone()).with_context(|| {
        format!(
            "the `params` of {} must be an array of numbers",
            path.display()
        )
    })?;
    Ok(ParamFile {
        params,
        controller: None,
    })
}

/// Closed loop (the learned vector) against open loop in the same worlds, with the same seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Generalization {
    /// The learned controller's episodes.
    pub closed_loop: Vec<WorldResult>,
    /// The open loop's episodes.
    pub open_loop: Vec<WorldResult>,
}

impl Generalization {
    /// Share of worlds whose finish line was reached, closed and open loop.
    pub fn success_rates(&self) -> (f64, f64) {
        let rate = |r: &[WorldResult]| {
            if r.is_empty() {
                0.0
            } else {
                r.iter().filter(|w| w.score.finished).count() as f64 / r.len() as f64
            }
        };
        (rate(&self.closed_loop), rate(&self.open_loop))
    }

    /// Share of worlds where the closed loop's fitness is at least the open loop's.
    pub fn closed_at_least_open(&self) -> f64 {
        if self.closed_loop.is_empty() {
            return 0.0;
        }
        let better = self
            .closed_loop
            .iter()
            .zip(&self.open_loop)
            .filter(|(c, o)| c.score.fitness >= o.score.fitness)
            .count();
        better as f64 / self.closed_loop.len() as f64
    }
}

/// The paper's generalization test: `params` and the open loop in `n` random worlds.
pub fn generalize<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    n: usize,
    seed: u64,
) -> anyhow::Result<Generalization> {
    let worlds = random_worlds(config.experiment, n, seed);
    let open = backend.open_loop_params(config);
    Ok(Generalization {
        closed_loop: evaluate_in_worlds(backend, config, params, &worlds, seed)?,
        open_loop: evaluate_in_worlds(backend, config, &open, &worlds, seed)?,
    })
}
