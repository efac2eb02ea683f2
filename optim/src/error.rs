//! The one error type of the crate.

use std::path::PathBuf;

/// A boxed error from a problem or an observer.
pub type BoxError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// Everything that can stop a PSO run. Each message names the thing and the fix.
#[derive(Debug, thiserror::Error)]
pub enum OptimError {
    /// A configuration or search-space value is out of its domain.
    #[error("invalid PSO setting `{field}`: {reason}")]
    InvalidConfig {
        /// The setting's name, as in [`crate::PsoConfig`] or [`crate::SearchSpace`].
        field: &'static str,
        /// What is wrong and what would be accepted.
        reason: String,
    },
    /// [`crate::Problem::make_worker`] failed.
    #[error("could not create evaluation worker {worker}: {source}")]
    WorkerStart {
        /// Worker index.
        worker: usize,
        /// The problem's error.
        source: BoxError,
    },
    /// [`crate::Problem::evaluate`] returned an error (a broken worker, not a bad particle:
    /// a problem scores a failed episode itself and returns `Ok`).
    #[error("evaluation of particle {particle} at iteration {iteration} failed: {source}")]
    Evaluation {
        /// Iteration (0 = the initial swarm).
        iteration: usize,
        /// Particle index.
        particle: usize,
        /// The problem's error.
        source: BoxError,
    },
    /// A worker thread panicked while creating its worker or evaluating a particle.
    #[error("evaluation worker {worker} panicked{}: {message}", at_particle(*.iteration, *.particle))]
    WorkerPanic {
        /// Worker index.
        worker: usize,
        /// Iteration being evaluated, if the panic happened in `evaluate`.
        iteration: Option<usize>,
        /// Particle being evaluated, if the panic happened in `evaluate`.
        particle: Option<usize>,
        /// The panic payload, when it is a string.
        message: String,
    },
    /// The problem returned NaN, which has no place in an ordering of fitness values.
    #[error(
        "the problem returned NaN for particle {particle} at iteration {iteration}; \
         Problem::evaluate must map a failed evaluation to a worst score (e.g. 0 when maximizing a distance)"
    )]
    NanFitness {
        /// Iteration.
        iteration: usize,
        /// Particle index.
        particle: usize,
    },
    /// A checkpoint file could not be read.
    #[error("cannot read checkpoint {}: {source}; check the path (a run directory keeps it as `checkpoint.json`)", path.display())]
    CheckpointRead {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A checkpoint file is not a valid checkpoint of this crate.
    #[error("checkpoint {} is corrupt or not a PSO checkpoint: {reason}; restore it from a backup, or delete it and start a new run", path.display())]
    CheckpointCorrupt {
        /// The file.
        path: PathBuf,
        /// What was wrong with it.
        reason: String,
    },
    /// A checkpoint was written by a run with another configuration.
    #[error("checkpoint {} was written by a different run: {difference}; resume with the configuration that wrote it, or start a new run in another directory", path.display())]
    CheckpointMismatch {
        /// The file.
        path: PathBuf,
        /// The first setting that differs, with both values.
        difference: String,
    },
    /// A checkpoint could not be written.
    #[error("cannot write checkpoint {}: {source}; check that its directory exists and is writable", path.display())]
    CheckpointWrite {
        /// The file.
        path: PathBuf,
        /// The I/O or serialization error.
        source: std::io::Error,
    },
    /// An [`crate::Executor`] other than the built-in threads failed (a remote process died or
    /// refused the work); its message names the process and the fix.
    #[error("{source}")]
    Executor {
        /// The executor's error.
        source: BoxError,
    },
    /// An observer returned an error (e.g. its CSV file could not be written).
    #[error("observer failed{}: {source}", iteration.map(|i| format!(" after iteration {i}")).unwrap_or_default())]
    Observer {
        /// The iteration just finished, if any.
        iteration: Option<usize>,
        /// The observer's error.
        source: BoxError,
    },
}

fn at_particle(iteration: Option<usize>, particle: Option<usize>) -> String {
    match (iteration, particle) {
        (Some(i), Some(p)) => format!(" evaluating particle {p} at iteration {i}"),
        _ => " while creating its worker".to_string(),
    }
}

/// A panic's message, when its payload is a string (what `panic!` with a message gives).
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".to_string()
    }
}
