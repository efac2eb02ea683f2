//! Training: the PSO problem made of episodes in a list of worlds ([`TrainingProblem`]), and
//! the run that writes a run directory ([`train`]).

use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context;
use optim::{Ars, Driver, EvalContext, Optimizer, Problem, RunStatus, Search, SepCma, Solver};

use std::path::Path;

use cosim::EpisodeRunner;
use optim::{OptimError, RunResult};

use crate::backend::Backend;
use crate::config::{OptimizerName, RunConfig};
use crate::fitness::{mean_objective, EpisodeScore, EvaluationFigures};
use crate::jobs::{run_one, Job, Pool};
use crate::normalization::with_measured_normalization;
use crate::observers::{best_iteration, FitnessPlot, HistoryCsv};
use crate::progress::{ProgressDisplay, ProgressReporter};
use crate::rundir::{resume_command, serde_name, RunDir};
use crate::summary::Summary;
use crate::validation::{
    validate_candidates, validation_candidates, validation_csv, ArchiveObserver, Archived,
    BestArchive, ValidatedCandidate,
};

/// An episode runner failed (wraps its `anyhow` error for the `optim` crate).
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
        self.evaluate_aux(runner, x, ctx).map(|(f, _)| f)
    }

    /// The fitness in iteration `ctx.iteration`'s worlds, with [`EvaluationFigures`] as the
    /// auxiliary figures (history.csv's angle, success and distance columns).
    fn evaluate_aux(
        &self,
        runner: &mut B::Runner<'a>,
        x: &[f64],
        ctx: EvalContext,
    ) -> Result<(f64, Vec<f64>), RunnerError> {
        particle_fitness(runner, self.config, x, ctx).map_err(RunnerError)
    }
}

/// The fitness of `x` in iteration `ctx.iteration`'s worlds of `config`, with
/// [`EvaluationFigures`] as the auxiliary figures: [`TrainingProblem`]'s evaluation, on any
/// runner (the MPI layer runs it on every rank).
pub fn particle_fitness<R: EpisodeRunner>(
    runner: &mut R,
    config: &RunConfig,
    x: &[f64],
    ctx: EvalContext,
) -> anyhow::Result<(f64, Vec<f64>)> {
    let scores = config
        .training_worlds(ctx.iteration)
        .into_iter()
        .enumerate()
        .map(|(w, world)| {
            let job = Job {
                params: x,
                world,
                seed: ctx.seed_for(w as u64),
            };
            run_one(runner, config, &job).map(|r| r.score)
        })
        .collect::<anyhow::Result<Vec<EpisodeScore>>>()?;
    Ok((
        mean_objective(&scores, &config.fitness),
        EvaluationFigures::of(&scores).to_vec(),
    ))
}

/// What a training session did.
#[derive(Debug, Clone)]
pub struct TrainingReport {
    /// Finished or stopped.
    pub status: RunStatus,
    /// The PSO's best (training) fitness.
    pub best_fitness: f64,
    /// The chosen parameters (validated, when validation is on).
    pub best_params: Vec<f64>,
    /// The summary written to `summary.txt`.
    pub summary: Summary,
    /// The run directory.
    pub dir: std::path::PathBuf,
}

/// How to start: fresh, or from the run directory's checkpoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// A new run (the directory was just created).
    Fresh,
    /// Continue from `checkpoint.json`.
    Resume,
}

/// Runs (or resumes) the optimizer of `config` with `backend`, writing everything into `dir`:
/// `config.toml` first, then after every iteration the checkpoint, `history.csv` and
/// `fitness.svg`, and at the end (finished or stopped) `best_params.json` and `summary.txt`.
/// A finished run with validation worlds chooses its controller among the validation
/// candidates (`validation.csv`); `pso_best_params.json` keeps the optimizer's own choice
/// (the PSO's best, ARS's theta, sep-CMA-ES's mean).
pub fn train<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    dir: &RunDir,
    start: Start,
    stop: Arc<AtomicBool>,
    progress: ProgressDisplay,
) -> anyhow::Result<TrainingReport> {
    config.validate()?;
    let measured;
    let config =
        if config.network.normalize_inputs && config.network.input_normalization.is_identity() {
            measured = with_measured_normalization(backend, config)?;
            &measured
        } else {
            config
        };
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
    let problem = TrainingProblem::new(backend, config);
    let started = Instant::now();
    let resume_from = (start == Start::Resume).then(|| dir.file(RunDir::CHECKPOINT));
    // ODE runs keep the tag of runs made before a second engine existed.
    let problem_tag = match backend.other_engine() {
        Some(engine) => format!("{} in {engine}", config.problem_tag()),
        None => config.problem_tag(),
    };
    let run = Run {
        problem_tag,
        problem: &problem,
        pool,
        config,
        dir,
        stop,
        progress,
        resume: resume_from.as_deref(),
    };
    let (iterations, workers) = (config.pso.iterations, config.pso.workers);
    let start = || start_point(backend.open_loop_params(config), config, &space);
    let (result, recommendation) = match config.optimizer {
        OptimizerName::Pso => {
            let result = run.search(Solver::new(config.pso_config(), space)?)?;
            let best = result.best_position.clone();
            (result, best)
        }
        OptimizerName::Ars => {
            let ars = Ars::new(config.ars_config(), space.clone(), start(), None)?;
            run.driver(Driver::new(ars, iterations).with_workers(workers))?
        }
        OptimizerName::SepCmaEs => {
            let cma = SepCma::new(config.sep_cma_config(), space.clone(), start(), None)?;
            run.driver(Driver::new(cma, iterations).with_workers(workers))?
        }
    };
    let own_choice = described(
        backend.best_params_document(config, &recommendation, result.best_fitness),
        training_record(config, &result, result.best_fitness, 0),
    );
    dir.write(
        RunDir::PSO_BEST_PARAMS,
        &serde_json::to_vec_pretty(&own_choice)?,
    )?;
    let validated = match result.status {
        RunStatus::Finished if config.validation.worlds > 0 => {
            choose_controller(backend, pool, config, dir, &result.state)?
        }
        _ => None,
    };
    let (chosen, chosen_fitness, validation_episodes) = match &validated {
        Some((v, episodes)) => (&v.position, v.training_fitness, *episodes),
        None => (&recommendation, result.best_fitness, 0),
    };
    let validated = validated.as_ref().map(|(v, _)| v);
    let record = training_record(config, &result, chosen_fitness, validation_episodes);
    let summary = summary(config, dir, &result, validated, &record, started.elapsed());
    dir.write_best_params(&described(
        backend.best_params_document(config, chosen, chosen_fitness),
        record,
    ))?;
    dir.write_summary(&summary.text())?;
    Ok(TrainingReport {
        status: result.status,
        best_fitness: result.best_fitness,
        best_params: chosen.clone(),
        summary,
        dir: dir.path().to_path_buf(),
    })
}

/// Purpose tag of the start's random weights (ASCII "start.w1").
const START_WEIGHTS: u64 = u64::from_be_bytes(*b"start.w1");

/// Where ARS and sep-CMA-ES start: the open loop, its input-to-hidden weights `W1` drawn with
/// `[start] input_weights_sd` from the run's seed and clamped into the bounds (see
/// [`crate::config::StartSettings`] for why).
fn start_point(open_loop: Vec<f64>, config: &RunConfig, space: &optim::SearchSpace) -> Vec<f64> {
    let mut start = open_loop;
    let sd = config.start.input_weights_sd;
    if sd > 0.0 {
        let w1 = config
            .base_controller()
            .input_weight_count()
            .min(start.len());
        let mut rng = seeds::rng(&[config.pso.seed, START_WEIGHTS]);
        for (d, w) in start[..w1].iter_mut().enumerate() {
            *w = (sd * seeds::normal(&mut rng)).clamp(space.lower()[d], space.upper()[d]);
        }
    }
    start
}

/// One training session's surroundings: the problem, where it runs, the run directory and
/// how progress shows.
struct Run<'r, B> {
    /// What the checkpoint says the problem is (resuming another is refused).
    problem_tag: String,
    problem: &'r TrainingProblem<'r, B>,
    pool: &'r Pool,
    config: &'r RunConfig,
    dir: &'r RunDir,
    stop: Arc<AtomicBool>,
    progress: ProgressDisplay,
    resume: Option<&'r Path>,
}

impl<B: Backend> Run<'_, B> {
    /// Runs `driver`'s optimizer; returns the result and the optimizer's recommendation.
    fn driver<O: Optimizer>(&self, driver: Driver<'_, O>) -> anyhow::Result<(RunResult, Vec<f64>)> {
        let mut driver = self.observed(driver);
        let result = self.run_search(&mut driver)?;
        Ok((result, driver.optimizer().recommendation().to_vec()))
    }

    /// Runs the PSO's `solver`.
    fn search(&self, solver: Solver<'_>) -> anyhow::Result<RunResult> {
        let mut solver = self.observed(solver);
        Ok(self.run_search(&mut solver)?)
    }

    /// `search` with the run directory's checkpoint and observers: progress, `history.csv`,
    /// `fitness.svg`, `best_history.json`.
    fn observed<'o, S: Search<'o>>(&self, search: S) -> S {
        let config = self.config;
        let title = format!(
            "{} / {}: fitness per iteration",
            serde_name(&config.experiment),
            serde_name(&config.sensor)
        );
        search
            .with_problem_tag(self.problem_tag.clone())
            .with_checkpoint(self.dir.file(RunDir::CHECKPOINT))
            .with_stop_flag(self.stop.clone())
            .with_observer(ProgressReporter::new(self.progress))
            .with_observer(HistoryCsv::new(self.dir.file(RunDir::HISTORY)))
            .with_observer(FitnessPlot::new(self.dir.file(RunDir::PLOT), title))
            .with_observer(ArchiveObserver::new(
                self.dir.file(RunDir::BEST_HISTORY),
                archived(config),
            ))
    }

    /// Runs `search` (fresh, or resumed from the checkpoint) where the pool says: the
    /// dispatcher's ranks and threads, or `config.pso.workers` threads of this process.
    fn run_search<'o, S: Search<'o>>(&self, search: &mut S) -> Result<RunResult, OptimError> {
        match (self.pool, self.resume) {
            (Pool::Dispatch(d), None) => search.run_on(&mut *d.swarm_executor(self.config)),
            (Pool::Dispatch(d), Some(path)) => {
                search.resume_on(&mut *d.swarm_executor(self.config), path)
            }
            (Pool::Threads, None) => search.run(self.problem),
            (Pool::Threads, Some(path)) => search.resume(self.problem, path),
        }
    }
}

/// How a controller of this run was made: what its parameter file records.
fn training_record(
    config: &RunConfig,
    result: &RunResult,
    fitness: f64,
    validation_episodes: u64,
) -> controller::TrainingRecord {
    let episodes_per_evaluation = config.training_worlds(0).len() as u64;
    controller::TrainingRecord {
        experiment: serde_name(&config.experiment),
        sensor: serde_name(&config.sensor),
        optimizer: config.optimizer.to_string(),
        seed: config.pso.seed,
        evaluations: result.evaluations,
        training_episodes: result.evaluations * episodes_per_evaluation,
        validation_episodes,
        fitness,
    }
}

/// `document` (a parameter file) with its training `record`, when it is an object.
fn described(
    mut document: serde_json::Value,
    record: controller::TrainingRecord,
) -> serde_json::Value {
    if let Some(map) = document.as_object_mut() {
        map.insert(
            "trained".to_string(),
            serde_json::to_value(record).expect("plain data serializes"),
        );
    }
    document
}

/// What the run's archive keeps: the PSO's best so far, the others' recommendation.
fn archived(config: &RunConfig) -> Archived {
    match config.optimizer {
        OptimizerName::Pso => Archived::BestSoFar,
        OptimizerName::Ars | OptimizerName::SepCmaEs => Archived::Recommendation,
    }
}

/// The validation step of a finished run: its candidates scored on the validation worlds,
/// written as `validation.csv`; returns the chosen one (none without candidates) and the
/// validation episodes spent.
fn choose_controller<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    dir: &RunDir,
    swarm: &optim::SwarmState,
) -> anyhow::Result<Option<(ValidatedCandidate, u64)>> {
    let archive = BestArchive::load(&dir.file(RunDir::BEST_HISTORY))?;
    let candidates = validation_candidates(
        &archive,
        swarm,
        config.validation.candidates,
        archived(config),
    );
    log::info!(
        "choosing the controller: {} candidates on {} validation worlds",
        candidates.len(),
        config.validation.worlds
    );
    let scored = validate_candidates(backend, pool, config, candidates)
        .context("validating the candidates")?;
    dir.write(RunDir::VALIDATION, validation_csv(&scored).as_bytes())?;
    // A race plays the candidates it knocks out on fewer worlds than the winner.
    let episodes = scored.iter().map(|v| v.validation_worlds as u64).sum();
    Ok(scored.into_iter().next().map(|v| (v, episodes)))
}

/// The facts of `summary.txt`.
fn summary(
    config: &RunConfig,
    dir: &RunDir,
    result: &optim::RunResult,
    validated: Option<&ValidatedCandidate>,
    record: &controller::TrainingRecord,
    elapsed: std::time::Duration,
) -> Summary {
    let status = match result.status {
        RunStatus::Finished => "finished".to_string(),
        RunStatus::Stopped { next_iteration } => format!(
            "stopped after iteration {} (continue with `{}`)",
            next_iteration - 1,
            resume_command(dir.path())
        ),
    };
    Summary {
        status,
        experiment: format!(
            "{} / {}",
            serde_name(&config.experiment),
            serde_name(&config.sensor)
        ),
        worlds: training_world_lines(config),
        validation: validated.map(|v| {
            format!(
                "{} (training fitness {:.4}; validation fitness {:.4}, {:.0} % of {} validation worlds finished)",
                v.source,
                v.training_fitness,
                v.validation_fitness,
                100.0 * v.validation_success,
                config.validation.worlds
            )
        }),
        optimizer: match config.optimizer {
            OptimizerName::Pso => None,
            other => Some((
                serde_name(&other),
                (result.evaluations / result.history.len().max(1) as u64) as usize,
            )),
        },
        particles: config.pso.particles,
        iterations_done: result.history.len(),
        iterations: config.pso.iterations,
        dimension: result.best_position.len(),
        best_fitness: result.best_fitness,
        best_iteration: best_iteration(&result.history),
        evaluations: result.evaluations,
        episodes: (record.training_episodes, record.validation_episodes),
        elapsed_s: elapsed.as_secs_f64(),
        seed: config.pso.seed,
    }
}

/// The training worlds, as `summary.txt` lists them.
fn training_world_lines(config: &RunConfig) -> Vec<String> {
    let mut lines: Vec<String> = config.worlds.iter().map(|w| w.to_string()).collect();
    if let Some(d) = config.draw.as_ref().filter(|d| d.per_evaluation > 0) {
        lines.push(format!(
            "{} drawn anew every iteration from {}",
            d.per_evaluation, d.distribution
        ));
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Experiment, Sensor};
    use controller::{Controller, FeedbackSwitch};

    fn slope_start(sd: f64, seed: u64) -> (RunConfig, Vec<f64>) {
        let mut config = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        config.start.input_weights_sd = sd;
        config.pso.seed = seed;
        let backend = cosim::CosimBackend::native();
        let space = backend.search_space(&config).unwrap();
        let start = start_point(backend.open_loop_params(&config), &config, &space);
        (config, start)
    }

    #[test]
    fn the_random_start_draws_the_input_weights_only_and_still_walks_the_open_loop() {
        let (config, start) = slope_start(0.5, 7);
        let base = config.base_controller();
        let w1 = base.input_weight_count();
        assert_eq!(w1, 3 * config.network.hidden);
        let drawn = &start[..w1];
        let sd = (drawn.iter().map(|w| w * w).sum::<f64>() / w1 as f64).sqrt();
        assert!((0.25..0.75).contains(&sd), "spread {sd} of {drawn:?}");
        assert_eq!(start[w1..], base.param_vector()[w1..], "W2 and the gains");
        assert_eq!(
            slope_start(0.5, 7).1,
            start,
            "the same seed, the same start"
        );
        assert_ne!(slope_start(0.5, 8).1, start, "another seed, another start");
        assert_eq!(
            slope_start(0.0, 7).1,
            base.param_vector(),
            "0: the all-zero start"
        );

        // W2 = 0: the feedback is exactly 0 whatever the gyro reads.
        let mut open = Controller::new(&base).unwrap();
        let mut started = Controller::new(&base.with_param_vector(&start).unwrap()).unwrap();
        for k in 0..300 {
            let t = k as f64 * 0.006;
            let gyro = [(3.0 * t).sin(), 1.5 * (7.0 * t).cos(), -0.4];
            let a = open.step(0.006, &gyro, FeedbackSwitch::On).unwrap();
            let b = started.step(0.006, &gyro, FeedbackSwitch::On).unwrap();
            assert_eq!(a, b, "step {k}");
        }
    }
}
