//! Deterministic, checkpointable optimizers behind one ask-tell interface: the noise-resistant
//! Particle Swarm Optimization, Augmented Random Search and sep-CMA-ES.
//!
//! The problem is separated from the optimizer: a [`Problem`] evaluates one position with a
//! per-thread [`Problem::Worker`] (an FMU instance, a physics world, ...). An [`Optimizer`]
//! asks for a batch of positions and is told their fitness; the [`Driver`] (or, for the PSO,
//! the [`Solver`]) owns the worker threads, the checkpoints and the [`Observer`]s, and hands
//! every batch to an [`Executor`] (threads, or the orchestrator's MPI layer).
//!
//! The PSO is the constriction PSO of Clerc and Kennedy, as used by the lab framework the
//! paper was run with: `v <- chi (v + c1 r1 (p - x) + c2 r2 (l - x))`, `x <- x + v`, with
//! chi = 0.729, c1 = c2 = 2.05, a global-best (or ring) attractor `l`, reflecting bounds and no
//! velocity clamp.
//!
//! [`Ars`] (Mania, Guy and Recht 2018, V2-t) and [`SepCma`] (Ros and Hansen 2008, with the
//! uncertainty handling of Hansen et al. 2009) are described in their modules.
//!
//! Guarantees, for every optimizer:
//! - a run is a function of its configuration (seed included), its [`SearchSpace`] and the
//!   problem: the number of worker threads never changes a single bit of the result;
//! - every iteration can write a checkpoint ([`Checkpoint`] from the [`Solver`],
//!   [`StateCheckpoint`] from the [`Driver`]); resuming from it gives bit-identically the
//!   result of the uninterrupted run;
//! - a stop flag ends the run cleanly after the current iteration's checkpoint.
//!
//! Table of contents:
//! - [`config`] — [`PsoConfig`], [`Direction`], [`Boundary`], [`Topology`], [`SearchSpace`];
//! - [`problem`] — the [`Problem`] trait, [`EvalContext`], the closure adaptor [`FnProblem`];
//! - [`optimizer`] — the ask-tell interface: [`Optimizer`], [`Ask`] (blocks of positions; the
//!   same index in two blocks = the same evaluation context, for paired evaluations);
//! - [`driver`] — [`Driver`]: any optimizer on threads or an executor, with checkpoints
//!   ([`StateCheckpoint`], in [`state_checkpoint`]), stop flag and observers;
//! - [`particle_swarm`] — the PSO as an optimizer, [`Pso`];
//! - [`ars`] — Augmented Random Search, [`Ars`], [`ArsConfig`];
//! - [`sep_cma`] — sep-CMA-ES with uncertainty handling, [`SepCma`], [`SepCmaConfig`];
//! - [`solver`] — the PSO's first interface, [`Solver`] (`run`, `resume`, and `run_on`/`resume_on`
//!   an executor): a [`Driver`] of the [`Pso`] that writes [`Checkpoint`]s; [`RunResult`],
//!   [`RunStatus`];
//! - [`search`] — [`Search`]: the [`Solver`] and every [`Driver`] set up and run alike;
//! - [`executor`] — the seam every optimizer hands its batches to: [`Executor`], [`Batch`],
//!   [`Evaluated`]; worker threads ([`with_threads`], [`Threads`]) are the built-in one;
//! - [`swarm`] — [`SwarmState`] and the update rules (velocity, reflection, bests);
//! - [`checkpoint`] — [`Checkpoint`], [`RunFingerprint`], atomic save and checked load;
//! - [`observer`] — [`Observer`], [`IterationStats`], [`Progress`], [`LogObserver`];
//! - [`seed`] — how every random stream is derived from the run seed;
//! - [`benchmarks`] — Sphere, Rastrigin, Rosenbrock, Ackley test functions;
//! - [`error`] — [`OptimError`].

#![warn(missing_docs)]

pub mod ars;
pub mod benchmarks;
pub mod checkpoint;
pub mod config;
pub mod driver;
pub mod error;
pub mod executor;
mod json_f64;
pub mod observer;
pub mod optimizer;
pub mod particle_swarm;
mod pool;
pub mod problem;
pub mod search;
pub mod seed;
pub mod sep_cma;
pub mod solver;
pub mod state_checkpoint;
pub mod swarm;

pub use ars::{Ars, ArsConfig};
pub use checkpoint::{Checkpoint, RunFingerprint};
pub use config::{Boundary, Direction, PsoConfig, SearchSpace, Topology};
pub use driver::Driver;
pub use error::{BoxError, OptimError};
pub use executor::{Batch, Evaluated, Executor};
pub use observer::{IterationStats, LogObserver, Observer, Progress, RunStart};
pub use optimizer::{Ask, Optimizer};
pub use particle_swarm::Pso;
pub use pool::{with_threads, Threads};
pub use problem::{EvalContext, FnProblem, Problem};
pub use search::Search;
pub use sep_cma::{SepCma, SepCmaConfig};
pub use solver::{RunResult, RunStatus, Solver};
pub use state_checkpoint::StateCheckpoint;
pub use swarm::SwarmState;
