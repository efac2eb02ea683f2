//! The checkpoint of a [`crate::Driver`] run: any [`Optimizer`]'s whole state as JSON, written
//! atomically, checked on load against the run that resumes from it. (The [`crate::Solver`]
//! keeps writing its own [`crate::Checkpoint`].)

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::checkpoint::{load_or_previous, read_checked, write_checksummed};
use crate::error::OptimError;
use crate::optimizer::Optimizer;

/// The `format` field of every optimizer checkpoint.
pub const STATE_FORMAT: &str = "optimizer-checkpoint";
/// The layout version; bumped whenever a field changes meaning.
pub const STATE_VERSION: u32 = 1;

/// An optimizer's state after an iteration, with what identifies the run that wrote it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StateCheckpoint<O> {
    /// Always [`STATE_FORMAT`].
    pub format: String,
    /// Always [`STATE_VERSION`] for files this version writes.
    pub version: u32,
    /// [`Optimizer::kind`] of the optimizer that wrote it.
    pub kind: String,
    /// The caller's description of its problem ([`crate::Driver::with_problem_tag`]).
    pub problem: String,
    /// The optimizer, settings and state.
    pub optimizer: O,
}

/// What [`StateCheckpoint::save`] writes, borrowing the optimizer.
#[derive(Serialize)]
struct Borrowed<'a, O> {
    format: &'a str,
    version: u32,
    kind: &'a str,
    problem: &'a str,
    optimizer: &'a O,
}

impl<O: Optimizer> StateCheckpoint<O> {
    /// Writes `optimizer`'s checkpoint to `path` atomically: to `<path>.tmp` in the same
    /// directory, flushed to disk, then renamed over `path`, so a crash leaves either the old
    /// or the new checkpoint.
    pub fn save(path: &Path, problem: &str, optimizer: &O) -> Result<(), OptimError> {
        let write_err = |source| OptimError::CheckpointWrite {
            path: path.to_path_buf(),
            source,
        };
        let out = Borrowed {
            format: STATE_FORMAT,
            version: STATE_VERSION,
            kind: optimizer.kind(),
            problem,
            optimizer,
        };
        let json = serde_json::to_vec(&out).map_err(|e| write_err(std::io::Error::other(e)))?;
        write_checksummed(path, &json)
    }

    /// Reads a checkpoint and checks its header, its optimizer kind (`kind`) and the shape of
    /// the state; a problem names the file and the fix. A missing, truncated or damaged newest
    /// checkpoint gives way to the previous one (`<path>.prev`) with a warning, as for the
    /// swarm's own checkpoint.
    pub fn load(path: &Path, kind: &str) -> Result<Self, OptimError> {
        load_or_previous(path, |p| Self::load_file(p, kind))
    }

    /// [`Self::load`] of one file, without the fallback.
    pub fn load_file(path: &Path, kind: &str) -> Result<Self, OptimError> {
        let bytes = read_checked(path, STATE_FORMAT, STATE_VERSION)?;
        let corrupt = |reason: String| OptimError::CheckpointCorrupt {
            path: path.to_path_buf(),
            reason,
        };
        #[derive(Deserialize)]
        struct Header {
            kind: Option<String>,
        }
        let header: Header =
            serde_json::from_slice(&bytes).map_err(|e| corrupt(format!("invalid JSON ({e})")))?;
        if header.kind.as_deref() != Some(kind) {
            return Err(OptimError::CheckpointMismatch {
                path: path.to_path_buf(),
                difference: format!(
                    "it holds a {:?} optimizer, this run uses {kind:?}",
                    header.kind
                ),
            });
        }
        let cp: Self = serde_json::from_slice(&bytes).map_err(|e| corrupt(format!("{e}")))?;
        cp.optimizer.check().map_err(corrupt)?;
        Ok(cp)
    }

    /// Checks that this checkpoint was written by the run of `problem` with `now`'s settings.
    pub fn check_matches(&self, path: &Path, problem: &str, now: &O) -> Result<(), OptimError> {
        let difference =
            first_difference("", &self.optimizer.settings(), &now.settings()).or_else(|| {
                (self.problem != problem).then(|| {
                    format!(
                        "`problem` is {:?} in the checkpoint but {problem:?} in this run",
                        self.problem
                    )
                })
            });
        match difference {
            None => Ok(()),
            Some(difference) => Err(OptimError::CheckpointMismatch {
                path: path.to_path_buf(),
                difference,
            }),
        }
    }
}

/// The first setting that differs between `saved` and `now`, as "`path` is A in the checkpoint
/// but B in this run" (long values are only named).
fn first_difference(
    path: &str,
    saved: &serde_json::Value,
    now: &serde_json::Value,
) -> Option<String> {
    use serde_json::Value;
    match (saved, now) {
        (Value::Object(a), Value::Object(b)) => b.iter().find_map(|(key, bv)| {
            let name = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            match a.get(key) {
                Some(av) => first_difference(&name, av, bv),
                None => Some(format!("`{name}` is missing from the checkpoint")),
            }
        }),
        _ if saved == now => None,
        _ => {
            let (a, b) = (saved.to_string(), now.to_string());
            Some(if a.len() + b.len() > 80 {
                format!("`{path}` differs between the checkpoint and this run")
            } else {
                format!("`{path}` is {a} in the checkpoint but {b} in this run")
            })
        }
    }
}
