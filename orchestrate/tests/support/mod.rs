//! Shared by this crate's tests: a temporary directory, and a test double of the simulation (no
//! FMU, no physics, a closed-form "episode"); the binary never sees them.

#![allow(dead_code)]

use experiments::Pool;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use cosim::World;
use cosim::{EpisodeOutcome, EpisodeRunner, EpisodeSpec};
use experiments::config::{Experiment, OptimizerName, RunConfig, Sensor};
use experiments::fitness::EpisodeRecorder;
use experiments::progress::ProgressDisplay;
use experiments::rundir::RunDir;
use experiments::training::{self, Start};
use experiments::Backend;

/// The slope / gyro preset shrunk for a test: a network of `hidden` neurons, a swarm of
/// `particles` for `iterations` on `workers` threads from run seed `seed`, episodes of
/// `duration_s`.
pub fn small_slope_config(
    hidden: usize,
    (particles, iterations): (usize, usize),
    workers: usize,
    seed: u64,
    duration_s: f64,
) -> RunConfig {
    let mut c = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
    c.optimizer = OptimizerName::Pso;
    c.network.hidden = hidden;
    c.pso.particles = particles;
    c.pso.iterations = iterations;
    c.pso.workers = workers;
    c.pso.seed = seed;
    c.episode.duration_s = duration_s;
    c
}

/// Runs the `orchestrate` binary in `cwd` with the words of `line` (split at white space) as its
/// arguments: (exit code, stdout, stderr).
pub fn orchestrate(line: &str, cwd: &Path) -> (i32, String, String) {
    orchestrate_args(line.split_whitespace(), cwd)
}

/// [`orchestrate`] with the arguments one by one.
pub fn orchestrate_args(
    args: impl IntoIterator<Item = impl AsRef<std::ffi::OsStr>>,
    cwd: &Path,
) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_orchestrate"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// An FMU `make fmu` packages into the workspace's `target/fmu/`, found from this crate's
/// directory.
pub fn packaged(file: &str) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"));
    let path = target.join("fmu").join(file);
    assert!(
        path.is_file(),
        "{} is missing: run make fmu (make test does it first)",
        path.display()
    );
    path
}

/// A directory under the system's temp dir, removed on drop.
pub struct TempDir(tempfile::TempDir);

impl TempDir {
    /// A new empty directory named after the test.
    pub fn new(name: &str) -> Self {
        let prefix = format!("orchestrator-test-{name}-");
        TempDir(tempfile::Builder::new().prefix(&prefix).tempdir().unwrap())
    }

    /// A path inside the directory.
    pub fn join(&self, p: &str) -> PathBuf {
        self.0.path().join(p)
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        self.0.path()
    }

    /// Writes `contents` to `file` in the directory; returns its path.
    pub fn write(&self, file: &str, contents: impl AsRef<[u8]>) -> PathBuf {
        let path = self.join(file);
        std::fs::write(&path, contents).unwrap();
        path
    }
}

/// Trains `config` with `backend` in run directory `dir` (created, or resumed), without a
/// progress bar; with `stop` the run stops after its first iteration's checkpoint.
pub fn train_in<B: Backend>(
    backend: &B,
    config: &RunConfig,
    dir: &Path,
    start: Start,
    stop: bool,
) -> training::TrainingReport {
    let rd = match start {
        Start::Fresh => RunDir::create(dir).unwrap(),
        Start::Resume => RunDir::open_for_resume(dir).unwrap().0,
    };
    train_on(backend, config, &rd, start, stop).unwrap()
}

/// [`training::train`] of `config` with `backend` into `rd`, on this process's threads and
/// without a progress bar; with `stop` the run stops after its first iteration's checkpoint.
pub fn train_on<B: Backend>(
    backend: &B,
    config: &RunConfig,
    rd: &RunDir,
    start: Start,
    stop: bool,
) -> anyhow::Result<training::TrainingReport> {
    let stop = Arc::new(AtomicBool::new(stop));
    training::train(
        backend,
        &Pool::Threads,
        config,
        rd,
        start,
        stop,
        ProgressDisplay::Log,
    )
}

/// Asserts that `text` contains every one of `parts` (and shows `text` when one is missing).
pub fn assert_mentions(text: &str, parts: &[&str]) {
    let missing: Vec<&str> = parts
        .iter()
        .copied()
        .filter(|p| !text.contains(p))
        .collect();
    assert!(missing.is_empty(), "{missing:?} not in: {text}");
}

/// A file of a run directory, as text.
pub fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A fake simulation: the robot walks `distance = 3 - mean((params - 0.3)^2) - slope penalty` metres,
/// with pitch and roll growing with the parameters and a little seeded "sensor noise". It falls
/// (halfway) when `params[0] > 0.8`. It fails (returns `Err`) on call number `fail_on_call`.
pub struct FakeSimulation {
    pub dimension: usize,
    pub fail_on_call: Option<usize>,
    pub calls: AtomicUsize,
}

impl FakeSimulation {
    pub fn new(config: &RunConfig) -> Self {
        FakeSimulation {
            dimension: config.parameter_count(),
            fail_on_call: None,
            calls: AtomicUsize::new(0),
        }
    }
}

pub struct FakeRunner<'a> {
    sim: &'a FakeSimulation,
    /// Per-thread state that must not influence results.
    episodes_run: u64,
}

impl EpisodeRunner for FakeRunner<'_> {
    fn run(
        &mut self,
        params: &[f64],
        world: &World,
        spec: &EpisodeSpec,
    ) -> anyhow::Result<EpisodeOutcome> {
        self.episodes_run += 1;
        let call = self.sim.calls.fetch_add(1, Ordering::SeqCst);
        if Some(call) == self.sim.fail_on_call {
            anyhow::bail!("FMU instance refused fmi2DoStep (fake)");
        }
        let d2: f64 =
            params.iter().map(|p| (p - 0.3) * (p - 0.3)).sum::<f64>() / params.len() as f64;
        let penalty = match world {
            World::Slope { angle_rad, .. } => angle_rad,
            World::HeightMap { h_max_m, .. } => &(h_max_m * 10.0),
            World::Flat { .. } => &0.0,
        };
        let noise = (seeds::mix(&[spec.seed]) >> 11) as f64 / (1u64 << 53) as f64;
        let distance = 3.0 - d2 - penalty + 0.01 * noise;
        let fallen = params[0] > 0.8;
        let steps = (spec.episode.duration_s / spec.episode.control_step_s).round() as usize;
        // A fall ends the episode halfway.
        let last = if fallen { steps / 2 } else { steps };
        let mut recording = EpisodeRecorder::new();
        for k in 1..=last {
            let t = k as f64 / steps as f64;
            recording.record(
                spec.episode.control_step_s,
                distance * t,
                0.05 + params[1].abs() * 0.1,
                0.02 * noise,
            );
        }
        Ok(EpisodeOutcome {
            recording,
            fallen,
            note: fallen.then(|| "fell (fake)".to_string()),
        })
    }
}

impl Backend for FakeSimulation {
    type Runner<'a>
        = FakeRunner<'a>
    where
        Self: 'a;
    fn search_space(&self, _config: &RunConfig) -> anyhow::Result<optim::SearchSpace> {
        Ok(optim::SearchSpace::uniform(self.dimension, -1.0, 1.0)?
            .with_init_range(vec![-0.05; self.dimension], vec![0.05; self.dimension])?)
    }
    fn make_runner(&self, _worker: usize, _config: &RunConfig) -> anyhow::Result<FakeRunner<'_>> {
        Ok(FakeRunner {
            sim: self,
            episodes_run: 0,
        })
    }
    fn open_loop_params(&self, _config: &RunConfig) -> Vec<f64> {
        vec![0.0; self.dimension]
    }
}
