//! The checkpoint of a [`crate::Driver`] run: any [`Optimizer`]'s whole state as JSON, written
//! atomically, checked on load against the run that resumes from it. (The [`crate::Solver`]
//! keeps writing its own [`crate::Checkpoint`].)

use std::fs;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::checkpoint::write_atomically;
use crate::error::PsoError;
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
    pub fn save(path: &Path, problem: &str, optimizer: &O) -> Result<(), PsoError> {
        let write_err = |source| PsoError::CheckpointWrite {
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
        write_atomically(path, &json)
    }

    /// Reads a checkpoint and checks its header, its optimizer kind (`kind`) and the shape of
    /// the state; a problem names the file and the fix.
    pub fn load(path: &Path, kind: &str) -> Result<Self, PsoError> {
        let bytes = fs::read(path).map_err(|source| PsoError::CheckpointRead {
            path: path.to_path_buf(),
            source,
        })?;
        let corrupt = |reason: String| PsoError::CheckpointCorrupt {
            path: path.to_path_buf(),
            reason,
        };
        #[derive(Deserialize)]
        struct Header {
            format: Option<String>,
            version: Option<u32>,
            kind: Option<String>,
        }
        let header: Header =
            serde_json::from_slice(&bytes).map_err(|e| corrupt(format!("invalid JSON ({e})")))?;
        if header.format.as_deref() != Some(STATE_FORMAT) {
            return Err(corrupt(format!(
                "its `format` is {:?}, expected \"{STATE_FORMAT}\"",
                header.format
            )));
        }
        if header.version != Some(STATE_VERSION) {
            return Err(corrupt(format!(
                "its `version` is {:?}; this program reads version {STATE_VERSION}",
                header.version
            )));
        }
        if header.kind.as_deref() != Some(kind) {
            return Err(PsoError::CheckpointMismatch {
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
    pub fn check_matches(&self, path: &Path, problem: &str, now: &O) -> Result<(), PsoError> {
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
            Some(difference) => Err(PsoError::CheckpointMismatch {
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
