//! A campaign's description and its directory: the checked-in TOML ([`CampaignSpec`]: the
//! paper's experiments x sensors x repetitions at a scale), the names of its runs ([`RunKey`])
//! and where everything lives ([`CampaignDir`]):
//!
//! ```text
//! CAMPAIGN_DIR/
//!   campaign.toml                 the spec it was started with (a resume reads it back)
//!   runs/EXP-SENSOR-rK/           one training run directory per repetition
//!   results/*.json                every test, learning-curve point, transfer and trajectory
//!   REPORT.md, figures/*.svg      the report (rewritten at the end of every session)
//! ```

use std::path::{Path, PathBuf};

use anyhow::Context;
use serde::{Deserialize, Serialize};

use experiments::config::{ConfigLayers, Experiment, OptimizerName, RunConfig, Sensor};
use experiments::rundir::{create_dir, save_file, serde_name};
/// A campaign: what to train and test, at which scale.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampaignSpec {
    /// The scale's name, shown in the report (e.g. `small`, `reference`, `paper`).
    pub scale: String,
    /// The optimizer of every experiment that names none of its own. Neither named: the PSO
    /// when `particles` is given (campaigns were sized in particles before there were other
    /// optimizers), else each experiment's preset optimizer (`orchestrate config`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimizer: Option<OptimizerName>,
    /// Swarm size of every PSO run (paper: 100); required when a run trains with the PSO.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub particles: Option<usize>,
    /// Iterations of every run whose experiment gives none (paper: 300).
    pub iterations: usize,
    /// Repetitions with different seeds (paper: 3).
    pub repetitions: usize,
    /// Worlds per held-out test (paper: 100).
    pub test_worlds: usize,
    /// Held-out tests of the archived vector at this many iterations of each experiment's lead
    /// run ([`CampaignSpec::lead_sensor`]; the learning curve that shows the result holds as
    /// the search grows); 0 = none.
    #[serde(default)]
    pub learning_curve_points: usize,
    /// Test each terrain's lead controller on the other terrains (the paper's question).
    #[serde(default)]
    pub transfer: bool,
    /// Run the in-air probe of Fig. 8 on the slope's gyro controller.
    #[serde(default)]
    pub probe: bool,
    /// Seed of repetition 0 (repetition k uses `seed + k`); the tests use their own stream.
    #[serde(default)]
    pub seed: u64,
    /// The experiments.
    pub experiments: Vec<ExperimentSpec>,
}

/// One experiment of a campaign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentSpec {
    /// flat, slope or heightmap.
    pub experiment: Experiment,
    /// Sensors to train with.
    pub sensors: Vec<Sensor>,
    /// The optimizer of these runs [default: the campaign's `optimizer`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimizer: Option<OptimizerName>,
    /// Iterations of these runs [default: the campaign's `iterations`] (optimizers differ in
    /// evaluations per iteration, so equal budgets need different counts).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<usize>,
    /// Repetitions of these runs [default: the campaign's `repetitions`] (e.g. fewer for the
    /// slower camera runs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub repetitions: Option<usize>,
    /// A run configuration TOML over the preset (path relative to the campaign file), e.g. to
    /// shorten episodes in a test campaign.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub config: Option<PathBuf>,
}

impl CampaignSpec {
    /// Reads and checks a campaign file.
    pub fn load(path: &Path) -> anyhow::Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read campaign file {}", path.display()))?;
        let mut spec: CampaignSpec = toml::from_str(&text)
            .with_context(|| format!("campaign file {} is invalid", path.display()))?;
        let base = path.parent().unwrap_or(Path::new("."));
        for e in &mut spec.experiments {
            if let Some(c) = &mut e.config {
                if c.is_relative() {
                    *c = base.join(&*c);
                }
            }
        }
        spec.validate()
            .with_context(|| format!("campaign file {}", path.display()))?;
        Ok(spec)
    }

    /// Checks the numbers; the message names the key.
    pub fn validate(&self) -> anyhow::Result<()> {
        for (key, v) in [
            ("particles", self.particles),
            ("iterations", Some(self.iterations)),
            ("repetitions", Some(self.repetitions)),
            ("test_worlds", Some(self.test_worlds)),
        ] {
            if let Some(v) = v {
                anyhow::ensure!(v >= 1, "`{key}` is {v}; it must be at least 1");
            }
        }
        anyhow::ensure!(
            !self.experiments.is_empty(),
            "`experiments` is empty; give at least one [[experiments]] table"
        );
        for e in &self.experiments {
            anyhow::ensure!(
                !e.sensors.is_empty(),
                "experiment {} has no sensors",
                serde_name(&e.experiment)
            );
            for (key, v) in [("repetitions", e.repetitions), ("iterations", e.iterations)] {
                anyhow::ensure!(
                    v != Some(0),
                    "experiment {}: `{key}` is 0; it must be at least 1",
                    serde_name(&e.experiment)
                );
            }
            let settings: Vec<_> = self
                .experiments
                .iter()
                .filter(|x| x.experiment == e.experiment)
                .map(|x| (&x.config, x.optimizer, x.iterations))
                .collect();
            anyhow::ensure!(
                settings.windows(2).all(|w| w[0] == w[1]),
                "experiment {} is listed with different `config`, `optimizer` or `iterations`; an experiment has one configuration",
                serde_name(&e.experiment)
            );
        }
        Ok(())
    }

    /// The experiments in the order first listed, each once, with all its sensors.
    pub fn experiment_sensors(&self) -> Vec<(Experiment, Vec<Sensor>)> {
        let mut out: Vec<(Experiment, Vec<Sensor>)> = Vec::new();
        for e in &self.experiments {
            match out.iter_mut().find(|(x, _)| *x == e.experiment) {
                Some((_, sensors)) => sensors.extend(
                    e.sensors
                        .iter()
                        .filter(|s| !sensors.contains(s))
                        .copied()
                        .collect::<Vec<_>>(),
                ),
                None => out.push((e.experiment, e.sensors.clone())),
            }
        }
        out
    }

    /// The sensor of `experiment`'s lead runs: its first listed (gyro in the campaigns of the
    /// paper's sensors; gyro+phase on the winners' height maps). Repetition 0 of the lead
    /// gets the learning curve and carries the terrain in the transfer.
    pub fn lead_sensor(&self, experiment: Experiment) -> Option<Sensor> {
        self.experiment(experiment).map(|e| e.sensors[0])
    }

    /// Whether `run` is its experiment's lead run (see [`CampaignSpec::lead_sensor`]).
    pub fn is_lead(&self, run: &RunKey) -> bool {
        run.repetition == 0 && self.lead_sensor(run.experiment) == Some(run.sensor)
    }

    /// Every training run of the campaign, in the order they are run.
    pub fn runs(&self) -> Vec<RunKey> {
        let mut out = Vec::new();
        for e in &self.experiments {
            for &sensor in &e.sensors {
                for repetition in 0..e.repetitions.unwrap_or(self.repetitions) {
                    out.push(RunKey {
                        experiment: e.experiment,
                        sensor,
                        repetition,
                    });
                }
            }
        }
        out
    }

    /// The experiment's entry (the first; [`CampaignSpec::validate`] makes them agree).
    fn experiment(&self, experiment: Experiment) -> Option<&ExperimentSpec> {
        self.experiments.iter().find(|e| e.experiment == experiment)
    }

    /// The iterations of `experiment`'s runs.
    pub fn iterations_of(&self, experiment: Experiment) -> usize {
        self.experiment(experiment)
            .and_then(|e| e.iterations)
            .unwrap_or(self.iterations)
    }

    /// The run configuration of `run`: preset, the experiment's file over it, the scale (the
    /// optimizer as [`CampaignSpec::optimizer`] says). A PSO run without `particles` is
    /// refused: the preset's 100 would make it the paper's size unasked.
    pub fn run_config(&self, run: &RunKey, workers: Option<usize>) -> anyhow::Result<RunConfig> {
        let entry = self.experiment(run.experiment);
        let file = entry.and_then(|e| e.config.as_deref());
        let optimizer = entry.and_then(|e| e.optimizer).or(self.optimizer);
        let cfg = ConfigLayers::preset(Some(run.experiment), Some(run.sensor))
            .file(file)
            .set("optimizer", optimizer)
            .set("pso.particles", self.particles)
            .set("pso.iterations", Some(self.iterations_of(run.experiment)))
            .set("pso.seed", Some(self.seed + run.repetition as u64))
            .set("pso.workers", workers)
            .set("test.worlds", Some(self.test_worlds))
            .resolve()?;
        anyhow::ensure!(
            cfg.optimizer != OptimizerName::Pso || self.particles.is_some(),
            "run {} trains with the PSO, but the campaign gives no `particles`; give `particles` (the swarm size), or an `optimizer` for experiment {}",
            run.name(),
            serde_name(&run.experiment)
        );
        Ok(cfg)
    }
}

/// One training run of a campaign.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunKey {
    /// The experiment.
    pub experiment: Experiment,
    /// The sensor.
    pub sensor: Sensor,
    /// Repetition index (seed offset).
    pub repetition: usize,
}

impl RunKey {
    /// `EXP-SENSOR-rK`.
    pub fn name(&self) -> String {
        format!(
            "{}-{}-r{}",
            serde_name(&self.experiment),
            serde_name(&self.sensor),
            self.repetition
        )
    }
}

/// The campaign directory's layout.
#[derive(Clone, Debug)]
pub struct CampaignDir {
    root: PathBuf,
}

impl CampaignDir {
    /// The spec file a campaign keeps.
    pub const SPEC: &'static str = "campaign.toml";

    /// The directory at `root`.
    pub fn new(root: &Path) -> Self {
        CampaignDir {
            root: root.to_path_buf(),
        }
    }

    /// Creates the directory of a new campaign and writes its spec into it (with the
    /// experiments' config paths made absolute, so the copy reads back from anywhere). Refuses
    /// a directory that already holds a campaign.
    pub fn create(root: &Path, spec: &CampaignSpec) -> anyhow::Result<Self> {
        let file = root.join(Self::SPEC);
        anyhow::ensure!(
            !file.exists(),
            "{} already holds a campaign; continue it with `orchestrate reproduce --resume {}`",
            root.display(),
            root.display()
        );
        create_dir(root)?;
        let mut spec = spec.clone();
        for e in &mut spec.experiments {
            if let Some(c) = &mut e.config {
                *c = std::path::absolute(&*c)
                    .with_context(|| format!("cannot resolve {}", c.display()))?;
            }
        }
        save_file(&file, toml::to_string_pretty(&spec)?.as_bytes())?;
        Ok(Self::new(root))
    }

    /// Opens the campaign at `root` and reads its spec.
    pub fn open(root: &Path) -> anyhow::Result<(Self, CampaignSpec)> {
        let spec = CampaignSpec::load(&root.join(Self::SPEC))
            .with_context(|| format!("{} is not a campaign directory", root.display()))?;
        Ok((Self::new(root), spec))
    }

    /// The root.
    pub fn path(&self) -> &Path {
        &self.root
    }

    /// The run directory of `run`.
    pub fn run_dir(&self, run: &RunKey) -> PathBuf {
        self.root.join("runs").join(run.name())
    }

    /// A result file.
    pub fn result(&self, name: &str) -> PathBuf {
        self.root.join("results").join(format!("{name}.json"))
    }

    /// A figure file.
    pub fn figure(&self, name: &str) -> PathBuf {
        self.root.join("figures").join(name)
    }

    /// `REPORT.md`.
    pub fn report(&self) -> PathBuf {
        self.root.join("REPORT.md")
    }
}

/// The result file with the wall-clock seconds of every session of the campaign.
pub const WALL_TIME: &str = "wall-time";

/// Whether every run of `spec` in `dir` has its held-out test (what `--report-only` reports
/// as a finished campaign).
pub fn is_complete(spec: &CampaignSpec, dir: &CampaignDir) -> bool {
    spec.runs()
        .iter()
        .all(|r| dir.result(&format!("test-{}-paper", r.name())).is_file())
}

/// The seed of every held-out test of a campaign (the test stream; the same worlds for every
/// run of an experiment, so closed loops are compared on equal terms).
pub fn test_seed(spec: &CampaignSpec) -> u64 {
    seeds::mix(&[spec.seed, u64::from_be_bytes(*b"cmp.test")])
}

/// How a campaign session ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CampaignStatus {
    /// Every step is done and the report written.
    Finished,
    /// Stopped by Ctrl-C; the report shows what is done.
    Stopped,
}

/// Fig. 9's file names: `fig9-before.png`, `fig9-on.png`, `fig9-after.png`.
pub const FIG9_PREFIX: &str = "fig9-";

/// Pitch and roll per control step of one flat episode, closed and open loop (Fig. 6).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FlatTraces {
    /// (t, pitch rad, roll rad) with the learned controller.
    pub closed: Vec<(f64, f64, f64)>,
    /// The same with the open loop.
    pub open: Vec<(f64, f64, f64)>,
}

/// The iterations of `experiment`'s learning curve: evenly spread from 0 to the last.
pub fn learning_curve_iterations(spec: &CampaignSpec, experiment: Experiment) -> Vec<usize> {
    experiments::curves::spread(spec.iterations_of(experiment), spec.learning_curve_points)
}
