//! Runs a campaign (`orchestrate reproduce`) step by step: training runs, held-out tests,
//! learning curves, cross-terrain transfer, the flat-ground trajectories of Fig. 6, the in-air
//! probe of Fig. 8 and the snapshots of Fig. 9, then the report.
//!
//! Every step writes its result atomically and is skipped when its file exists, and a training
//! run resumes from its checkpoint, so a campaign stopped by Ctrl-C or a crash continues where
//! it was with `reproduce --resume CAMPAIGN_DIR`, with nothing recomputed and nothing lost.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context;

use cosim::CosimBackend;
use experiments::config::{Experiment, RunConfig, Sensor, TestSet};

use experiments::params_file::load_params_for;
use experiments::{Backend, Pool, WorldResult};

use crate::spec::{
    is_complete, learning_curve_iterations, test_seed, CampaignDir, CampaignSpec, CampaignStatus,
    FlatTraces, RunKey, FIG9_PREFIX, WALL_TIME,
};
use cosim::World;
use experiments::generalization::{self, Generalization};
use experiments::progress::ProgressDisplay;
use experiments::rundir::{create_dir, load_json, save_file, save_json, serde_name, RunDir};
use experiments::training::{self, Start};
use experiments::validation::BestArchive;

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
                    experiments::rundir::utc_stamp(std::time::SystemTime::now())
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
    crate::report::write_report(spec, dir, status)
}

/// Runs a campaign step by step (skipping the steps whose results exist).
pub struct CampaignRunner<'a> {
    /// The campaign.
    pub spec: &'a CampaignSpec,
    /// Where it lives.
    pub dir: CampaignDir,
    /// The simulation.
    pub backend: &'a CosimBackend,
    /// Where the episodes run (this process's threads, or a dispatcher's ranks).
    pub pool: Pool,
    /// Worker threads (none: the presets' default, all cores).
    pub workers: Option<usize>,
    /// Set by Ctrl-C: stop after the current step (a training run after its iteration).
    pub stop: Arc<AtomicBool>,
    /// How training runs show their progress.
    pub progress: ProgressDisplay,
    /// Training runs trained at once (their evaluations share the workers, so one run's
    /// stragglers leave theirs to the others: what keeps many MPI ranks busy); 1: one after
    /// the other. Never changes a result.
    pub runs_at_once: usize,
    started: Instant,
    steps_done: AtomicUsize,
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
            pool: Pool::Threads,
            workers: None,
            stop,
            progress: ProgressDisplay::Auto,
            runs_at_once: 1,
            started: Instant::now(),
            steps_done: AtomicUsize::new(0),
        }
    }

    fn stopped(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }

    /// One log line per step: which, how far, elapsed.
    fn announce(&self, what: &str) {
        let step = self.steps_done.fetch_add(1, Ordering::SeqCst) + 1;
        log::info!(
            "campaign step {step}: {what} ({:.0} s into this session)",
            self.started.elapsed().as_secs_f64()
        );
    }

    /// Runs every step not yet done, then writes the report.
    pub fn run(&mut self) -> anyhow::Result<CampaignStatus> {
        let runs = self.spec.runs();
        if !self.train_all(&runs)? {
            return self.finish(CampaignStatus::Stopped);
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
            for run in runs.iter().filter(|r| self.spec.is_lead(r)) {
                for it in learning_curve_iterations(self.spec, run.experiment) {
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
        crate::report::write_report(self.spec, &self.dir, status)?;
        Ok(status)
    }

    /// Trains every run, [`CampaignRunner::runs_at_once`] at a time; false if stopped.
    fn train_all(&self, runs: &[RunKey]) -> anyhow::Result<bool> {
        let next = AtomicUsize::new(0);
        let all_finished = AtomicBool::new(true);
        let trainer = || -> anyhow::Result<()> {
            loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= runs.len() || self.stopped() {
                    return Ok(());
                }
                if !self.train(&runs[i], i, runs.len())? {
                    all_finished.store(false, Ordering::SeqCst);
                    return Ok(());
                }
            }
        };
        std::thread::scope(|s| {
            let trainers: Vec<_> = (0..self.runs_at_once.clamp(1, runs.len().max(1)))
                .map(|_| s.spawn(trainer))
                .collect();
            trainers
                .into_iter()
                .map(|t| t.join().expect("a training thread panicked"))
                .collect::<anyhow::Result<Vec<()>>>()
        })?;
        Ok(all_finished.load(Ordering::SeqCst) && !self.stopped())
    }

    /// Trains (or resumes, or skips) `run`; false if it was stopped.
    fn train(&self, run: &RunKey, index: usize, total: usize) -> anyhow::Result<bool> {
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
            "training {} ({}/{total}: {})",
            run.name(),
            index + 1,
            cfg.search_description()
        ));
        // Bars of runs side by side would draw over each other.
        let progress = if self.runs_at_once > 1 {
            ProgressDisplay::Log
        } else {
            self.progress
        };
        let report = training::train(
            self.backend,
            &self.pool,
            &cfg,
            &dir,
            start,
            self.stop.clone(),
            progress,
        )
        .with_context(|| format!("training {}", run.name()))?;
        Ok(report.status == optim::RunStatus::Finished)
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
            &self.pool,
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

    /// Each experiment's lead controller (its first sensor, repetition 0) on every other
    /// experiment's paper test.
    fn transfer(&mut self) -> anyhow::Result<()> {
        let experiments: Vec<Experiment> = self
            .spec
            .experiment_sensors()
            .into_iter()
            .map(|(e, _)| e)
            .collect();
        for &from in &experiments {
            let Some(sensor) = self.spec.lead_sensor(from) else {
                continue;
            };
            let key = RunKey {
                experiment: from,
                sensor,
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
                // The other experiment's worlds, test and episodes, with the network the
                // controller was trained with (the presets' networks differ).
                let mut cfg = self.spec.run_config(&target, self.workers)?;
                let run_dir = self.dir.run_dir(&key);
                let trained = RunConfig::from_resolved_file(&run_dir.join(RunDir::CONFIG))?;
                cfg.network = trained.network;
                let params = load_params_for(&run_dir.join(RunDir::BEST_PARAMS), &mut cfg)?;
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
        let csv = self.dir.path().join("results").join("probe-slope-gyro.csv");
        if !self.spec.runs().contains(&key) || csv.is_file() {
            return Ok(());
        }
        let cfg = self.spec.run_config(&key, self.workers)?;
        let params = chosen_params(&self.dir.run_dir(&key))?;
        self.announce("Fig. 8: the in-air probe of the slope controller");
        let controller = cfg.controller_for(&params)?;
        let trace =
            experiments::probe::run_probe(&controller, &experiments::probe::ProbeSpec::default())?;
        save_file(&csv, trace.csv().as_bytes())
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
        let chromium = match replay::browser::Chromium::find() {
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
        save_file(&html, page.to_html().as_bytes())?;
        let tmp = self.dir.path().join("results").join("fig9-snapshots");
        let figures = self.dir.path().join("figures");
        create_dir(&figures)?;
        // One at a time: two times may coincide (a place never reached).
        for (&t, name) in times.iter().zip(["before", "on", "after"]) {
            let files = replay::browser::snapshots(&chromium, &html, &[t], &tmp.join(name))?;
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
    ) -> anyhow::Result<(replay::Replay, Vec<(f64, f64)>)> {
        let open = self.backend.open_loop_params(cfg);
        let spec = experiments::episode_spec(cfg, seed);
        let mut runner = self.backend.make_runner(0, cfg)?;
        let mut tracks = Vec::new();
        let mut x_at = Vec::new();
        let mut scene = None;
        for (params, label, color) in [
            (params, "closed loop", replay::CLOSED_LOOP_COLOR),
            (&open, "open loop", replay::OPEN_LOOP_COLOR),
        ] {
            let mut rec = replay::TrackRecorder::new(label, color);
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
        let page = replay::Replay::new(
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

/// The times at which the trunk is 0.5 m into the run-up, halfway down the slope, and 0.4 m
/// past its foot (the last time for a place never reached).
fn snapshot_times(world: &World, x_at: &[(f64, f64)]) -> Vec<f64> {
    let x0 = x_at.first().map_or(0.0, |p| p.1);
    let layout = world.slope_layout();
    let slope = layout.map_or(1.0, |l| l.slope_m);
    let run_up = layout.map_or(cosim::world::SLOPE_RUN_UP_M, |l| l.run_up_m);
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

/// One episode of `params` in the first test world of `cfg`, as (t, pitch, roll) per step.
fn trajectory(
    backend: &CosimBackend,
    cfg: &RunConfig,
    params: &[f64],
) -> anyhow::Result<Vec<(f64, f64, f64)>> {
    let world = generalization::test_worlds(cfg, 1, 0).remove(0);
    let mut runner = backend.make_runner(0, cfg)?;
    let spec = experiments::episode_spec(cfg, 0);
    let mut out = Vec::new();
    runner.run_observed(params, &world, &spec, &mut |o| {
        out.push((o.time, o.rpy[1], o.rpy[0]));
    })?;
    Ok(out)
}

/// Whether the run in `dir` has done all `iterations` (its history has that many rows).
fn run_finished(dir: &Path, iterations: usize) -> bool {
    let history = std::fs::read_to_string(dir.join(RunDir::HISTORY)).unwrap_or_default();
    history.lines().count().saturating_sub(1) >= iterations
}

/// The chosen controller of a finished run (its `best_params.json`).
pub fn chosen_params(run_dir: &Path) -> anyhow::Result<Vec<f64>> {
    experiments::params_file::load_params(&run_dir.join(RunDir::BEST_PARAMS))
}
