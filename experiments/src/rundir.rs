//! The run directory: everything a training run leaves behind, in one place.
//!
//! ```text
//! RUN_DIR/
//!   config.toml       the resolved configuration (what `--resume RUN_DIR` reads back)
//!   checkpoint.json   the swarm after the last finished iteration (`optim` crate format)
//!   history.csv       iteration,min,mean,max,best_so_far,evaluations, then the particles'
//!                     mean |pitch|, |roll|, success share and distance
//!   best_history.json the global best after every iteration where it changed
//!   best_params.json  the chosen controller: the best validation candidate (or the PSO's best)
//!   pso_best_params.json the PSO's best-so-far, before validation
//!   validation.csv    the candidates and their validation scores
//!   fitness.svg       min/mean/max fitness per iteration (paper Fig. 7 / 11)
//!   summary.txt       a short human-readable summary
//! ```
//!
//! A [`RunDir`] holds an exclusive lock on the directory (`flock` on the directory itself, no
//! file of its own) while it lives, so a second process cannot write into a running run, e.g.
//! a `--resume` started while the first process is still finishing its iteration after Ctrl-C.
//! The lock goes with the process, however it ends (kill -9 included).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{SystemTime, UNIX_EPOCH};

use serde::Serialize;

use crate::config::{ConfigError, RunConfig};

/// The command line that continues the run in `path` from its checkpoint (what a stopped
/// run's `summary.txt` says, and the refusal to start a run over another).
pub fn resume_command(path: &Path) -> String {
    format!("orchestrate --pso --resume {}", path.display())
}

/// Why a run directory could not be used.
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    /// `--out` points at a directory that already holds a run.
    #[error("{} already holds a run (it has a checkpoint); continue it with `{}`, or choose another --out", path.display(), resume_command(path))]
    AlreadyARun {
        /// The directory.
        path: PathBuf,
    },
    /// `--out` points at a non-empty directory or a file.
    #[error("{} exists and is not an empty directory; choose another --out (a new run needs a fresh directory)", path.display())]
    NotEmpty {
        /// The path.
        path: PathBuf,
    },
    /// `--resume` points at something that is not a run directory.
    #[error("{} is not a run directory: {} is missing; give the directory a previous `orchestrate --pso` wrote into", path.display(), missing)]
    NotARun {
        /// The directory.
        path: PathBuf,
        /// The missing file.
        missing: &'static str,
    },
    /// Another process holds the directory (a run, or a resume of it, is still going).
    #[error("{} is in use by another process (a run or a resume of it is still going, or still stopping after its iteration's checkpoint); wait until it has ended, then run the command again", path.display())]
    InUse {
        /// The directory.
        path: PathBuf,
    },
    /// The run directory could not be opened to lock it.
    #[error("cannot open the run directory {} to lock it: {source}; check that it exists and that this user may read it", path.display())]
    Open {
        /// The directory.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The resolved configuration of a run directory is unreadable.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A file could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

/// A run directory, locked against other processes while this value or a clone of it lives
/// (module documentation).
#[derive(Clone, Debug)]
pub struct RunDir {
    root: PathBuf,
    /// The directory opened and locked; the lock is released when the last clone drops.
    _lock: Option<Arc<fs::File>>,
}

impl RunDir {
    /// The resolved configuration.
    pub const CONFIG: &'static str = "config.toml";
    /// The PSO checkpoint.
    pub const CHECKPOINT: &'static str = "checkpoint.json";
    /// The per-iteration statistics.
    pub const HISTORY: &'static str = "history.csv";
    /// The best parameters.
    pub const BEST_PARAMS: &'static str = "best_params.json";
    /// The fitness plot.
    pub const PLOT: &'static str = "fitness.svg";
    /// The summary.
    pub const SUMMARY: &'static str = "summary.txt";
    /// The global best after every iteration where it changed (`validation::BestArchive`).
    pub const BEST_HISTORY: &'static str = "best_history.json";
    /// The PSO's own best (before validation).
    pub const PSO_BEST_PARAMS: &'static str = "pso_best_params.json";
    /// The validation step's candidates and scores.
    pub const VALIDATION: &'static str = "validation.csv";

    /// Creates the directory of a new run (it may exist if empty).
    pub fn create(path: &Path) -> Result<Self, RunDirError> {
        if path.join(Self::CHECKPOINT).exists() {
            return Err(RunDirError::AlreadyARun {
                path: path.to_path_buf(),
            });
        }
        if path.exists() {
            let empty = fs::read_dir(path)
                .map(|mut d| d.next().is_none())
                .unwrap_or(false);
            if !empty {
                return Err(RunDirError::NotEmpty {
                    path: path.to_path_buf(),
                });
            }
        }
        fs::create_dir_all(path).map_err(|source| RunDirError::Write {
            path: path.to_path_buf(),
            source,
        })?;
        Self::locked(path)
    }

    /// Opens the directory of a run to resume, and reads its resolved configuration.
    pub fn open_for_resume(path: &Path) -> Result<(Self, RunConfig), RunDirError> {
        for missing in [Self::CONFIG, Self::CHECKPOINT] {
            if !path.join(missing).is_file() {
                return Err(RunDirError::NotARun {
                    path: path.to_path_buf(),
                    missing,
                });
            }
        }
        let dir = Self::locked(path)?;
        let config = RunConfig::from_resolved_file(&dir.file(Self::CONFIG))?;
        Ok((dir, config))
    }

    /// The directory at `path`, locked (refused if another process holds it). Where the file
    /// system cannot lock, the run goes on unlocked, with a warning.
    fn locked(path: &Path) -> Result<Self, RunDirError> {
        let handle = fs::File::open(path).map_err(|source| RunDirError::Open {
            path: path.to_path_buf(),
            source,
        })?;
        let lock = match handle.try_lock() {
            Ok(()) => Some(Arc::new(handle)),
            Err(fs::TryLockError::WouldBlock) => {
                return Err(RunDirError::InUse {
                    path: path.to_path_buf(),
                })
            }
            Err(fs::TryLockError::Error(e)) => {
                log::warn!(
                    "{}: cannot lock the run directory ({e}); make sure no other process writes into it",
                    path.display()
                );
                None
            }
        };
        Ok(RunDir {
            root: path.to_path_buf(),
            _lock: lock,
        })
    }

    /// A default directory name under `parent`: `EXPERIMENT-SENSOR-sSEED-YYYYMMDD-HHMMSS` (UTC).
    pub fn default_path(parent: &Path, config: &RunConfig) -> PathBuf {
        parent.join(format!(
            "{}-{}-s{}-{}",
            serde_name(&config.experiment),
            serde_name(&config.sensor),
            config.pso.seed,
            utc_stamp(SystemTime::now())
        ))
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        &self.root
    }

    /// One of the files, e.g. `dir.file(RunDir::CHECKPOINT)`.
    pub fn file(&self, name: &str) -> PathBuf {
        self.root.join(name)
    }

    /// Writes the resolved configuration.
    pub fn write_config(&self, config: &RunConfig) -> Result<(), RunDirError> {
        self.write(Self::CONFIG, config.to_toml().as_bytes())
    }

    /// Writes `best_params.json` from any serializable value (the backend defines its content).
    pub fn write_best_params<T: Serialize + ?Sized>(&self, value: &T) -> Result<(), RunDirError> {
        let json = serde_json::to_vec_pretty(value).map_err(|e| RunDirError::Write {
            path: self.file(Self::BEST_PARAMS),
            source: std::io::Error::other(e),
        })?;
        self.write(Self::BEST_PARAMS, &json)
    }

    /// Writes the summary.
    pub fn write_summary(&self, text: &str) -> Result<(), RunDirError> {
        self.write(Self::SUMMARY, text.as_bytes())
    }

    /// Writes one file of the directory atomically.
    pub fn write(&self, name: &str, bytes: &[u8]) -> Result<(), RunDirError> {
        let path = self.file(name);
        write_atomic(&path, bytes).map_err(|source| RunDirError::Write { path, source })
    }
}

/// Writes `bytes` to `<path>.tmp`, then renames it over `path`: readers (and a crash) see the
/// old file or the new one, never a half-written one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut tmp = path.as_os_str().to_os_string();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    let mut f = fs::File::create(&tmp)?;
    f.write_all(bytes)?;
    f.sync_all()?;
    drop(f);
    fs::rename(&tmp, path)
}

/// The serde name of a unit enum value (`heightmap`, `gyro`, ...), as the config file spells it.
pub fn serde_name<T: Serialize>(value: &T) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_else(|| "run".into())
}

/// `YYYYMMDD-HHMMSS` in UTC (civil-from-days, so no date crate is needed for a file name).
pub fn utc_stamp(t: SystemTime) -> String {
    let secs = t.duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    // Howard Hinnant's days-to-civil algorithm.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}{month:02}{day:02}-{:02}{:02}{:02}",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

/// [`write_atomic`] with an error that names the file ("cannot write PATH"), as every result
/// file of a run, a test or a campaign is written.
pub fn save_file(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    use anyhow::Context;
    write_atomic(path, bytes).with_context(|| format!("cannot write {}", path.display()))
}

/// Creates `dir` and its parents, with an error that names it ("cannot create DIR").
pub fn create_dir(dir: &Path) -> anyhow::Result<()> {
    use anyhow::Context;
    fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))
}

/// Writes `value` as JSON to `path` (atomically, creating the folder).
pub fn save_json<T: Serialize>(path: &Path, value: &T) -> anyhow::Result<()> {
    if let Some(parent) = path.parent() {
        create_dir(parent)?;
    }
    save_file(path, &serde_json::to_vec(value)?)
}

/// Reads the JSON at `path`, none if there is no such file.
pub fn load_json<T: serde::de::DeserializeOwned>(path: &Path) -> anyhow::Result<Option<T>> {
    use anyhow::Context;
    match fs::read(path) {
        Ok(bytes) => Ok(Some(serde_json::from_slice(&bytes).with_context(|| {
            format!("{} is not a valid result file", path.display())
        })?)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e).with_context(|| format!("cannot read {}", path.display())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn utc_stamps() {
        assert_eq!(utc_stamp(UNIX_EPOCH), "19700101-000000");
        // 2024-02-29 12:34:56 UTC = 1709210096.
        assert_eq!(
            utc_stamp(UNIX_EPOCH + Duration::from_secs(1_709_210_096)),
            "20240229-123456"
        );
    }

    #[test]
    fn default_name_has_experiment_sensor_and_seed() {
        let cfg = RunConfig::preset(
            crate::config::Experiment::HeightMap,
            crate::config::Sensor::Camera,
        );
        let p = RunDir::default_path(Path::new("runs"), &cfg);
        let name = p.file_name().unwrap().to_str().unwrap();
        assert!(name.starts_with("heightmap-camera-s0-"), "{name}");
    }
}
