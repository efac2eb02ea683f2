//! Particle Swarm Optimization, deterministic and checkpointable.
//!
//! The problem is separated from the solver: a [`Problem`] evaluates one position with a
//! per-thread [`Problem::Worker`] (an FMU instance, a physics world, ...), and the [`Solver`]
//! owns the swarm, the worker threads, the checkpoints and the [`Observer`]s.
//!
//! The algorithm is the constriction PSO of Clerc and Kennedy, as used by the lab framework the
//! paper was run with: `v <- chi (v + c1 r1 (p - x) + c2 r2 (l - x))`, `x <- x + v`, with
//! chi = 0.729, c1 = c2 = 2.05, a global-best (or ring) attractor `l`, reflecting bounds and no
//! velocity clamp.
//!
//! Guarantees:
//! - a run is a function of its [`PsoConfig`] (seed included), its [`SearchSpace`] and the
//!   problem: the number of worker threads never changes a single bit of the result;
//! - every iteration can write a [`Checkpoint`]; resuming from it gives bit-identically the
//!   result of the uninterrupted run;
//! - a stop flag ends the run cleanly after the current iteration's checkpoint.
//!
//! Table of contents:
//! - [`config`] — [`PsoConfig`], [`Direction`], [`Boundary`], [`Topology`], [`SearchSpace`];
//! - [`problem`] — the [`Problem`] trait, [`EvalContext`], the closure adaptor [`FnProblem`];
//! - [`solver`] — [`Solver`] (`run`, `resume`, and `run_on`/`resume_on` an executor),
//!   [`RunResult`], [`RunStatus`];
//! - [`executor`] — the seam the swarm hands its batches to: [`Executor`], [`Batch`],
//!   [`Evaluated`]; worker threads ([`with_threads`], [`Threads`]) are the built-in one;
//! - [`swarm`] — [`SwarmState`] and the update rules (velocity, reflection, bests);
//! - [`checkpoint`] — [`Checkpoint`], [`RunFingerprint`], atomic save and checked load;
//! - [`observer`] — [`Observer`], [`IterationStats`], [`Progress`], [`LogObserver`];
//! - [`seed`] — how every random stream is derived from the run seed;
//! - [`benchmarks`] — Sphere, Rastrigin, Rosenbrock, Ackley test functions;
//! - [`error`] — [`PsoError`].

#![warn(missing_docs)]

pub mod benchmarks;
pub mod checkpoint;
pub mod config;
pub mod error;
pub mod executor;
mod json_f64;
pub mod observer;
mod pool;
pub mod problem;
pub mod seed;
pub mod solver;
pub mod swarm;

pub use checkpoint::{Checkpoint, RunFingerprint};
pub use config::{Boundary, Direction, PsoConfig, SearchSpace, Topology};
pub use error::{BoxError, PsoError};
pub use executor::{Batch, Evaluated, Executor};
pub use observer::{IterationStats, LogObserver, Observer, Progress, RunStart};
pub use pool::{with_threads, Threads};
pub use problem::{EvalContext, FnProblem, Problem};
pub use solver::{RunResult, RunStatus, Solver};
pub use swarm::SwarmState;
