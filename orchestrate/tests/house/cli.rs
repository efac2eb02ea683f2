//! The `orchestrate` binary as a user runs it.

use std::process::Command;

use crate::support;

use support::{assert_mentions, orchestrate, TempDir};

#[test]
fn config_prints_a_preset_that_reads_back() {
    let tmp = TempDir::new("cli-config");
    let dir = tmp.path();
    let (code, out, err) = orchestrate("config --experiment heightmap --sensor both", dir);
    assert_eq!(code, 0, "{err}");
    let path = dir.join("c.toml");
    std::fs::write(&path, &out).unwrap();
    let cfg = experiments::config::RunConfig::from_resolved_file(&path).unwrap();
    assert_eq!(
        cfg.training_worlds(0).len(),
        6,
        "six new maps per evaluation"
    );
    assert_eq!(cfg.inputs(), 11);
}

#[test]
fn config_files_lay_over_each_other() {
    let tmp = TempDir::new("cli-config-layers");
    let dir = tmp.path();
    tmp.write(
        "network.toml",
        "[network]\nhidden = 3\n[ars]\nstep = 0.02\n",
    );
    tmp.write("step.toml", "[ars]\nstep = 0.07\n");
    let (code, out, err) = orchestrate(
        "config --experiment slope --config network.toml --config step.toml",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    let path = dir.join("c.toml");
    std::fs::write(&path, &out).unwrap();
    let cfg = experiments::config::RunConfig::from_resolved_file(&path).unwrap();
    assert_eq!((cfg.network.hidden, cfg.ars.step), (3, 0.07));
}

#[test]
fn bad_input_gets_a_clear_error() {
    let tmp = TempDir::new("cli-errors");
    let dir = tmp.path();
    tmp.write("bad.toml", "[pso]\nparticles = 0\n");
    let (code, _, err) = orchestrate("--pso --config bad.toml", dir);
    assert_eq!(code, 1);
    assert!(err.contains("`pso.particles` is 0"), "{err}");
    let (code, _, err) = orchestrate("--pso --resume nowhere", dir);
    assert_eq!(code, 1);
    assert!(err.contains("not a run directory"), "{err}");
    let (code, _, err) = orchestrate("--pso --resume nowhere --seed 3", dir);
    assert_eq!(code, 1);
    assert!(
        err.contains("--seed cannot be changed when resuming"),
        "{err}"
    );
    let (code, _, err) = orchestrate("", dir);
    assert_eq!(code, 1);
    assert!(err.contains("nothing to do"), "{err}");
}

#[test]
fn a_missing_fmu_is_named_and_nothing_is_left_behind() {
    let tmp = TempDir::new("cli-missing-fmu");
    let dir = tmp.path();
    let (code, _, err) = orchestrate(
        "--pso --experiment flat --particles 4 --fmu nowhere/Controller.fmu",
        dir,
    );
    assert_eq!(code, 1);
    assert_mentions(&err, &["nowhere/Controller.fmu", "make fmu"]);
    assert!(!dir.join("runs").exists());
    // A camera that cannot be built is refused before anything runs, whatever the controller.
    tmp.write("k3.toml", "[network]\nflow_regions = 3\n");
    let (code, _, err) = orchestrate(
        "--pso --experiment flat --sensor camera --controller native --config k3.toml",
        dir,
    );
    assert_eq!(code, 1);
    assert!(
        err.contains("flow_regions") || err.contains("camera"),
        "{err}"
    );
    assert!(!dir.join("runs").exists());
}

#[test]
fn evaluate_and_generalize_run_the_real_plant() {
    let tmp = TempDir::new("cli-evaluate");
    let dir = tmp.path();
    let open = serde_json::to_string(&controller::ControllerConfig::paper_open_loop()).unwrap();
    tmp.write("open.json", open);
    tmp.write("short.toml", "[episode]\nduration_s = 2.0\n");
    let (code, out, err) = orchestrate(
        "evaluate open.json --world flat:0.3 --controller native --csv traj.csv",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("reached the finish line"), "{out}");
    let csv = std::fs::read_to_string(dir.join("traj.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert!(rows[0].starts_with("time,x,y,z,roll,pitch,yaw"));
    // The start and one row per 6 ms control step until 0.3 m were walked.
    let last_x: f64 = rows
        .last()
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        last_x >= 0.3 && rows.len() > 20,
        "{} rows, x {last_x}",
        rows.len()
    );

    let (code, out, err) = orchestrate(
        "evaluate open.json --world slope:0.4 --json --config short.toml --controller native",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    let r: experiments::WorldResult = serde_json::from_str(&out).unwrap();
    assert!(
        r.score.duration_s <= 2.0 + 1e-9 && r.score.rho > 0.2,
        "{r:?}"
    );

    let (code, out, err) = orchestrate(
        "generalize open.json --worlds 2 --config short.toml --out gen --controller native",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    assert_mentions(&out, &["success at 5 m:", "gen"]);
    let csv = std::fs::read_to_string(dir.join("gen/generalization.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3);
    // A held-out episode is evaluate's with the row's world and seed, so it can be replayed
    // (`evaluate --world W --seed S --replay out.html`).
    let row: Vec<&str> = csv.lines().nth(2).unwrap().split(',').collect();
    let (code, out, err) = orchestrate(&format!("evaluate open.json --world {} --seed {} --json --config short.toml --controller native", row[1], row[3]), dir);
    assert_eq!(code, 0, "{err}");
    let r: experiments::WorldResult = serde_json::from_str(&out).unwrap();
    assert_eq!(r.score.rho.to_string(), row[4], "{row:?}");
    assert!(std::fs::read_to_string(dir.join("gen/generalization.svg"))
        .unwrap()
        .contains("</svg>"));

    // A parameter file of another network shape is refused with the fix.
    let (code, _, err) = orchestrate(
        "evaluate open.json --world flat --sensor both --controller native",
        dir,
    );
    assert_eq!(code, 1);
    assert_mentions(&err, &["open.json", "--sensor"]);
}

/// A run's reported validation fitness is what `orchestrate validate` computes again from its
/// best_params.json and config.toml.
#[test]
fn validate_reproduces_the_runs_validation_score() {
    let tmp = TempDir::new("cli-validate");
    let dir = tmp.path();
    tmp.write("tiny.toml", "[episode]\nduration_s = 1.0\n[validation]\nworlds = 4\ncandidates = 3\n[draw]\nper_evaluation = 1\n[draw.distribution]\nkind = \"slope\"\nangle_rad = [0.3, 0.5]\ncourse_m = [3.9, 5.4]\n");
    let (code, _, err) = orchestrate(
        "--pso --particles 3 --iterations 2 --config tiny.toml --out run --controller native",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(dir.join("run/validation.csv")).unwrap();
    let reported = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(3)
        .unwrap()
        .to_string();
    let (code, out, err) = orchestrate(
        "validate run/best_params.json --config run/config.toml --controller native",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains(&format!("validation fitness {reported} ")),
        "{out} vs {csv}"
    );
    // The parameter file says how it was made: 3 particles, then 3 more with their 3 bests
    // re-evaluated (the noise-resistant PSO), of 1 drawn slope each; then the validation's race:
    // 3 candidates on 2 of the 4 worlds, the better 2 on all 4.
    let params: controller::ControllerConfig =
        serde_json::from_str(&std::fs::read_to_string(dir.join("run/best_params.json")).unwrap())
            .unwrap();
    let record = params.trained.expect("a training record");
    let played: u64 = csv
        .lines()
        .skip(1)
        .map(|l| l.rsplit(',').next().unwrap().parse::<u64>().unwrap())
        .sum();
    assert_eq!(
        (
            record.experiment.as_str(),
            record.sensor.as_str(),
            record.optimizer.as_str()
        ),
        ("slope", "gyro", "pso")
    );
    assert_eq!((record.evaluations, record.training_episodes), (9, 9));
    assert_eq!((record.validation_episodes, played), (10, 10), "{csv}");
    assert_mentions(
        &std::fs::read_to_string(dir.join("run/summary.txt")).unwrap(),
        &[&format!("episodes:      9 training + {played} validation")],
    );

    // Its held-out learning curve: the archived best after iterations 0 and 1, tested in 2
    // worlds against the open loop; asked again, it is read back, not measured again.
    let curve = "curve run --points 2 --worlds 2 --out curve --controller native";
    let (code, out, err) = orchestrate(curve, dir);
    assert_eq!(code, 0, "{err}");
    assert_mentions(&out, &["pso", "curves in curve"]);
    let csv = std::fs::read_to_string(dir.join("curve/curves.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let columns: Vec<(&str, &str, &str, &str)> =
        rows.iter().map(|r| (r[1], r[2], r[3], r[4])).collect();
    assert_eq!(
        columns,
        [("pso", "0", "3", "3"), ("pso", "1", "9", "9")],
        "{csv}"
    );
    assert!(rows.iter().all(|r| r[0] == "run"), "{csv}");
    assert!(std::fs::read_to_string(dir.join("curve/curves.svg"))
        .unwrap()
        .contains("</svg>"));
    let kept_path = dir.join("curve/points/run.json");
    let mut kept: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&kept_path).unwrap()).unwrap();
    for point in kept["points"].as_array_mut().unwrap() {
        point["figures"]["closed_at_least_open"] = serde_json::json!(0.25);
    }
    std::fs::write(&kept_path, kept.to_string()).unwrap();
    let (code, _, err) = orchestrate(curve, dir);
    assert_eq!(code, 0, "{err}");
    let again = std::fs::read_to_string(dir.join("curve/curves.csv")).unwrap();
    assert!(
        again.contains(",0.25"),
        "the kept points were measured again:\n{again}"
    );
}

/// `generalize` (and `evaluate`, `validate`) test a controller as its file describes it: a
/// gyro+phase network of 3 hidden neurons trained on height maps needs no flags.
#[test]
fn a_parameter_file_says_which_experiment_sensor_and_network_it_needs() {
    let tmp = TempDir::new("cli-described");
    let dir = tmp.path();
    let mut cfg = cosim::Sensor::GyroPhase.base_controller(&cosim::NetworkSettings {
        hidden: 3,
        ..Default::default()
    });
    cfg.trained = Some(controller::TrainingRecord {
        experiment: "heightmap".into(),
        sensor: "gyro+phase".into(),
        optimizer: "ars".into(),
        seed: 1,
        evaluations: 0,
        training_episodes: 0,
        validation_episodes: 0,
        fitness: 0.0,
    });
    tmp.write("p.json", serde_json::to_string(&cfg).unwrap());
    tmp.write("short.toml", "[episode]\nduration_s = 1.0\n");
    let (code, out, err) = orchestrate(
        "generalize p.json --worlds 1 --config short.toml --out gen --controller native",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(dir.join("gen/generalization.csv")).unwrap();
    assert!(csv.contains("heightmap"), "{csv}\n{out}");
    // A flag still wins, and a sensor that does not fit the file is refused with the fix.
    let (code, _, err) = orchestrate(
        "evaluate p.json --world flat:0.1 --sensor gyro --controller native",
        dir,
    );
    assert_eq!(code, 1);
    assert_mentions(&err, &["p.json", "--sensor"]);
}

/// SIGTERM (what a cluster scheduler sends before it kills a job) stops a campaign after the
/// running iteration's checkpoint; `reproduce --resume` finishes it.
#[test]
fn sigterm_stops_a_campaign_cleanly_and_resume_finishes_it() {
    let tmp = TempDir::new("cli-sigterm");
    let dir = tmp.path();
    tmp.write(
        "short.toml",
        "[episode]\nduration_s = 1.0\n[validation]\nworlds = 1\ncandidates = 1\n",
    );
    tmp.write("c.toml", "scale = \"t\"\nparticles = 2\niterations = 400\nrepetitions = 1\ntest_worlds = 1\n[[experiments]]\nexperiment = \"flat\"\nsensors = [\"gyro\"]\nconfig = \"short.toml\"\n");
    let child = Command::new(env!("CARGO_BIN_EXE_orchestrate"))
        .args([
            "reproduce",
            "--campaign",
            "c.toml",
            "--out",
            "camp",
            "--controller",
            "native",
        ])
        .current_dir(dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let checkpoint = dir.join("camp/runs/flat-gyro-r0/checkpoint.json");
    let started = std::time::Instant::now();
    while !checkpoint.exists() {
        assert!(
            started.elapsed().as_secs() < 120,
            "no checkpoint after 2 minutes"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let pid = child.id().to_string();
    assert!(Command::new("kill")
        .args(["-TERM", &pid])
        .status()
        .unwrap()
        .success());
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(130), "{stdout}");
    assert!(stdout.contains("reproduce --resume"), "{stdout}");
    let history = std::fs::read_to_string(dir.join("camp/runs/flat-gyro-r0/history.csv")).unwrap();
    let done = history.lines().count() - 1;
    assert!((1..400).contains(&done), "{done} iterations");
    let report = std::fs::read_to_string(dir.join("camp/REPORT.md")).unwrap();
    assert!(report.contains("**Incomplete:**"), "{report}");
    // Shorten the campaign so the resume finishes quickly: iterations is the one setting a
    // resume may change (the run's checkpoint stays valid).
    let spec = std::fs::read_to_string(dir.join("camp/campaign.toml")).unwrap();
    let spec = spec.replace("iterations = 400", &format!("iterations = {}", done + 1));
    tmp.write("camp/campaign.toml", spec);
    let (code, out, err) = orchestrate("reproduce --resume camp --controller native", dir);
    assert_eq!(code, 0, "{out}{err}");
    let history = std::fs::read_to_string(dir.join("camp/runs/flat-gyro-r0/history.csv")).unwrap();
    assert_eq!(history.lines().count() - 1, done + 1);
    assert!(!std::fs::read_to_string(dir.join("camp/REPORT.md"))
        .unwrap()
        .contains("**Incomplete:**"));
}
