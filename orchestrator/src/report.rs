//! What a run reports: `history.csv`, `fitness.svg` (observers of the PSO) and `summary.txt`;
//! the held-out test's `generalization.csv` and `.svg`; and what every subcommand prints, as
//! `Display` impls: a training run's summary, an evaluated episode, a validation score, a
//! held-out test's figures, the benchmark's table.

use std::fmt;
use std::fs::OpenOptions;
use std::io::Write;
use std::path::PathBuf;

use pso::{BoxError, IterationStats, Observer, Progress, RunStart};

use crate::bench::{BenchResult, BenchSetup, BenchTable};
use crate::evaluation::{Drawn, Evaluation};
use crate::generalization::{GeneralizationReport, TestFigures};
use crate::rundir::write_atomic;
use crate::training::TrainingReport;
use crate::validation::ValidationScore;

/// The PSO's columns of `history.csv`, then [`crate::training::EvaluationFigures::NAMES`].
pub const PSO_COLUMNS: [&str; 6] = [
    "iteration",
    "min",
    "mean",
    "max",
    "best_so_far",
    "evaluations",
];

/// The CSV header of `history.csv`: the PSO's figures, then the particles' means of each
/// evaluation's figures (`crate::training::EvaluationFigures`: mean |pitch| and |roll| in rad,
/// share of episodes finished, distance in m; paper Fig. 11 right).
pub fn history_header() -> String {
    PSO_COLUMNS
        .iter()
        .chain(crate::training::EvaluationFigures::NAMES.iter())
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
    let columns = crate::training::EvaluationFigures::NAMES.len();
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
        write_atomic(&self.path, history_csv(start.history).as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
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
        write_atomic(
            &self.path,
            fitness_svg(&self.history, &self.title).as_bytes(),
        )
        .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
        Ok(())
    }
}

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` ticks over `span`.
fn tick_step(span: f64, target: f64) -> f64 {
    let raw = (span / target).max(f64::MIN_POSITIVE);
    let magnitude = 10f64.powf(raw.log10().floor());
    let r = raw / magnitude;
    let nice = if r <= 1.0 {
        1.0
    } else if r <= 2.0 {
        2.0
    } else if r <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * magnitude
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

// Geometry shared by the charts, in pixels: the canvas, its margins and the plot area.
const W: f64 = 760.0;
const H: f64 = 440.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 150.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 50.0;
const PLOT_W: f64 = W - LEFT - RIGHT;
const PLOT_H: f64 = H - TOP - BOTTOM;

/// The axes of a chart: data ranges and tick steps.
struct Axes {
    x0: f64,
    x1: f64,
    xstep: f64,
    y0: f64,
    y1: f64,
    ystep: f64,
}

impl Axes {
    fn px(&self, x: f64) -> f64 {
        LEFT + (x - self.x0) / (self.x1 - self.x0) * PLOT_W
    }

    fn py(&self, y: f64) -> f64 {
        TOP + (1.0 - (y - self.y0) / (self.y1 - self.y0)) * PLOT_H
    }

    /// The opening of the SVG: title, horizontal grid with y ticks, x ticks, frame and labels.
    fn open_svg(&self, title: &str, xlabel: &str, ylabel: &str) -> String {
        let mut svg = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\" font-family=\"sans-serif\" font-size=\"12\">\n\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
             <text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n",
            LEFT + PLOT_W / 2.0,
            escape(title)
        );
        let mut y = self.y0;
        while y <= self.y1 + self.ystep * 1e-9 {
            let yy = self.py(y);
            svg += &format!(
                "<line x1=\"{LEFT}\" y1=\"{yy:.1}\" x2=\"{:.1}\" y2=\"{yy:.1}\" stroke=\"#ddd\"/>\
                 <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n",
                LEFT + PLOT_W,
                LEFT - 6.0,
                yy + 4.0,
                format_tick(y, self.ystep)
            );
            y += self.ystep;
        }
        let mut x = self.x0;
        while x <= self.x1 + self.xstep * 1e-9 {
            let xx = self.px(x);
            svg += &format!(
                "<line x1=\"{xx:.1}\" y1=\"{:.1}\" x2=\"{xx:.1}\" y2=\"{:.1}\" stroke=\"#333\"/>\
                 <text x=\"{xx:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\n",
                TOP + PLOT_H,
                TOP + PLOT_H + 5.0,
                TOP + PLOT_H + 19.0,
                format_tick(x, self.xstep)
            );
            x += self.xstep;
        }
        svg += &format!(
            "<rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{PLOT_W}\" height=\"{PLOT_H}\" fill=\"none\" stroke=\"#333\"/>\n\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\n\
             <text transform=\"translate(18 {:.1}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
            LEFT + PLOT_W / 2.0,
            H - 12.0,
            escape(xlabel),
            TOP + PLOT_H / 2.0,
            escape(ylabel)
        );
        svg
    }
}

/// The axes of [`fitness_svg`]: every iteration, and the finite fitness values' range (unit
/// range when there are none, widened when flat) rounded out to whole ticks.
fn fitness_axes(history: &[IterationStats]) -> Axes {
    let finite = history
        .iter()
        .flat_map(|s| [s.min, s.mean, s.max, s.best_so_far])
        .filter(|v| v.is_finite());
    let (mut y0, mut y1) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !y0.is_finite() {
        (y0, y1) = (0.0, 1.0);
    }
    if y1 - y0 < 1e-12 {
        (y0, y1) = (y0 - 0.5, y1 + 0.5);
    }
    let ystep = tick_step(y1 - y0, 6.0);
    let (y0, y1) = ((y0 / ystep).floor() * ystep, (y1 / ystep).ceil() * ystep);
    let x1 = history.last().map_or(1.0, |s| s.iteration.max(1) as f64);
    let xstep = tick_step(x1, 8.0).max(1.0);
    Axes {
        x0: 0.0,
        x1,
        xstep,
        y0,
        y1,
        ystep,
    }
}

/// An SVG line chart of min, mean and max fitness per iteration, and the best so far (the
/// paper's Fig. 7 and 11). Hand-written: four polylines and two axes do not need a plotting
/// library. Non-finite values are left out of the lines.
pub fn fitness_svg(history: &[IterationStats], title: &str) -> String {
    let pw = PLOT_W;
    let axes = fitness_axes(history);
    let px = |x: f64| axes.px(x);
    let py = |y: f64| axes.py(y);
    let mut svg = axes.open_svg(title, "iteration", "fitness");
    type Series = (
        &'static str,
        &'static str,
        &'static str,
        fn(&IterationStats) -> f64,
    );
    let series: [Series; 4] = [
        ("max", "#2a9d3f", "", |s| s.max),
        ("mean", "#1f5fbf", "", |s| s.mean),
        ("min", "#c83232", "", |s| s.min),
        ("best so far", "#000", " stroke-dasharray=\"5 3\"", |s| {
            s.best_so_far
        }),
    ];
    for (k, (name, color, dash, get)) in series.iter().enumerate() {
        let points: Vec<String> = history
            .iter()
            .filter(|s| get(s).is_finite())
            .map(|s| format!("{:.1},{:.1}", px(s.iteration as f64), py(get(s))))
            .collect();
        svg += &format!(
            "<polyline fill=\"none\" stroke=\"{color}\" stroke-width=\"1.5\"{dash} points=\"{}\"/>\n",
            points.join(" ")
        );
        let ly = TOP + 14.0 + 20.0 * k as f64;
        svg += &format!(
            "<line x1=\"{:.1}\" y1=\"{ly:.1}\" x2=\"{:.1}\" y2=\"{ly:.1}\" stroke=\"{color}\" stroke-width=\"2\"{dash}/>\
             <text x=\"{:.1}\" y=\"{:.1}\">{name}</text>\n",
            LEFT + pw + 14.0,
            LEFT + pw + 40.0,
            LEFT + pw + 46.0,
            ly + 4.0
        );
    }
    svg += "</svg>\n";
    svg
}

fn format_tick(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    format!("{v:.decimals$}")
}

/// The facts `summary.txt` is made of.
#[derive(Debug, Clone)]
pub struct Summary {
    /// "finished" or "stopped after iteration N (continue with ...)".
    pub status: String,
    /// Experiment and sensor, e.g. "slope / gyro".
    pub experiment: String,
    /// The worlds, one per line.
    pub worlds: Vec<String>,
    /// The chosen controller and its validation score (none: the PSO's best, unvalidated).
    pub validation: Option<String>,
    /// Particles x iterations done / configured.
    pub particles: usize,
    /// Iterations done.
    pub iterations_done: usize,
    /// Iterations configured.
    pub iterations: usize,
    /// Parameter vector length.
    pub dimension: usize,
    /// Best fitness.
    pub best_fitness: f64,
    /// First iteration that reached it.
    pub best_iteration: Option<usize>,
    /// Evaluations (particles x iterations done).
    pub evaluations: u64,
    /// Wall-clock time of this session, s.
    pub elapsed_s: f64,
    /// Run seed.
    pub seed: u64,
}

impl Summary {
    /// The text of `summary.txt`.
    pub fn text(&self) -> String {
        let mut s = String::new();
        s += &format!("status:        {}\n", self.status);
        s += &format!("experiment:    {}\n", self.experiment);
        s += &format!("worlds:        {}\n", self.worlds.join("; "));
        s += &format!(
            "swarm:         {} particles x {}/{} iterations, {} parameters, seed {}\n",
            self.particles, self.iterations_done, self.iterations, self.dimension, self.seed
        );
        s += &format!("best fitness:  {}\n", self.best_fitness);
        if let Some(i) = self.best_iteration {
            s += &format!("first reached: iteration {i}\n");
        }
        match &self.validation {
            Some(v) => s += &format!("chosen:        {v}\n"),
            None => s += "chosen:        the PSO's best (not validated)\n",
        }
        s += &format!(
            "evaluations:   {} ({:.1} s this session)\n",
            self.evaluations, self.elapsed_s
        );
        s
    }
}

/// A held-out test's figures as lines of text (what `generalize` prints).
impl fmt::Display for TestFigures {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use crate::generalization::relative_change as change;
        for (d, c, o) in &self.success {
            writeln!(
                f,
                "success at {d} m: closed loop {:.0} %, open loop {:.0} % ({} worlds)",
                100.0 * c,
                100.0 * o,
                self.worlds
            )?;
        }
        writeln!(
            f,
            "closed loop >= open loop in {:.0} % of the worlds, better in {:.0} %",
            100.0 * self.closed_at_least_open,
            100.0 * self.closed_better
        )?;
        let (dc, dopen) = self.distance_m;
        writeln!(
            f,
            "distance: closed loop {dc:.3} m, open loop {dopen:.3} m on average ({:+.0} %)",
            100.0 * change(dc, dopen)
        )?;
        for (name, (c, o)) in [("pitch", self.mean_abs_pitch), ("roll", self.mean_abs_roll)] {
            writeln!(
                f,
                "mean |{name}|: closed loop {c:.4} rad, open loop {o:.4} rad ({:+.0} %)",
                100.0 * change(c, o)
            )?;
        }
        let (vc, vo) = self.speed_m_s;
        writeln!(
            f,
            "speed: closed loop {vc:.3} m/s, open loop {vo:.3} m/s ({:+.1} %)",
            100.0 * change(vc, vo)
        )
    }
}

/// The figures, then where the files are.
impl fmt::Display for GeneralizationReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.figures)?;
        writeln!(
            f,
            "results in {} (generalization.csv, .svg, .json)",
            self.dir.display()
        )
    }
}

/// The text report of one episode (what `evaluate` prints), then the files it wrote.
impl fmt::Display for Evaluation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (s, outcome) = (&self.score, &self.outcome);
        let end = if outcome.fallen {
            format!("fell: {}", outcome.note.as_deref().unwrap_or("?"))
        } else if s.finished {
            "reached the finish line".to_string()
        } else {
            "time limit".to_string()
        };
        let speed = if s.duration_s > 0.0 {
            outcome.recording.distance_m / s.duration_s
        } else {
            0.0
        };
        writeln!(f, "world          {}", self.world)?;
        writeln!(f, "controller     {}", self.controller)?;
        writeln!(f, "ended          {end}")?;
        writeln!(f, "duration       {:.3} s (tau)", s.duration_s)?;
        writeln!(
            f,
            "distance       {:.3} m (rho, capped at the finish)",
            s.rho
        )?;
        writeln!(f, "speed          {speed:.3} m/s")?;
        for (name, mean, theta, axis, beta) in [
            (
                "pitch",
                s.mean_abs_pitch,
                s.theta_pitch,
                "P",
                self.weights.beta_pitch,
            ),
            (
                "roll",
                s.mean_abs_roll,
                s.theta_roll,
                "R",
                self.weights.beta_roll,
            ),
        ] {
            let label = format!("mean |{name}|");
            writeln!(
                f,
                "{label:<15}{mean:.4} rad ({:.2} deg) -> Theta_{axis} {theta:.4} (beta_{axis} {beta})",
                mean.to_degrees(),
            )?;
        }
        writeln!(f, "fitness        {} (Eq. 19)", s.fitness)?;
        writeln!(
            f,
            "wall time      {:.2} s ({:.0}x real time)",
            self.wall_s,
            s.duration_s / self.wall_s.max(1e-9)
        )?;
        if let Some(p) = &self.trajectory {
            writeln!(f, "trajectory     {}", p.display())?;
        }
        for d in &self.drawn {
            writeln!(f, "{d}")?;
        }
        Ok(())
    }
}

/// A file of a replay, as `evaluate` lists it.
impl fmt::Display for Drawn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Drawn::Page(p, bytes) => write!(
                f,
                "replay         {} ({:.1} MB; open it in a browser)",
                p.display(),
                *bytes as f64 / 1e6
            ),
            Drawn::Snapshot(p) => write!(f, "snapshot       {}", p.display()),
        }
    }
}

/// What `validate` prints.
impl fmt::Display for ValidationScore {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "validation fitness {} (mean Eq. 19 over {} validation worlds of seed {}), {:.0} % finished",
            self.candidate.validation_fitness,
            self.worlds,
            self.seed,
            100.0 * self.candidate.validation_success
        )
    }
}

/// The line `bench` prints before it measures.
impl fmt::Display for BenchSetup {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} episodes of {} s in {} per case, fastest of {} round(s); {} cores",
            self.episodes,
            self.config.episode.duration_s,
            self.world,
            self.rounds.max(1),
            std::thread::available_parallelism().map_or(1, |n| n.get())
        )
    }
}

/// The benchmark's table, then the FMU's overhead and the scaling to 2 workers with their
/// targets.
impl fmt::Display for BenchTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "controller  workers  episodes/s  simulated s / wall s  CPU ms / simulated s   (fmu+plant: the plant FMU too)"
        )?;
        for (name, r) in &self.cases {
            writeln!(
                f,
                "{name:<10}  {:>7}  {:>10.2}  {:>20.1}  {:>20.2}",
                r.workers,
                r.episodes_per_s(),
                r.realtime_factor(),
                r.cpu_ms_per_simulated_s()
            )?;
        }
        let (Some(n1), Some(f1), Some(n2), Some(f2)) = (
            self.case("native", 1),
            self.case("fmu", 1),
            self.case("native", 2),
            self.case("fmu", 2),
        ) else {
            return Ok(());
        };
        let overhead =
            |fmu: &BenchResult, nat: &BenchResult| 100.0 * (fmu.wall_s / nat.wall_s - 1.0);
        writeln!(
            f,
            "FMU overhead over native: {:+.1}% (1 worker), {:+.1}% (2 workers)   [target <= 5%]",
            overhead(f1, n1),
            overhead(f2, n2)
        )?;
        if let (Some(p1), Some(p2)) = (self.case("fmu+plant", 1), self.case("fmu+plant", 2)) {
            let cpu = |a: &BenchResult, b: &BenchResult| {
                100.0 * (a.cpu_ms_per_simulated_s() / b.cpu_ms_per_simulated_s() - 1.0)
            };
            writeln!(
                f,
                "plant FMU over in-process plant: {:+.1}% wall, {:+.1}% CPU (1 worker); {:+.1}% wall, {:+.1}% CPU (2 workers)   [target <= 5%]",
                overhead(p1, f1),
                cpu(p1, f1),
                overhead(p2, f2),
                cpu(p2, f2)
            )?;
        }
        writeln!(
            f,
            "2 workers / 1 worker:     {:.2}x (native), {:.2}x (FMU)           [target >= 1.8x]",
            n2.episodes_per_s() / n1.episodes_per_s(),
            f2.episodes_per_s() / f1.episodes_per_s()
        )
    }
}

/// `summary.txt`'s text, then where the run directory is (what a training run prints).
impl fmt::Display for TrainingReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.summary.text())?;
        writeln!(f, "results in {}", self.dir.display())
    }
}

/// The first iteration whose best-so-far equals the final best.
pub fn best_iteration(history: &[IterationStats]) -> Option<usize> {
    let last = history.last()?.best_so_far;
    history
        .iter()
        .find(|s| s.best_so_far == last)
        .map(|s| s.iteration)
}

/// The x value of a generalization world in its plot and CSV, and the axis label: the slope
/// angle in degrees, the height map's largest height in cm, or the world's index on flat ground.
pub(crate) fn world_x(world: &crate::world::World, index: usize) -> (f64, &'static str) {
    match *world {
        crate::world::World::Slope { angle_rad, .. } => {
            (angle_rad.to_degrees(), "slope angle (deg)")
        }
        crate::world::World::HeightMap { h_max_m, .. } => {
            (100.0 * h_max_m, "largest height of the map (cm)")
        }
        crate::world::World::Flat { .. } => (index as f64, "world"),
    }
}

/// The header of `generalization.csv`.
pub const GENERALIZATION_HEADER: &str = "world_index,world,x,seed,closed_distance_m,closed_finished,closed_fallen,closed_fitness,open_distance_m,open_finished,open_fallen,open_fitness";

/// `generalization.csv`: one row per world, closed and open loop side by side.
pub fn generalization_csv(g: &crate::generalization::Generalization) -> String {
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

/// The axes of [`generalization_svg`]: the worlds' x values (a unit range around a single
/// one), the distances from 0 to the farthest (at least the finish line, 0.5 m) with 5 %
/// headroom.
fn generalization_axes(
    g: &crate::generalization::Generalization,
    xs: &[f64],
    finish: Option<f64>,
) -> Axes {
    let (mut x0, mut x1) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if !x0.is_finite() {
        (x0, x1) = (0.0, 1.0);
    } else if x1 <= x0 {
        (x0, x1) = (x0 - 1.0, x1 + 1.0);
    }
    let dmax = g
        .closed_loop
        .iter()
        .chain(&g.open_loop)
        .map(|r| r.score.rho)
        .filter(|v| v.is_finite())
        .fold(finish.unwrap_or(0.0), f64::max)
        .max(0.5);
    let ystep = tick_step(dmax, 6.0);
    // 5% headroom, so points on the finish line do not sit on the frame.
    let y1 = (1.05 * dmax / ystep).ceil() * ystep;
    let xstep = tick_step(x1 - x0, 8.0);
    let (x0, x1) = ((x0 / xstep).floor() * xstep, (x1 / xstep).ceil() * xstep);
    Axes {
        x0,
        x1,
        xstep,
        y0: 0.0,
        y1,
        ystep,
    }
}

/// The legend of [`generalization_svg`], with the success rates `closed` and `open`.
fn generalization_legend(closed: f64, open: f64) -> String {
    let lx = LEFT + PLOT_W + 14.0;
    format!(
        "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3.5\" fill=\"#1f5fbf\"/><text x=\"{:.1}\" y=\"{:.1}\">closed loop</text>\n\
         <text x=\"{:.1}\" y=\"{:.1}\">success {:.0}%</text>\n\
         <path d=\"M{:.1},{:.1}l8,8m0,-8l-8,8\" stroke=\"#c83232\" stroke-width=\"1.5\"/><text x=\"{:.1}\" y=\"{:.1}\">open loop</text>\n\
         <text x=\"{:.1}\" y=\"{:.1}\">success {:.0}%</text>\n",
        lx + 4.0,
        TOP + 14.0,
        lx + 16.0,
        TOP + 18.0,
        lx + 16.0,
        TOP + 34.0,
        100.0 * closed,
        lx,
        TOP + 56.0,
        lx + 16.0,
        TOP + 64.0,
        lx + 16.0,
        TOP + 80.0,
        100.0 * open
    )
}

/// A scatter plot of the travelled distance in each random world, closed loop (blue dots)
/// against open loop (red crosses), over the slope angle or the map height, with the success
/// distance dashed (the paper's Fig. 10 and 12).
pub fn generalization_svg(g: &crate::generalization::Generalization, title: &str) -> String {
    let pw = PLOT_W;
    let xs: Vec<f64> = g
        .closed_loop
        .iter()
        .enumerate()
        .map(|(i, r)| world_x(&r.world, i).0)
        .collect();
    let label = g
        .closed_loop
        .first()
        .map_or("world", |r| world_x(&r.world, 0).1);
    let finish = g.closed_loop.first().and_then(|r| r.world.finish_m());
    let axes = generalization_axes(g, &xs, finish);
    let px = |x: f64| axes.px(x);
    let py = |y: f64| axes.py(y);
    let (closed, open) = g.success_rates();
    let mut svg = axes.open_svg(title, label, "distance travelled (m)");
    if let Some(f) = finish {
        svg += &format!(
            "<line x1=\"{LEFT}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"#000\" stroke-dasharray=\"5 3\"/>\n",
            py(f),
            LEFT + pw,
            py(f)
        );
    }
    for (x, r) in xs.iter().zip(&g.open_loop) {
        let (cx, cy) = (px(*x), py(r.score.rho.max(0.0)));
        svg += &format!(
            "<path d=\"M{:.1},{:.1}l8,8m0,-8l-8,8\" stroke=\"#c83232\" stroke-width=\"1.5\"/>\n",
            cx - 4.0,
            cy - 4.0
        );
    }
    for (x, r) in xs.iter().zip(&g.closed_loop) {
        svg += &format!(
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3.5\" fill=\"#1f5fbf\" fill-opacity=\"0.8\"/>\n",
            px(*x),
            py(r.score.rho.max(0.0))
        );
    }
    svg += &generalization_legend(closed, open);
    svg += "</svg>\n";
    svg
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
    fn svg_draws_four_series_inside_the_plot_area() {
        let h: Vec<_> = (0..50)
            .map(|i| {
                let b = 3.9 * (1.0 - (-(i as f64) / 10.0).exp());
                stats(i, 0.0, b / 2.0, b, b)
            })
            .collect();
        let svg = fitness_svg(&h, "slope / gyro <test>");
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<polyline").count(), 4);
        assert!(svg.contains("&lt;test&gt;"));
        // Every plotted point lies in the plot rectangle.
        for poly in svg.split("points=\"").skip(1) {
            let pts = poly.split('"').next().unwrap();
            assert_eq!(pts.split(' ').count(), 50);
            for p in pts.split(' ') {
                let (x, y) = p.split_once(',').unwrap();
                let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
                assert!(
                    (70.0..=610.1).contains(&x) && (40.0..=390.1).contains(&y),
                    "{p}"
                );
            }
        }
        // Degenerate inputs still give a valid picture.
        assert!(fitness_svg(&[], "empty").contains("</svg>"));
        assert!(
            fitness_svg(&[stats(0, f64::NEG_INFINITY, 1.0, 1.0, 1.0)], "one").contains("</svg>")
        );
    }

    #[test]
    fn ticks_are_nice() {
        assert_eq!(tick_step(3.9, 6.0), 1.0);
        assert_eq!(tick_step(300.0, 8.0), 50.0);
        assert!((tick_step(0.07, 6.0) - 0.02).abs() < 1e-15);
    }

    fn world_result(angle: f64, rho: f64) -> crate::episode::WorldResult {
        crate::episode::WorldResult {
            world: crate::world::World::Slope {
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
        let g = crate::generalization::Generalization {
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
        let svg = generalization_svg(&g, "slope");
        assert_eq!(svg.matches("<circle").count(), 2 + 1, "two worlds + legend");
        assert!(svg.contains("success 50%") && svg.contains("success 0%"));
        assert!(svg.contains("slope angle (deg)"));
    }
}
