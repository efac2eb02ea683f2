//! [`Search`]: what the [`crate::Solver`] and every [`crate::Driver`] have in common, so a
//! caller can set up and run any optimizer with one piece of code.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use crate::driver::Driver;
use crate::error::OptimError;
use crate::executor::Executor;
use crate::observer::Observer;
use crate::optimizer::Optimizer;
use crate::problem::Problem;
use crate::solver::{RunResult, Solver};

/// A run of some optimizer with checkpoints, a stop flag and observers, on worker threads or
/// an executor: the [`Solver`] (the PSO in its own checkpoint format) and every [`Driver`].
pub trait Search<'o>: Sized {
    /// Writes a checkpoint to `path` after every iteration.
    fn with_checkpoint(self, path: impl Into<PathBuf>) -> Self;
    /// Stops after the iteration during which `flag` becomes true (after its checkpoint).
    fn with_stop_flag(self, flag: Arc<AtomicBool>) -> Self;
    /// Adds an observer.
    fn with_observer(self, observer: impl Observer + 'o) -> Self;
    /// Describes the problem in the checkpoint, so that resuming another problem is refused.
    fn with_problem_tag(self, tag: impl Into<String>) -> Self;
    /// Runs from the start on worker threads evaluating `problem`.
    fn run<P: Problem>(&mut self, problem: &P) -> Result<RunResult, OptimError>;
    /// Runs from the start, every batch evaluated by `executor`.
    fn run_on(&mut self, executor: &mut dyn Executor) -> Result<RunResult, OptimError>;
    /// Continues the run saved in `checkpoint` on worker threads evaluating `problem`.
    fn resume<P: Problem>(
        &mut self,
        problem: &P,
        checkpoint: &Path,
    ) -> Result<RunResult, OptimError>;
    /// Continues the run saved in `checkpoint`, every batch evaluated by `executor`.
    fn resume_on(
        &mut self,
        executor: &mut dyn Executor,
        checkpoint: &Path,
    ) -> Result<RunResult, OptimError>;
}

/// Implements [`Search`] by forwarding to the type's own methods of the same names.
macro_rules! forward_search {
    ($ty:ty $(, $param:ident: $bound:path)?) => {
        impl<'o $(, $param: $bound)?> Search<'o> for $ty {
            fn with_checkpoint(self, path: impl Into<PathBuf>) -> Self {
                <$ty>::with_checkpoint(self, path)
            }
            fn with_stop_flag(self, flag: Arc<AtomicBool>) -> Self {
                <$ty>::with_stop_flag(self, flag)
            }
            fn with_observer(self, observer: impl Observer + 'o) -> Self {
                <$ty>::with_observer(self, observer)
            }
            fn with_problem_tag(self, tag: impl Into<String>) -> Self {
                <$ty>::with_problem_tag(self, tag)
            }
            fn run<P: Problem>(&mut self, problem: &P) -> Result<RunResult, OptimError> {
                <$ty>::run(self, problem)
            }
            fn run_on(&mut self, executor: &mut dyn Executor) -> Result<RunResult, OptimError> {
                <$ty>::run_on(self, executor)
            }
            fn resume<P: Problem>(
                &mut self,
                problem: &P,
                checkpoint: &Path,
            ) -> Result<RunResult, OptimError> {
                <$ty>::resume(self, problem, checkpoint)
            }
            fn resume_on(
                &mut self,
                executor: &mut dyn Executor,
                checkpoint: &Path,
            ) -> Result<RunResult, OptimError> {
                <$ty>::resume_on(self, executor, checkpoint)
            }
        }
    };
}

forward_search!(Solver<'o>);
forward_search!(Driver<'o, O>, O: Optimizer);
