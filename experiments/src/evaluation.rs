//! `orchestrate evaluate`: one parameter vector in one world, scored by Eq. (19)-(21), with its
//! trajectory as CSV and its 3-D replay (the open loop overlaid, PNG snapshots) on request.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use cosim::{CosimBackend, CosimRunner, EpisodeOutcome, EpisodeSpec, World};
use physics_ode::{Observation, Plant, TrajectoryWriter};
use replay::TrackRecorder;

use crate::backend::{episode_spec, Backend, WorldResult};
use crate::config::RunConfig;
use crate::fitness::{score, EpisodeScore, FitnessWeights};
use crate::rundir::{create_dir, save_file};

/// What to run and write.
#[derive(Debug, Clone)]
pub struct EvaluationRequest {
    /// The world.
    pub world: World,
    /// The episode's seed (sensor noise, start offset).
    pub seed: u64,
    /// Where the parameter vector came from, for the replay's title.
    pub label: String,
    /// Write the trajectory (one row per control step) as CSV here.
    pub csv: Option<PathBuf>,
    /// Draw a 3-D replay.
    pub replay: Option<ReplayRequest>,
}

/// A 3-D replay of the episode (see [`crate::replay`]).
#[derive(Debug, Clone, Default)]
pub struct ReplayRequest {
    /// The page; none: `replay.html` in the snapshots' directory.
    pub page: Option<PathBuf>,
    /// Also run the open loop with the same seed and overlay it.
    pub open_loop: bool,
    /// PNG snapshots at these times (s), into this directory (needs headless Chromium).
    pub snapshots: Option<(Vec<f64>, PathBuf)>,
}

/// A file of the replay.
#[derive(Debug, Clone, PartialEq)]
pub enum Drawn {
    /// The replay page and its size in bytes.
    Page(PathBuf, u64),
    /// A PNG snapshot.
    Snapshot(PathBuf),
}

/// One evaluated episode.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// The world.
    pub world: World,
    /// The episode's seed.
    pub seed: u64,
    /// Which controller ran.
    pub controller: String,
    /// What the episode produced.
    pub outcome: EpisodeOutcome,
    /// Eq. (19) and its factors.
    pub score: EpisodeScore,
    /// The exponents the score was computed with.
    pub weights: FitnessWeights,
    /// Wall-clock time of the episode, s.
    pub wall_s: f64,
    /// The trajectory CSV, if written.
    pub trajectory: Option<PathBuf>,
    /// The replay's files.
    pub drawn: Vec<Drawn>,
}

impl Evaluation {
    /// The episode as a row of a test (`evaluate --json`).
    pub fn result(&self) -> WorldResult {
        WorldResult {
            world: self.world.clone(),
            seed: self.seed,
            fallen: self.outcome.fallen,
            score: self.score.clone(),
        }
    }
}

/// Runs `params` once as `request` says, with `config`'s episode settings, and writes the
/// trajectory and the replay asked for.
pub fn evaluate(
    backend: &CosimBackend,
    config: &RunConfig,
    params: &[f64],
    request: &EvaluationRequest,
) -> anyhow::Result<Evaluation> {
    let world = &request.world;
    let mut runner = backend.make_runner(0, config)?;
    let spec = episode_spec(config, request.seed);
    let mut track = request
        .replay
        .is_some()
        .then(|| TrackRecorder::new("closed loop", replay::CLOSED_LOOP_COLOR));
    let started = Instant::now();
    let outcome = run_recorded(
        &mut runner,
        params,
        world,
        &spec,
        request.csv.as_deref(),
        track.as_mut(),
    )?;
    let wall_s = started.elapsed().as_secs_f64();
    let drawn = match (track, &request.replay) {
        (Some(track), Some(r)) => {
            let closed = track.finish(&outcome, world)?;
            let open = r.open_loop.then(|| backend.open_loop_params(config));
            let title = format!("{world}: {}", request.label);
            let subtitle = format!("seed {}, {}", request.seed, backend.describe());
            let page = Page {
                title: &title,
                subtitle: &subtitle,
                world,
                spec: &spec,
            };
            draw_replay(&mut runner, r, &page, closed, open.as_deref())?
        }
        _ => Vec::new(),
    };
    Ok(Evaluation {
        world: world.clone(),
        seed: request.seed,
        controller: backend.describe(),
        score: score(&outcome.recording, world.finish_m(), config.fitness),
        outcome,
        weights: config.fitness,
        wall_s,
        trajectory: request.csv.clone(),
        drawn,
    })
}

/// Runs the episode, writing the trajectory CSV to `csv` and recording `track` as it goes.
fn run_recorded(
    runner: &mut CosimRunner<'_>,
    params: &[f64],
    world: &World,
    spec: &EpisodeSpec,
    csv: Option<&Path>,
    track: Option<&mut TrackRecorder>,
) -> anyhow::Result<EpisodeOutcome> {
    let cannot_write = |p: &Path| format!("cannot write {}", p.display());
    let mut writer = match csv {
        Some(p) => Some(
            TrajectoryWriter::new(BufWriter::new(
                File::create(p).with_context(|| format!("cannot create {}", p.display()))?,
            ))
            .with_context(|| cannot_write(p))?,
        ),
        None => None,
    };
    let mut write_error = None;
    let mut write = |o: &Observation| {
        if let Some(w) = writer.as_mut() {
            if let Err(e) = w.write(o) {
                write_error.get_or_insert(e);
            }
        }
    };
    let outcome = match track {
        // Only the replay reads the plant's bodies, and so needs the in-process plant.
        Some(t) => runner.run_inspected(params, world, spec, &mut |plant: &Plant, o| {
            t.record(plant, o);
            write(o);
        })?,
        None => runner.run_observed(params, world, spec, &mut write)?,
    };
    if let (Some(w), Some(p)) = (writer, csv) {
        if let Some(e) = write_error {
            return Err(e).with_context(|| cannot_write(p));
        }
        w.finish().with_context(|| cannot_write(p))?;
    }
    Ok(outcome)
}

/// What the replay page shows besides the tracks.
struct Page<'a> {
    title: &'a str,
    subtitle: &'a str,
    world: &'a World,
    spec: &'a EpisodeSpec,
}

/// Writes the replay page (and the snapshots) of the closed loop, with the open loop of
/// `open_params` run in the same episode and overlaid when given.
fn draw_replay(
    runner: &mut CosimRunner<'_>,
    request: &ReplayRequest,
    page: &Page<'_>,
    (closed, scene): (replay::Track, replay::Scene),
    open_params: Option<&[f64]>,
) -> anyhow::Result<Vec<Drawn>> {
    let mut tracks = vec![closed];
    if let Some(open) = open_params {
        let mut rec = TrackRecorder::new("open loop", replay::OPEN_LOOP_COLOR);
        let outcome =
            runner.run_inspected(open, page.world, page.spec, &mut |p, o| rec.record(p, o))?;
        tracks.push(rec.finish(&outcome, page.world)?.0);
    }
    let html = match (&request.page, &request.snapshots) {
        (Some(p), _) => p.clone(),
        (None, Some((_, dir))) => {
            create_dir(dir)?;
            dir.join("replay.html")
        }
        (None, None) => anyhow::bail!("a replay needs a page or a snapshot directory"),
    };
    let page = replay::Replay::new(page.title, page.subtitle, page.world, scene, tracks);
    save_file(&html, page.to_html().as_bytes())?;
    let size = std::fs::metadata(&html).map_or(0, |m| m.len());
    let mut drawn = vec![Drawn::Page(html.clone(), size)];
    if let Some((times, dir)) = &request.snapshots {
        let chromium = replay::browser::Chromium::find()?;
        for f in replay::browser::snapshots(&chromium, &html, times, dir)? {
            drawn.push(Drawn::Snapshot(f));
        }
    }
    Ok(drawn)
}
