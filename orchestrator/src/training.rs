//! Training: the PSO problem made of episodes in a list of worlds, and the run that writes a
//! run directory. Also the one-parameter-vector evaluations (`evaluate`, `generalize`).

use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context;
use pso::{EvalContext, Problem, RunStatus, Solver};
use serde::{Deserialize, Serialize};

use crate::config::RunConfig;
use crate::episode::{Backend, EpisodeRunner};
use crate::fitness::{mean_fitness, EpisodeScore};
use crate::parallel::{run_jobs, run_one, run_swarm, Job};
use crate::progress::ProgressReporter;
use crate::report::{best_iteration, FitnessPlot, HistoryCsv, Summary};
use crate::rundir::{serde_name, RunDir};
use crate::world::{World, WorldStream};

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

/// An evaluation's means over its episodes, kept per iteration in the history (paper Fig. 11
/// right plots the mean pitch and roll per iteration).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EvaluationFigures {
    /// Mean |pitch|, rad.
    pub mean_abs_pitch: f64,
    /// Mean |roll|, rad.
    pub mean_abs_roll: f64,
    /// Share of episodes that reached the finish line.
    pub success: f64,
    /// Mean distance rho, m.
    pub distance_m: f64,
}

impl EvaluationFigures {
    /// The names of [`EvaluationFigures::to_vec`]'s values, as history.csv's columns.
    pub const NAMES: [&'static str; 4] = ["mean_abs_pitch", "mean_abs_roll", "success", "distance"];

    /// The means over `scores` (zeros for none).
    pub fn of(scores: &[EpisodeScore]) -> Self {
        let n = scores.len().max(1) as f64;
        let sum = |f: fn(&EpisodeScore) -> f64| scores.iter().map(f).sum::<f64>() / n;
        EvaluationFigures {
            mean_abs_pitch: sum(|s| s.mean_abs_pitch),
            mean_abs_roll: sum(|s| s.mean_abs_roll),
            success: sum(|s| f64::from(u8::from(s.finished))),
            distance_m: sum(|s| s.rho),
        }
    }

    /// As the PSO's auxiliary vector, in the order of [`EvaluationFigures::NAMES`].
    pub fn to_vec(self) -> Vec<f64> {
        vec![
            self.mean_abs_pitch,
            self.mean_abs_roll,
            self.success,
            self.distance_m,
        ]
    }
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
        .with_observer(FitnessPlot::new(dir.file(RunDir::PLOT), title))
        .with_observer(ArchiveObserver::new(dir.file(RunDir::BEST_HISTORY)));
    let problem = TrainingProblem::new(backend, config);
    let started = Instant::now();
    let resume_from = (start == Start::Resume).then(|| dir.file(RunDir::CHECKPOINT));
    let result = run_swarm(&mut solver, &problem, config, resume_from.as_deref())?;
    let pso_best = backend.best_params_document(config, &result.best_position, result.best_fitness);
    dir.write(
        RunDir::PSO_BEST_PARAMS,
        &serde_json::to_vec_pretty(&pso_best)?,
    )?;
    let validated = match result.status {
        RunStatus::Finished if config.validation.worlds > 0 => {
            let archive = BestArchive::load(&dir.file(RunDir::BEST_HISTORY))?;
            let candidates =
                validation_candidates(&archive, &result.state, config.validation.candidates);
            log::info!(
                "choosing the controller: {} candidates on {} validation worlds",
                candidates.len(),
                config.validation.worlds
            );
            let scored = validate_candidates(backend, config, candidates)
                .context("validating the candidates")?;
            dir.write(RunDir::VALIDATION, validation_csv(&scored).as_bytes())?;
            scored.into_iter().next()
        }
        _ => None,
    };
    let (chosen, chosen_fitness) = match &validated {
        Some(v) => (&v.position, v.training_fitness),
        None => (&result.best_position, result.best_fitness),
    };
    dir.write_best_params(&backend.best_params_document(config, chosen, chosen_fitness))?;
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
        worlds: training_world_lines(config),
        validation: validated.as_ref().map(|v| {
            format!(
                "{} (training fitness {:.4}; validation fitness {:.4}, {:.0} % of {} validation worlds finished)",
                v.source,
                v.training_fitness,
                v.validation_fitness,
                100.0 * v.validation_success,
                config.validation.worlds
            )
        }),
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
        best_params: chosen.clone(),
        summary,
    })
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

/// `validation.csv`: every candidate with its training and validation scores, the chosen first.
pub fn validation_csv(scored: &[ValidatedCandidate]) -> String {
    let mut out =
        String::from("rank,source,training_fitness,validation_fitness,validation_success\n");
    for (i, c) in scored.iter().enumerate() {
        out += &format!(
            "{i},{},{},{},{}\n",
            c.source, c.training_fitness, c.validation_fitness, c.validation_success
        );
    }
    out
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

/// Runs `params` once in each of `worlds` (episode `w` with seed `mix(seed, w)`), on the
/// configuration's worker threads.
pub fn evaluate_in_worlds<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    worlds: &[World],
    seed: u64,
) -> anyhow::Result<Vec<WorldResult>> {
    let jobs = world_jobs(params, worlds, seed);
    run_jobs(backend, config, &jobs, config.pso.workers)
}

/// The jobs of `params` in `worlds`, episode `w` with seed `mix(seed, w)`.
fn world_jobs<'p>(params: &'p [f64], worlds: &[World], seed: u64) -> Vec<Job<'p>> {
    worlds
        .iter()
        .enumerate()
        .map(|(w, world)| Job {
            params,
            world: world.clone(),
            seed: pso::seed::mix(&[seed, w as u64]),
        })
        .collect()
}

/// `n` held-out test worlds of `config` (its `test.distribution`) drawn from `seed` on the test
/// stream, which no training or validation world comes from.
pub fn test_worlds(config: &RunConfig, n: usize, seed: u64) -> Vec<World> {
    config.test.distribution.draw(WorldStream::Test, seed, 0, n)
}

/// The global best after every iteration where it changed, in iteration order: the
/// candidates of the validation step and the points of the held-out learning curve.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BestArchive {
    /// (iteration, best-so-far fitness, position).
    pub entries: Vec<ArchivedBest>,
}

/// One entry of [`BestArchive`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArchivedBest {
    /// The iteration after which this was the global best.
    pub iteration: usize,
    /// Its (training) fitness.
    pub fitness: f64,
    /// The parameter vector.
    pub position: Vec<f64>,
}

impl BestArchive {
    /// The best after iteration `iteration` (the last entry at or before it).
    pub fn at(&self, iteration: usize) -> Option<&ArchivedBest> {
        self.entries.iter().rev().find(|e| e.iteration <= iteration)
    }

    /// Reads `path` (an empty archive if there is none).
    pub fn load(path: &std::path::Path) -> anyhow::Result<Self> {
        Ok(crate::rundir::load_json(path)?.unwrap_or_default())
    }
}

/// Keeps `best_history.json` (a [`BestArchive`]) in step with the run; on resume, entries of
/// iterations the checkpoint does not hold are dropped, so the file matches an uninterrupted run.
pub struct ArchiveObserver {
    path: std::path::PathBuf,
    archive: BestArchive,
}

impl ArchiveObserver {
    /// Writes to `path`.
    pub fn new(path: std::path::PathBuf) -> Self {
        ArchiveObserver {
            path,
            archive: BestArchive::default(),
        }
    }
}

impl pso::Observer for ArchiveObserver {
    fn on_start(&mut self, start: &pso::RunStart<'_>) -> Result<(), pso::BoxError> {
        self.archive = BestArchive::load(&self.path).map_err(|e| format!("{e:#}"))?;
        self.archive
            .entries
            .retain(|e| e.iteration < start.start_iteration);
        Ok(())
    }

    fn on_iteration(&mut self, p: &pso::Progress<'_>) -> Result<(), pso::BoxError> {
        let changed = self
            .archive
            .entries
            .last()
            .map_or(true, |e| e.position != p.best_position);
        if changed {
            self.archive.entries.push(ArchivedBest {
                iteration: p.stats.iteration,
                fitness: p.stats.best_so_far,
                position: p.best_position.to_vec(),
            });
            let text = serde_json::to_string(&self.archive)?;
            crate::rundir::write_atomic(&self.path, text.as_bytes())
                .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
        }
        Ok(())
    }
}

/// One candidate of the validation step and its scores.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidatedCandidate {
    /// Where it came from, e.g. "best after iteration 17" or "personal best of particle 3".
    pub source: String,
    /// Its training fitness (as the PSO saw it).
    pub training_fitness: f64,
    /// Mean Eq. (19) over the validation worlds.
    pub validation_fitness: f64,
    /// Share of validation worlds whose finish line it reached.
    pub validation_success: f64,
    /// The vector.
    pub position: Vec<f64>,
}

/// The validation candidates: the archive's latest global bests first, then the personal bests
/// of the final swarm by fitness, `n` in all. A personal best already in the list is skipped;
/// the archive's entries are taken as they are, and one position can be the global best at two
/// different iterations, so it may then be scored twice (a few wasted validation episodes, never
/// a different choice: its scores are the same both times).
pub fn validation_candidates(
    archive: &BestArchive,
    state: &pso::SwarmState,
    n: usize,
) -> Vec<(String, f64, Vec<f64>)> {
    let mut out: Vec<(String, f64, Vec<f64>)> = Vec::new();
    let from_archive = archive.entries.iter().rev().take(n.div_ceil(2));
    for e in from_archive {
        out.push((
            format!("best after iteration {}", e.iteration),
            e.fitness,
            e.position.clone(),
        ));
    }
    let mut order: Vec<usize> = (0..state.best_fitness.len()).collect();
    order.sort_by(|&a, &b| {
        state.best_fitness[b]
            .total_cmp(&state.best_fitness[a])
            .then(a.cmp(&b))
    });
    for i in order {
        if out.len() >= n {
            break;
        }
        if out.iter().all(|(_, _, p)| *p != state.best_positions[i]) {
            out.push((
                format!("personal best of particle {i}"),
                state.best_fitness[i],
                state.best_positions[i].clone(),
            ));
        }
    }
    out.truncate(n);
    out
}

/// Scores `candidates` on `config`'s validation worlds (the same episodes for every candidate)
/// and returns them with their scores, the chosen one (highest validation fitness; the earlier
/// in the list on a tie) first.
pub fn validate_candidates<B: Backend>(
    backend: &B,
    config: &RunConfig,
    candidates: Vec<(String, f64, Vec<f64>)>,
) -> anyhow::Result<Vec<ValidatedCandidate>> {
    let worlds = config.validation_worlds();
    let seed = pso::seed::mix(&[config.pso.seed, u64::from_be_bytes(*b"val.epis")]);
    let jobs: Vec<Job<'_>> = candidates
        .iter()
        .flat_map(|(_, _, p)| world_jobs(p, &worlds, seed))
        .collect();
    let results = run_jobs(backend, config, &jobs, config.pso.workers)?;
    let mut scored: Vec<ValidatedCandidate> = candidates
        .into_iter()
        .zip(results.chunks(worlds.len().max(1)))
        .map(|((source, training_fitness, position), r)| {
            let scores: Vec<EpisodeScore> = r.iter().map(|w| w.score.clone()).collect();
            ValidatedCandidate {
                source,
                training_fitness,
                validation_fitness: mean_fitness(&scores),
                validation_success: EvaluationFigures::of(&scores).success,
                position,
            }
        })
        .collect();
    let best = (0..scored.len())
        .max_by(|&a, &b| {
            scored[a]
                .validation_fitness
                .total_cmp(&scored[b].validation_fitness)
                .then(b.cmp(&a))
        })
        .unwrap_or(0);
    if !scored.is_empty() {
        let chosen = scored.remove(best);
        scored.insert(0, chosen);
    }
    Ok(scored)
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

/// The figures of a held-out test (paper Fig. 10 and 12, and the text around them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TestFigures {
    /// Worlds tested.
    pub worlds: usize,
    /// Success distances and the share of worlds reaching each, (distance m, closed, open);
    /// the finish line when none are configured.
    pub success: Vec<(f64, f64, f64)>,
    /// Share of worlds where the closed loop's Eq. (19) fitness (with the experiment's betas:
    /// the distance on slopes) is at least the open loop's.
    pub closed_at_least_open: f64,
    /// Share of worlds where it is strictly larger ("better").
    pub closed_better: f64,
    /// Mean distance rho, closed and open loop, m.
    pub distance_m: (f64, f64),
    /// Mean |pitch|, closed and open loop, rad.
    pub mean_abs_pitch: (f64, f64),
    /// Mean |roll|, closed and open loop, rad.
    pub mean_abs_roll: (f64, f64),
    /// Mean speed rho / tau, closed and open loop, m/s.
    pub speed_m_s: (f64, f64),
}

/// `a / b - 1` (0 when `b` is 0).
pub fn relative_change(closed: f64, open: f64) -> f64 {
    if open != 0.0 {
        closed / open - 1.0
    } else {
        0.0
    }
}

impl Generalization {
    /// Share of worlds whose finish line was reached, closed and open loop.
    pub fn success_rates(&self) -> (f64, f64) {
        let rate = |r: &[WorldResult]| share(r, |w| w.score.finished);
        (rate(&self.closed_loop), rate(&self.open_loop))
    }

    /// Share of worlds where the closed loop's fitness is at least the open loop's.
    pub fn closed_at_least_open(&self) -> f64 {
        self.paired_share(|c, o| c.score.fitness >= o.score.fitness)
    }

    fn paired_share(&self, f: impl Fn(&WorldResult, &WorldResult) -> bool) -> f64 {
        if self.closed_loop.is_empty() {
            return 0.0;
        }
        let n = self
            .closed_loop
            .iter()
            .zip(&self.open_loop)
            .filter(|(c, o)| f(c, o))
            .count();
        n as f64 / self.closed_loop.len() as f64
    }

    /// The test's figures, with success measured at `success_m` (none: the finish line).
    pub fn figures(&self, success_m: &[f64]) -> TestFigures {
        let mean = |r: &[WorldResult], f: fn(&WorldResult) -> f64| {
            r.iter().map(f).sum::<f64>() / r.len().max(1) as f64
        };
        let both =
            |f: fn(&WorldResult) -> f64| (mean(&self.closed_loop, f), mean(&self.open_loop, f));
        let success = if success_m.is_empty() {
            let (c, o) = self.success_rates();
            let finish = self.closed_loop.first().and_then(|w| w.world.finish_m());
            finish.map(|d| vec![(d, c, o)]).unwrap_or_default()
        } else {
            success_m
                .iter()
                .map(|&d| {
                    let reach = |r: &[WorldResult]| share(r, |w| w.score.rho >= d - 1e-9);
                    (d, reach(&self.closed_loop), reach(&self.open_loop))
                })
                .collect()
        };
        TestFigures {
            worlds: self.closed_loop.len(),
            success,
            closed_at_least_open: self.closed_at_least_open(),
            closed_better: self.paired_share(|c, o| c.score.fitness > o.score.fitness),
            distance_m: both(|w| w.score.rho),
            mean_abs_pitch: both(|w| w.score.mean_abs_pitch),
            mean_abs_roll: both(|w| w.score.mean_abs_roll),
            speed_m_s: both(|w| w.score.rho / w.score.duration_s.max(1e-9)),
        }
    }
}

fn share(r: &[WorldResult], f: impl Fn(&WorldResult) -> bool) -> f64 {
    if r.is_empty() {
        0.0
    } else {
        r.iter().filter(|w| f(w)).count() as f64 / r.len() as f64
    }
}

/// The held-out test: `params` and the open loop in `worlds`, the same episode seeds for both,
/// with the configuration's test start offset.
pub fn test_against_open_loop<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    worlds: &[World],
    seed: u64,
) -> anyhow::Result<Generalization> {
    let cfg = config.for_test_episodes();
    let open = backend.open_loop_params(config);
    let mut jobs = world_jobs(params, worlds, seed);
    jobs.extend(world_jobs(&open, worlds, seed));
    let mut results = run_jobs(backend, &cfg, &jobs, cfg.pso.workers)?;
    let open_loop = results.split_off(worlds.len());
    Ok(Generalization {
        closed_loop: results,
        open_loop,
    })
}

/// The paper's generalization test: `params` and the open loop in `n` held-out worlds of the
/// configuration's test distribution.
pub fn generalize<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    n: usize,
    seed: u64,
) -> anyhow::Result<Generalization> {
    let worlds = test_worlds(config, n, seed);
    test_against_open_loop(backend, config, params, &worlds, seed)
}
