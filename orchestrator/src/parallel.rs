//! Many single episodes at once: `(parameter vector, world, seed)` jobs on worker threads,
//! each thread with its own runner (FMU instance and plant), jobs handed out one at a time from
//! a shared counter (episodes differ widely in length: falls end early), results put back by
//! job index, so the answer never depends on the number of threads.
//!
//! Every list of episodes outside the PSO's own evaluations (validation, held-out tests,
//! `evaluate_in_worlds`) runs through [`run_jobs`]; the PSO's evaluations run on the `pso`
//! crate's worker pool, one [`run_one`] per world of a particle's evaluation
//! ([`run_swarm`]).
//!
//! This is also the seam of the MPI layer: when this process is rank 0 of several, a
//! [`Dispatcher`] is installed here ([`use_dispatcher`]) and job lists ([`run_jobs`]) and
//! training runs ([`run_swarm`]) are spread over ranks x threads instead.

use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, RwLock};

use anyhow::Context;
use pso::{PsoError, RunResult, Solver};

use crate::config::RunConfig;
use crate::distributed::Dispatcher;
use crate::episode::{Backend, EpisodeRunner, EpisodeSpec, WorldResult};
use crate::fitness::score;
use crate::training::TrainingProblem;
use crate::world::World;

/// One episode to run.
#[derive(Clone, Debug)]
pub struct Job<'p> {
    /// The parameter vector.
    pub params: &'p [f64],
    /// The world.
    pub world: World,
    /// The episode's seed (start offset, noise; the solver's too with `resample_solver`).
    pub seed: u64,
}

/// The jobs of `params` in `worlds`, episode `w` with seed `mix(seed, w)` (so a world's episode
/// is the same whichever list of jobs it is part of).
pub fn world_jobs<'p>(params: &'p [f64], worlds: &[World], seed: u64) -> Vec<Job<'p>> {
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

/// Runs every job of `jobs` with the settings of `config` on `workers` threads (or the
/// installed dispatcher's ranks and threads) and returns their results in job order. The first
/// runner error stops the others and is returned.
pub fn run_jobs<B: Backend>(
    backend: &B,
    config: &RunConfig,
    jobs: &[Job<'_>],
    workers: usize,
) -> anyhow::Result<Vec<WorldResult>> {
    if let Some(d) = dispatcher() {
        return d.run_jobs(config, jobs);
    }
    let next = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let results: Mutex<Vec<Option<WorldResult>>> = Mutex::new(vec![None; jobs.len()]);
    let first_error: Mutex<Option<anyhow::Error>> = Mutex::new(None);
    let fail = |e: anyhow::Error| {
        failed.store(true, Ordering::SeqCst);
        first_error.lock().expect("error slot").get_or_insert(e);
    };
    std::thread::scope(|scope| {
        for w in 0..workers.clamp(1, jobs.len().max(1)) {
            let (next, failed, results, fail) = (&next, &failed, &results, &fail);
            scope.spawn(move || {
                let mut runner = match backend.make_runner(w, config) {
                    Ok(r) => r,
                    Err(e) => return fail(e.context(format!("starting episode worker {w}"))),
                };
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    if i >= jobs.len() || failed.load(Ordering::SeqCst) {
                        return;
                    }
                    match run_one(&mut runner, config, &jobs[i]) {
                        Ok(r) => results.lock().expect("results")[i] = Some(r),
                        Err(e) => return fail(e),
                    }
                }
            });
        }
    });
    if let Some(e) = first_error.into_inner().expect("error slot") {
        return Err(e);
    }
    Ok(results
        .into_inner()
        .expect("results")
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect())
}

/// Runs one job on `runner` with the settings of `config` and scores it (Eq. 19-21): the one
/// way an episode becomes a [`WorldResult`], for training evaluations and tests alike.
pub fn run_one<R: EpisodeRunner>(
    runner: &mut R,
    config: &RunConfig,
    job: &Job<'_>,
) -> anyhow::Result<WorldResult> {
    let spec = EpisodeSpec::from_config(config, job.seed);
    let outcome = runner
        .run(job.params, &job.world, &spec)
        .with_context(|| format!("episode in world {} (seed {})", job.world, job.seed))?;
    if outcome.fallen || outcome.recording.diverged {
        log::debug!(
            "{}: fell ({})",
            job.world,
            outcome.note.as_deref().unwrap_or("no detail")
        );
    }
    Ok(WorldResult {
        world: job.world.clone(),
        seed: job.seed,
        fallen: outcome.fallen || outcome.recording.diverged,
        score: score(&outcome.recording, job.world.finish_m(), config.fitness),
    })
}

/// The dispatcher every job list and training run of this process goes to, when it is rank 0
/// of an MPI job (installed by [`crate::distributed`]); none: worker threads.
static DISPATCHER: RwLock<Option<Arc<Dispatcher>>> = RwLock::new(None);

/// Sends every later job list and training run of this process to `dispatcher` (none: back to
/// worker threads). The dispatcher evaluates with its own backend, made from the same
/// controller as the command's.
pub fn use_dispatcher(dispatcher: Option<Arc<Dispatcher>>) {
    *DISPATCHER.write().unwrap_or_else(|e| e.into_inner()) = dispatcher;
}

/// The installed dispatcher, if any.
pub fn dispatcher() -> Option<Arc<Dispatcher>> {
    DISPATCHER.read().unwrap_or_else(|e| e.into_inner()).clone()
}

/// Runs `solver` on `problem` (fresh, or resumed from checkpoint `resume`): on the installed
/// dispatcher's ranks and threads, else on `config.pso.workers` threads.
pub fn run_swarm<B: Backend>(
    solver: &mut Solver<'_>,
    problem: &TrainingProblem<'_, B>,
    config: &RunConfig,
    resume: Option<&Path>,
) -> Result<RunResult, PsoError> {
    match (dispatcher(), resume) {
        (Some(d), None) => solver.run_on(&mut d.executor(config)),
        (Some(d), Some(path)) => solver.resume_on(&mut d.executor(config), path),
        (None, None) => solver.run(problem),
        (None, Some(path)) => solver.resume(problem, path),
    }
}
