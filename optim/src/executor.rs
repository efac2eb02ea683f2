//! The seam between the swarm and whatever evaluates it: the solver hands each iteration's
//! positions to an [`Executor`] as one [`Batch`] and gets an [`Evaluated`] back, indexed like
//! the batch. Worker threads ([`crate::with_threads`]) are one executor; a cluster of processes
//! is another (the orchestrator's MPI layer), and the swarm cannot tell them apart. Every
//! optimizer of the crate ([`crate::Optimizer`]) evaluates through this seam.

use crate::error::OptimError;
use crate::problem::EvalContext;

/// One iteration's positions to evaluate; position `k` is particle index `k` of
/// [`EvalContext`] (indices past the swarm size are re-evaluations of personal bests).
#[derive(Clone, Copy, Debug)]
pub struct Batch<'a> {
    /// The run seed.
    pub seed: u64,
    /// The iteration (0 = the initial swarm).
    pub iteration: usize,
    /// The positions, in particle order.
    pub positions: &'a [Vec<f64>],
}

impl Batch<'_> {
    /// The evaluation context of position `k`: the only randomness its evaluation may use.
    pub fn context(&self, k: usize) -> EvalContext {
        EvalContext {
            seed: self.seed,
            iteration: self.iteration,
            particle: k,
        }
    }
}

/// A batch's results, indexed like its positions (whatever order they were computed in).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Evaluated {
    /// Fitness of each position.
    pub fitness: Vec<f64>,
    /// Auxiliary figures of each position ([`crate::Problem::evaluate_aux`]).
    pub aux: Vec<Vec<f64>>,
}

/// Evaluates the swarm's batches.
///
/// An implementation must return, for position `k`, exactly what
/// [`crate::Problem::evaluate_aux`] gives for it with [`Batch::context`]`(k)`: that is what
/// makes a run's result independent of how (and where) its evaluations were spread.
pub trait Executor {
    /// Evaluates every position of `batch`.
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Evaluated, OptimError>;

    /// Evaluates several batches of one iteration (an [`crate::Ask`]'s blocks, e.g. ARS's
    /// `+` and `-` members), returning one [`Evaluated`] per batch, in order. The default
    /// evaluates them one after the other with [`Executor::evaluate`]; an executor that can
    /// keep its workers busy across the batches (the built-in threads) overrides it. Either
    /// way the results are the same.
    fn evaluate_all(&mut self, batches: &[Batch<'_>]) -> Result<Vec<Evaluated>, OptimError> {
        batches.iter().map(|b| self.evaluate(b)).collect()
    }
}
