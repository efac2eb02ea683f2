//! What is optimized: the [`Problem`] trait, separated from the solver.

use rand_chacha::ChaCha8Rng;

use crate::seed;

/// Which evaluation this is: the only source of randomness an evaluation may use.
///
/// An episode's sensor noise, start offset or random world must derive from this context
/// ([`EvalContext::seed_for`], [`EvalContext::rng`]) and never from the worker, so the result does
/// not depend on which thread ran it, nor on what that thread ran before.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EvalContext {
    /// The run seed ([`crate::PsoConfig::seed`]).
    pub seed: u64,
    /// Iteration (0 = the initial swarm).
    pub iteration: usize,
    /// Particle index.
    pub particle: usize,
}

impl EvalContext {
    /// A seed for sub-stream `stream` of this evaluation (e.g. the world index when a particle is
    /// evaluated in several worlds): a stable hash of (run seed, iteration, particle, stream).
    pub fn seed_for(&self, stream: u64) -> u64 {
        seed::mix(&[
            self.seed,
            seed::EVAL,
            self.iteration as u64,
            self.particle as u64,
            stream,
        ])
    }

    /// A ChaCha8 generator for sub-stream `stream` of this evaluation.
    pub fn rng(&self, stream: u64) -> ChaCha8Rng {
        seed::rng(&[self.seed_for(stream)])
    }
}

/// A fitness function over a box of `f64`, evaluated with per-thread state.
///
/// The solver creates one worker per thread with [`Problem::make_worker`] *on that thread* and
/// keeps it there for the whole run, so a worker may hold thread-bound resources (an FMU
/// instance, a physics world) and needs no `Send`. The problem itself is shared by reference
/// between the threads, hence `Sync`.
///
/// A failing *evaluation* (a robot that falls, a simulation that explodes) is not an error: the
/// problem scores it (e.g. as a fallen episode) and returns `Ok`. `Err` means the worker is
/// broken, and stops the run with [`crate::OptimError::Evaluation`].
pub trait Problem: Sync {
    /// Per-thread evaluation state.
    type Worker;
    /// The problem's error.
    type Error: std::error::Error + Send + Sync + 'static;

    /// Creates the worker of thread `index` (0-based).
    fn make_worker(&self, index: usize) -> Result<Self::Worker, Self::Error>;

    /// The fitness of position `x` (NaN is refused with [`crate::OptimError::NanFitness`]).
    fn evaluate(
        &self,
        worker: &mut Self::Worker,
        x: &[f64],
        ctx: EvalContext,
    ) -> Result<f64, Self::Error>;

    /// The fitness of `x` and auxiliary figures of the evaluation (e.g. the mean pitch and roll
    /// behind a locomotion fitness), averaged per iteration into
    /// [`crate::IterationStats::aux_mean`] and checkpointed with it. Every evaluation of a run
    /// returns the same number of figures. Default: [`Problem::evaluate`] with none.
    fn evaluate_aux(
        &self,
        worker: &mut Self::Worker,
        x: &[f64],
        ctx: EvalContext,
    ) -> Result<(f64, Vec<f64>), Self::Error> {
        self.evaluate(worker, x, ctx).map(|f| (f, Vec::new()))
    }
}

/// A [`Problem`] made of a plain closure `Fn(&[f64]) -> f64` (benchmark functions, tests).
pub struct FnProblem<F> {
    f: F,
}

impl<F: Fn(&[f64]) -> f64 + Sync> FnProblem<F> {
    /// Wraps `f`.
    pub fn new(f: F) -> Self {
        FnProblem { f }
    }
}

impl<F: Fn(&[f64]) -> f64 + Sync> Problem for FnProblem<F> {
    type Worker = ();
    type Error = std::convert::Infallible;

    fn make_worker(&self, _index: usize) -> Result<(), Self::Error> {
        Ok(())
    }

    fn evaluate(&self, _worker: &mut (), x: &[f64], _ctx: EvalContext) -> Result<f64, Self::Error> {
        Ok((self.f)(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn context_seeds_differ_by_every_index() {
        let base = EvalContext {
            seed: 1,
            iteration: 2,
            particle: 3,
        };
        let s = base.seed_for(0);
        assert_eq!(s, base.seed_for(0));
        assert_ne!(s, base.seed_for(1));
        assert_ne!(
            s,
            EvalContext {
                particle: 4,
                ..base
            }
            .seed_for(0)
        );
        assert_ne!(
            s,
            EvalContext {
                iteration: 3,
                ..base
            }
            .seed_for(0)
        );
        assert_ne!(s, EvalContext { seed: 2, ..base }.seed_for(0));
    }
}
