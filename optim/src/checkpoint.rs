//! Checkpoints: the full state of a run after an iteration, as JSON, written atomically and
//! checked on load against the run that wants to resume from it. The previous checkpoint is
//! kept beside the newest (`<name>.prev`), so a newest one torn by a crash or damaged on disk
//! costs one iteration, not the run.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::config::{Boundary, Direction, PsoConfig, SearchSpace, Topology};
use crate::error::OptimError;
use crate::swarm::SwarmState;

/// The `format` field of every checkpoint.
pub const FORMAT: &str = "pso-checkpoint";
/// The layout version; bumped whenever a field changes meaning.
pub const VERSION: u32 = 1;

/// Everything that makes two runs the same run. `iterations` and `workers` are left out on
/// purpose: more iterations continue a run, and the thread count never changes a result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunFingerprint {
    /// Swarm size.
    pub particles: usize,
    /// Search-space dimension.
    pub dimension: usize,
    /// Constriction factor.
    pub chi: f64,
    /// Cognitive coefficient.
    pub c1: f64,
    /// Social coefficient.
    pub c2: f64,
    /// Topology.
    pub topology: Topology,
    /// Boundary handling.
    pub boundary: Boundary,
    /// Direction.
    pub direction: Direction,
    /// Run seed.
    pub seed: u64,
    /// Noise-resistant re-evaluation of the personal bests.
    #[serde(default)]
    pub reevaluate_bests: bool,
    /// Search space (bounds and init range).
    pub space: SearchSpace,
    /// The caller's description of its problem (e.g. experiment and sensor), compared verbatim;
    /// see [`crate::Solver::with_problem_tag`].
    pub problem: String,
}

impl RunFingerprint {
    /// The fingerprint of a run.
    pub fn new(config: &PsoConfig, space: &SearchSpace, problem: &str) -> Self {
        RunFingerprint {
            particles: config.particles,
            dimension: space.dimension(),
            chi: config.chi,
            c1: config.c1,
            c2: config.c2,
            topology: config.topology,
            boundary: config.boundary,
            direction: config.direction,
            seed: config.seed,
            reevaluate_bests: config.reevaluate_bests,
            space: space.clone(),
            problem: problem.to_string(),
        }
    }

    /// The first setting that differs, as "`name` is A in the checkpoint but B now".
    pub fn difference(&self, now: &RunFingerprint) -> Option<String> {
        fn show<T: std::fmt::Debug + PartialEq>(name: &str, a: &T, b: &T) -> Option<String> {
            (a != b).then(|| format!("`{name}` is {a:?} in the checkpoint but {b:?} in this run"))
        }
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let space_diff = |name: &str, a: &[f64], b: &[f64]| {
            (bits(a) != bits(b))
                .then(|| format!("`{name}` differs between the checkpoint and this run"))
        };
        show("dimension", &self.dimension, &now.dimension)
            .or_else(|| show("particles", &self.particles, &now.particles))
            .or_else(|| show("seed", &self.seed, &now.seed))
            .or_else(|| {
                show(
                    "reevaluate_bests",
                    &self.reevaluate_bests,
                    &now.reevaluate_bests,
                )
            })
            .or_else(|| show("direction", &self.direction, &now.direction))
            .or_else(|| show("topology", &self.topology, &now.topology))
            .or_else(|| show("boundary", &self.boundary, &now.boundary))
            .or_else(|| float_diff("chi", self.chi, now.chi))
            .or_else(|| float_diff("c1", self.c1, now.c1))
            .or_else(|| float_diff("c2", self.c2, now.c2))
            .or_else(|| space_diff("lower bounds", self.space.lower(), now.space.lower()))
            .or_else(|| space_diff("upper bounds", self.space.upper(), now.space.upper()))
            .or_else(|| {
                space_diff(
                    "init range (lower)",
                    self.space.init_lower(),
                    now.space.init_lower(),
                )
            })
            .or_else(|| {
                space_diff(
                    "init range (upper)",
                    self.space.init_upper(),
                    now.space.init_upper(),
                )
            })
            .or_else(|| show("problem", &self.problem, &now.problem))
    }
}

/// Floats are compared bit for bit: a checkpoint reads back exactly what was written.
fn float_diff(name: &str, a: f64, b: f64) -> Option<String> {
    (a.to_bits() != b.to_bits())
        .then(|| format!("`{name}` is {a} in the checkpoint but {b} in this run"))
}

/// A run's state after an iteration, with the fingerprint of the run that wrote it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`] for files this version writes.
    pub version: u32,
    /// The run that wrote it.
    pub fingerprint: RunFingerprint,
    /// The swarm.
    pub state: SwarmState,
}

impl Checkpoint {
    /// Wraps a state.
    pub fn new(fingerprint: RunFingerprint, state: SwarmState) -> Self {
        Checkpoint {
            format: FORMAT.to_string(),
            version: VERSION,
            fingerprint,
            state,
        }
    }

    /// Writes the checkpoint to `path` atomically: to `<path>.tmp` in the same directory,
    /// flushed to disk, then renamed over `path`, after the checkpoint there was renamed to
    /// `<path>.prev` ([`previous_path`]). A crash at any moment leaves the old or the new
    /// checkpoint whole, never half of one; a file damaged later still leaves the other.
    pub fn save(&self, path: &Path) -> Result<(), OptimError> {
        let write_err = |source| OptimError::CheckpointWrite {
            path: path.to_path_buf(),
            source,
        };
        let json = serde_json::to_vec(self).map_err(|e| write_err(std::io::Error::other(e)))?;
        write_checksummed(path, &json)
    }

    /// Reads and checks the checkpoint at `path` ([`Self::load_file`]); if it is missing,
    /// truncated or corrupt and the previous one (`<path>.prev`) is sound, logs a warning
    /// naming the bad file and returns the previous one (the run then repeats one iteration,
    /// which gives the same result: runs are deterministic). Otherwise the error names `path`.
    pub fn load(path: &Path) -> Result<Self, OptimError> {
        load_or_previous(path, Self::load_file)
    }

    /// Reads and checks one checkpoint file (format, version, shape of the state); a problem
    /// names the file and the fix.
    pub fn load_file(path: &Path) -> Result<Self, OptimError> {
        let bytes = read_checked(path, FORMAT, VERSION)?;
        let corrupt = |reason: String| OptimError::CheckpointCorrupt {
            path: path.to_path_buf(),
            reason,
        };
        let cp: Checkpoint = serde_json::from_slice(&bytes).map_err(|e| corrupt(format!("{e}")))?;
        if cp.fingerprint.dimension != cp.fingerprint.space.dimension() {
            return Err(corrupt(
                "its dimension disagrees with its search space".into(),
            ));
        }
        cp.state
            .check_shape(cp.fingerprint.particles, &cp.fingerprint.space)
            .map_err(corrupt)?;
        Ok(cp)
    }

    /// Checks that this checkpoint was written by the run `now` describes.
    pub fn check_matches(&self, path: &Path, now: &RunFingerprint) -> Result<(), OptimError> {
        match self.fingerprint.difference(now) {
            None => Ok(()),
            Some(difference) => Err(OptimError::CheckpointMismatch {
                path: path.to_path_buf(),
                difference,
            }),
        }
    }
}

/// Loads the checkpoint at `path` with `load`; if that fails and the previous one
/// (`<path>.prev`) loads, warns naming the bad file and returns the previous one; else the
/// newest's error (both checkpoint kinds resume this way).
pub(crate) fn load_or_previous<T>(
    path: &Path,
    load: impl Fn(&Path) -> Result<T, OptimError>,
) -> Result<T, OptimError> {
    let newest = match load(path) {
        Ok(cp) => return Ok(cp),
        Err(e) => e,
    };
    let prev = previous_path(path);
    if !prev.exists() {
        return Err(newest);
    }
    match load(&prev) {
        Ok(cp) => {
            log::warn!(
                "{newest}; resuming from the previous checkpoint {} instead (one iteration is repeated)",
                prev.display()
            );
            Ok(cp)
        }
        Err(_) => Err(newest),
    }
}

/// The JSON of the checkpoint file at `path`, its checksum (if any) verified and its header
/// checked to name `format` at `version`, read first so that a file of another kind or version
/// says so instead of failing on some missing field.
pub(crate) fn read_checked(path: &Path, format: &str, version: u32) -> Result<Vec<u8>, OptimError> {
    let bytes = fs::read(path).map_err(|source| OptimError::CheckpointRead {
        path: path.to_path_buf(),
        source,
    })?;
    let corrupt = |reason: String| OptimError::CheckpointCorrupt {
        path: path.to_path_buf(),
        reason,
    };
    let json = verify_checksum(&bytes).map_err(corrupt)?.into_owned();
    #[derive(Deserialize)]
    struct Header {
        format: Option<String>,
        version: Option<u32>,
    }
    let header: Header =
        serde_json::from_slice(&json).map_err(|e| corrupt(format!("invalid JSON ({e})")))?;
    if header.format.as_deref() != Some(format) {
        return Err(corrupt(format!(
            "its `format` is {:?}, expected \"{format}\"",
            header.format
        )));
    }
    if header.version != Some(version) {
        return Err(corrupt(format!(
            "its `version` is {:?}; this program reads version {version}",
            header.version
        )));
    }
    Ok(json)
}

/// Writes a checkpoint's `json` to `path` with its checksum ([`write_atomically`]).
pub(crate) fn write_checksummed(path: &Path, json: &[u8]) -> Result<(), OptimError> {
    write_atomically(path, &with_checksum(json))
}

/// Writes `bytes` to `path` atomically, keeping the file it replaces as `<path>.prev`: to
/// `<path>.tmp` in the same directory, flushed to disk, the old file renamed aside, the new one
/// renamed into place, the directory flushed (both checkpoint kinds write this way).
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), OptimError> {
    let write_err = |source| OptimError::CheckpointWrite {
        path: path.to_path_buf(),
        source,
    };
    let tmp = sibling(path, ".tmp");
    let mut file = fs::File::create(&tmp).map_err(write_err)?;
    file.write_all(bytes).map_err(write_err)?;
    file.sync_all().map_err(write_err)?;
    drop(file);
    if path.exists() {
        fs::rename(path, previous_path(path)).map_err(write_err)?;
    }
    fs::rename(&tmp, path).map_err(write_err)?;
    // The renames are durable once the directory is (Linux: fsync of the directory).
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        if let Ok(d) = fs::File::open(dir) {
            let _ = d.sync_all();
        }
    }
    Ok(())
}

/// Where [`Checkpoint::save`] keeps the checkpoint before the newest: `<path>.prev`.
pub fn previous_path(path: &Path) -> PathBuf {
    sibling(path, ".prev")
}

/// `path` with `suffix` appended to its file name.
fn sibling(path: &Path, suffix: &str) -> PathBuf {
    let mut name = path
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_else(|| "checkpoint".into());
    name.push(suffix);
    path.with_file_name(name)
}

/// The start of a checksummed checkpoint: `{"crc32":"` 8 hex digits `",` then the rest of the
/// checkpoint's JSON object. The file stays JSON (readers ignore the extra field), and files
/// without it (written before checksums) still load.
const CHECKSUM_KEY: &[u8] = br#"{"crc32":""#;
const CHECKSUM_LEN: usize = CHECKSUM_KEY.len() + 8 + 2;

/// `json` (an object) with the CRC-32 of its own bytes as its first field.
fn with_checksum(json: &[u8]) -> Vec<u8> {
    let mut out = format!(r#"{{"crc32":"{:08x}","#, crc32fast::hash(json)).into_bytes();
    out.extend_from_slice(&json[1..]);
    out
}

/// The checkpoint's own JSON from a file's bytes, its checksum (if it has one) verified: a
/// flipped or lost byte anywhere is caught, not only where it breaks the JSON.
fn verify_checksum(bytes: &[u8]) -> Result<std::borrow::Cow<'_, [u8]>, String> {
    if !bytes.starts_with(CHECKSUM_KEY) {
        return Ok(bytes.into());
    }
    let tail = bytes.get(CHECKSUM_KEY.len()..CHECKSUM_LEN);
    let written = tail
        .filter(|t| t.ends_with(b"\",") && t.len() == 10)
        .and_then(|t| std::str::from_utf8(&t[..8]).ok())
        .and_then(|h| u32::from_str_radix(h, 16).ok())
        .ok_or("its `crc32` field is malformed")?;
    let mut json = b"{".to_vec();
    json.extend_from_slice(&bytes[CHECKSUM_LEN..]);
    let actual = crc32fast::hash(&json);
    if actual != written {
        return Err(format!(
            "its checksum does not match its contents (crc32 {actual:08x}, written {written:08x}): the file was truncated or damaged"
        ));
    }
    Ok(json.into())
}
