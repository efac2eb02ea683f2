//! Held-out learning curves of finished runs (`orchestrate curve`): what a run had learned after
//! a few of its iterations, tested on the held-out worlds, against its budget in evaluations and
//! in episodes, one line per optimizer (the mean of its runs): the sample-efficiency figure.
//!
//! A point is the run's archived vector after that iteration (`best_history.json`: the PSO's
//! best so far, ARS's theta, sep-CMA-ES's mean), before any validation, so the curve shows the
//! search itself. The open loop is tested once per run, in the same worlds with the same seeds.
//! Wall time is not an axis of its own: every evaluation is the same number of episodes of the
//! same simulation whatever the optimizer, so the episode axis orders the optimizers as a wall
//! clock on a quiet machine would (the optimizers' own arithmetic, a few vectors per iteration,
//! is nothing beside an episode).

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Context;
use serde::{Deserialize, Serialize};

use crate::backend::Backend;
use crate::config::{RunConfig, TestSet};
use crate::figures::{Chart, Series, Style, RUN_CHART_SIZE};
use crate::generalization::{evaluate_in_worlds, test_worlds, Generalization, TestFigures};
use crate::jobs::Pool;
use crate::rundir::{serde_name, write_atomic, RunDir};
use crate::validation::BestArchive;

/// One point of a run's held-out learning curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// The run directory's name.
    pub run: String,
    /// Its optimizer.
    pub optimizer: String,
    /// The iteration after which the vector was archived.
    pub iteration: usize,
    /// Evaluations up to and including that iteration.
    pub evaluations: u64,
    /// Training episodes up to and including that iteration.
    pub episodes: u64,
    /// The held-out test of the vector (against the open loop).
    pub figures: TestFigures,
}

/// The held-out curve of the run in `run_dir` at `request.points` iterations spread evenly
/// from the first to the last one done, on `request.worlds` worlds of the test set
/// `request.set` drawn from `request.seed`.
pub fn run_curve<B: Backend>(
    backend: &B,
    pool: &Pool,
    run_dir: &Path,
    request: &CurveRequest,
) -> anyhow::Result<Vec<CurvePoint>> {
    let CurveRequest {
        points,
        worlds,
        seed,
        set,
    } = *request;
    let config = RunConfig::from_resolved_file(&run_dir.join(RunDir::CONFIG))
        .with_context(|| format!("{} is not a run directory", run_dir.display()))?;
    let config = set.apply(&config).with_context(|| {
        format!(
            "the {} configuration has no test.calibrated distribution",
            serde_name(&config.experiment)
        )
    })?;
    let archive = BestArchive::load(&run_dir.join(RunDir::BEST_HISTORY))?;
    let evaluations = evaluations_per_iteration(&run_dir.join(RunDir::HISTORY))?;
    anyhow::ensure!(
        !evaluations.is_empty() && !archive.entries.is_empty(),
        "{} has no iteration done yet",
        run_dir.display()
    );
    let test = test_worlds(&config, worlds, seed);
    let episode_config = config.for_test_episodes();
    let open_loop = evaluate_in_worlds(
        backend,
        pool,
        &episode_config,
        &backend.open_loop_params(&config),
        &test,
        seed,
    )?;
    let episodes_per_evaluation = config.training_worlds(0).len() as u64;
    let name = run_dir.file_name().map_or_else(
        || run_dir.display().to_string(),
        |n| n.to_string_lossy().into(),
    );
    let mut out = Vec::new();
    for iteration in spread(evaluations.len(), points) {
        let Some(entry) = archive.at(iteration) else {
            continue;
        };
        log::info!("{name}: held-out test of the vector after iteration {iteration}");
        let closed_loop =
            evaluate_in_worlds(backend, pool, &episode_config, &entry.position, &test, seed)?;
        let g = Generalization {
            closed_loop,
            open_loop: open_loop.clone(),
        };
        out.push(CurvePoint {
            run: name.clone(),
            optimizer: config.learner_name(),
            iteration,
            evaluations: evaluations[iteration],
            episodes: evaluations[iteration] * episodes_per_evaluation,
            figures: g.figures(&config.test.success_m),
        });
    }
    Ok(out)
}

/// What a curve was measured on: a run's points are kept (in `points/RUN.json` of the output
/// directory) and measured again only when one of these changes, so a stopped `orchestrate
/// curve` goes on where it stopped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CurveRequest {
    /// Points per run.
    pub points: usize,
    /// Held-out worlds per point.
    pub worlds: usize,
    /// Seed of the held-out worlds and episodes.
    pub seed: u64,
    /// The test set.
    pub set: TestSet,
}

#[derive(Serialize, Deserialize)]
struct KeptCurve {
    request: CurveRequest,
    iterations_done: usize,
    points: Vec<CurvePoint>,
}

/// The curves of every run in `runs`, each measured once for `request` and kept in
/// `out/points/`.
pub fn runs_curves<B: Backend>(
    backend: &B,
    pool: &Pool,
    runs: &[std::path::PathBuf],
    request: &CurveRequest,
    out: &Path,
) -> anyhow::Result<Vec<CurvePoint>> {
    let kept_dir = out.join("points");
    std::fs::create_dir_all(&kept_dir)
        .with_context(|| format!("cannot create {}", kept_dir.display()))?;
    let mut all = Vec::new();
    for run in runs {
        let name = run
            .file_name()
            .with_context(|| format!("{} names no run directory", run.display()))?
            .to_string_lossy()
            .into_owned();
        let iterations_done = evaluations_per_iteration(&run.join(RunDir::HISTORY))?.len();
        let kept_path = kept_dir.join(format!("{name}.json"));
        let kept: Option<KeptCurve> = std::fs::read(&kept_path)
            .ok()
            .and_then(|b| serde_json::from_slice(&b).ok())
            .filter(|k: &KeptCurve| k.request == *request && k.iterations_done == iterations_done);
        let points = match kept {
            Some(k) => k.points,
            None => {
                let points = run_curve(backend, pool, run, request)?;
                let kept = KeptCurve {
                    request: *request,
                    iterations_done,
                    points,
                };
                write_atomic(&kept_path, &serde_json::to_vec_pretty(&kept)?)
                    .with_context(|| format!("cannot write {}", kept_path.display()))?;
                kept.points
            }
        };
        all.extend(points);
    }
    Ok(all)
}

/// `n` iterations of `0..len` spread evenly, the first and the last included (also the
/// iterations of a campaign's learning curve).
pub fn spread(len: usize, n: usize) -> Vec<usize> {
    let last = len.saturating_sub(1);
    if n <= 1 {
        return vec![last];
    }
    let mut its: Vec<usize> = (0..n).map(|k| k * last / (n - 1)).collect();
    its.dedup();
    its
}

/// The `evaluations` column of a `history.csv`: evaluations done after each iteration.
fn evaluations_per_iteration(path: &Path) -> anyhow::Result<Vec<u64>> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut lines = text.lines();
    let column = lines
        .next()
        .and_then(|h| h.split(',').position(|c| c == "evaluations"))
        .with_context(|| format!("{} has no `evaluations` column", path.display()))?;
    lines
        .map(|l| {
            l.split(',')
                .nth(column)
                .and_then(|v| v.parse().ok())
                .with_context(|| format!("{}: a row without evaluations: {l}", path.display()))
        })
        .collect()
}

/// `curves.csv`: every point of every run.
pub fn curves_csv(points: &[CurvePoint]) -> String {
    let mut s = String::from(
        "run,optimizer,iteration,evaluations,episodes,success_distance_m,success_closed,success_open,closed_at_least_open,distance_closed_m,distance_open_m\n",
    );
    for p in points {
        let f = &p.figures;
        let (d, c, o) = f.success.first().copied().unwrap_or((f64::NAN, 0.0, 0.0));
        let _ = writeln!(
            s,
            "{},{},{},{},{},{d},{c},{o},{},{},{}",
            p.run,
            p.optimizer,
            p.iteration,
            p.evaluations,
            p.episodes,
            f.closed_at_least_open,
            f.distance_m.0,
            f.distance_m.1
        );
    }
    s
}

/// The points of one optimizer at one budget: the k-th point of each of its runs. Runs of one
/// configuration are measured at the same iterations, but their evaluation counts may differ a
/// little (sep-CMA-ES's uncertainty handling re-evaluates a varying number), so points are
/// matched by their place in the run, and the budget is the mean of theirs.
struct Budget<'a> {
    optimizer: &'a str,
    points: Vec<&'a CurvePoint>,
}

impl Budget<'_> {
    fn mean(&self, f: impl Fn(&CurvePoint) -> f64) -> f64 {
        self.points.iter().map(|p| f(p)).sum::<f64>() / self.points.len() as f64
    }
    fn episodes(&self) -> f64 {
        self.mean(|p| p.episodes as f64)
    }
    fn evaluations(&self) -> f64 {
        self.mean(|p| p.evaluations as f64)
    }
}

/// Held-out success of the closed loop and of the open loop at a point (fractions).
fn closed_success(p: &CurvePoint) -> f64 {
    p.figures.success.first().map_or(f64::NAN, |s| s.1)
}
fn open_success(p: &CurvePoint) -> f64 {
    p.figures.success.first().map_or(f64::NAN, |s| s.2)
}

/// Every optimizer's budgets, optimizers in their order of appearance, budgets in order.
fn budgets(points: &[CurvePoint]) -> Vec<Budget<'_>> {
    let mut place: Vec<(&str, usize)> = Vec::new();
    let mut out: Vec<(usize, Budget)> = Vec::new();
    let mut optimizers: Vec<&str> = Vec::new();
    for p in points {
        if !optimizers.contains(&p.optimizer.as_str()) {
            optimizers.push(&p.optimizer);
        }
        let k = match place.iter_mut().find(|(run, _)| *run == p.run) {
            Some((_, n)) => {
                *n += 1;
                *n
            }
            None => {
                place.push((&p.run, 0));
                0
            }
        };
        match out
            .iter_mut()
            .find(|(i, b)| *i == k && b.optimizer == p.optimizer)
        {
            Some((_, b)) => b.points.push(p),
            None => out.push((
                k,
                Budget {
                    optimizer: &p.optimizer,
                    points: vec![p],
                },
            )),
        }
    }
    out.sort_by_key(|(k, b)| (optimizers.iter().position(|o| *o == b.optimizer), *k));
    out.into_iter().map(|(_, b)| b).collect()
}

/// Every point as a table: one row per optimizer and budget (the k-th point of each of its
/// runs, at the mean of their episodes and evaluations), the mean of its runs there and their
/// range.
pub fn curves_table(points: &[CurvePoint]) -> String {
    let budgets = budgets(points);
    // the optimizer column: 12 wide, or as wide as the longest name ("ars + normalized inputs")
    let width = budgets
        .iter()
        .map(|b| b.optimizer.len())
        .fold(12, usize::max);
    let mut s = format!(
        "{:<width$} {:>9} {:>12} {:>5} {:>22} {:>10} {:>10}\n",
        "optimizer",
        "episodes",
        "evaluations",
        "runs",
        "success % mean (range)",
        "open %",
        ">= open %"
    );
    for b in budgets {
        let (lo, hi) = b
            .points
            .iter()
            .map(|p| 100.0 * closed_success(p))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, z), x| {
                (a.min(x), z.max(x))
            });
        let _ = writeln!(
            s,
            "{:<width$} {:>9.0} {:>12.0} {:>5} {:>22} {:>10.0} {:>10.0}",
            b.optimizer,
            b.episodes(),
            b.evaluations(),
            b.points.len(),
            format!("{:.0} ({lo:.0}-{hi:.0})", 100.0 * b.mean(closed_success)),
            100.0 * b.mean(open_success),
            100.0 * b.mean(|p| p.figures.closed_at_least_open)
        );
    }
    s
}

/// The sample-efficiency chart: held-out success (%) against training episodes, one line per
/// optimizer through the means of its runs at each budget (see [`curves_table`]), and the open
/// loop.
pub fn curves_chart(title: &str, points: &[CurvePoint]) -> Chart {
    let budgets = budgets(points);
    let mut lines: Vec<(&str, Series)> = Vec::new();
    for b in &budgets {
        let xy = (b.episodes(), 100.0 * b.mean(closed_success));
        match lines.iter_mut().find(|(o, _)| *o == b.optimizer) {
            Some((_, line)) => line.points.push(xy),
            None => lines.push((
                b.optimizer,
                Series {
                    label: format!("{} (mean of {} runs)", b.optimizer, b.points.len()),
                    points: vec![xy],
                    style: Style::Line,
                },
            )),
        }
    }
    let mut series: Vec<Series> = lines.into_iter().map(|(_, line)| line).collect();
    if let Some(first) = budgets.first() {
        let level = 100.0 * first.mean(open_success);
        let xs = points.iter().map(|p| p.episodes as f64);
        let lo = xs.clone().fold(f64::INFINITY, f64::min);
        let hi = xs.fold(f64::NEG_INFINITY, f64::max);
        series.push(Series {
            label: "open loop".into(),
            points: vec![(lo, level), (hi, level)],
            style: Style::DashedLine,
        });
    }
    // Every optimizer plays the same episodes per evaluation here; say so on the axis.
    let per_evaluation: Vec<u64> = points
        .iter()
        .map(|p| p.episodes / p.evaluations.max(1))
        .collect();
    let x_label = match per_evaluation.first() {
        Some(&k) if per_evaluation.iter().all(|&e| e == k) => {
            format!("training episodes ({k} per evaluation)")
        }
        _ => "training episodes".to_string(),
    };
    Chart {
        title: title.to_string(),
        x_label,
        y_label: "held-out success (%)".into(),
        series,
        y_range: Some((0.0, 100.0)),
        ..Chart::default()
    }
}

/// Writes `curves.csv` and `curves.svg` of `points` into `dir`.
pub fn write_curves(dir: &Path, title: &str, points: &[CurvePoint]) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let csv = dir.join("curves.csv");
    write_atomic(&csv, curves_csv(points).as_bytes())
        .with_context(|| format!("cannot write {}", csv.display()))?;
    let svg = dir.join("curves.svg");
    let chart = curves_chart(title, points).svg(RUN_CHART_SIZE.0, RUN_CHART_SIZE.1)?;
    write_atomic(&svg, chart.as_bytes()).with_context(|| format!("cannot write {}", svg.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(run: &str, optimizer: &str, evaluations: u64, closed: f64) -> CurvePoint {
        CurvePoint {
            run: run.into(),
            optimizer: optimizer.into(),
            iteration: 0,
            evaluations,
            episodes: 4 * evaluations,
            figures: TestFigures {
                worlds: 10,
                success: vec![(5.0, closed, 0.1)],
                closed_at_least_open: 1.0,
                closed_better: 1.0,
                distance_m: (1.0, 1.0),
                mean_abs_pitch: (0.1, 0.1),
                mean_abs_roll: (0.1, 0.1),
                speed_m_s: (0.1, 0.1),
            },
        }
    }

    #[test]
    fn runs_are_matched_by_the_place_of_their_points_not_by_equal_counts() {
        // Two sep-CMA-ES runs whose uncertainty handling re-evaluated different numbers.
        let points = [
            point("a", "sep-cma-es", 23, 0.1),
            point("a", "sep-cma-es", 1200, 0.5),
            point("b", "sep-cma-es", 24, 0.3),
            point("b", "sep-cma-es", 1208, 0.7),
            point("c", "pso", 16, 0.0),
        ];
        let table = curves_table(&points);
        let rows: Vec<Vec<&str>> = table
            .lines()
            .skip(1)
            .map(|l| l.split_whitespace().collect())
            .collect();
        assert_eq!(rows.len(), 3, "{table}");
        assert_eq!(
            rows[0][..6],
            ["sep-cma-es", "94", "24", "2", "20", "(10-30)"]
        );
        assert_eq!(
            rows[1][..6],
            ["sep-cma-es", "4816", "1204", "2", "60", "(50-70)"]
        );
        assert_eq!(rows[2][..4], ["pso", "64", "16", "1"]);
        let chart = curves_chart("t", &points);
        assert_eq!(chart.series[0].points.len(), 2);
        assert_eq!(chart.series[0].points[1], (4816.0, 60.0));
        assert_eq!(chart.series[1].points, vec![(64.0, 0.0)]);
        assert_eq!(chart.series[2].label, "open loop");
    }

    #[test]
    fn spread_takes_the_first_and_the_last() {
        assert_eq!(spread(37, 4), vec![0, 12, 24, 36]);
        assert_eq!(spread(3, 5), vec![0, 1, 2]);
        assert_eq!(spread(10, 1), vec![9]);
    }
}
