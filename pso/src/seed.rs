//! The optimizer's random streams: the initial swarm, each iteration's `r1, r2` and each
//! evaluation's seed, keyed by (run seed, purpose, iteration[, particle, ...]) with the `seeds`
//! crate's hash and ChaCha8 streams (re-exported here), so a checkpoint needs no RNG state and
//! no number depends on which worker thread evaluated which particle.

pub use seeds::{mix, rng, unit};

/// Purpose tag of the initial swarm's stream (ASCII "pso.init").
pub(crate) const INIT: u64 = u64::from_be_bytes(*b"pso.init");
/// Purpose tag of the velocity updates' streams (ASCII "pso.move").
pub(crate) const MOVE: u64 = u64::from_be_bytes(*b"pso.move");
/// Purpose tag of the evaluations' seeds (ASCII "pso.eval").
pub(crate) const EVAL: u64 = u64::from_be_bytes(*b"pso.eval");
