//! The solver: runs a [`Problem`] on a swarm, with checkpoints, a stop flag and observers.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use crate::checkpoint::{Checkpoint, RunFingerprint};
use crate::config::{PsoConfig, SearchSpace};
use crate::error::PsoError;
use crate::executor::Executor;
use crate::observer::{IterationStats, Observer, Progress, RunStart};
use crate::particle_swarm;
use crate::pool::with_threads;
use crate::problem::Problem;
use crate::swarm::SwarmState;

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunStatus {
    /// All configured iterations are done.
    Finished,
    /// The stop flag was raised; the checkpoint holds everything needed to resume.
    Stopped {
        /// The iteration a resume starts with.
        next_iteration: usize,
    },
}

/// The outcome of [`Solver::run`] or [`Solver::resume`].
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    /// Finished or stopped.
    pub status: RunStatus,
    /// The best position found.
    pub best_position: Vec<f64>,
    /// Its fitness.
    pub best_fitness: f64,
    /// One record per iteration, from iteration 0 (including iterations restored from a
    /// checkpoint).
    pub history: Vec<IterationStats>,
    /// Evaluations done in all (including those before a resume).
    pub evaluations: u64,
    /// The final swarm (what the last checkpoint holds).
    pub state: SwarmState,
}

/// Runs the constriction PSO; see the crate documentation.
///
/// ```
/// use pso::{benchmarks, FnProblem, PsoConfig, SearchSpace, Solver};
/// let config = PsoConfig { particles: 20, iterations: 100, ..PsoConfig::default() };
/// let space = SearchSpace::uniform(5, -5.12, 5.12).unwrap();
/// let result = Solver::new(config, space).unwrap().run(&FnProblem::new(benchmarks::sphere)).unwrap();
/// assert!(result.best_fitness < 1e-6);
/// ```
pub struct Solver<'o> {
    config: PsoConfig,
    space: SearchSpace,
    problem_tag: String,
    checkpoint: Option<PathBuf>,
    stop: Option<Arc<AtomicBool>>,
    observers: Vec<Box<dyn Observer + 'o>>,
}

impl<'o> Solver<'o> {
    /// A solver for `config` on `space`; both are validated here.
    pub fn new(config: PsoConfig, space: SearchSpace) -> Result<Self, PsoError> {
        config.validate()?;
        Ok(Solver {
            config,
            space,
            problem_tag: String::new(),
            checkpoint: None,
            stop: None,
            observers: Vec::new(),
        })
    }

    /// Writes a checkpoint to `path` after every iteration.
    pub fn with_checkpoint(mut self, path: impl Into<PathBuf>) -> Self {
        self.checkpoint = Some(path.into());
        self
    }

    /// Stops after the iteration during which `flag` becomes true (after its checkpoint).
    pub fn with_stop_flag(mut self, flag: Arc<AtomicBool>) -> Self {
        self.stop = Some(flag);
        self
    }

    /// Adds an observer (pass `&mut obs` to keep ownership).
    pub fn with_observer(mut self, observer: impl Observer + 'o) -> Self {
        self.observers.push(Box::new(observer));
        self
    }

    /// Describes the problem in the checkpoint fingerprint, so that resuming a run with another
    /// problem (another experiment, sensor, world list) is refused.
    pub fn with_problem_tag(mut self, tag: impl Into<String>) -> Self {
        self.problem_tag = tag.into();
        self
    }

    /// The settings.
    pub fn config(&self) -> &PsoConfig {
        &self.config
    }

    /// The fingerprint this solver writes into its checkpoints.
    pub fn fingerprint(&self) -> RunFingerprint {
        RunFingerprint::new(&self.config, &self.space, &self.problem_tag)
    }

    /// Runs from a fresh swarm on `config.workers` threads.
    pub fn run<P: Problem>(&mut self, problem: &P) -> Result<RunResult, PsoError> {
        let state = SwarmState::initial(&self.config, &self.space);
        self.on_threads(problem, state)
    }

    /// Runs from a fresh swarm, every batch evaluated by `executor`.
    pub fn run_on(&mut self, executor: &mut dyn Executor) -> Result<RunResult, PsoError> {
        let state = SwarmState::initial(&self.config, &self.space);
        self.drive(state, |iterations, state| iterations.run(executor, state))
    }

    /// Continues the run saved in `checkpoint` (which must match this solver's settings; only
    /// `iterations` and `workers` may differ) on `config.workers` threads. With a checkpoint
    /// path set, new checkpoints go there; without one, they go back to `checkpoint`.
    pub fn resume<P: Problem>(
        &mut self,
        problem: &P,
        checkpoint: &Path,
    ) -> Result<RunResult, PsoError> {
        let state = self.restore(checkpoint)?;
        self.on_threads(problem, state)
    }

    /// [`Solver::resume`] with every batch evaluated by `executor`.
    pub fn resume_on(
        &mut self,
        executor: &mut dyn Executor,
        checkpoint: &Path,
    ) -> Result<RunResult, PsoError> {
        let state = self.restore(checkpoint)?;
        self.drive(state, |iterations, state| iterations.run(executor, state))
    }

    /// The state saved in `checkpoint`, checked against this solver's settings.
    fn restore(&mut self, checkpoint: &Path) -> Result<SwarmState, PsoError> {
        let saved = Checkpoint::load(checkpoint)?;
        saved.check_matches(checkpoint, &self.fingerprint())?;
        if self.checkpoint.is_none() {
            self.checkpoint = Some(checkpoint.to_path_buf());
        }
        log::info!(
            "resuming from {} at iteration {} of {}",
            checkpoint.display(),
            saved.state.next_iteration,
            self.config.iterations
        );
        Ok(saved.state)
    }

    /// Drives `state` on worker threads (started only when there is something to evaluate).
    fn on_threads<P: Problem>(
        &mut self,
        problem: &P,
        state: SwarmState,
    ) -> Result<RunResult, PsoError> {
        let workers = self.config.workers.min(self.config.particles);
        self.drive(state, |iterations, state| {
            with_threads(problem, workers, |threads| iterations.run(threads, state))
        })
    }

    /// Tells the observers, runs the iterations left with `iterate` (skipped when none are),
    /// and tells the observers how it ended.
    fn drive(
        &mut self,
        mut state: SwarmState,
        iterate: impl FnOnce(&mut Iterations<'_, 'o>, &mut SwarmState) -> Result<RunStatus, PsoError>,
    ) -> Result<RunResult, PsoError> {
        let start = RunStart {
            config: &self.config,
            space: &self.space,
            start_iteration: state.next_iteration,
            history: &state.history,
        };
        for o in &mut self.observers {
            o.on_start(&start).map_err(|source| PsoError::Observer {
                iteration: None,
                source,
            })?;
        }
        let mut status = RunStatus::Finished;
        if state.next_iteration < self.config.iterations {
            let mut iterations = Iterations {
                fingerprint: self.fingerprint(),
                config: &self.config,
                space: &self.space,
                observers: &mut self.observers,
                checkpoint: self.checkpoint.as_deref(),
                stop: self.stop.as_deref(),
                started: Instant::now(),
                start_iteration: state.next_iteration,
            };
            status = iterate(&mut iterations, &mut state)?;
        }
        let result = RunResult {
            status,
            best_position: state.best_position().to_vec(),
            best_fitness: state.best_fitness(),
            history: state.history.clone(),
            evaluations: state.evaluations,
            state,
        };
        for o in &mut self.observers {
            o.on_finish(&result).map_err(|source| PsoError::Observer {
                iteration: None,
                source,
            })?;
        }
        Ok(result)
    }
}

/// The iterations of one session of a run, with the solver's settings borrowed.
struct Iterations<'s, 'o> {
    config: &'s PsoConfig,
    space: &'s SearchSpace,
    fingerprint: RunFingerprint,
    observers: &'s mut Vec<Box<dyn Observer + 'o>>,
    checkpoint: Option<&'s Path>,
    stop: Option<&'s AtomicBool>,
    started: Instant,
    start_iteration: usize,
}

impl Iterations<'_, '_> {
    /// Iterates until the configured count, or until a stop is requested.
    fn run(
        &mut self,
        executor: &mut dyn Executor,
        state: &mut SwarmState,
    ) -> Result<RunStatus, PsoError> {
        while state.next_iteration < self.config.iterations {
            let stats = self.iterate(executor, state)?;
            self.notify(state, &stats)?;
            if self.stop.is_some_and(|f| f.load(Ordering::SeqCst))
                && state.next_iteration < self.config.iterations
            {
                log::info!(
                    "stop requested: stopping after iteration {}",
                    stats.iteration
                );
                return Ok(RunStatus::Stopped {
                    next_iteration: state.next_iteration,
                });
            }
        }
        Ok(RunStatus::Finished)
    }

    /// One iteration: evaluate, update the bests, move the swarm, write the checkpoint (the
    /// [`crate::Pso`] optimizer's ask and tell, on this solver's state).
    fn iterate(
        &self,
        executor: &mut dyn Executor,
        state: &mut SwarmState,
    ) -> Result<IterationStats, PsoError> {
        let evaluated = particle_swarm::ask(self.config, state).evaluate_on(executor)?;
        let stats = particle_swarm::tell(self.config, self.space, state, evaluated)?.clone();
        if let Some(path) = self.checkpoint {
            // Cloning the state to write it keeps the borrow simple; a checkpoint is rare next
            // to the evaluations it protects.
            Checkpoint::new(self.fingerprint.clone(), state.clone()).save(path)?;
        }
        Ok(stats)
    }

    /// Shows the iteration to every observer.
    fn notify(&mut self, state: &SwarmState, stats: &IterationStats) -> Result<(), PsoError> {
        let progress = Progress {
            stats,
            total_iterations: self.config.iterations,
            start_iteration: self.start_iteration,
            elapsed: self.started.elapsed(),
            best_position: state.best_position(),
            recommendation: state.best_position(),
        };
        for o in self.observers.iter_mut() {
            o.on_iteration(&progress)
                .map_err(|source| PsoError::Observer {
                    iteration: Some(stats.iteration),
                    source,
                })?;
        }
        Ok(())
    }
}
