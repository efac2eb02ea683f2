//! The campaign's report: `REPORT.md` and its SVG figures, made only from what the campaign
//! directory holds (run directories and result files), so that re-running the report on the
//! same directory gives the same text, and a test can check every number against its source.

use std::fmt::Write as _;
use std::path::Path;

use crate::spec::{
    learning_curve_iterations, test_seed, CampaignDir, CampaignSpec, CampaignStatus, FlatTraces,
    RunKey,
};
use experiments::config::{Experiment, RunConfig, Sensor, TestSet};
use experiments::figures::{
    grouped_bars_with_points_svg, stacked_svg, Chart, FigureError, Series, Style,
};
use experiments::generalization::world_x;
use experiments::generalization::{relative_change, Generalization, TestFigures};
use experiments::rundir::{create_dir, load_json, save_file, serde_name, RunDir};

/// The paper's numbers the report puts next to ours (Section III).
pub mod paper {
    /// Slope, closed-loop success on 100 random 0.3-0.5 rad, 5 m slopes (Fig. 10).
    pub const SLOPE_CLOSED: f64 = 0.85;
    /// Slope, open-loop success on the same slopes.
    pub const SLOPE_OPEN: f64 = 0.26;
    /// Slope, share of worlds where the closed loop did at least as well.
    pub const SLOPE_AT_LEAST_OPEN: f64 = 1.0;
    /// Height map, closed-loop success at 2, 2.6 and 2.9 m (Fig. 12).
    pub const MAP_CLOSED: [f64; 3] = [0.57, 0.49, 0.40];
    /// Height map, open-loop success at 2, 2.6 and 2.9 m.
    pub const MAP_OPEN: [f64; 3] = [0.25, 0.13, 0.09];
    /// Height map, share of worlds where the closed loop was better.
    pub const MAP_BETTER: f64 = 0.74;
    /// Height map, mean distance change.
    pub const MAP_DISTANCE: f64 = 0.41;
    /// Flat ground, change of the mean |pitch| and |roll| (Section III-B).
    pub const FLAT_PITCH: f64 = -0.32;
    /// See [`FLAT_PITCH`].
    pub const FLAT_ROLL: f64 = -0.89;
}

/// What the report reads of one run.
struct RunData {
    key: RunKey,
    history: History,
    tests: Vec<(TestSet, TestFigures, Generalization)>,
}

/// Writes `REPORT.md` and `figures/*.svg` into the campaign directory.
pub fn write_report(
    spec: &CampaignSpec,
    dir: &CampaignDir,
    status: CampaignStatus,
) -> anyhow::Result<()> {
    create_dir(&dir.path().join("figures"))?;
    let runs = read_runs(spec, dir)?;
    let sessions: Vec<f64> = load_json(&dir.result(crate::spec::WALL_TIME))?.unwrap_or_default();
    let mut md = header(spec, status, &runs, &sessions);
    md += &summary_table(spec, &runs);
    for (e, sensors) in spec.experiment_sensors() {
        md += &experiment_section(spec, dir, e, &sensors, &runs)?;
    }
    md += &inputs_section(spec, dir, &runs)?;
    md += &learning_curve_section(spec, dir)?;
    md += &transfer_section(spec, dir)?;
    md += &flat_trajectory_section(dir)?;
    md += &probe_section(dir)?;
    md += &snapshot_section(spec, dir)?;
    md += FOOTER;
    let path = dir.report();
    save_file(&path, md.as_bytes())
}

fn read_runs(spec: &CampaignSpec, dir: &CampaignDir) -> anyhow::Result<Vec<RunData>> {
    let mut out = Vec::new();
    for key in spec.runs() {
        let run_dir = dir.run_dir(&key);
        let history = History::read(&run_dir.join(RunDir::HISTORY));
        let mut tests = Vec::new();
        for set in TestSet::ALL {
            let name = format!("test-{}-{}", key.name(), serde_name(&set));
            if let Some(g) = load_json::<Generalization>(&dir.result(&name))? {
                let cfg = config_as_run(spec, dir, &key)?;
                tests.push((set, g.figures(&cfg.test.success_m), g));
            }
        }
        out.push(RunData {
            key,
            history,
            tests,
        });
    }
    Ok(out)
}

/// A run's `history.csv`, its columns looked up by name.
#[derive(Debug, Default)]
pub struct History {
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl History {
    /// Reads `path` (empty cells as NaN; an empty history if the file is missing).
    pub fn read(path: &Path) -> Self {
        let Ok(text) = std::fs::read_to_string(path) else {
            return Self::default();
        };
        let mut lines = text.lines();
        let columns = lines
            .next()
            .unwrap_or_default()
            .split(',')
            .map(String::from)
            .collect();
        let rows = lines
            .map(|l| {
                l.split(',')
                    .map(|c| c.parse::<f64>().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect();
        History { columns, rows }
    }

    /// Whether it has no iteration.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Column `name` against the iteration (NaN where the file has no such column).
    pub fn column(&self, name: &str) -> Vec<(f64, f64)> {
        let k = self.columns.iter().position(|c| c == name);
        self.rows
            .iter()
            .map(|row| {
                (
                    row[0],
                    k.and_then(|k| row.get(k).copied()).unwrap_or(f64::NAN),
                )
            })
            .collect()
    }

    /// The last value of column `name` (NaN if none).
    pub fn last(&self, name: &str) -> f64 {
        self.column(name).last().map_or(f64::NAN, |p| p.1)
    }
}

fn header(
    spec: &CampaignSpec,
    status: CampaignStatus,
    runs: &[RunData],
    sessions: &[f64],
) -> String {
    let done = runs.iter().filter(|r| !r.tests.is_empty()).count();
    let mut s = String::from("# Reproduction report\n\n");
    // An experiment may have its own repetitions: say so where it does.
    let own: Vec<String> = spec
        .experiments
        .iter()
        .filter_map(|e| e.repetitions.map(|r| (e, r)))
        .filter(|(_, r)| *r != spec.repetitions)
        .map(|(e, r)| format!("{} {r}", serde_name(&e.experiment)))
        .collect();
    let most = spec
        .experiments
        .iter()
        .map(|e| e.repetitions.unwrap_or(spec.repetitions))
        .max()
        .unwrap_or(spec.repetitions);
    let repetitions = if own.is_empty() {
        format!("{} repetition(s)", spec.repetitions)
    } else {
        format!("{} repetition(s) ({})", spec.repetitions, own.join(", "))
    };
    let _ = writeln!(
        s,
        "Scale **{}**: {} per run, {repetitions} (seeds {}..{}), {} held-out worlds per test (test seed stream {}, disjoint from training and validation).",
        spec.scale,
        searches(spec),
        spec.seed,
        spec.seed + most as u64 - 1,
        spec.test_worlds,
        test_seed(spec)
    );
    let _ = writeln!(
        s,
        "The paper's scale is 100 particles x 300 iterations, 3 repetitions, 100 test worlds. {} runs; wall-clock time {:.0} min in {} session(s).\n",
        runs.len(),
        sessions.iter().sum::<f64>() / 60.0,
        sessions.len()
    );
    if status == CampaignStatus::Stopped {
        let _ = writeln!(
            s,
            "**Incomplete:** the campaign was stopped; {done} of {} runs are tested so far. Continue with `orchestrate reproduce --resume DIR`.\n",
            runs.len()
        );
    }
    s += "Every number below is computed from the files of this directory (`runs/*/`, `results/*.json`). ";
    s += "Figures with several repetitions are given as mean ± standard deviation over repetitions.\n\n";
    s
}

/// `mean ± sd` of percentages (`mean` alone for one value, `-` for none).
fn pct(values: &[f64]) -> String {
    match values.len() {
        0 => "-".into(),
        1 => format!("{:.0} %", 100.0 * values[0]),
        n => {
            let m = values.iter().sum::<f64>() / n as f64;
            let var = values.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1) as f64;
            format!("{:.0} ± {:.0} %", 100.0 * m, 100.0 * var.sqrt())
        }
    }
}

/// `pct` with a sign on the mean.
fn signed_pct(values: &[f64]) -> String {
    let p = pct(values);
    if !values.is_empty() && mean(values) >= 0.0 {
        format!("+{p}")
    } else {
        p
    }
}

fn figures_of(runs: &[RunData], e: Experiment, s: Sensor, set: TestSet) -> Vec<&TestFigures> {
    runs.iter()
        .filter(|r| r.key.experiment == e && r.key.sensor == s)
        .flat_map(|r| r.tests.iter().filter(|t| t.0 == set).map(|t| &t.1))
        .collect()
}

fn collect(f: &[&TestFigures], pick: impl Fn(&TestFigures) -> f64) -> Vec<f64> {
    f.iter().map(|t| pick(t)).collect()
}

fn summary_table(spec: &CampaignSpec, runs: &[RunData]) -> String {
    let mut s = String::from("## Every figure next to the paper's\n\n");
    s += "| experiment | figure | paper | here, paper's test set | here, calibrated set | target: paper's / calibrated set |\n|---|---|---|---|---|---|\n";
    for (e, sensors) in spec.experiment_sensors() {
        for sensor in sensors {
            for row in paper_rows(e, sensor, runs) {
                s += &row;
            }
        }
    }
    s += "\nThe calibrated set is a test distribution chosen so that this plant's open loop succeeds about as often as the paper's open loop did on the paper's test (26 % on slopes; 25, 13 and 9 % at 2, 2.6 and 2.9 m on height maps), so that closed against open loop is like for like; the open-loop rows above show how often it succeeds here. On the paper's own test distributions this plant's open loop is weaker on slopes and stronger on height maps than the paper's.\n\n";
    s
}

/// One row of the summary table: what is measured, the paper's value, the issue's target.
struct Figure {
    name: String,
    paper: String,
    pick: Pick,
    signed: bool,
    /// The target (`>= v` when true, `<= v` when false), if there is one.
    target: Option<(bool, f64)>,
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// A figure picked from a held-out test's figures.
type Pick = Box<dyn Fn(&TestFigures) -> f64>;

impl Figure {
    fn new(
        name: &str,
        paper: String,
        pick: Pick,
        signed: bool,
        target: Option<(bool, f64)>,
    ) -> Self {
        Figure {
            name: name.into(),
            paper,
            pick,
            signed,
            target,
        }
    }
}

/// The closed loop's share of worlds reaching success distance `k`.
fn closed_success(k: usize) -> Pick {
    Box::new(move |t: &TestFigures| t.success.get(k).map_or(f64::NAN, |x| x.1))
}

/// The open loop's share of worlds reaching success distance `k`.
fn open_success(k: usize) -> Pick {
    Box::new(move |t: &TestFigures| t.success.get(k).map_or(f64::NAN, |x| x.2))
}

/// The closed loop's relative change over the open loop of a (closed, open) pair.
fn change(f: fn(&TestFigures) -> (f64, f64)) -> Pick {
    Box::new(move |t: &TestFigures| {
        let (c, o) = f(t);
        relative_change(c, o)
    })
}

/// The paper's percentage.
fn paper_pct(v: f64) -> String {
    pct(&[v])
}

/// The slope's figures (paper III-C, Fig. 10) with the targets they are held to.
fn slope_figures() -> Vec<Figure> {
    vec![
        Figure::new(
            "success, closed loop",
            paper_pct(paper::SLOPE_CLOSED),
            closed_success(0),
            false,
            Some((true, 0.90)),
        ),
        Figure::new(
            "success, open loop",
            paper_pct(paper::SLOPE_OPEN),
            open_success(0),
            false,
            None,
        ),
        Figure::new(
            "closed >= open",
            paper_pct(paper::SLOPE_AT_LEAST_OPEN),
            Box::new(|t| t.closed_at_least_open),
            false,
            Some((true, 0.95)),
        ),
        Figure::new(
            "distance change",
            "-".into(),
            change(|t| t.distance_m),
            true,
            None,
        ),
    ]
}

/// The height map's figures (paper III-D, Fig. 12) with their targets.
fn map_figures() -> Vec<Figure> {
    let mut rows = Vec::new();
    for (k, d) in [2.0, 2.6, 2.9].iter().enumerate() {
        let sides = [
            (
                "closed",
                paper::MAP_CLOSED[k],
                closed_success(k),
                (k == 0).then_some((true, 0.70)),
            ),
            ("open", paper::MAP_OPEN[k], open_success(k), None),
        ];
        for (side, paper_share, pick, target) in sides {
            let name = format!("success at {d} m, {side}");
            rows.push(Figure::new(
                &name,
                paper_pct(paper_share),
                pick,
                false,
                target,
            ));
        }
    }
    rows.push(Figure::new(
        "better than open",
        paper_pct(paper::MAP_BETTER),
        Box::new(|t| t.closed_better),
        false,
        Some((true, 0.80)),
    ));
    rows.push(Figure::new(
        "distance change",
        format!("+{:.0} %", 100.0 * paper::MAP_DISTANCE),
        change(|t| t.distance_m),
        true,
        Some((true, 0.40)),
    ));
    rows
}

/// A figure that is a relative change, closed over open loop: name, the paper's value, the
/// (closed, open) pair, the target.
type ChangeRow = (
    &'static str,
    String,
    fn(&TestFigures) -> (f64, f64),
    (bool, f64),
);

/// Flat ground's figures (paper III-B, Fig. 6) with their targets.
fn flat_figures() -> Vec<Figure> {
    let changes: [ChangeRow; 3] = [
        (
            "mean abs pitch change",
            paper_pct(paper::FLAT_PITCH),
            |t| t.mean_abs_pitch,
            (false, -0.32),
        ),
        (
            "mean abs roll change",
            paper_pct(paper::FLAT_ROLL),
            |t| t.mean_abs_roll,
            (false, -0.50),
        ),
        ("speed change", "-".into(), |t| t.speed_m_s, (true, -0.05)),
    ];
    changes
        .into_iter()
        .map(|(name, paper, pair, target)| {
            Figure::new(name, paper, change(pair), true, Some(target))
        })
        .collect()
}

fn paper_rows(e: Experiment, sensor: Sensor, runs: &[RunData]) -> Vec<String> {
    let sets = [TestSet::Paper, TestSet::Calibrated].map(|set| figures_of(runs, e, sensor, set));
    let gyro =
        [TestSet::Paper, TestSet::Calibrated].map(|set| figures_of(runs, e, Sensor::Gyro, set));
    let name = format!("{} / {}", serde_name(&e), serde_name(&sensor));
    let figures = match e {
        Experiment::Slope => slope_figures(),
        Experiment::HeightMap => map_figures(),
        Experiment::Flat => flat_figures(),
    };
    let mut out: Vec<String> = figures
        .iter()
        .map(|f| {
            let values = sets.clone().map(|set| collect(&set, &f.pick));
            let show = if f.signed { signed_pct } else { pct };
            format!(
                "| {name} | {} | {} | {} | {} | {} |\n",
                f.name,
                f.paper,
                show(&values[0]),
                show(&values[1]),
                verdict(f.target, &values)
            )
        })
        .collect();
    if sensor.uses_camera() && e != Experiment::Flat {
        // "camera and both within 10 points of gyro": the mean success difference.
        let diff = |k: usize| {
            mean(&collect(&sets[k], closed_success(0)))
                - mean(&collect(&gyro[k], closed_success(0)))
        };
        let values = [vec![diff(0)], vec![diff(1)]];
        out.push(format!(
            "| {name} | success minus gyro's | \"similar\" | {} | {} | {} |\n",
            signed_pct(&values[0]),
            signed_pct(&values[1]),
            verdict(Some((true, -0.10)), &values)
        ));
    }
    out
}

/// "met" / "not met" per test set against a target, on the mean over repetitions.
fn verdict(target: Option<(bool, f64)>, values: &[Vec<f64>; 2]) -> String {
    let Some((at_least, t)) = target else {
        return "-".into();
    };
    let mark = |v: &[f64]| {
        if v.is_empty() || v.iter().any(|x| x.is_nan()) {
            "-"
        } else if (at_least && mean(v) >= t) || (!at_least && mean(v) <= t) {
            "met"
        } else {
            "not met"
        }
    };
    let sign = if at_least { ">=" } else { "<=" };
    format!(
        "{sign} {:.0} %: {} / {}",
        100.0 * t,
        mark(&values[0]),
        mark(&values[1])
    )
}

fn experiment_section(
    spec: &CampaignSpec,
    dir: &CampaignDir,
    e: Experiment,
    sensors: &[Sensor],
    runs: &[RunData],
) -> anyhow::Result<String> {
    let mut s = format!("## {}\n\n", serde_name(&e));
    if let Some(protocol) = protocol_line(spec, dir, e, sensors[0]) {
        let _ = writeln!(s, "{protocol}\n");
    }
    s += &results_table(e, runs);
    s += "\n";
    for &sensor in sensors {
        s += &run_figures(dir, e, sensor, runs)?;
    }
    s += &success_bars(dir, e, sensors, runs)?;
    Ok(s)
}

/// The configuration run `key` was made with, as its `config.toml` recorded it (a preset may
/// have changed since the campaign ran), else as the campaign builds it now.
fn config_as_run(
    spec: &CampaignSpec,
    dir: &CampaignDir,
    key: &RunKey,
) -> anyhow::Result<RunConfig> {
    match RunConfig::from_resolved_file(&dir.run_dir(key).join(RunDir::CONFIG)) {
        Ok(cfg) => Ok(cfg),
        Err(_) => spec.run_config(key, None),
    }
}

/// Each experiment's search ([`RunConfig::search_description`] of its lead run), once when
/// every experiment searches alike.
fn searches(spec: &CampaignSpec) -> String {
    let each: Vec<(Experiment, String)> = spec
        .experiment_sensors()
        .into_iter()
        .filter_map(|(e, _)| {
            let key = RunKey {
                experiment: e,
                sensor: spec.lead_sensor(e)?,
                repetition: 0,
            };
            Some((e, spec.run_config(&key, None).ok()?.search_description()))
        })
        .collect();
    if each.windows(2).all(|w| w[0].1 == w[1].1) {
        return each
            .first()
            .map_or(String::from("no search"), |e| e.1.clone());
    }
    each.iter()
        .map(|(e, d)| format!("{} {d}", serde_name(e)))
        .collect::<Vec<_>>()
        .join("; ")
}

/// How the experiment was posed: its training, validation and test worlds (none if the
/// campaign cannot build its configuration).
fn protocol_line(
    spec: &CampaignSpec,
    dir: &CampaignDir,
    e: Experiment,
    sensor: Sensor,
) -> Option<String> {
    let key = RunKey {
        experiment: e,
        sensor,
        repetition: 0,
    };
    let cfg = config_as_run(spec, dir, &key).ok()?;
    let draw = cfg.draw.as_ref().map_or("none".into(), |d| {
        format!(
            "{} per evaluation from {}",
            d.per_evaluation, d.distribution
        )
    });
    let bonus = match cfg.fitness.finish_bonus_m {
        b if b > 0.0 => format!(", finish bonus {b}"),
        _ => String::new(),
    };
    Some(format!(
        "Search: {}. Training: fixed worlds {}, drawn worlds {draw}; start offset ±{} m; {} s episodes; fitness beta {} ({:?}){bonus}. Validation: best of {} candidates on {} worlds. Test: {}{}.",
        cfg.search_description(),
        cfg.worlds.len(),
        cfg.episode.start_offset_m,
        cfg.episode.duration_s,
        cfg.fitness.beta_pitch,
        cfg.fitness.angle_unit,
        cfg.validation.candidates,
        cfg.validation.worlds,
        cfg.test.distribution,
        cfg.test.calibrated.as_ref().map_or(String::new(), |c| format!("; calibrated: {c}")),
    ))
}

/// A test's success at each success distance, `D m: CLOSED / OPEN %`.
fn success_cells(f: &TestFigures) -> Vec<String> {
    f.success
        .iter()
        .map(|(d, c, o)| format!("{d} m: {:.0} / {:.0} %", 100.0 * c, 100.0 * o))
        .collect()
}

/// One row per run of experiment `e` and test set: the held-out test's figures.
fn results_table(e: Experiment, runs: &[RunData]) -> String {
    let mut s = String::from("| sensor | repetition | best training fitness | set | success (closed / open) | closed >= open | better | distance | mean abs pitch | mean abs roll |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for r in runs.iter().filter(|r| r.key.experiment == e) {
        let best = r.history.last("best_so_far");
        for (set, f, _) in &r.tests {
            let success = success_cells(f);
            let _ = writeln!(
                s,
                "| {} | {} | {best:.3} | {} | {} | {:.0} % | {:.0} % | {:.2} / {:.2} m | {:.4} / {:.4} rad | {:.4} / {:.4} rad |",
                serde_name(&r.key.sensor),
                r.key.repetition,
                serde_name(set),
                success.join("; "),
                100.0 * f.closed_at_least_open,
                100.0 * f.closed_better,
                f.distance_m.0,
                f.distance_m.1,
                f.mean_abs_pitch.0,
                f.mean_abs_pitch.1,
                f.mean_abs_roll.0,
                f.mean_abs_roll.1
            );
        }
    }
    s
}

/// Writes `svg` (a figure, or why it could not be drawn) to `figures/{file}` and returns the
/// report's link to it.
fn save_svg(
    dir: &CampaignDir,
    file: &str,
    svg: Result<String, FigureError>,
) -> anyhow::Result<String> {
    let svg = svg?;
    let path = dir.figure(file);
    save_file(&path, svg.as_bytes())?;
    Ok(format!("![{file}](figures/{file})\n\n"))
}

fn line(label: &str, points: Vec<(f64, f64)>, style: Style) -> Series {
    Series {
        label: label.into(),
        points,
        style,
    }
}

/// Fig. 7 / 11 left (fitness per iteration), Fig. 11 right (mean pitch and roll per
/// iteration), Fig. 10 / 12 (distance per held-out world) for one experiment and sensor.
fn run_figures(
    dir: &CampaignDir,
    e: Experiment,
    sensor: Sensor,
    runs: &[RunData],
) -> anyhow::Result<String> {
    let mine: Vec<&RunData> = runs
        .iter()
        .filter(|r| r.key.experiment == e && r.key.sensor == sensor)
        .collect();
    let Some(first) = mine.first().filter(|r| !r.history.is_empty()) else {
        return Ok(String::new());
    };
    let tag = format!("{}-{}", serde_name(&e), serde_name(&sensor));
    let mut s = format!("### {tag}\n\n");
    s += &save_svg(
        dir,
        &format!("fitness-{tag}.svg"),
        fitness_chart(&tag, &mine).svg(720, 400),
    )?;
    s += &save_svg(
        dir,
        &format!("angles-{tag}.svg"),
        angles_chart(&tag, first).svg(720, 360),
    )?;
    for (set, _, g) in &first.tests {
        let chart = generalization_chart(
            &format!(
                "{tag}, {} test set, repetition 0 (paper Fig. 10 / 12)",
                serde_name(set)
            ),
            g,
        );
        s += &save_svg(
            dir,
            &format!("test-{tag}-{}.svg", serde_name(set)),
            chart.svg(720, 400),
        )?;
    }
    Ok(s)
}

/// Fig. 7 / 11 left: min, mean and max fitness of repetition 0 (`runs[0]`), and every
/// repetition's best so far.
fn fitness_chart(tag: &str, runs: &[&RunData]) -> Chart {
    let first = &runs[0].history;
    let mut series = vec![
        line("max (repetition 0)", first.column("max"), Style::Line),
        line("mean (repetition 0)", first.column("mean"), Style::Line),
        line("min (repetition 0)", first.column("min"), Style::Line),
    ];
    for r in runs {
        series.push(line(
            &format!("best so far (repetition {})", r.key.repetition),
            r.history.column("best_so_far"),
            Style::DashedLine,
        ));
    }
    Chart {
        title: format!("{tag}: training fitness per iteration (paper Fig. 7 / 11 left)"),
        x_label: "iteration".into(),
        y_label: "fitness (Eq. 19)".into(),
        series,
        ..Chart::default()
    }
}

/// Fig. 11 right: the particles' mean |pitch| and |roll| per iteration of `run`.
fn angles_chart(tag: &str, run: &RunData) -> Chart {
    Chart {
        title: format!(
            "{tag}: mean |pitch| and |roll| of the particles per iteration (paper Fig. 11 right)"
        ),
        x_label: "iteration".into(),
        y_label: "rad".into(),
        series: vec![
            line(
                "mean |pitch|",
                run.history.column("mean_abs_pitch"),
                Style::Line,
            ),
            line(
                "mean |roll|",
                run.history.column("mean_abs_roll"),
                Style::Line,
            ),
        ],
        ..Chart::default()
    }
}

/// Distance reached in each held-out world, closed against open loop, over the world's
/// parameter (slope angle, largest height, or index).
fn generalization_chart(title: &str, g: &Generalization) -> Chart {
    let points = |r: &[experiments::WorldResult]| {
        r.iter()
            .enumerate()
            .map(|(i, w)| (world_x(&w.world, i).0, w.score.rho))
            .collect()
    };
    let x_label = g
        .closed_loop
        .first()
        .map_or("world", |w| world_x(&w.world, 0).1);
    Chart {
        title: title.into(),
        x_label: x_label.into(),
        y_label: "distance travelled (m)".into(),
        series: vec![
            line("closed loop", points(&g.closed_loop), Style::Points),
            line("open loop", points(&g.open_loop), Style::Points),
        ],
        ..Chart::default()
    }
}

fn success_bars(
    dir: &CampaignDir,
    e: Experiment,
    sensors: &[Sensor],
    runs: &[RunData],
) -> anyhow::Result<String> {
    if e == Experiment::Flat {
        return Ok(String::new());
    }
    let mut categories = Vec::new();
    let mut values = vec![Vec::new(), Vec::new()];
    for &sensor in sensors {
        for set in TestSet::ALL {
            let f = figures_of(runs, e, sensor, set);
            if f.is_empty() {
                continue;
            }
            let mean = |k: fn(&(f64, f64, f64)) -> f64| {
                f.iter()
                    .filter_map(|t| t.success.first().map(k))
                    .sum::<f64>()
                    / f.len() as f64
            };
            categories.push(format!("{} / {}", serde_name(&sensor), serde_name(&set)));
            values[0].push(100.0 * mean(|x| x.1));
            values[1].push(100.0 * mean(|x| x.2));
        }
    }
    if categories.is_empty() {
        return Ok(String::new());
    }
    SUCCESS_BARS.save(dir, e, &categories, &values, &[])
}

/// How a figure of held-out success (%) on one terrain looks: bars per category in two
/// series, optionally with the values behind each bar as dots.
struct SuccessBars {
    /// The file name's start: the figure is `figures/{file}-{terrain}.svg`.
    file: &'static str,
    /// The title after the terrain's name.
    what: &'static str,
    /// The legend.
    series: [&'static str; 2],
    /// Width and height, px.
    size: (u32, u32),
}

/// [`success_bars`]' figure.
const SUCCESS_BARS: SuccessBars = SuccessBars {
    file: "success",
    what: "held-out success, closed vs open loop (mean over repetitions)",
    series: ["closed loop", "open loop"],
    size: (720, 400),
};

impl SuccessBars {
    /// Draws the figure of terrain `e` into `dir` and returns the report's link to it:
    /// `values[s][c]` is series s, category c; `points[s][c]` the values behind that bar, or
    /// `points` is empty.
    fn save(
        &self,
        dir: &CampaignDir,
        e: Experiment,
        categories: &[String],
        values: &[Vec<f64>],
        points: &[Vec<Vec<f64>>],
    ) -> anyhow::Result<String> {
        let title = format!("{}: {}", serde_name(&e), self.what);
        let labels = self.series.map(String::from);
        let svg = grouped_bars_with_points_svg(
            &title,
            "success (%)",
            categories,
            &labels,
            values,
            points,
            Some((0.0, 100.0)),
            self.size,
        );
        save_svg(dir, &format!("{}-{}.svg", self.file, serde_name(&e)), svg)
    }
}

/// The feedbacks compared by [`inputs_section`], in its order: the learned network on its input
/// sets, then the hand-designed reflexes.
const COMPARED_FEEDBACKS: [Sensor; 5] = [
    Sensor::Gyro,
    Sensor::GyroContacts,
    Sensor::GyroPhase,
    Sensor::All,
    Sensor::Reflex,
];

/// Points (not per cent) between two success shares' means.
fn points(a: &[f64], b: &[f64]) -> String {
    if a.is_empty() || b.is_empty() {
        return "-".into();
    }
    format!("{:+.0}", 100.0 * (mean(a) - mean(b)))
}

/// The network's input sets against each other and against the reflex baseline, per terrain:
/// held-out success at the first success distance (mean ± sd over repetitions), the points
/// each is above gyro only and above the reflexes, the issue's two targets, a figure with every
/// repetition as a dot, and the reflex gains the PSO chose.
fn inputs_section(
    spec: &CampaignSpec,
    dir: &CampaignDir,
    runs: &[RunData],
) -> anyhow::Result<String> {
    let mut s = String::new();
    for (e, sensors) in spec.experiment_sensors() {
        let compared: Vec<Sensor> = COMPARED_FEEDBACKS
            .into_iter()
            .filter(|x| sensors.contains(x))
            .collect();
        if e == Experiment::Flat || compared.len() < 2 || compared == [Sensor::Gyro] {
            continue;
        }
        let success = |sensor: Sensor, set: TestSet| {
            collect(&figures_of(runs, e, sensor, set), closed_success(0))
        };
        let open = |set: TestSet| {
            let f = figures_of(runs, e, compared[0], set);
            collect(&f[..f.len().min(1)], open_success(0))
        };
        let distance = figures_of(runs, e, compared[0], TestSet::Paper)
            .first()
            .and_then(|f| f.success.first())
            .map_or(String::new(), |x| format!(" at {} m", x.0));
        let _ = writeln!(
            s,
            "## {}: which inputs help, and the hand-designed reflexes
",
            serde_name(&e)
        );
        let _ = writeln!(
            s,
            "Held-out success{distance} of each feedback on the same 100 worlds per test set as the open loop, mean ± sd over repetitions; \"points\" are differences of means. `gyro+contacts` adds the 4 foot contacts and 4 foot forces (in body weights), `gyro+phase` the sin and cos of the 4 hip phases, `all` both; `reflex` is the hand-designed baseline (posture, leg-extension and stumbling reflexes, `controller::reflex`) with its 6 gains and the CPG gains tuned by the same PSO on the same training worlds.\n"
        );
        s += "| feedback | runs | paper set: success | vs gyro only | vs reflex | calibrated set: success | vs gyro only | vs reflex |\n|---|---|---|---|---|---|---|---|\n";
        let sets = [TestSet::Paper, TestSet::Calibrated];
        for &sensor in &compared {
            let row: Vec<String> = sets
                .iter()
                .flat_map(|&set| {
                    let mine = success(sensor, set);
                    [
                        pct(&mine),
                        points(&mine, &success(Sensor::Gyro, set)),
                        points(&mine, &success(Sensor::Reflex, set)),
                    ]
                })
                .collect();
            let _ = writeln!(
                s,
                "| {} | {} | {} |",
                serde_name(&sensor),
                figures_of(runs, e, sensor, TestSet::Paper).len(),
                row.join(" | ")
            );
        }
        let _ = writeln!(
            s,
            "| open loop | - | {} | | | {} | | |\n",
            pct(&open(TestSet::Paper)),
            pct(&open(TestSet::Calibrated))
        );
        s += &input_targets(e, &compared, &success);
        s += &input_bars(dir, e, &compared, &success, &open)?;
        s += &reflex_gains_table(dir, e, runs)?;
    }
    Ok(s)
}

/// The issue's targets for one terrain: the best input set's lead over gyro only (height maps:
/// at least 15 points) and the best learned feedback's lead over the reflexes.
fn input_targets(
    e: Experiment,
    compared: &[Sensor],
    success: &dyn Fn(Sensor, TestSet) -> Vec<f64>,
) -> String {
    let mut s = String::new();
    for set in [TestSet::Paper, TestSet::Calibrated] {
        let learned = compared
            .iter()
            .filter(|x| **x != Sensor::Reflex)
            .map(|&x| (x, success(x, set)))
            .filter(|(_, v)| !v.is_empty())
            .max_by(|a, b| mean(&a.1).total_cmp(&mean(&b.1)));
        let Some((best, best_success)) = learned else {
            continue;
        };
        let gyro = success(Sensor::Gyro, set);
        let reflex = success(Sensor::Reflex, set);
        let lead = 100.0 * (mean(&best_success) - mean(&gyro));
        let _ = write!(
            s,
            "- {} set: the best learned feedback is `{}` ({});",
            serde_name(&set),
            serde_name(&best),
            pct(&best_success)
        );
        if e == Experiment::HeightMap && !gyro.is_empty() {
            let verdict = if lead >= 15.0 { "met" } else { "not met" };
            let _ = write!(
                s,
                " {lead:+.0} points over gyro only (target >= +15: {verdict});"
            );
        }
        if !reflex.is_empty() {
            let ahead = 100.0 * (mean(&best_success) - mean(&reflex));
            let verdict = if ahead > 0.0 { "met" } else { "not met" };
            let _ = write!(
                s,
                " {ahead:+.0} points over the reflexes ({}; target: learned ahead: {verdict})",
                pct(&reflex)
            );
        }
        s += ".\n";
    }
    s + "\n"
}

/// The figure of [`inputs_section`]: mean success per feedback and test set, each repetition
/// a dot, the open loop as the last group.
fn input_bars(
    dir: &CampaignDir,
    e: Experiment,
    compared: &[Sensor],
    success: &dyn Fn(Sensor, TestSet) -> Vec<f64>,
    open: &dyn Fn(TestSet) -> Vec<f64>,
) -> anyhow::Result<String> {
    let sets = [TestSet::Paper, TestSet::Calibrated];
    let mut categories: Vec<String> = compared.iter().map(serde_name).collect();
    categories.push("open loop".into());
    let points: Vec<Vec<Vec<f64>>> = sets
        .iter()
        .map(|&set| {
            let mut row: Vec<Vec<f64>> = compared
                .iter()
                .map(|&x| success(x, set).iter().map(|v| 100.0 * v).collect())
                .collect();
            row.push(open(set).iter().map(|v| 100.0 * v).collect());
            row
        })
        .collect();
    let values: Vec<Vec<f64>> = points
        .iter()
        .map(|row| {
            row.iter()
                .map(|v| if v.is_empty() { f64::NAN } else { mean(v) })
                .collect()
        })
        .collect();
    if values.iter().flatten().all(|v| !v.is_finite()) {
        return Ok(String::new());
    }
    INPUT_BARS.save(dir, e, &categories, &values, &points)
}

/// [`input_bars`]' figure.
const INPUT_BARS: SuccessBars = SuccessBars {
    file: "inputs",
    what: "held-out success by feedback (bars: mean, dots: repetitions)",
    series: ["paper's test set", "calibrated set"],
    size: (760, 400),
};

/// The reflex gains the PSO chose for each repetition of the reflex baseline on `e`.
fn reflex_gains_table(
    dir: &CampaignDir,
    e: Experiment,
    runs: &[RunData],
) -> anyhow::Result<String> {
    let mut rows = String::new();
    for r in runs
        .iter()
        .filter(|r| r.key.experiment == e && r.key.sensor == Sensor::Reflex)
    {
        let path = dir.run_dir(&r.key).join(RunDir::BEST_PARAMS);
        let Some(cfg) = load_json::<::controller::ControllerConfig>(&path)? else {
            continue;
        };
        let Some(gains) = cfg.reflex else { continue };
        let values: Vec<String> = gains
            .to_array()
            .iter()
            .chain([cfg.gains.kappa_o, cfg.gains.lambda].iter())
            .map(|v| format!("{v:+.3}"))
            .collect();
        let _ = writeln!(rows, "| {} | {} |", r.key.repetition, values.join(" | "));
    }
    if rows.is_empty() {
        return Ok(String::new());
    }
    let names: Vec<String> = ::controller::ReflexGains::NAMES
        .iter()
        .map(|n| format!("k {n}"))
        .chain(["kappa_o".into(), "lambda (tracking)".into()])
        .collect();
    Ok(format!(
        "The reflex gains the PSO chose (equations in `controller/src/reflex.rs`; a sign the design did not expect is the tuning's finding):\n\n| repetition | {} |\n|{}\n{rows}\n",
        names.join(" | "),
        "---|".repeat(names.len() + 1)
    ))
}

fn learning_curve_section(spec: &CampaignSpec, dir: &CampaignDir) -> anyhow::Result<String> {
    if spec.learning_curve_points == 0 {
        return Ok(String::new());
    }
    let mut s = String::from("## The result as the search grows\n\nHeld-out figures (paper's test set) of each experiment's lead run (its first sensor, repetition 0) after these iterations, before validation: the PSO's best-so-far vector, ARS's and sep-CMA-ES's recommendation (flat ground: the change of the mean |pitch| and |roll| instead of success):\n\n| run | iteration | success closed (flat: pitch change) | success open (flat: roll change) | closed >= open |\n|---|---|---|---|---|\n");
    let mut series = Vec::new();
    for key in spec.runs().into_iter().filter(|k| spec.is_lead(k)) {
        let cfg = config_as_run(spec, dir, &key)?;
        let mut pts = Vec::new();
        for it in learning_curve_iterations(spec, key.experiment) {
            let Some(g) =
                load_json::<Generalization>(&dir.result(&format!("curve-{}-i{it}", key.name())))?
            else {
                continue;
            };
            let f = g.figures(&cfg.test.success_m);
            let (c, o) = match f.success.first() {
                Some(x) => (x.1, x.2),
                None => (
                    relative_change(f.mean_abs_pitch.0, f.mean_abs_pitch.1),
                    relative_change(f.mean_abs_roll.0, f.mean_abs_roll.1),
                ),
            };
            let _ = writeln!(
                s,
                "| {} | {it} | {:.0} % | {:.0} % | {:.0} % |",
                key.name(),
                100.0 * c,
                100.0 * o,
                100.0 * f.closed_at_least_open
            );
            pts.push((it as f64, 100.0 * c));
        }
        if !pts.is_empty() && key.experiment != Experiment::Flat {
            series.push(line(&key.name(), pts, Style::Line));
        }
    }
    s += "\n";
    if !series.is_empty() {
        let chart = Chart {
            title: "held-out success of the best-so-far by iteration (repetition 0)".into(),
            x_label: "iteration".into(),
            y_label: "success (%)".into(),
            series,
            y_range: Some((0.0, 100.0)),
            ..Chart::default()
        };
        s += &save_svg(dir, "learning-curve.svg", chart.svg(720, 400))?;
    }
    Ok(s)
}

fn transfer_section(spec: &CampaignSpec, dir: &CampaignDir) -> anyhow::Result<String> {
    if !spec.transfer {
        return Ok(String::new());
    }
    let mut s = String::from("## Across terrains\n\nEach terrain's lead controller (its first sensor, repetition 0) on the other terrains' held-out worlds (paper's test sets):\n\n| trained on | tested on | success closed / open | closed >= open | distance | mean abs pitch | mean abs roll |\n|---|---|---|---|---|---|---|\n");
    let experiments: Vec<Experiment> = spec
        .experiment_sensors()
        .into_iter()
        .map(|(e, _)| e)
        .collect();
    for &from in &experiments {
        let Some(sensor) = spec.lead_sensor(from) else {
            continue;
        };
        for &to in experiments.iter().filter(|&&t| t != from) {
            let name = format!("transfer-{}-to-{}", serde_name(&from), serde_name(&to));
            let Some(g) = load_json::<Generalization>(&dir.result(&name))? else {
                continue;
            };
            let cfg = config_as_run(
                spec,
                dir,
                &RunKey {
                    experiment: to,
                    sensor,
                    repetition: 0,
                },
            )?;
            let f = g.figures(&cfg.test.success_m);
            let success = success_cells(&f);
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.0} % | {:+.0} % | {:+.0} % | {:+.0} % |",
                serde_name(&from),
                serde_name(&to),
                if success.is_empty() {
                    "-".into()
                } else {
                    success.join("; ")
                },
                100.0 * f.closed_at_least_open,
                100.0 * relative_change(f.distance_m.0, f.distance_m.1),
                100.0 * relative_change(f.mean_abs_pitch.0, f.mean_abs_pitch.1),
                100.0 * relative_change(f.mean_abs_roll.0, f.mean_abs_roll.1),
            );
        }
    }
    s += "\n";
    Ok(s)
}

fn flat_trajectory_section(dir: &CampaignDir) -> anyhow::Result<String> {
    let Some(t) = load_json::<FlatTraces>(&dir.result("trajectory-flat"))? else {
        return Ok(String::new());
    };
    let deg = |v: &[(f64, f64, f64)]| {
        v.iter()
            .map(|&(_, p, r)| (r.to_degrees(), p.to_degrees()))
            .collect()
    };
    let phase = Chart {
        title: "flat ground: pitch against roll, open and closed loop (paper Fig. 6)".into(),
        x_label: "roll (deg)".into(),
        y_label: "pitch (deg)".into(),
        series: vec![
            line("closed loop", deg(&t.closed), Style::Line),
            line("open loop", deg(&t.open), Style::Line),
        ],
        ..Chart::default()
    };
    let mut s = String::from("## Flat ground over time\n\nOne held-out flat episode with the flat gyro controller (repetition 0) and the open loop:\n\n");
    s += &save_svg(dir, "fig6-flat.svg", phase.svg(600, 500))?;
    Ok(s)
}

fn probe_section(dir: &CampaignDir) -> anyhow::Result<String> {
    let path = dir.path().join("results").join("probe-slope-gyro.csv");
    let Ok(text) = std::fs::read_to_string(&path) else {
        return Ok(String::new());
    };
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let col = |name: &str| -> Option<Vec<(f64, f64)>> {
        let k = header.iter().position(|h| *h == name)?;
        Some(rows.iter().map(|r| (r[0], r[k])).collect())
    };
    let legs = ["LF", "RF", "LH", "RH"];
    let panel = |title: &str, suffix: &str, y: &str| Chart {
        title: title.into(),
        x_label: "time (s)".into(),
        y_label: y.into(),
        series: legs
            .iter()
            .filter_map(|l| col(&format!("{l}.{suffix}")).map(|p| line(l, p, Style::Line)))
            .collect(),
        ..Chart::default()
    };
    let panels = [
        panel("(a) feedback on the hip radius F^r", "hip.Fr", "F"),
        panel("(b) feedback on the hip offset F^o", "hip.Fo", "F"),
        panel("(c) hip radius r_h", "hip.r", "rad"),
        panel("(d) hip offset o_h", "hip.o", "rad"),
        panel("(e) hip command", "hip.cmd", "rad"),
    ];
    let panels: Vec<Chart> = panels
        .into_iter()
        .filter(|p| !p.series.is_empty())
        .collect();
    if panels.is_empty() {
        return Ok(String::new());
    }
    let mut s = String::from("## The in-air probe\n\nThe slope gyro controller (repetition 0), robot held in the air, pitched nose-down by 0.4 rad from t = 4 s over 0.5 s and back from t = 6 s (paper Fig. 8); the whole trace, every leg and joint, is `results/probe-slope-gyro.csv`.\n\n");
    s += &save_svg(
        dir,
        "fig8-probe.svg",
        stacked_svg("in-air probe (paper Fig. 8)", &panels, 720, 220),
    )?;
    Ok(s)
}

fn snapshot_section(spec: &CampaignSpec, dir: &CampaignDir) -> anyhow::Result<String> {
    if !spec.probe {
        return Ok(String::new());
    }
    let Some((world, seed, times)) =
        load_json::<(cosim::World, u64, Vec<f64>)>(&dir.result("fig9"))?
    else {
        return Ok("## Snapshots\n\nFig. 9 was not drawn: it needs headless Chromium (`make` installs the Debian package `chromium`).\n\n".into());
    };
    let mut s = format!(
        "## Snapshots\n\nThe slope gyro controller (repetition 0, orange) and the open loop (blue) on the held-out slope {world} (episode seed {seed}), before, on and after the slope (paper Fig. 9), at t = {} s; the whole episode plays in `results/fig9-replay.html` (3-D, offline).\n\n",
        times.iter().map(|t| format!("{t:.2}")).collect::<Vec<_>>().join(", ")
    );
    for name in ["before", "on", "after"] {
        let file = format!("{}{name}.png", crate::spec::FIG9_PREFIX);
        if dir.figure(&file).is_file() {
            s += &format!("![{name} the slope](figures/{file})\n\n");
        }
    }
    Ok(s)
}

const FOOTER: &str = "## How to read and regenerate\n\n- *success*: share of held-out worlds whose success distance was reached (slopes: the 5 m finish; height maps: 2, 2.6 and 2.9 m).\n- *closed >= open*, *better*: share of worlds where the learned controller scored at least as high / higher than the open loop on the experiment's own fitness (Eq. 19: the distance on slopes; distance and angles on height maps and flat ground), in the same world with the same start.\n- *target*: the goals this project set itself (paper-level results); \"met / not met\" is judged on the mean over repetitions, on the paper's and on the calibrated test set.\n- How the experiments are posed, what each choice bought and what was tried where a target is not met: the project README (\"How the experiments are posed\") and, for the checked-in reference campaign, the README beside its report (`docs/results/reference/README.md`).\n- Every run's own files (config, history, validation, chosen controller) are in `runs/`; the tests in `results/`.\n- Regenerate with `orchestrate reproduce --campaign CAMPAIGN.toml --out DIR`; continue a stopped one with `orchestrate reproduce --resume DIR`; redraw this report with `orchestrate reproduce --resume DIR --report-only`.\n";
