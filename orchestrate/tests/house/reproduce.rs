//! `orchestrate reproduce` end to end on the real plant (in-process controller), at a tiny
//! scale: every step runs, the report's numbers are those of the run directories and result
//! files, and a resumed campaign redoes nothing.

use crate::support;

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use campaigns::runner::chosen_params;
use campaigns::spec::{test_seed, RunKey};
use campaigns::{CampaignDir, CampaignRunner, CampaignSpec, CampaignStatus};
use cosim::CosimBackend;
use experiments::config::{Experiment, RunConfig, Sensor, TestSet};
use experiments::generalization::{self, Generalization};
use experiments::progress::ProgressDisplay;
use experiments::rundir::{load_json, RunDir};
use experiments::Pool;
use support::{assert_mentions, TempDir};

/// The campaign `toml` as `file` in `tmp`, beside `short.toml`: the experiment configuration
/// of the test campaigns (short episodes, a small validation).
fn campaign_in(tmp: &TempDir, file: &str, toml: &str) -> CampaignSpec {
    tmp.write(
        "short.toml",
        "[episode]\nduration_s = 1.5\n[validation]\nworlds = 2\ncandidates = 2\n",
    );
    CampaignSpec::load(&tmp.write(file, toml)).unwrap()
}

fn tiny_campaign(tmp: &TempDir) -> CampaignSpec {
    campaign_in(
        tmp,
        "tiny.toml",
        r#"
scale = "tiny"
particles = 3
iterations = 2
repetitions = 2
test_worlds = 3
learning_curve_points = 2
transfer = true
probe = true
seed = 5
[[experiments]]
experiment = "slope"
sensors = ["gyro"]
config = "short.toml"
[[experiments]]
experiment = "flat"
sensors = ["gyro"]
repetitions = 1
config = "short.toml"
"#,
    )
}

fn run(spec: &CampaignSpec, dir: &std::path::Path, backend: &CosimBackend) -> CampaignStatus {
    let mut runner = CampaignRunner::new(
        spec,
        CampaignDir::new(dir),
        backend,
        Arc::new(AtomicBool::new(false)),
    );
    runner.workers = Some(2);
    runner.progress = ProgressDisplay::Log;
    runner.run().unwrap()
}

#[test]
fn a_tiny_campaign_runs_every_step_and_reports_what_its_files_hold() {
    let tmp = TempDir::new("campaign");
    let spec = tiny_campaign(&tmp);
    assert_eq!(spec.runs().len(), 3, "2 slope repetitions and 1 flat");
    let out = tmp.join("out");
    CampaignDir::create(&out, &spec).unwrap();
    let backend = CosimBackend::native();
    assert_eq!(run(&spec, &out, &backend), CampaignStatus::Finished);
    let dir = CampaignDir::new(&out);
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();

    // Every figure the report shows exists: an SVG chart or a PNG snapshot.
    let mut shown = 0;
    for line in report.lines().filter(|l| l.starts_with("![")) {
        let file = line.split("](").nth(1).unwrap().trim_end_matches(')');
        let bytes = std::fs::read(out.join(file)).unwrap();
        if file.ends_with(".png") {
            assert!(
                bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000,
                "{file}"
            );
        } else {
            let svg = String::from_utf8(bytes).unwrap();
            assert!(
                svg.trim_start().starts_with("<svg") && svg.contains("</svg>"),
                "{file}"
            );
        }
        shown += 1;
    }
    // fitness, angles, 2 tests (slope); fitness, angles, 1 test (flat); success bars; learning
    // curve; Fig. 6; Fig. 8; Fig. 9's three snapshots (headless Chromium, which make installs).
    assert_eq!(shown, 14, "{report}");

    // The summary table's slope success is the mean over the repetitions' test files.
    let success: Vec<f64> = (0..2)
        .map(|r| {
            let key = RunKey {
                experiment: Experiment::Slope,
                sensor: Sensor::Gyro,
                repetition: r,
            };
            let g: Generalization = load_json(&dir.result(&format!("test-{}-paper", key.name())))
                .unwrap()
                .unwrap();
            g.success_rates().0
        })
        .collect();
    let row = report
        .lines()
        .find(|l| l.starts_with("| slope / gyro | success, closed loop |"))
        .unwrap();
    let mean = (success[0] + success[1]) / 2.0;
    assert!(
        row.contains(&format!("| {:.0} ± ", 100.0 * mean)),
        "{row} vs {success:?}"
    );

    // A run's row gives its history's best and its test file's figures; the test episodes are
    // reproduced by evaluating best_params.json in the same held-out worlds.
    let key = RunKey {
        experiment: Experiment::Slope,
        sensor: Sensor::Gyro,
        repetition: 1,
    };
    let history = std::fs::read_to_string(dir.run_dir(&key).join(RunDir::HISTORY)).unwrap();
    let best: f64 = history
        .lines()
        .last()
        .unwrap()
        .split(',')
        .nth(4)
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        report.contains(&format!("| gyro | 1 | {best:.3} | paper |")),
        "{report}"
    );
    let g: Generalization = load_json(&dir.result(&format!("test-{}-paper", key.name())))
        .unwrap()
        .unwrap();
    let cfg = spec.run_config(&key, Some(2)).unwrap();
    let worlds = generalization::test_worlds(&cfg, 3, test_seed(&spec));
    assert_eq!(
        g.closed_loop.iter().map(|w| &w.world).collect::<Vec<_>>(),
        worlds.iter().collect::<Vec<_>>()
    );
    let params = chosen_params(&dir.run_dir(&key)).unwrap();
    let again = generalization::evaluate_in_worlds(
        &backend,
        &Pool::Threads,
        &cfg.for_test_episodes(),
        &params,
        &worlds,
        test_seed(&spec),
    )
    .unwrap();
    assert_eq!(
        again, g.closed_loop,
        "the test is not reproduced from best_params.json"
    );

    // The calibrated set, the curve, the transfer, Fig. 6 and the probe were all written.
    for name in [
        format!("test-{}-{}", key.name(), "calibrated"),
        "curve-slope-gyro-r0-i1".into(),
        "transfer-slope-to-flat".into(),
        "transfer-flat-to-slope".into(),
        "trajectory-flat".into(),
        "fig9".into(),
    ] {
        assert!(dir.result(&name).is_file(), "{name}");
    }
    assert!(TestSet::Calibrated.apply(&cfg).is_some());
    let probe = std::fs::read_to_string(out.join("results/probe-slope-gyro.csv")).unwrap();
    assert!(probe.lines().count() > 1000, "10 s at 6 ms");

    // Resuming redoes nothing: every result file keeps its bytes, the report its numbers.
    let before: Vec<(std::path::PathBuf, Vec<u8>)> = std::fs::read_dir(out.join("results"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !p.ends_with("wall-time.json"))
        .map(|p| (p.clone(), std::fs::read(&p).unwrap()))
        .collect();
    let spec_again = CampaignSpec::load(&out.join(CampaignDir::SPEC)).unwrap();
    assert_eq!(spec_again, spec, "the campaign keeps its spec");
    assert_eq!(run(&spec_again, &out, &backend), CampaignStatus::Finished);
    for (p, bytes) in before {
        assert_eq!(
            std::fs::read(&p).unwrap(),
            bytes,
            "{} was rewritten",
            p.display()
        );
    }
    let sessions: Vec<f64> = load_json(&dir.result("wall-time")).unwrap().unwrap();
    assert_eq!(sessions.len(), 2);
    let strip = |r: &str| {
        r.lines()
            .filter(|l| !l.contains("wall-clock"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let report_again = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    assert_eq!(strip(&report_again), strip(&report));
}

#[test]
fn malformed_campaigns_are_refused_with_the_key() {
    let tmp = TempDir::new("bad-campaign");
    tmp.write("c.toml", "scale = \"x\"\nparticles = 0\niterations = 1\nrepetitions = 1\ntest_worlds = 1\n[[experiments]]\nexperiment = \"slope\"\nsensors = [\"gyro\"]\n");
    let e = format!("{:#}", CampaignSpec::load(&tmp.join("c.toml")).unwrap_err());
    assert_mentions(&e, &["`particles` is 0", "c.toml"]);
    tmp.write("d.toml", "scale = \"x\"\nparticles = 2\niterations = 1\nrepetitions = 1\ntest_worlds = 1\n[[experiments]]\nexperiment = \"hill\"\nsensors = [\"gyro\"]\n");
    let e = format!("{:#}", CampaignSpec::load(&tmp.join("d.toml")).unwrap_err());
    assert_mentions(&e, &["hill", "slope"]);
}

/// A campaign names its optimizer per experiment (or once for all) and sizes each
/// experiment's runs in iterations of its own: equal budgets in episodes take different counts.
/// Without `particles` the PSO is refused (the preset's 100 would be the paper's size unasked),
/// and the report says which search each experiment ran.
#[test]
fn a_campaign_gives_each_experiment_its_optimizer_and_iterations() {
    use experiments::config::OptimizerName;
    let tmp = TempDir::new("optimizer-campaign");
    let body = "iterations = 4\nrepetitions = 1\ntest_worlds = 1\n[[experiments]]\nexperiment = \"slope\"\nsensors = [\"gyro\"]\n";
    let spec = campaign_in(
        &tmp,
        "mixed.toml",
        &format!("scale = \"x\"\n{body}optimizer = \"sep-cma-es\"\niterations = 7\n[[experiments]]\nexperiment = \"flat\"\nsensors = [\"gyro\"]\n"),
    );
    let config = |spec: &CampaignSpec, experiment| {
        let key = RunKey {
            experiment,
            sensor: Sensor::Gyro,
            repetition: 0,
        };
        spec.run_config(&key, None)
    };
    let slope = config(&spec, Experiment::Slope).unwrap();
    assert_eq!(
        (slope.optimizer, slope.pso.iterations),
        (OptimizerName::SepCmaEs, 7)
    );
    let flat = config(&spec, Experiment::Flat).unwrap();
    assert_eq!(
        (flat.optimizer, flat.pso.iterations),
        (RunConfig::preset(Experiment::Flat, Sensor::Gyro).optimizer, 4),
        "an experiment without an optimizer of its own takes its preset's, and the campaign's iterations"
    );
    let everyone = campaign_in(
        &tmp,
        "all.toml",
        &format!("scale = \"x\"\noptimizer = \"ars\"\n{body}"),
    );
    assert_eq!(
        config(&everyone, Experiment::Slope).unwrap().optimizer,
        OptimizerName::Ars
    );
    let pso = campaign_in(
        &tmp,
        "pso.toml",
        &format!("scale = \"x\"\noptimizer = \"pso\"\n{body}"),
    );
    let e = format!("{:#}", config(&pso, Experiment::Slope).unwrap_err());
    assert_mentions(&e, &["PSO", "`particles`", "`optimizer`"]);
    let sized = campaign_in(
        &tmp,
        "sized.toml",
        &format!("scale = \"x\"\noptimizer = \"pso\"\nparticles = 5\n{body}"),
    );
    assert_eq!(config(&sized, Experiment::Slope).unwrap().pso.particles, 5);
    tmp.write(
        "zero.toml",
        format!("scale = \"x\"\n{body}iterations = 0\n"),
    );
    let e = format!(
        "{:#}",
        CampaignSpec::load(&tmp.join("zero.toml")).unwrap_err()
    );
    assert_mentions(&e, &["experiment slope", "`iterations` is 0"]);
    tmp.write("split.toml", format!("scale = \"x\"\n{body}[[experiments]]\nexperiment = \"slope\"\nsensors = [\"camera\"]\noptimizer = \"ars\"\n"));
    let e = format!(
        "{:#}",
        CampaignSpec::load(&tmp.join("split.toml")).unwrap_err()
    );
    assert_mentions(
        &e,
        &["experiment slope", "`optimizer`", "one configuration"],
    );
}

/// A campaign comparing the network's input sets with the reflexes gets the comparison
/// section: one row per feedback whose success is its test file's, the points over gyro only
/// as the difference, the issue's target lines and the figure.
#[test]
fn an_inputs_campaign_reports_each_feedback_against_gyro_only_and_the_reflexes() {
    let tmp = TempDir::new("inputs-campaign");
    let spec = campaign_in(
        &tmp,
        "inputs.toml",
        r#"
scale = "tiny"
particles = 2
iterations = 2
repetitions = 1
test_worlds = 3
seed = 2
[[experiments]]
experiment = "heightmap"
sensors = ["gyro", "all", "reflex"]
config = "short.toml"
"#,
    );
    let out = tmp.join("out");
    CampaignDir::create(&out, &spec).unwrap();
    assert_eq!(
        run(&spec, &out, &CosimBackend::native()),
        CampaignStatus::Finished
    );
    let dir = CampaignDir::new(&out);
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    assert!(
        report.contains("## heightmap: which inputs help, and the hand-designed reflexes"),
        "{report}"
    );
    let success = |sensor| {
        let key = RunKey {
            experiment: Experiment::HeightMap,
            sensor,
            repetition: 0,
        };
        let g: Generalization = load_json(&dir.result(&format!("test-{}-paper", key.name())))
            .unwrap()
            .unwrap();
        let cfg = spec.run_config(&key, None).unwrap();
        g.figures(&cfg.test.success_m).success[0].1
    };
    let row = |name: &str| {
        report
            .lines()
            .find(|l| l.starts_with(&format!("| {name} | 1 |")))
            .unwrap_or_else(|| panic!("no row for {name}: {report}"))
            .to_string()
    };
    let all = row("all");
    assert!(
        all.contains(&format!(
            "| 1 | {:.0} % | {:+.0} |",
            100.0 * success(Sensor::All),
            100.0 * (success(Sensor::All) - success(Sensor::Gyro))
        )),
        "{all}"
    );
    assert!(row("reflex").contains(&format!("{:.0} %", 100.0 * success(Sensor::Reflex))));
    assert!(report.contains("points over gyro only (target >= +15"));
    assert!(report.contains("points over the reflexes"));
    assert!(report.contains("![inputs-heightmap.svg](figures/inputs-heightmap.svg)"));
    assert!(report.contains("| repetition | k pitch_hip |"));
    let svg = std::fs::read_to_string(out.join("figures/inputs-heightmap.svg")).unwrap();
    assert!(svg.contains("<circle"), "a dot per repetition");
}

/// `dst` as a copy of the directory tree `src`.
fn copy_tree(src: &std::path::Path, dst: &std::path::Path) {
    std::fs::create_dir_all(dst).unwrap();
    for entry in std::fs::read_dir(src).unwrap() {
        let entry = entry.unwrap();
        let to = dst.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &to);
        } else {
            std::fs::copy(entry.path(), &to).unwrap();
        }
    }
}

/// The checked-in reports are what `--report-only` writes from their directories, byte for
/// byte, even after a preset changed (the protocol line describes the runs as they were made).
#[test]
fn the_checked_in_reports_regenerate_byte_for_byte() {
    let results = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/results");
    for name in ["reference", "inputs", "winners"] {
        let tmp = TempDir::new(&format!("regenerate-{name}"));
        let copy = tmp.join(name);
        copy_tree(&results.join(name), &copy);
        let line = format!("reproduce --resume {} --report-only", copy.display());
        let (code, _, err) = support::orchestrate(&line, tmp.path());
        assert_eq!(code, 0, "{err}");
        let want = std::fs::read_to_string(results.join(name).join("REPORT.md")).unwrap();
        let got = std::fs::read_to_string(copy.join("REPORT.md")).unwrap();
        assert!(
            want == got,
            "{name}/REPORT.md is not what --report-only writes now"
        );
        for entry in std::fs::read_dir(results.join(name).join("figures")).unwrap() {
            let entry = entry.unwrap();
            let got = std::fs::read(copy.join("figures").join(entry.file_name())).unwrap();
            assert!(
                std::fs::read(entry.path()).unwrap() == got,
                "{name}/figures/{:?} changed",
                entry.file_name()
            );
        }
    }
}
