//! Beyond one process: job lists and training runs spread over MPI ranks x threads.
//!
//! Rank 0 runs the command and owns the swarm, the run directory, the checkpoint and the
//! progress display; its [`Dispatcher`] (passed to the command as [`experiments::Pool::Dispatch`]) hands
//! out work items one at a time to its own threads and to the other ranks, and puts their
//! outcomes back by index, so the answer never depends on the number of ranks or threads.
//!
//! - [`work`] — the work items ([`Work`]: a particle, an episode), their [`Outcome`]s, and the
//!   one way any rank runs them ([`WorkRunner`]);
//! - [`dispatch`] — rank 0's queue, its threads, dynamic or static [`Schedule`];
//! - [`bench`] — `orchestrate bench --mpi`: evaluations/s, overhead, efficiency of the schedules;
//! - [`launcher`] — what an MPI launcher tells its processes (in every build: one without the
//!   `mpi` feature refuses to run as one of several copies);
//! - [`model`] — a campaign's wall time on a cluster, from measured costs;
//! - `identity` (feature `mpi`) — the build, FMU and configuration every rank must share;
//! - `mpi` (feature `mpi`) — the start-up handshake, rank 0's message pump, the other ranks'
//!   serve loop (rsmpi over the system's MPI).

#![warn(missing_docs)]

pub mod bench;
pub mod dispatch;
#[cfg(feature = "mpi")]
pub mod identity;
pub mod launcher;
pub mod model;
#[cfg(feature = "mpi")]
pub mod mpi;
pub mod work;

pub use dispatch::{Dispatcher, RankSlots, Schedule};
pub use work::{ConfigId, Outcome, Work, WorkRunner};
