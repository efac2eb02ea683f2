//! `orchestrate reproduce`: the paper's experiments as one campaign (experiments x sensors x
//! repetitions), held-out tests, learning curves, cross-terrain transfer, the flat-ground
//! trajectories of Fig. 6 and the in-air probe of Fig. 8, then `REPORT.md` with its figures.
//!
//! A campaign is described by a checked-in TOML ([`CampaignSpec`]) and lives in one directory:
//!
//! ```text
//! CAMPAIGN_DIR/
//!   campaign.toml                 the spec it was started with (a resume reads it back)
//!   runs/EXP-SENSOR-rK/           one training run directory per repetition
//!   results/*.json                every test, learning-curve point, transfer and trajectory
//!   REPORT.md, figures/*.svg      the report (rewritten at the end of every session)
//! ```
//!
//! Every step writes its result atomically and is skipped when its file exists, and a training
//! run resumes from its checkpoint, so a campaign stopped by Ctrl-C or a crash continues where
//! it was with `reproduce --resume CAMPAIGN_DIR`, with nothing recomputed and nothing lost.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context;
use serde::{Deserialize, Serialize};

use crate::config::{ConfigLayers, Experiment, RunConfig, Sensor, TestSet};
use crate::cosim::CosimBackend;
use crate::episode::{Backend, EpisodeSpec, WorldResult};
use crate::generalization::{self, Generalization};
use crate::progress::ProgressDisplay;
use crate::rundir::{load_json, save_json, serde_name, write_atomic, RunDir};
use crate::training::{self, Start};
use crate::validation::BestArchive;
use crate::world::World;

/// A campaign: what to train and test, at which scale.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampaignSpec {
    /// The scale's name, shown in the report (e.g. `small`, `reference`, `paper`).
    pub scale: String,
    /// Swarm size of every run (paper: 100).
    pub particles: usize,
    /// Iterations of every run (paper: 300).
    pub iterations: usize,
    /// Repetitions with different seeds (paper: 3).
    pub repetitions: usize,
    /// Worlds per held-out test (paper: 100).
    pub test_worlds: usize,
    /// Held-out tests of the best-so-far at this many iterations of each gyro run's repetition 0
    /// (the learning curve that shows the result holds as the search grows); 0 = none.
    #[serde(default)]
    pub learning_curve_points: usize,
    /// Test each terrain's gyro controller on the other terrains (the paper's question).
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
            ("iterations", self.iterations),
            ("repetitions", self.repetitions),
            ("test_worlds", self.test_worlds),
        ] {
            anyhow::ensure!(v >= 1, "`{key}` is {v}; it must be at least 1");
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
            anyhow::ensure!(
                e.repetitions != Some(0),
                "experiment {}: `repetitions` is 0; it must be at least 1",
                serde_name(&e.experiment)
            );
            let configs: Vec<_> = self
                .experiments
                .iter()
                .filter(|x| x.experiment == e.experiment)
                .map(|x| &x.config)
                .collect();
            anyhow::ensure!(
                configs.windows(2).all(|w| w[0] == w[1]),
                "experiment {} is listed with different `config` files; an experiment has one configuration",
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

    /// The run configuration of `run`: preset, the experiment's file over it, the scale.
    pub fn run_config(&self, run: &RunKey, workers: Option<usize>) -> anyhow::Result<RunConfig> {
        let file = self
            .experiments
            .iter()
            .find(|e| e.experiment == run.experiment)
            .and_then(|e| e.config.as_deref());
        let cfg = ConfigLayers::preset(Some(run.experiment), Some(run.sensor))
            .file(file)
            .set("pso.particles", Some(self.particles))
            .set("pso.iterations", Some(self.iterations))
            .set("pso.seed", Some(self.seed + run.repetition as u64))
            .set("pso.workers", workers)
            .set("test.worlds", Some(self.test_worlds))
            .resolve()?;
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
        std::fs::create_dir_all(root)
            .with_context(|| format!("cannot create {}", root.display()))?;
        let mut spec = spec.clone();
        for e in &mut spec.experiments {
            if let Some(c) = &mut e.config {
                *c = std::path::absolute(&*c)
                    .with_context(|| format!("cannot resolve {}", c.display()))?;
            }
        }
        write_atomic(&file, toml::to_string_pretty(&spec)?.as_bytes())
            .with_context(|| format!("cannot write {}", file.display()))?;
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

/// The campaign to work on: the one in `resume`, else a new one of the spec file `campaign` in
/// `out` (default `runs/reproduce-SCALE-TIMESTAMP`).
pub fn start_or_resume(
    campaign: Option<&Path>,
    out: Option<PathBuf>,
    resume: Option<&Path>,
) -> anyhow::Result<(CampaignDir, CampaignSpec)> {
    match (resume, campaign) {
        (Some(dir), _) => CampaignDir::open(dir),
        (None, Some(file)) => {
            let spec = CampaignSpec::load(file)?;
            let dir = out.unwrap_or_else(|| {
                PathBuf::from("runs").join(format!(
                    "reproduce-{}-{}",
                    spec.scale,
                    crate::rundir::utc_stamp(std::time::SystemTime::now())
                ))
            });
            Ok((CampaignDir::create(&dir, &spec)?, spec))
        }
        (None, None) => anyhow::bail!("give --campaign FILE or --resume DIR"),
    }
}

/// Rewrites `REPORT.md` and the figures of the campaign in `dir` from what it holds, as a
/// finished campaign when every run has its held-out test.
pub fn write_report_only(spec: &CampaignSpec, dir: &CampaignDir) -> anyhow::Result<()> {
    let status = if is_complete(spec, dir) {
        CampaignStatus::Finished
    } else {
        CampaignStatus::Stopped
    };
    crate::reproduction::write_report(spec, dir, status)
}

/// The seed of every held-out test of a campaign (the test stream; the same worlds for every
/// run of an experiment, so closed loops are compared on equal terms).
pub fn test_seed(spec: &CampaignSpec) -> u64 {
    pso::seed::mix(&[spec.seed, u64::from_be_bytes(*b"cmp.test")])
}

/// Runs a campaign step by step (skipping the steps whose results exist).
pub struct CampaignRunner<'a> {
    /// The campaign.
    pub spec: &'a CampaignSpec,
    /// Where it lives.
    pub dir: CampaignDir,
    /// The simulation.
    pub backend: &'a CosimBackend,
    /// Worker threads (none: the presets' default, all cores).
    pub workers: Option<usize>,
    /// Set by Ctrl-C: stop after the current step (a training run after its iteration).
    pub stop: Arc<AtomicBool>,
    /// How training runs show their progress.
    pub progress: ProgressDisplay,
    started: Instant,
    steps_done: usize,
}

/// How a campaign session ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CampaignStatus {
    /// Every step is done and the report written.
    Finished,
    /// Stopped by Ctrl-C; the report shows what is done.
    Stopped,
}

impl<'a> CampaignRunner<'a> {
    /// A runner of `spec` in `dir`.
    pub fn new(
        spec: &'a CampaignSpec,
        dir: CampaignDir,
        backend: &'a CosimBackend,
        stop: Arc<AtomicBool>,
    ) -> Self {
        CampaignRunner {
            spec,
            dir,
            backend,
            workers: None,
            stop,
            progress: ProgressDisplay::Auto,
            started: Instant::now(),
            steps_done: 0,
        }
    }

    fn stopped(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }

    /// One log line per step: which, how far, elapsed.
    fn announce(&mut self, what: &str) {
        self.steps_done += 1;
        log::info!(
            "campaign step {}: {what} ({:.0} s into this session)",
            self.steps_done,
            self.started.elapsed().as_secs_f64()
        );
    }

    /// Runs every step not yet done, then writes the report.
    pub fn run(&mut self) -> anyhow::Result<CampaignStatus> {
        let runs = self.spec.runs();
        for (i, run) in runs.iter().enumerate() {
            if self.stopped() || !self.train(run, i, runs.len())? {
                return self.finish(CampaignStatus::Stopped);
            }
        }
        for run in &runs {
            for set in TestSet::ALL {
                if self.stopped() {
                    return self.finish(CampaignStatus::Stopped);
                }
                self.test(run, set)?;
            }
        }
        if self.spec.learning_curve_points > 0 {
            for run in runs
                .iter()
                .filter(|r| r.repetition == 0 && r.sensor == Sensor::Gyro)
            {
                for it in learning_curve_iterations(self.spec) {
                    if self.stopped() {
                        return self.finish(CampaignStatus::Stopped);
                    }
                    self.learning_point(run, it)?;
                }
            }
        }
        if self.spec.transfer {
            self.transfer()?;
        }
        if self.stopped() {
            return self.finish(CampaignStatus::Stopped);
        }
        self.flat_trajectories()?;
        if self.spec.probe {
            self.probe()?;
            self.snapshots()?;
        }
        self.finish(CampaignStatus::Finished)
    }

    fn finish(&mut self, status: CampaignStatus) -> anyhow::Result<CampaignStatus> {
        let path = self.dir.result(WALL_TIME);
        let mut sessions: Vec<f64> = load_json(&path)?.unwrap_or_default();
        sessions.push(self.started.elapsed().as_secs_f64());
        save_json(&path, &sessions)?;
        crate::reproduction::write_report(self.spec, &self.dir, status)?;
        Ok(status)
    }

    /// Trains (or resumes, or skips) `run`; false if it was stopped.
    fn train(&mut self, run: &RunKey, index: usize, total: usize) -> anyhow::Result<bool> {
        let path = self.dir.run_dir(run);
        let cfg = self.spec.run_config(run, self.workers)?;
        let (dir, start) = if path.join(RunDir::CHECKPOINT).is_file() {
            let (dir, _) = RunDir::open_for_resume(&path)?;
            // The campaign's iteration count decides (a campaign may be extended).
            if path.join(RunDir::BEST_PARAMS).is_file() && run_finished(&path, cfg.pso.iterations) {
                return Ok(true);
            }
            (dir, Start::Resume)
        } else {
            (RunDir::create(&path)?, Start::Fresh)
        };
        self.announce(&format!(
            "training {} ({}/{total}: {} particles x {} iterations)",
            run.name(),
            index + 1,
            cfg.pso.particles,
            cfg.pso.iterations
        ));
        let report = training::train(
            self.backend,
            &cfg,
            &dir,
            start,
            self.stop.clone(),
            self.progress,
        )
        .with_context(|| format!("training {}", run.name()))?;
        Ok(report.status == pso::RunStatus::Finished)
    }

    /// The held-out test of `run`'s chosen controller on `set`.
    fn test(&mut self, run: &RunKey, set: TestSet) -> anyhow::Result<()> {
        let name = format!("test-{}-{}", run.name(), serde_name(&set));
        if self.dir.result(&name).is_file() {
            return Ok(());
        }
        let base = self.spec.run_config(run, self.workers)?;
        let Some(cfg) = set.apply(&base) else {
            return Ok(());
        };
        let params = chosen_params(&self.dir.run_dir(run))?;
        self.announce(&format!(
            "held-out test of {} ({} set)",
            run.name(),
            serde_name(&set)
        ));
        let g = self.closed_vs_open(&cfg, &params, run.experiment, set)?;
        save_json(&self.dir.result(&name), &g)
    }

    /// The closed loop of `params` with the open loop of the experiment's test set (computed
    /// once per experiment and set, then reused: the same worlds and seeds for every run).
    fn closed_vs_open(
        &mut self,
        cfg: &RunConfig,
        params: &[f64],
        experiment: Experiment,
        set: TestSet,
    ) -> anyhow::Result<Generalization> {
        let seed = test_seed(self.spec);
        let worlds = generalization::test_worlds(cfg, cfg.test.worlds, seed);
        let open_name = format!("open-{}-{}", serde_name(&experiment), serde_name(&set));
        let open_loop: Vec<WorldResult> = match load_json(&self.dir.result(&open_name))? {
            Some(o) => o,
            None => {
                let open = self.backend.open_loop_params(cfg);
                let o = self.test_episodes(cfg, &open, &worlds, seed)?;
                save_json(&self.dir.result(&open_name), &o)?;
                o
            }
        };
        let closed_loop = self.test_episodes(cfg, params, &worlds, seed)?;
        Ok(Generalization {
            closed_loop,
            open_loop,
        })
    }

    fn test_episodes(
        &self,
        cfg: &RunConfig,
        params: &[f64],
        worlds: &[World],
        seed: u64,
    ) -> anyhow::Result<Vec<WorldResult>> {
        generalization::evaluate_in_worlds(
            self.backend,
            &cfg.for_test_episodes(),
            params,
            worlds,
            seed,
        )
    }

    /// The held-out test (paper set) of the best-so-far after iteration `iteration`.
    fn learning_point(&mut self, run: &RunKey, iteration: usize) -> anyhow::Result<()> {
        let name = format!("curve-{}-i{iteration}", run.name());
        if self.dir.result(&name).is_file() {
            return Ok(());
        }
        let archive = BestArchive::load(&self.dir.run_dir(run).join(RunDir::BEST_HISTORY))?;
        let Some(best) = archive.at(iteration) else {
            return Ok(());
        };
        let cfg = self.spec.run_config(run, self.workers)?;
        self.announce(&format!(
            "learning curve of {}: best after iteration {iteration}",
            run.name()
        ));
        let g =
            self.closed_vs_open(&cfg, &best.position.clone(), run.experiment, TestSet::Paper)?;
        save_json(&self.dir.result(&name), &g)
    }

    /// Each experiment's gyro controller (repetition 0) on every other experiment's paper test.
    fn transfer(&mut self) -> anyhow::Result<()> {
        let experiments: Vec<Experiment> = self
            .spec
            .experiment_sensors()
            .into_iter()
            .map(|(e, _)| e)
            .collect();
        for &from in &experiments {
            let key = RunKey {
                experiment: from,
                sensor: Sensor::Gyro,
                repetition: 0,
            };
            if !self.spec.runs().contains(&key) {
                continue;
            }
            for &to in experiments.iter().filter(|&&t| t != from) {
                let name = format!("transfer-{}-to-{}", serde_name(&from), serde_name(&to));
                if self.dir.result(&name).is_file() || self.stopped() {
                    continue;
                }
                let target = RunKey {
                    experiment: to,
                    ..key
                };
                let cfg = self.spec.run_config(&target, self.workers)?;
                let params = chosen_params(&self.dir.run_dir(&key))?;
                self.announce(&format!(
                    "transfer: the {} controller on {} worlds",
                    serde_name(&from),
                    serde_name(&to)
                ));
                let g = self.closed_vs_open(&cfg, &params, to, TestSet::Paper)?;
                save_json(&self.dir.result(&name), &g)?;
            }
        }
        Ok(())
    }

    /// Fig. 6: pitch and roll over one flat episode, open and closed loop (flat gyro, rep 0).
    fn flat_trajectories(&mut self) -> anyhow::Result<()> {
        let key = RunKey {
            experiment: Experiment::Flat,
            sensor: Sensor::Gyro,
            repetition: 0,
        };
        let name = "trajectory-flat";
        if !self.spec.runs().contains(&key) || self.dir.result(name).is_file() {
            return Ok(());
        }
        let cfg = self.spec.run_config(&key, self.workers)?;
        let params = chosen_params(&self.dir.run_dir(&key))?;
        self.announce("Fig. 6: flat-ground trajectories, open and closed loop");
        let open = self.backend.open_loop_params(&cfg);
        let traces = FlatTraces {
            closed: trajectory(self.backend, &cfg, &params)?,
            open: trajectory(self.backend, &cfg, &open)?,
        };
        save_json(&self.dir.result(name), &traces)
    }

    /// Fig. 8: the slope gyro controller (rep 0) held in the air and pitched.
    fn probe(&mut self) -> anyhow::Result<()> {
        let key = RunKey {
            experiment: Experiment::Slope,
            sensor: Sensor::Gyro,
            repetition: 0,
        };
        let csv = self.dir.root.join("results").join("probe-slope-gyro.csv");
        if !self.spec.runs().contains(&key) || csv.is_file() {
            return Ok(());
        }
        let cfg = self.spec.run_config(&key, self.workers)?;
        let params = chosen_params(&self.dir.run_dir(&key))?;
        self.announce("Fig. 8: the in-air probe of the slope controller");
        let controller = cfg.controller_for(&params)?;
        let trace = crate::probe::run_probe(&controller, &crate::probe::ProbeSpec::default())?;
        write_atomic(&csv, trace.csv().as_bytes())
            .with_context(|| format!("cannot write {}", csv.display()))
    }
}

impl CampaignRunner<'_> {
    /// Fig. 9: snapshots of the slope gyro controller (rep 0) before, on and after a held-out
    /// slope it crossed where the open loop fell (else the first it crossed, else the first),
    /// from the 3-D replay in headless Chromium. Without Chromium the report says so.
    fn snapshots(&mut self) -> anyhow::Result<()> {
        let key = RunKey {
            experiment: Experiment::Slope,
            sensor: Sensor::Gyro,
            repetition: 0,
        };
        let done = self.dir.figure(&format!("{FIG9_PREFIX}after.png"));
        let test = self.dir.result(&format!("test-{}-paper", key.name()));
        let Some(g) = load_json::<Generalization>(&test)? else {
            return Ok(());
        };
        if done.is_file() || !self.spec.runs().contains(&key) {
            return Ok(());
        }
        let chromium = match crate::replay::browser::Chromium::find() {
            Ok(c) => c,
            Err(e) => {
                log::warn!("Fig. 9 not drawn: {e:#}");
                return Ok(());
            }
        };
        self.announce("Fig. 9: snapshots of the slope controller before, on and after a slope");
        let (world, seed) = fig9_episode(&g);
        let cfg = self
            .spec
            .run_config(&key, self.workers)?
            .for_test_episodes();
        let params = chosen_params(&self.dir.run_dir(&key))?;
        let (page, x_at) = self.fig9_replay(&cfg, &params, &world, seed)?;
        let times = snapshot_times(&world, &x_at);
        let html = self.dir.path().join("results").join("fig9-replay.html");
        page.write(&html)?;
        let tmp = self.dir.path().join("results").join("fig9-snapshots");
        let figures = self.dir.path().join("figures");
        std::fs::create_dir_all(&figures)
            .with_context(|| format!("cannot create {}", figures.display()))?;
        // One at a time: two times may coincide (a place never reached).
        for (&t, name) in times.iter().zip(["before", "on", "after"]) {
            let files = crate::replay::browser::snapshots(&chromium, &html, &[t], &tmp.join(name))?;
            let to = self.dir.figure(&format!("{FIG9_PREFIX}{name}.png"));
            std::fs::rename(&files[0], &to)
                .with_context(|| format!("cannot write {}", to.display()))?;
        }
        let _ = std::fs::remove_dir_all(&tmp);
        save_json(&self.dir.result("fig9"), &(world, seed, times))
    }
}

impl CampaignRunner<'_> {
    /// The replay page of Fig. 9: `params` and the open loop in the episode `(world, seed)`,
    /// and the closed loop's (time, x) at every control step.
    fn fig9_replay(
        &self,
        cfg: &RunConfig,
        params: &[f64],
        world: &World,
        seed: u64,
    ) -> anyhow::Result<(crate::replay::Replay, Vec<(f64, f64)>)> {
        let open = self.backend.open_loop_params(cfg);
        let spec = EpisodeSpec::from_config(cfg, seed);
        let mut runner = self.backend.runner(0, cfg)?;
        let mut tracks = Vec::new();
        let mut x_at = Vec::new();
        let mut scene = None;
        for (params, label, color) in [
            (params, "closed loop", crate::replay::CLOSED_LOOP_COLOR),
            (&open, "open loop", crate::replay::OPEN_LOOP_COLOR),
        ] {
            let mut rec = crate::replay::TrackRecorder::new(label, color);
            let outcome = runner.run_inspected(params, world, &spec, &mut |p, o| {
                rec.record(p, o);
                if label == "closed loop" {
                    x_at.push((o.time, o.position[0]));
                }
            })?;
            let (track, s) = rec.finish(&outcome, world)?;
            scene.get_or_insert(s);
            tracks.push(track);
        }
        let title = format!("Fig. 9: the slope gyro controller on {world}");
        let page = crate::replay::Replay::new(
            &title,
            "held-out slope, repetition 0",
            world,
            scene.expect("two tracks"),
            tracks,
        );
        Ok((page, x_at))
    }
}

/// The held-out episode Fig. 9 shows: the first slope the closed loop crossed where the open
/// loop did not, else the first it crossed, else the first.
fn fig9_episode(g: &Generalization) -> (World, u64) {
    let pick = (0..g.closed_loop.len())
        .find(|&i| g.closed_loop[i].score.finished && !g.open_loop[i].score.finished)
        .or_else(|| (0..g.closed_loop.len()).find(|&i| g.closed_loop[i].score.finished))
        .unwrap_or(0);
    (g.closed_loop[pick].world.clone(), g.closed_loop[pick].seed)
}

/// Fig. 9's file names: `fig9-before.png`, `fig9-on.png`, `fig9-after.png`.
pub const FIG9_PREFIX: &str = "fig9-";

/// The times at which the trunk is 0.5 m into the run-up, halfway down the slope, and 0.4 m
/// past its foot (the last time for a place never reached).
fn snapshot_times(world: &World, x_at: &[(f64, f64)]) -> Vec<f64> {
    let x0 = x_at.first().map_or(0.0, |p| p.1);
    let layout = world.slope_layout();
    let slope = layout.map_or(1.0, |l| l.slope_m);
    let run_up = layout.map_or(crate::world::SLOPE_RUN_UP_M, |l| l.run_up_m);
    [0.5, run_up + slope / 2.0, run_up + slope + 0.4]
        .iter()
        .map(|&d| {
            x_at.iter()
                .find(|(_, x)| x - x0 >= d)
                .or(x_at.last())
                .map_or(0.0, |p| p.0)
        })
        .collect()
}

/// Pitch and roll per control step of one flat episode, closed and open loop (Fig. 6).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FlatTraces {
    /// (t, pitch rad, roll rad) with the learned controller.
    pub closed: Vec<(f64, f64, f64)>,
    /// The same with the open loop.
    pub open: Vec<(f64, f64, f64)>,
}

/// One episode of `params` in the first test world of `cfg`, as (t, pitch, roll) per step.
fn trajectory(
    backend: &CosimBackend,
    cfg: &RunConfig,
    params: &[f64],
) -> anyhow::Result<Vec<(f64, f64, f64)>> {
    let world = generalization::test_worlds(cfg, 1, 0).remove(0);
    let mut runner = backend.runner(0, cfg)?;
    let spec = EpisodeSpec::from_config(cfg, 0);
    let mut out = Vec::new();
    runner.run_observed(params, &world, &spec, &mut |o| {
        out.push((o.time, o.rpy[1], o.rpy[0]));
    })?;
    Ok(out)
}

/// The iterations of the learning curve: evenly spread from 0 to the last.
pub fn learning_curve_iterations(spec: &CampaignSpec) -> Vec<usize> {
    let n = spec.learning_curve_points;
    let last = spec.iterations.saturating_sub(1);
    if n <= 1 {
        return vec![last];
    }
    let mut its: Vec<usize> = (0..n).map(|k| k * last / (n - 1)).collect();
    its.dedup();
    its
}

/// Whether the run in `dir` has done all `iterations` (its history has that many rows).
fn run_finished(dir: &Path, iterations: usize) -> bool {
    let history = std::fs::read_to_string(dir.join(RunDir::HISTORY)).unwrap_or_default();
    history.lines().count().saturating_sub(1) >= iterations
}

/// The chosen controller of a finished run (its `best_params.json`).
pub fn chosen_params(run_dir: &Path) -> anyhow::Result<Vec<f64>> {
    crate::params_file::load_params(&run_dir.join(RunDir::BEST_PARAMS))
}
