//! The driver: runs any [`Optimizer`] on a [`Problem`] (worker threads) or an [`Executor`],
//! with checkpoints, a stop flag and observers. The [`crate::Solver`] is a driver of the
//! [`crate::Pso`] that writes its own [`crate::Checkpoint`] format.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use crate::error::OptimError;
use crate::executor::Executor;
use crate::observer::{IterationStats, Observer, Progress, RunStart};
use crate::optimizer::Optimizer;
use crate::pool::with_threads;
use crate::problem::Problem;
use crate::solver::{RunResult, RunStatus};
use crate::state_checkpoint::StateCheckpoint;

/// Runs an [`Optimizer`] for a number of iterations; see the module documentation.
///
/// ```
/// use optim::{benchmarks, Driver, FnProblem, Pso, PsoConfig, SearchSpace};
/// let config = PsoConfig { particles: 20, ..PsoConfig::default() };
/// let space = SearchSpace::uniform(5, -5.12, 5.12).unwrap();
/// let mut driver = Driver::new(Pso::new(config, space).unwrap(), 100).with_workers(2);
/// let result = driver.run(&FnProblem::new(benchmarks::sphere)).unwrap();
/// assert!(result.best_fitness < 1e-6);
/// ```
pub struct Driver<'o, O> {
    optimizer: O,
    iterations: usize,
    workers: usize,
    problem_tag: String,
    checkpoint: Option<PathBuf>,
    write_checkpoint: CheckpointWriter<O>,
    stop: Option<Arc<AtomicBool>>,
    observers: Vec<Box<dyn Observer + 'o>>,
}

/// Writes the checkpoint of `optimizer` on the problem tagged `problem` to `path`.
pub(crate) type CheckpointWriter<O> =
    fn(path: &Path, problem: &str, optimizer: &O) -> Result<(), OptimError>;

impl<'o, O: Optimizer> Driver<'o, O> {
    /// Runs `optimizer` until it has done `iterations` iterations, on one worker thread until
    /// [`Driver::with_workers`] says otherwise.
    pub fn new(optimizer: O, iterations: usize) -> Self {
        Driver {
            optimizer,
            iterations,
            workers: 1,
            problem_tag: String::new(),
            checkpoint: None,
            write_checkpoint: StateCheckpoint::save,
            stop: None,
            observers: Vec::new(),
        }
    }

    /// Writes checkpoints with `write` instead of as a [`StateCheckpoint`] (the
    /// [`crate::Solver`]'s own format).
    pub(crate) fn with_checkpoint_writer(mut self, write: CheckpointWriter<O>) -> Self {
        self.write_checkpoint = write;
        self
    }

    /// Evaluates on `workers` threads in [`Driver::run`] (at least 1; never changes a result).
    pub fn with_workers(mut self, workers: usize) -> Self {
        self.workers = workers.max(1);
        self
    }

    /// Writes a [`StateCheckpoint`] to `path` after every iteration.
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

    /// Describes the problem in the checkpoint, so that resuming with another problem is
    /// refused.
    pub fn with_problem_tag(mut self, tag: impl Into<String>) -> Self {
        self.problem_tag = tag.into();
        self
    }

    /// The optimizer (after a run: its final state).
    pub fn optimizer(&self) -> &O {
        &self.optimizer
    }

    /// The problem tag ([`Driver::with_problem_tag`]).
    pub(crate) fn problem_tag(&self) -> &str {
        &self.problem_tag
    }

    /// Replaces the optimizer (a fresh one, or one read from a checkpoint).
    pub(crate) fn set_optimizer(&mut self, optimizer: O) {
        self.optimizer = optimizer;
    }

    /// Continues with `optimizer`, restored from `checkpoint`: with no checkpoint path set, new
    /// checkpoints go back to `checkpoint`.
    pub(crate) fn continue_from(&mut self, optimizer: O, checkpoint: &Path) {
        if self.checkpoint.is_none() {
            self.checkpoint = Some(checkpoint.to_path_buf());
        }
        self.optimizer = optimizer;
    }

    /// Gives the optimizer back.
    pub fn into_optimizer(self) -> O {
        self.optimizer
    }

    /// Runs the iterations left on worker threads evaluating `problem`.
    pub fn run<P: Problem>(&mut self, problem: &P) -> Result<RunResult, OptimError> {
        let workers = self.workers.min(self.optimizer.ask().len().max(1));
        self.drive(|session| with_threads(problem, workers, |threads| session.run(threads)))
    }

    /// Runs the iterations left, every batch evaluated by `executor`.
    pub fn run_on(&mut self, executor: &mut dyn Executor) -> Result<RunResult, OptimError> {
        self.drive(|session| session.run(executor))
    }

    /// Replaces the optimizer by the state in `checkpoint` (which must have this optimizer's
    /// kind and settings, and this driver's problem tag), then [`Driver::run`]s. With no
    /// checkpoint path set, new checkpoints go back to `checkpoint`.
    pub fn resume<P: Problem>(
        &mut self,
        problem: &P,
        checkpoint: &Path,
    ) -> Result<RunResult, OptimError> {
        self.restore(checkpoint)?;
        self.run(problem)
    }

    /// [`Driver::resume`] with every batch evaluated by `executor`.
    pub fn resume_on(
        &mut self,
        executor: &mut dyn Executor,
        checkpoint: &Path,
    ) -> Result<RunResult, OptimError> {
        self.restore(checkpoint)?;
        self.run_on(executor)
    }

    fn restore(&mut self, checkpoint: &Path) -> Result<(), OptimError> {
        let saved = StateCheckpoint::<O>::load(checkpoint, self.optimizer.kind())?;
        saved.check_matches(checkpoint, &self.problem_tag, &self.optimizer)?;
        log::info!(
            "resuming {} from {} at iteration {} of {}",
            self.optimizer.kind(),
            checkpoint.display(),
            saved.optimizer.next_iteration(),
            self.iterations
        );
        self.continue_from(saved.optimizer, checkpoint);
        Ok(())
    }

    /// Tells the observers, runs the iterations left with `iterate` (skipped when none are),
    /// and tells the observers how it ended.
    fn drive(
        &mut self,
        iterate: impl FnOnce(&mut Session<'_, 'o, O>) -> Result<RunStatus, OptimError>,
    ) -> Result<RunResult, OptimError> {
        let mut config = self.optimizer.run_config();
        config.iterations = self.iterations;
        config.workers = self.workers;
        let start = RunStart {
            config: &config,
            space: self.optimizer.space(),
            start_iteration: self.optimizer.next_iteration(),
            history: self.optimizer.history(),
        };
        for o in &mut self.observers {
            o.on_start(&start).map_err(|source| OptimError::Observer {
                iteration: None,
                source,
            })?;
        }
        let mut status = RunStatus::Finished;
        if self.optimizer.next_iteration() < self.iterations {
            let mut session = Session {
                start_iteration: self.optimizer.next_iteration(),
                optimizer: &mut self.optimizer,
                iterations: self.iterations,
                problem_tag: &self.problem_tag,
                observers: &mut self.observers,
                checkpoint: self.checkpoint.as_deref(),
                write_checkpoint: self.write_checkpoint,
                stop: self.stop.as_deref(),
                started: Instant::now(),
            };
            status = iterate(&mut session)?;
        }
        let o = &self.optimizer;
        let result = RunResult {
            status,
            best_position: o.best_position().to_vec(),
            best_fitness: o.best_fitness(),
            history: o.history().to_vec(),
            evaluations: o.evaluations(),
            state: o.swarm(),
        };
        for obs in &mut self.observers {
            obs.on_finish(&result)
                .map_err(|source| OptimError::Observer {
                    iteration: None,
                    source,
                })?;
        }
        Ok(result)
    }
}

/// The iterations of one session of a run, with the driver's settings borrowed.
struct Session<'s, 'o, O> {
    optimizer: &'s mut O,
    iterations: usize,
    problem_tag: &'s str,
    observers: &'s mut Vec<Box<dyn Observer + 'o>>,
    checkpoint: Option<&'s Path>,
    write_checkpoint: CheckpointWriter<O>,
    stop: Option<&'s AtomicBool>,
    started: Instant,
    start_iteration: usize,
}

impl<O: Optimizer> Session<'_, '_, O> {
    /// Iterates until the configured count, or until a stop is requested.
    fn run(&mut self, executor: &mut dyn Executor) -> Result<RunStatus, OptimError> {
        while self.optimizer.next_iteration() < self.iterations {
            let evaluated = self.optimizer.ask().evaluate_on(executor)?;
            let stats = self.optimizer.tell(evaluated)?.clone();
            if let Some(path) = self.checkpoint {
                (self.write_checkpoint)(path, self.problem_tag, &*self.optimizer)?;
            }
            self.notify(&stats)?;
            if self.stop.is_some_and(|f| f.load(Ordering::SeqCst))
                && self.optimizer.next_iteration() < self.iterations
            {
                log::info!(
                    "stop requested: stopping after iteration {}",
                    stats.iteration
                );
                return Ok(RunStatus::Stopped {
                    next_iteration: self.optimizer.next_iteration(),
                });
            }
        }
        Ok(RunStatus::Finished)
    }

    /// Shows the iteration to every observer.
    fn notify(&mut self, stats: &IterationStats) -> Result<(), OptimError> {
        let progress = Progress {
            stats,
            total_iterations: self.iterations,
            start_iteration: self.start_iteration,
            elapsed: self.started.elapsed(),
            best_position: self.optimizer.best_position(),
            recommendation: self.optimizer.recommendation(),
        };
        for o in self.observers.iter_mut() {
            o.on_iteration(&progress)
                .map_err(|source| OptimError::Observer {
                    iteration: Some(stats.iteration),
                    source,
                })?;
        }
        Ok(())
    }
}
