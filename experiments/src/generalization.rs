//! Held-out tests: a learned parameter vector against the open loop in worlds of the test
//! stream, which no training or validation world comes from (the paper's Fig. 10 and 12), and
//! the files `orchestrate generalize` writes.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::config::RunConfig;
use cosim::World;

use crate::backend::{Backend, WorldResult};
use crate::figures::{Chart, FigureError, Series, Style, RUN_CHART_SIZE};
use crate::jobs::{run_jobs, world_jobs, Pool};
use crate::rundir::{create_dir, save_file, serde_name};
use crate::worlds::WorldStream;

/// Runs `params` once in each of `worlds` (episode `w` with seed `mix(seed, w)`), on the
/// configuration's worker threads.
pub fn evaluate_in_worlds<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    params: &[f64],
    worlds: &[World],
    seed: u64,
) -> anyhow::Result<Vec<WorldResult>> {
    let jobs = world_jobs(params, worlds, seed);
    run_jobs(backend, pool, config, &jobs)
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

/// The paper's generalization test: `params` and the open loop in `n` held-out worlds of the
/// configuration's test distribution, the same episode seeds for both, with the
/// configuration's test start offset.
pub fn generalize<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    params: &[f64],
    n: usize,
    seed: u64,
) -> anyhow::Result<Generalization> {
    let worlds = test_worlds(config, n, seed);
    let cfg = config.for_test_episodes();
    let open = backend.open_loop_params(config);
    let mut jobs = world_jobs(params, &worlds, seed);
    jobs.extend(world_jobs(&open, &worlds, seed));
    let mut results = run_jobs(backend, pool, &cfg, &jobs)?;
    let open_loop = results.split_off(worlds.len());
    Ok(Generalization {
        closed_loop: results,
        open_loop,
    })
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
    pool: &Pool,
    config: &RunConfig,
    params: &[f64],
    seed: u64,
    dir: &Path,
) -> anyhow::Result<GeneralizationReport> {
    create_dir(dir)?;
    let g = generalize(backend, pool, config, params, config.test.worlds, seed)?;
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
        (svg, generalization_svg(&g, &title)?),
        (json, serde_json::to_string_pretty(&g)?),
    ];
    for (path, text) in texts {
        save_file(&path, text.as_bytes())?;
    }
    Ok(GeneralizationReport {
        figures: g.figures(&config.test.success_m),
        dir: dir.to_path_buf(),
    })
}

/// The x value of a generalization world in its plot and CSV, and the axis label: the slope
/// angle in degrees, the height map's largest height in cm, or the world's index on flat ground.
pub fn world_x(world: &World, index: usize) -> (f64, &'static str) {
    match *world {
        World::Slope { angle_rad, .. } => (angle_rad.to_degrees(), "slope angle (deg)"),
        World::HeightMap { h_max_m, .. } => (100.0 * h_max_m, "largest height of the map (cm)"),
        World::Flat { .. } => (index as f64, "world"),
    }
}

/// The header of `generalization.csv`.
pub const GENERALIZATION_HEADER: &str = "world_index,world,x,seed,closed_distance_m,closed_finished,closed_fallen,closed_fitness,open_distance_m,open_finished,open_fallen,open_fitness";

/// `generalization.csv`: one row per world, closed and open loop side by side.
pub fn generalization_csv(g: &Generalization) -> String {
    let mut out = format!("{GENERALIZATION_HEADER}\n");
    for (i, (c, o)) in g.closed_loop.iter().zip(&g.open_loop).enumerate() {
        let (x, _) = world_x(&c.world, i);
        out += &format!(
            "{i},{},{x},{},{},{},{},{},{},{},{},{}\n",
            c.world,
            c.seed,
            c.score.rho,
            u8::from(c.score.finished),
            u8::from(c.fallen),
            c.score.fitness,
            o.score.rho,
            u8::from(o.score.finished),
            u8::from(o.fallen),
            o.score.fitness
        );
    }
    out
}

/// A scatter plot of the travelled distance in each random world, closed loop against open
/// loop (their success rates in the legend), over the slope angle or the map height, with the
/// success distance dashed (the paper's Fig. 10 and 12).
pub fn generalization_svg(g: &Generalization, title: &str) -> Result<String, FigureError> {
    let points = |rs: &[WorldResult]| -> Vec<(f64, f64)> {
        (rs.iter().enumerate())
            .map(|(i, r)| (world_x(&r.world, i).0, r.score.rho.max(0.0)))
            .collect()
    };
    let label = g
        .closed_loop
        .first()
        .map_or("world", |r| world_x(&r.world, 0).1);
    let finish = g.closed_loop.first().and_then(|r| r.world.finish_m());
    let (closed, open) = g.success_rates();
    let mut series = vec![
        Series {
            label: format!("closed loop, success {:.0}%", 100.0 * closed),
            points: points(&g.closed_loop),
            style: Style::Points,
        },
        Series {
            label: format!("open loop, success {:.0}%", 100.0 * open),
            points: points(&g.open_loop),
            style: Style::Points,
        },
    ];
    let (x0, x1) = (series[0].points.iter())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.0))
        });
    let x_range = if x0 < x1 {
        (x0, x1)
    } else {
        (x0 - 1.0, x0 + 1.0)
    };
    if let Some(f) = finish {
        series.push(Series {
            label: format!("success distance {f} m"),
            points: vec![(x_range.0, f), (x_range.1, f)],
            style: Style::DashedLine,
        });
    }
    let farthest = (g.closed_loop.iter().chain(&g.open_loop))
        .map(|r| r.score.rho)
        .filter(|v| v.is_finite())
        .fold(finish.unwrap_or(0.0), f64::max)
        .max(0.5);
    Chart {
        title: title.into(),
        x_label: label.into(),
        y_label: "distance travelled (m)".into(),
        series,
        // 5% headroom, so points on the finish line do not sit on the frame.
        y_range: Some((0.0, 1.05 * farthest)),
        x_range: Some(x_range),
    }
    .svg(RUN_CHART_SIZE.0, RUN_CHART_SIZE.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn world_result(angle: f64, rho: f64) -> WorldResult {
        WorldResult {
            world: World::Slope {
                angle_rad: angle,
                course_m: 5.0,
            },
            seed: 1,
            fallen: rho < 5.0,
            score: crate::fitness::EpisodeScore {
                rho,
                theta_pitch: 1.0,
                theta_roll: 1.0,
                fitness: rho,
                mean_abs_pitch: 0.0,
                mean_abs_roll: 0.0,
                duration_s: 10.0,
                finished: rho >= 5.0,
            },
        }
    }

    #[test]
    fn generalization_csv_and_plot_show_every_world() {
        let g = Generalization {
            closed_loop: vec![world_result(0.3, 5.0), world_result(0.5, 2.0)],
            open_loop: vec![world_result(0.3, 1.0), world_result(0.5, 0.5)],
        };
        let csv = generalization_csv(&g);
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(rows[0], GENERALIZATION_HEADER);
        assert_eq!(rows.len(), 3);
        let cols: Vec<&str> = rows[1].split(',').collect();
        assert_eq!(cols.len(), GENERALIZATION_HEADER.split(',').count());
        // x is the angle in degrees; closed 5 m finished, open 1 m not.
        assert!((cols[2].parse::<f64>().unwrap() - 0.3f64.to_degrees()).abs() < 1e-12);
        assert_eq!((cols[4], cols[5], cols[8], cols[9]), ("5", "1", "1", "0"));
        let svg = generalization_svg(&g, "slope").unwrap();
        let text = |t: &str| svg.lines().any(|l| l.trim() == t);
        assert!(text("closed loop, success 50%") && text("open loop, success 0%"));
        assert!(text("slope angle (deg)") && text("success distance 5 m"));
    }
}
