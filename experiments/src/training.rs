//! Training: the PSO problem made of episodes in a list of worlds ([`TrainingProblem`]), and
//! the run that writes a run directory ([`train`]).

use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context;
use pso::{EvalContext, Problem, RunStatus, Solver};

use std::path::Path;

use cosim::EpisodeRunner;
use pso::{PsoError, RunResult};

use crate::backend::Backend;
use crate::config::RunConfig;
use crate::fitness::{mean_fitness, EpisodeScore, EvaluationFigures};
use crate::jobs::{run_one, Job, Pool};
use crate::observers::{best_iteration, FitnessPlot, HistoryCsv};
use crate::progress::{ProgressDisplay, ProgressReporter};
use crate::rundir::{resume_command, serde_name, RunDir};
use crate::summary::Summary;
use crate::validation::{
    validate_candidates, validation_candidates, validation_csv, ArchiveObserver, BestArchive,
    ValidatedCandidate,
};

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
        mean_fitness(&scores),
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

/// Runs (or resumes) the PSO of `config` with `backend`, writing everything into `dir`:
/// `config.toml` first, then after every iteration the checkpoint, `history.csv` and
/// `fitness.svg`, and at the end (finished or stopped) `best_params.json` and `summary.txt`.
/// A finished run with validation worlds chooses its controller among the validation
/// candidates (`validation.csv`); `pso_best_params.json` keeps the PSO's own best.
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
    let mut solver = observed_solver(config, space, dir, stop, progress)?;
    let problem = TrainingProblem::new(backend, config);
    let started = Instant::now();
    let resume_from = (start == Start::Resume).then(|| dir.file(RunDir::CHECKPOINT));
    let result = run_swarm(&mut solver, &problem, pool, config, resume_from.as_deref())?;
    let pso_best = backend.best_params_document(config, &result.best_position, result.best_fitness);
    dir.write(
        RunDir::PSO_BEST_PARAMS,
        &serde_json::to_vec_pretty(&pso_best)?,
    )?;
    let validated = match result.status {
        RunStatus::Finished if config.validation.worlds > 0 => {
            choose_controller(backend, pool, config, dir, &result.state)?
        }
        _ => None,
    };
    let (chosen, chosen_fitness) = match &validated {
        Some(v) => (&v.position, v.training_fitness),
        None => (&result.best_position, result.best_fitness),
    };
    dir.write_best_params(&backend.best_params_document(config, chosen, chosen_fitness))?;
    let summary = summary(config, dir, &result, validated.as_ref(), started.elapsed());
    dir.write_summary(&summary.text())?;
    Ok(TrainingReport {
        status: result.status,
        best_fitness: result.best_fitness,
        best_params: chosen.clone(),
        summary,
        dir: dir.path().to_path_buf(),
    })
}

/// The solver of `config` with the run directory's checkpoint and observers: progress,
/// `history.csv`, `fitness.svg`, `best_history.json`.
fn observed_solver<'o>(
    config: &RunConfig,
    space: pso::SearchSpace,
    dir: &RunDir,
    stop: Arc<AtomicBool>,
    progress: ProgressDisplay,
) -> anyhow::Result<Solver<'o>> {
    let title = format!(
        "{} / {}: fitness per iteration",
        serde_name(&config.experiment),
        serde_name(&config.sensor)
    );
    Ok(Solver::new(config.pso_config(), space)?
        .with_problem_tag(config.problem_tag())
        .with_checkpoint(dir.file(RunDir::CHECKPOINT))
        .with_stop_flag(stop)
        .with_observer(ProgressReporter::new(config.pso.particles, progress))
        .with_observer(HistoryCsv::new(dir.file(RunDir::HISTORY)))
        .with_observer(FitnessPlot::new(dir.file(RunDir::PLOT), title))
        .with_observer(ArchiveObserver::new(dir.file(RunDir::BEST_HISTORY))))
}

/// The validation step of a finished run: its candidates scored on the validation worlds,
/// written as `validation.csv`; returns the chosen one (none without candidates).
fn choose_controller<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    dir: &RunDir,
    swarm: &pso::SwarmState,
) -> anyhow::Result<Option<ValidatedCandidate>> {
    let archive = BestArchive::load(&dir.file(RunDir::BEST_HISTORY))?;
    let candidates = validation_candidates(&archive, swarm, config.validation.candidates);
    log::info!(
        "choosing the controller: {} candidates on {} validation worlds",
        candidates.len(),
        config.validation.worlds
    );
    let scored = validate_candidates(backend, pool, config, candidates)
        .context("validating the candidates")?;
    dir.write(RunDir::VALIDATION, validation_csv(&scored).as_bytes())?;
    Ok(scored.into_iter().next())
}

/// The facts of `summary.txt`.
fn summary(
    config: &RunConfig,
    dir: &RunDir,
    result: &pso::RunResult,
    validated: Option<&ValidatedCandidate>,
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
        particles: config.pso.particles,
        iterations_done: result.history.len(),
        iterations: config.pso.iterations,
        dimension: result.best_position.len(),
        best_fitness: result.best_fitness,
        best_iteration: best_iteration(&result.history),
        evaluations: result.evaluations,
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

/// Runs `solver` on `problem` (fresh, or resumed from checkpoint `resume`) where `pool`
/// says: the dispatcher's ranks and threads, or `config.pso.workers` threads of this process.
fn run_swarm<B: Backend>(
    solver: &mut Solver<'_>,
    problem: &TrainingProblem<'_, B>,
    pool: &Pool,
    config: &RunConfig,
    resume: Option<&Path>,
) -> Result<RunResult, PsoError> {
    match (pool, resume) {
        (Pool::Dispatch(d), None) => solver.run_on(&mut *d.swarm_executor(config)),
        (Pool::Dispatch(d), Some(path)) => solver.resume_on(&mut *d.swarm_executor(config), path),
        (Pool::Threads, None) => solver.run(problem),
        (Pool::Threads, Some(path)) => solver.resume(problem, path),
    }
}
