//! The optimizers' random streams: the initial swarm, each iteration's `r1, r2`, ARS's
//! directions, sep-CMA-ES's samples and each evaluation's seed, keyed by (run seed, purpose,
//! iteration[, particle, ...]) with the `seeds` crate's hash and ChaCha8 streams (re-exported
//! here), so a checkpoint needs no RNG state and no number depends on which worker thread
//! evaluated which particle.

pub use seeds::{mix, normal, rng, unit};

/// Purpose tag of the initial swarm's stream (ASCII "pso.init").
pub(crate) const INIT: u64 = u64::from_be_bytes(*b"pso.init");
/// Purpose tag of the velocity updates' streams (ASCII "pso.move").
pub(crate) const MOVE: u64 = u64::from_be_bytes(*b"pso.move");
/// Purpose tag of the evaluations' seeds (ASCII "pso.eval").
pub(crate) const EVAL: u64 = u64::from_be_bytes(*b"pso.eval");
/// Purpose tag of ARS's directions (ASCII "ars.dirs").
pub(crate) const ARS: u64 = u64::from_be_bytes(*b"ars.dirs");
/// Purpose tag of sep-CMA-ES's samples (ASCII "sepcma.z").
pub(crate) const SEP_CMA: u64 = u64::from_be_bytes(*b"sepcma.z");
