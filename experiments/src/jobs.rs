//! Many single episodes at once: `(parameter vector, world, seed)` jobs on worker threads,
//! each thread with its own runner (FMU instance and plant), jobs handed out one at a time from
//! a shared counter (episodes differ widely in length: falls end early), results put back by
//! job index, so the answer never depends on the number of threads.
//!
//! Every list of episodes outside the PSO's own evaluations (validation, held-out tests,
//! `evaluate_in_worlds`) runs through [`run_jobs`]; the PSO's evaluations run on the `optim`
//! crate's worker pool, one [`run_one`] per world of a particle's evaluation
//! ([`crate::training`]).
//!
//! This is also the seam of the MPI layer: a caller that has more than this process's threads
//! (rank 0 of an MPI job) passes a [`Dispatch`] in ([`Pool::Dispatch`]), and job lists and
//! training runs are spread over its ranks x threads instead.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use anyhow::Context;
use cosim::{EpisodeRunner, World};

use crate::backend::{episode_spec, Backend, WorldResult};
use crate::config::RunConfig;
use crate::fitness::score;

/// Work spread beyond this process's threads (the MPI layer's rank 0 implements it): job lists
/// and a swarm's batches, each result put back by index, so the answer is the threads' own.
/// It evaluates with its own backend, made from the same controller as the command's.
pub trait Dispatch: Send + Sync {
    /// Runs every job of `jobs` with the settings of `config`; results in job order.
    fn run_jobs(&self, config: &RunConfig, jobs: &[Job<'_>]) -> anyhow::Result<Vec<WorldResult>>;

    /// The executor a swarm of `config` hands its batches to.
    fn swarm_executor<'a>(&'a self, config: &'a RunConfig) -> Box<dyn optim::Executor + 'a>;
}

/// Where a command's episodes run: this process's worker threads (`pso.workers` of the
/// configuration), or a [`Dispatch`] the caller passes in.
#[derive(Clone, Default)]
pub enum Pool {
    /// Worker threads of this process.
    #[default]
    Threads,
    /// Spread by the dispatcher (e.g. over MPI ranks x threads).
    Dispatch(Arc<dyn Dispatch>),
}

impl std::fmt::Debug for Pool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Pool::Threads => "Pool::Threads",
            Pool::Dispatch(_) => "Pool::Dispatch",
        })
    }
}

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
    world_jobs_from(params, worlds, 0, seed)
}

/// [`world_jobs`] of a part of a world list: `worlds` are the list's worlds `first..`, and
/// world `first + w` gets the seed it has in the whole list.
pub fn world_jobs_from<'p>(
    params: &'p [f64],
    worlds: &[World],
    first: usize,
    seed: u64,
) -> Vec<Job<'p>> {
    worlds
        .iter()
        .enumerate()
        .map(|(w, world)| Job {
            params,
            world: world.clone(),
            seed: seeds::mix(&[seed, (first + w) as u64]),
        })
        .collect()
}

/// Runs every job of `jobs` with the settings of `config` where `pool` says (the
/// configuration's `pso.workers` threads of this process, or the dispatcher's ranks and
/// threads) and returns their results in job order. The first runner error stops the others
/// and is returned.
pub fn run_jobs<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    jobs: &[Job<'_>],
) -> anyhow::Result<Vec<WorldResult>> {
    match pool {
        Pool::Dispatch(d) => d.run_jobs(config, jobs),
        Pool::Threads => run_on_threads(backend, config, jobs, config.pso.workers),
    }
}

/// [`run_jobs`] on `workers` threads of this process.
pub fn run_on_threads<B: Backend>(
    backend: &B,
    config: &RunConfig,
    jobs: &[Job<'_>],
    workers: usize,
) -> anyhow::Result<Vec<WorldResult>> {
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
    let spec = episode_spec(config, job.seed);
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
