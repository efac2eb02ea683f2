//! The solver: runs a [`Problem`] on a swarm, with checkpoints, a stop flag and observers: a
//! [`Driver`] of the [`Pso`] that keeps the solver's own [`Checkpoint`] format (older checkpoints
//! keep loading).

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use crate::checkpoint::{Checkpoint, RunFingerprint};
use crate::config::{PsoConfig, SearchSpace};
use crate::driver::Driver;
use crate::error::OptimError;
use crate::executor::Executor;
use crate::observer::{IterationStats, Observer};
use crate::optimizer::Optimizer;
use crate::particle_swarm::Pso;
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
/// use optim::{benchmarks, FnProblem, PsoConfig, SearchSpace, Solver};
/// let config = PsoConfig { particles: 20, iterations: 100, ..PsoConfig::default() };
/// let space = SearchSpace::uniform(5, -5.12, 5.12).unwrap();
/// let result = Solver::new(config, space).unwrap().run(&FnProblem::new(benchmarks::sphere)).unwrap();
/// assert!(result.best_fitness < 1e-6);
/// ```
pub struct Solver<'o> {
    driver: Driver<'o, Pso>,
}

impl<'o> Solver<'o> {
    /// A solver for `config` on `space`; both are validated here.
    pub fn new(config: PsoConfig, space: SearchSpace) -> Result<Self, OptimError> {
        let (iterations, workers) = (config.iterations, config.workers);
        let driver = Driver::new(Pso::new(config, space)?, iterations)
            .with_workers(workers)
            .with_checkpoint_writer(write_checkpoint);
        Ok(Solver { driver })
    }

    /// Writes a checkpoint to `path` after every iteration.
    pub fn with_checkpoint(mut self, path: impl Into<PathBuf>) -> Self {
        self.driver = self.driver.with_checkpoint(path);
        self
    }

    /// Stops after the iteration during which `flag` becomes true (after its checkpoint).
    pub fn with_stop_flag(mut self, flag: Arc<AtomicBool>) -> Self {
        self.driver = self.driver.with_stop_flag(flag);
        self
    }

    /// Adds an observer (pass `&mut obs` to keep ownership).
    pub fn with_observer(mut self, observer: impl Observer + 'o) -> Self {
        self.driver = self.driver.with_observer(observer);
        self
    }

    /// Describes the problem in the checkpoint fingerprint, so that resuming a run with another
    /// problem (another experiment, sensor, world list) is refused.
    pub fn with_problem_tag(mut self, tag: impl Into<String>) -> Self {
        self.driver = self.driver.with_problem_tag(tag);
        self
    }

    /// The settings.
    pub fn config(&self) -> &PsoConfig {
        self.driver.optimizer().config()
    }

    /// The fingerprint this solver writes into its checkpoints.
    pub fn fingerprint(&self) -> RunFingerprint {
        let pso = self.driver.optimizer();
        RunFingerprint::new(pso.config(), pso.space(), self.driver.problem_tag())
    }

    /// Runs from a fresh swarm on `config.workers` threads.
    pub fn run<P: Problem>(&mut self, problem: &P) -> Result<RunResult, OptimError> {
        self.restart()?;
        self.driver.run(problem)
    }

    /// Runs from a fresh swarm, every batch evaluated by `executor`.
    pub fn run_on(&mut self, executor: &mut dyn Executor) -> Result<RunResult, OptimError> {
        self.restart()?;
        self.driver.run_on(executor)
    }

    /// Continues the run saved in `checkpoint` (which must match this solver's settings; only
    /// `iterations` and `workers` may differ) on `config.workers` threads. With a checkpoint
    /// path set, new checkpoints go there; without one, they go back to `checkpoint`.
    pub fn resume<P: Problem>(
        &mut self,
        problem: &P,
        checkpoint: &Path,
    ) -> Result<RunResult, OptimError> {
        self.restore(checkpoint)?;
        self.driver.run(problem)
    }

    /// [`Solver::resume`] with every batch evaluated by `executor`.
    pub fn resume_on(
        &mut self,
        executor: &mut dyn Executor,
        checkpoint: &Path,
    ) -> Result<RunResult, OptimError> {
        self.restore(checkpoint)?;
        self.driver.run_on(executor)
    }

    /// Starts the driver's PSO again from the initial swarm.
    fn restart(&mut self) -> Result<(), OptimError> {
        let pso = self.driver.optimizer();
        let fresh = Pso::new(pso.config().clone(), pso.space().clone())?;
        self.driver.set_optimizer(fresh);
        Ok(())
    }

    /// Continues the driver's PSO from the state saved in `checkpoint`, checked against this
    /// solver's settings.
    fn restore(&mut self, checkpoint: &Path) -> Result<(), OptimError> {
        let saved = Checkpoint::load(checkpoint)?;
        saved.check_matches(checkpoint, &self.fingerprint())?;
        log::info!(
            "resuming from {} at iteration {} of {}",
            checkpoint.display(),
            saved.state.next_iteration,
            self.config().iterations
        );
        let pso = self.driver.optimizer();
        let restored = Pso::from_state(pso.config().clone(), pso.space().clone(), saved.state)?;
        self.driver.continue_from(restored, checkpoint);
        Ok(())
    }
}

/// The solver's checkpoint: the swarm with the run's [`RunFingerprint`].
fn write_checkpoint(path: &Path, problem: &str, pso: &Pso) -> Result<(), OptimError> {
    let fingerprint = RunFingerprint::new(pso.config(), pso.space(), problem);
    // Cloning the state to write it keeps the borrow simple; a checkpoint is rare next to the
    // evaluations it protects.
    Checkpoint::new(fingerprint, pso.state().clone()).save(path)
}
