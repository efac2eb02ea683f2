//! Held-out tests: a learned parameter vector against the open loop in worlds of the test
//! stream, which no training or validation world comes from (the paper's Fig. 10 and 12), and
//! the files `orchestrate generalize` writes.

use std::path::{Path, PathBuf};

use anyhow::Context;
use serde::{Deserialize, Serialize};

use crate::config::RunConfig;
use crate::episode::{Backend, WorldResult};
use crate::parallel::{run_jobs, world_jobs};
use crate::report::{generalization_csv, generalization_svg};
use crate::rundir::{serde_name, write_atomic};
use crate::world::{World, WorldStream};

/// Runs `params` once in each of `worlds` (episode `w` with seed `mix(seed, w)`), on the
/// configuration's worker threads.
pub fn evaluate_in_worlds<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    worlds: &[World],
    seed: u64,
) -> anyhow::Result<Vec<WorldResult>> {
    let jobs = world_jobs(params, worlds, seed);
    run_jobs(backend, config, &jobs, config.pso.workers)
}

/// `n` held-out test worlds of `config` (its `test.distribution`) drawn from `seed` on the test
/// stream, which no training or validation world comes from.
pub fn test_worlds(config: &RunConfig, n: usize, seed: u64) -> Vec<World> {
    config.test.distribution.draw(WorldStream::Test, seed, 0, n)
}

/// Closed loop (the learned vector) against open loop in the same worlds, with the same seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Generalization {
    /// The learned controller's episodes.
    pub closed_loop: Vec<WorldResult>,
    /// The open loop's episodes.
    pub open_loop: Vec<WorldResult>,
}

/// The figures of a held-out test (paper Fig. 10 and 12, and the text around them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TestFigures {
    /// Worlds tested.
    pub worlds: usize,
    /// Success distances and the share of worlds reaching each, (distance m, closed, open);
    /// the finish line when none are configured.
    pub success: Vec<(f64, f64, f64)>,
    /// Share of worlds where the closed loop's Eq. (19) fitness (with the experiment's betas:
    /// the distance on slopes) is at least the open loop's.
    pub closed_at_least_open: f64,
    /// Share of worlds where it is strictly larger ("better").
    pub closed_better: f64,
    /// Mean distance rho, closed and open loop, m.
    pub distance_m: (f64, f64),
    /// Mean |pitch|, closed and open loop, rad.
    pub mean_abs_pitch: (f64, f64),
    /// Mean |roll|, closed and open loop, rad.
    pub mean_abs_roll: (f64, f64),
    /// Mean speed rho / tau, closed and open loop, m/s.
    pub speed_m_s: (f64, f64),
}

/// `a / b - 1` (0 when `b` is 0).
pub fn relative_change(closed: f64, open: f64) -> f64 {
    if open != 0.0 {
        closed / open - 1.0
    } else {
        0.0
    }
}

impl Generalization {
    /// Share of worlds whose finish line was reached, closed and open loop.
    pub fn success_rates(&self) -> (f64, f64) {
        let rate = |r: &[WorldResult]| share(r, |w| w.score.finished);
        (rate(&self.closed_loop), rate(&self.open_loop))
    }

    /// Share of worlds where the closed loop's fitness is at least the open loop's.
    pub fn closed_at_least_open(&self) -> f64 {
        self.paired_share(|c, o| c.score.fitness >= o.score.fitness)
    }

    fn paired_share(&self, f: impl Fn(&WorldResult, &WorldResult) -> bool) -> f64 {
        if self.closed_loop.is_empty() {
            return 0.0;
        }
        let n = self
            .closed_loop
            .iter()
            .zip(&self.open_loop)
            .filter(|(c, o)| f(c, o))
            .count();
        n as f64 / self.closed_loop.len() as f64
    }

    /// The test's figures, with success measured at `success_m` (none: the finish line).
    pub fn figures(&self, success_m: &[f64]) -> TestFigures {
        let mean = |r: &[WorldResult], f: fn(&WorldResult) -> f64| {
            r.iter().map(f).sum::<f64>() / r.len().max(1) as f64
        };
        let both =
            |f: fn(&WorldResult) -> f64| (mean(&self.closed_loop, f), mean(&self.open_loop, f));
        let success = if success_m.is_empty() {
            let (c, o) = self.success_rates();
            let finish = self.closed_loop.first().and_then(|w| w.world.finish_m());
            finish.map(|d| vec![(d, c, o)]).unwrap_or_default()
        } else {
            success_m
                .iter()
                .map(|&d| {
                    let reach = |r: &[WorldResult]| share(r, |w| w.score.rho >= d - 1e-9);
                    (d, reach(&self.closed_loop), reach(&self.open_loop))
                })
                .collect()
        };
        TestFigures {
            worlds: self.closed_loop.len(),
            success,
            closed_at_least_open: self.closed_at_least_open(),
            closed_better: self.paired_share(|c, o| c.score.fitness > o.score.fitness),
            distance_m: both(|w| w.score.rho),
            mean_abs_pitch: both(|w| w.score.mean_abs_pitch),
            mean_abs_roll: both(|w| w.score.mean_abs_roll),
            speed_m_s: both(|w| w.score.rho / w.score.duration_s.max(1e-9)),
        }
    }
}

fn share(r: &[WorldResult], f: impl Fn(&WorldResult) -> bool) -> f64 {
    if r.is_empty() {
        0.0
    } else {
        r.iter().filter(|w| f(w)).count() as f64 / r.len() as f64
    }
}

/// The held-out test: `params` and the open loop in `worlds`, the same episode seeds for both,
/// with the configuration's test start offset.
pub fn test_against_open_loop<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    worlds: &[World],
    seed: u64,
) -> anyhow::Result<Generalization> {
    let cfg = config.for_test_episodes();
    let open = backend.open_loop_params(config);
    let mut jobs = world_jobs(params, worlds, seed);
    jobs.extend(world_jobs(&open, worlds, seed));
    let mut results = run_jobs(backend, &cfg, &jobs, cfg.pso.workers)?;
    let open_loop = results.split_off(worlds.len());
    Ok(Generalization {
        closed_loop: results,
        open_loop,
    })
}

/// The paper's generalization test: `params` and the open loop in `n` held-out worlds of the
/// configuration's test distribution.
pub fn generalize<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    n: usize,
    seed: u64,
) -> anyhow::Result<Generalization> {
    let worlds = test_worlds(config, n, seed);
    test_against_open_loop(backend, config, params, &worlds, seed)
}

/// The files of a held-out test in a directory.
pub const GENERALIZATION_FILES: [&str; 3] = [
    "generalization.csv",
    "generalization.svg",
    "generalization.json",
];

/// What [`generalize_into`] found and where it wrote it.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneralizationReport {
    /// The test's figures.
    pub figures: TestFigures,
    /// The directory of [`GENERALIZATION_FILES`].
    pub dir: PathBuf,
}

/// The paper's generalization test ([`generalize`]) of `params` in `config.test.worlds` worlds
/// of seed `seed`, written into `dir` (created if needed) as [`GENERALIZATION_FILES`]: one row
/// per world, the scatter plot of Fig. 10 / 12, and the whole result as JSON.
pub fn generalize_into<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    seed: u64,
    dir: &Path,
) -> anyhow::Result<GeneralizationReport> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let g = generalize(backend, config, params, config.test.worlds, seed)?;
    let title = format!(
        "{} / {}: {} held-out worlds ({}), closed vs open loop",
        serde_name(&config.experiment),
        serde_name(&config.sensor),
        config.test.worlds,
        config.test.distribution
    );
    let [csv, svg, json] = GENERALIZATION_FILES.map(|f| dir.join(f));
    let texts = [
        (csv, generalization_csv(&g)),
        (svg, generalization_svg(&g, &title)),
        (json, serde_json::to_string_pretty(&g)?),
    ];
    for (path, text) in texts {
        write_atomic(&path, text.as_bytes())
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(GeneralizationReport {
        figures: g.figures(&config.test.success_m),
        dir: dir.to_path_buf(),
    })
}
