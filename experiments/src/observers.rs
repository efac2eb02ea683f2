//! The observers of a training run's optimizer: `history.csv` (one row per iteration) and
//! `fitness.svg` (redrawn after every iteration, with the report's chart engine).

use std::fs::OpenOptions;
use std::io::Write;
use std::path::PathBuf;

use optim::{BoxError, IterationStats, Observer, Progress, RunStart};

use crate::figures::{Chart, FigureError, Series, Style, RUN_CHART_SIZE};
use crate::rundir::save_file;

/// The PSO's columns of `history.csv`, then [`crate::fitness::EvaluationFigures::NAMES`].
pub const PSO_COLUMNS: [&str; 6] = [
    "iteration",
    "min",
    "mean",
    "max",
    "best_so_far",
    "evaluations",
];

/// The CSV header of `history.csv`: the PSO's figures, then the particles' means of each
/// evaluation's figures (`crate::fitness::EvaluationFigures`: mean |pitch| and |roll| in rad,
/// share of episodes finished, distance in m; paper Fig. 11 right).
pub fn history_header() -> String {
    PSO_COLUMNS
        .iter()
        .chain(crate::fitness::EvaluationFigures::NAMES.iter())
        .copied()
        .collect::<Vec<_>>()
        .join(",")
}

fn csv_row(s: &IterationStats) -> String {
    // `{}` prints the shortest text that reads back as the same f64.
    let mut row = format!(
        "{},{},{},{},{},{}",
        s.iteration, s.min, s.mean, s.max, s.best_so_far, s.evaluations
    );
    let columns = crate::fitness::EvaluationFigures::NAMES.len();
    for k in 0..columns {
        match s.aux_mean.get(k) {
            Some(v) => row += &format!(",{v}"),
            None => row += ",",
        }
    }
    row + "\n"
}

/// The whole `history.csv` text for a history.
pub fn history_csv(history: &[IterationStats]) -> String {
    let mut out = history_header() + "\n";
    for s in history {
        out.push_str(&csv_row(s));
    }
    out
}

/// Keeps `history.csv` in step with the run: rewritten whole at the start (so a resumed run's
/// file holds the checkpoint's history even if the last row was lost), one row appended per
/// iteration.
pub struct HistoryCsv {
    path: PathBuf,
}

impl HistoryCsv {
    /// Writes to `path`.
    pub fn new(path: PathBuf) -> Self {
        HistoryCsv { path }
    }
}

impl Observer for HistoryCsv {
    fn on_start(&mut self, start: &RunStart<'_>) -> Result<(), BoxError> {
        save_file(&self.path, history_csv(start.history).as_bytes())
            .map_err(|e| format!("{e:#}"))?;
        Ok(())
    }

    fn on_iteration(&mut self, p: &Progress<'_>) -> Result<(), BoxError> {
        let mut f = OpenOptions::new()
            .append(true)
            .open(&self.path)
            .map_err(|e| format!("cannot append to {}: {e}", self.path.display()))?;
        f.write_all(csv_row(p.stats).as_bytes())?;
        Ok(())
    }
}

/// Redraws `fitness.svg` after every iteration (cheap next to an iteration of episodes), so a
/// running optimization can be watched.
pub struct FitnessPlot {
    path: PathBuf,
    title: String,
    history: Vec<IterationStats>,
}

impl FitnessPlot {
    /// Draws to `path` with `title`.
    pub fn new(path: PathBuf, title: String) -> Self {
        FitnessPlot {
            path,
            title,
            history: Vec::new(),
        }
    }
}

impl Observer for FitnessPlot {
    fn on_start(&mut self, start: &RunStart<'_>) -> Result<(), BoxError> {
        self.history = start.history.to_vec();
        Ok(())
    }

    fn on_iteration(&mut self, p: &Progress<'_>) -> Result<(), BoxError> {
        self.history.push(p.stats.clone());
        match fitness_svg(&self.history, &self.title) {
            Ok(svg) => save_file(&self.path, svg.as_bytes()).map_err(|e| format!("{e:#}"))?,
            // No finite fitness yet (every episode blew up): nothing to draw, the run goes on.
            Err(e) => log::debug!("fitness.svg not drawn: {e}"),
        }
        Ok(())
    }
}

/// A line chart of min, mean and max fitness per iteration, and the best so far (dashed; the
/// paper's Fig. 7 and 11). Non-finite values are left out of the lines.
pub fn fitness_svg(history: &[IterationStats], title: &str) -> Result<String, FigureError> {
    let line = |label: &str, style: Style, get: fn(&IterationStats) -> f64| Series {
        label: label.into(),
        points: history
            .iter()
            .map(|s| (s.iteration as f64, get(s)))
            .collect(),
        style,
    };
    Chart {
        title: title.into(),
        x_label: "iteration".into(),
        y_label: "fitness".into(),
        series: vec![
            line("max", Style::Line, |s| s.max),
            line("mean", Style::Line, |s| s.mean),
            line("min", Style::Line, |s| s.min),
            line("best so far", Style::DashedLine, |s| s.best_so_far),
        ],
        ..Chart::default()
    }
    .svg(RUN_CHART_SIZE.0, RUN_CHART_SIZE.1)
}

/// The first iteration whose best-so-far equals the final best.
pub fn best_iteration(history: &[IterationStats]) -> Option<usize> {
    let last = history.last()?.best_so_far;
    history
        .iter()
        .find(|s| s.best_so_far == last)
        .map(|s| s.iteration)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stats(i: usize, min: f64, mean: f64, max: f64, best: f64) -> IterationStats {
        IterationStats {
            iteration: i,
            min,
            mean,
            max,
            best_so_far: best,
            evaluations: (i as u64 + 1) * 10,
            aux_mean: vec![0.01 * i as f64, 0.02, 0.5, 1.5],
        }
    }

    #[test]
    fn csv_has_a_header_and_one_exact_row_per_iteration() {
        let h = vec![
            stats(0, 0.1, 0.2, 0.3, 0.3),
            stats(1, 0.0, 1.0 / 3.0, 2.5, 2.5),
        ];
        let csv = history_csv(&h);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "iteration,min,mean,max,best_so_far,evaluations,mean_abs_pitch,mean_abs_roll,success,distance"
        );
        assert_eq!(lines.len(), 3);
        let mean: f64 = lines[2].split(',').nth(2).unwrap().parse().unwrap();
        assert_eq!(mean, 1.0 / 3.0);
        // The evaluation figures (paper Fig. 11 right) follow, in the header's order.
        let row: Vec<f64> = lines[2].split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(row[6..], [0.01, 0.02, 0.5, 1.5]);
        assert_eq!(best_iteration(&h), Some(1));
    }

    #[test]
    fn fitness_chart_draws_four_series_with_their_legend() {
        let h: Vec<_> = (0..50)
            .map(|i| {
                let b = 3.9 * (1.0 - (-(i as f64) / 10.0).exp());
                stats(i, 0.0, b / 2.0, b, b)
            })
            .collect();
        let svg = fitness_svg(&h, "slope / gyro <test>").unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        for label in ["max", "mean", "min", "best so far"] {
            assert!(svg.lines().any(|l| l.trim() == label), "legend {label}");
        }
        assert!(svg.contains("&lt;test&gt;"), "the title is escaped");
        // A non-finite value is left out; no finite value at all is an error, not a picture.
        assert!(fitness_svg(&[stats(0, f64::NEG_INFINITY, 1.0, 1.0, 1.0)], "one").is_ok());
        assert!(fitness_svg(&[], "empty").is_err());
    }
}
