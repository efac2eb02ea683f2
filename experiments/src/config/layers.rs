//! A run configuration from layers: an experiment's preset (or a resolved configuration), TOML
//! files over it (each over the ones before), single settings (the command line's flags) over
//! all of them.
//!
//! The layers are merged as TOML values, table by table, and the result is deserialized once
//! into [`RunConfig`], so every key is spelled in one place (the struct), and a typo, a key
//! misplaced or a wrong type in the file is refused with the line it is on
//! (`#[serde(deny_unknown_fields)]` on every table). The merge rules:
//! - a key the file leaves out keeps the preset's value (or the earlier files');
//! - a table in both is merged key by key, unless the file's table names its `kind` (a world
//!   or a world distribution): that is a variant of its own and replaces the preset's whole;
//! - anything else the file gives (a number, a list such as `worlds`) replaces the preset's;
//! - `fitness.beta` sets both `beta_pitch` and `beta_roll` (the paper has beta_P = beta_R);
//!   an explicit one wins;
//! - a swarm size (`pso.particles`) given over a preset without an `optimizer` chooses the PSO
//!   (the preset's optimizer may be another; see [`RunConfig::preset`]).

use std::fmt::Display;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use toml_edit::{DocumentMut, Item, Table, TableLike};

use super::{ConfigError, Experiment, OptimizerName, RunConfig, Sensor};

/// The experiment of a configuration file without one, and of no file.
pub const DEFAULT_EXPERIMENT: Experiment = Experiment::Slope;
/// The sensor of a configuration file without one, and of no file.
pub const DEFAULT_SENSOR: Sensor = Sensor::Gyro;

/// Where the layers start.
#[derive(Debug, Clone)]
enum Base {
    /// The preset of this experiment and sensor (none: the file's keys, else the defaults).
    Preset(Option<Experiment>, Option<Sensor>),
    /// A complete configuration (a resumed run's).
    Resolved(Box<RunConfig>),
}

/// The layers of a run configuration, resolved by [`ConfigLayers::resolve`] (see the module
/// documentation for the merge rules).
///
/// ```
/// use experiments::config::{ConfigLayers, Experiment};
/// let cfg = ConfigLayers::preset(Some(Experiment::Flat), None)
///     .set("pso.particles", Some(20))
///     .resolve()
///     .unwrap();
/// assert_eq!((cfg.pso.particles, cfg.pso.iterations), (20, 300));
/// ```
#[derive(Debug, Clone)]
pub struct ConfigLayers {
    base: Base,
    files: Vec<PathBuf>,
    /// Dotted key and value (or why the value cannot be TOML), in the order given.
    settings: Vec<(&'static str, Result<toml_edit::Value, String>)>,
}

/// The preset's choice a file may make (the caller's wins).
#[derive(Deserialize)]
struct PresetChoice {
    experiment: Option<Experiment>,
    sensor: Option<Sensor>,
}

/// A configuration file, read and parsed, its spans kept for the error messages.
struct FileLayer {
    path: PathBuf,
    text: String,
    table: Table,
}

impl ConfigLayers {
    /// Starts from the preset of `experiment` and `sensor`; where one is `None`, from the
    /// file's own `experiment`/`sensor` key, else [`DEFAULT_EXPERIMENT`]/[`DEFAULT_SENSOR`].
    pub fn preset(experiment: Option<Experiment>, sensor: Option<Sensor>) -> Self {
        Self::from_base(Base::Preset(experiment, sensor))
    }

    /// Starts from a complete configuration (e.g. a resumed run's `config.toml`).
    pub fn over(config: &RunConfig) -> Self {
        Self::from_base(Base::Resolved(Box::new(config.clone())))
    }

    fn from_base(base: Base) -> Self {
        ConfigLayers {
            base,
            files: Vec::new(),
            settings: Vec::new(),
        }
    }

    /// Lays the TOML file at `path` (if any) over the start and the files laid before it.
    pub fn file(mut self, path: Option<&Path>) -> Self {
        self.files.extend(path.map(Path::to_path_buf));
        self
    }

    /// Lays the TOML files at `paths` over the start, in their order (the last one wins).
    pub fn files<P: AsRef<Path>>(self, paths: &[P]) -> Self {
        paths
            .iter()
            .fold(self, |layers, p| layers.file(Some(p.as_ref())))
    }

    /// Sets the dotted `key` (e.g. `pso.particles`) to `value` over the start and the files, as
    /// a command-line flag does; `None` leaves the key as it is.
    pub fn set<T: Serialize + Display>(mut self, key: &'static str, value: Option<T>) -> Self {
        if let Some(v) = value {
            let toml = v
                .serialize(toml_edit::ser::ValueSerializer::new())
                .map_err(|e| format!("is {v}, which TOML cannot hold ({e})"));
            self.settings.push((key, toml));
        }
        self
    }

    /// Merges the layers, deserializes the result and validates it.
    pub fn resolve(self) -> Result<RunConfig, ConfigError> {
        let files = self
            .files
            .iter()
            .map(|p| FileLayer::read(p))
            .collect::<Result<Vec<_>, _>>()?;
        let swarm_without_optimizer = matches!(self.base, Base::Preset(..))
            && self.names("pso.particles", &files)
            && !self.names("optimizer", &files);
        let base = match self.base {
            Base::Resolved(config) => to_table(&config),
            Base::Preset(experiment, sensor) => {
                // The last file naming the experiment (the sensor) chooses it, as over any key.
                let mut choice = PresetChoice {
                    experiment: None,
                    sensor: None,
                };
                for f in &files {
                    let c = f.preset_choice()?;
                    choice.experiment = c.experiment.or(choice.experiment);
                    choice.sensor = c.sensor.or(choice.sensor);
                }
                to_table(&RunConfig::preset(
                    experiment
                        .or(choice.experiment)
                        .unwrap_or(DEFAULT_EXPERIMENT),
                    sensor.or(choice.sensor).unwrap_or(DEFAULT_SENSOR),
                ))
            }
        };
        let mut merged = base.clone();
        for f in &files {
            merged = f.over(merged);
        }
        if swarm_without_optimizer {
            // A swarm size chooses the optimizer it sizes: the presets' default is not the PSO
            // everywhere, and `--particles 20` meant a PSO run before it was not.
            set_dotted(
                &mut merged,
                "optimizer",
                OptimizerName::Pso.to_string().into(),
            );
        }
        for (key, value) in self.settings {
            let value = value.map_err(|message| ConfigError::Invalid {
                key: key.to_string(),
                message,
            })?;
            set_dotted(&mut merged, key, value);
        }
        let config: RunConfig =
            toml_edit::de::from_document(DocumentMut::from(merged)).map_err(|e| {
                match &files[..] {
                    [] => ConfigError::Merged {
                        message: e.to_string(),
                    },
                    [f] => f.error(&e),
                    // The error's span points into one of the files' texts, which one it does not
                    // say: the file that is refused on its own over the start is the one to blame.
                    several => several
                        .iter()
                        .find_map(|f| f.refusal(&base))
                        .unwrap_or_else(|| ConfigError::Merged {
                            message: format!(
                                "{} (the files {} laid over each other)",
                                e.to_string().trim_end(),
                                several
                                    .iter()
                                    .map(|f| f.path.display().to_string())
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ),
                        }),
                }
            })?;
        config.validate()?;
        Ok(config)
    }

    /// Whether a file or a setting gives the dotted `key`.
    fn names(&self, key: &str, files: &[FileLayer]) -> bool {
        self.settings.iter().any(|(k, _)| *k == key) || files.iter().any(|f| f.gives(key))
    }
}

impl FileLayer {
    /// This file's table laid over `below` (see the module documentation for the rules).
    fn over(&self, below: Table) -> Table {
        let mut over = self.table.clone();
        // The preset chosen from the layers is the experiment and sensor.
        over.remove("experiment");
        over.remove("sensor");
        expand_beta(&mut over);
        fill(&mut over, below);
        over
    }

    /// Why this file alone over `base` makes no configuration, if it does not.
    fn refusal(&self, base: &Table) -> Option<ConfigError> {
        toml_edit::de::from_document::<RunConfig>(DocumentMut::from(self.over(base.clone())))
            .err()
            .map(|e| self.error(&e))
    }

    /// Whether the file gives the dotted `key`.
    fn gives(&self, key: &str) -> bool {
        let mut parts = key.split('.');
        let first = parts.next().unwrap_or_default();
        let mut item = self.table.get(first);
        for part in parts {
            item = item
                .and_then(|i| i.as_table_like())
                .and_then(|t| t.get(part));
        }
        item.is_some()
    }

    fn read(path: &Path) -> Result<Self, ConfigError> {
        let text = super::read(path)?;
        let table = toml_edit::ImDocument::parse(text.clone())
            .map_err(|e| ConfigError::Parse {
                path: path.to_path_buf(),
                message: e.to_string(),
            })?
            .into_table();
        Ok(FileLayer {
            path: path.to_path_buf(),
            text,
            table,
        })
    }

    fn preset_choice(&self) -> Result<PresetChoice, ConfigError> {
        toml_edit::de::from_document(DocumentMut::from(self.table.clone()))
            .map_err(|e| self.error(&e))
    }

    /// A deserialization error as a [`ConfigError::Parse`] of this file, with the line its span
    /// points at (values from the preset or the command line have no span).
    fn error(&self, e: &toml_edit::de::Error) -> ConfigError {
        let message = match e.span() {
            Some(span) => format!("{}{e}", excerpt(&self.text, span)),
            None => e.to_string(),
        };
        ConfigError::Parse {
            path: self.path.clone(),
            message,
        }
    }
}

/// `config` as a TOML table.
fn to_table(config: &RunConfig) -> Table {
    toml_edit::ser::to_document(config)
        .expect("a run configuration is plain data")
        .as_table()
        .clone()
}

/// Fills the keys `table` leaves out from `base` (see the module documentation).
fn fill(table: &mut dyn TableLike, base: Table) {
    for (key, base_item) in base {
        if !table.contains_key(&key) {
            table.insert(&key, base_item);
            continue;
        }
        let Some(inner) = table.get_mut(&key).and_then(Item::as_table_like_mut) else {
            continue;
        };
        if inner.contains_key("kind") {
            continue;
        }
        if let Ok(base_table) = base_item.into_table() {
            fill(inner, base_table);
        }
    }
}

/// `fitness.beta` as `beta_pitch` and `beta_roll` where the file gives neither.
fn expand_beta(file: &mut Table) {
    let Some(fitness) = file.get_mut("fitness").and_then(Item::as_table_like_mut) else {
        return;
    };
    if let Some(beta) = fitness.remove("beta") {
        for key in ["beta_pitch", "beta_roll"] {
            if !fitness.contains_key(key) {
                fitness.insert(key, beta.clone());
            }
        }
    }
}

/// Sets the dotted `key` in `root`, creating the tables on its way. A key under a value that
/// is not a table is left for the deserializer to refuse.
fn set_dotted(root: &mut Table, key: &str, value: toml_edit::Value) {
    let mut parts: Vec<&str> = key.split('.').collect();
    let last = parts.pop().expect("split yields one part at least");
    let mut table: &mut dyn TableLike = root;
    for part in parts {
        let item = table
            .entry(part)
            .or_insert_with(|| Item::Table(Table::new()));
        match item.as_table_like_mut() {
            Some(t) => table = t,
            None => return,
        }
    }
    table.insert(last, Item::Value(value));
}

/// The line of `text` that `span` starts on, marked under, as TOML's own parse errors show it.
fn excerpt(text: &str, span: Range<usize>) -> String {
    let start = span.start.min(text.len());
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next().unwrap_or("");
    let number = text[..start].matches('\n').count() + 1;
    let column = text[line_start..start].chars().count() + 1;
    let end = span.end.clamp(start, line_start + line.len());
    let marks = text[start..end].chars().count().max(1);
    let gutter = " ".repeat(number.to_string().len() + 1);
    format!(
        "TOML parse error at line {number}, column {column}\n{gutter}|\n{number} | {line}\n{gutter}| {}{}\n",
        " ".repeat(column - 1),
        "^".repeat(marks)
    )
}
