//! Training runs end to end on a fake simulation: the run directory, determinism across
//! workers, stop and resume, errors.

use crate::support;

use experiments::Pool;
use std::path::Path;

use cosim::World;
use experiments::config::{Experiment, OptimizerName, RunConfig, Sensor};
use experiments::rundir::RunDir;
use experiments::training::{self, Start};
use experiments::{generalization, params_file, validation};
use optim::RunStatus;
use support::{assert_mentions, read, train_in, train_on, FakeSimulation, TempDir};

/// A small slope run: 3 gyro inputs, 2 hidden neurons -> 3*2 + 2*28 + 6 = 68 parameters.
fn small_config(workers: usize) -> RunConfig {
    let mut c = support::small_slope_config(2, (8, 6), workers, 11, 0.6);
    c.fitness.beta_pitch = 1.0;
    c.fitness.beta_roll = 1.0;
    if let Some(d) = &mut c.draw {
        d.per_evaluation = 2;
    }
    c.validation.worlds = 3;
    c.validation.candidates = 3;
    c
}

fn run(config: &RunConfig, dir: &Path, start: Start, stop: bool) -> training::TrainingReport {
    train_in(&FakeSimulation::new(config), config, dir, start, stop)
}

#[test]
fn a_run_fills_its_directory() {
    let tmp = TempDir::new("fills");
    let dir = tmp.join("run");
    let cfg = small_config(2);
    assert_eq!(cfg.parameter_count(), 68);
    let report = run(&cfg, &dir, Start::Fresh, false);
    assert_eq!(report.status, RunStatus::Finished);

    let resolved = RunConfig::from_resolved_file(&dir.join(RunDir::CONFIG)).unwrap();
    assert_eq!(resolved, cfg);

    let csv = read(&dir, RunDir::HISTORY);
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows[0], experiments::observers::history_header());
    assert_eq!(rows.len(), 7);
    let last: Vec<f64> = rows[6].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(last[0], 5.0);
    assert_eq!(last[4], report.best_fitness);
    // 8 particles, then 5 iterations of 8 new positions and 8 re-evaluated personal bests
    // (noise-resistant PSO, the presets' default).
    assert_eq!(last[5], 88.0);
    // Mean |pitch| of the particles: the fake tilts by 0.05 + 0.1 |params[1]|.
    assert!((0.05..0.06).contains(&last[6]), "{}", last[6]);
    // The fake's episodes never reach a finish line: success 0, distance ~3 m less the slope.
    assert_eq!(last[8], 0.0);
    assert!((2.4..2.8).contains(&last[9]), "{}", last[9]);
    // The fake robot walks about 3 m minus the slope angle, tilted by > 0.05 rad: the fitness of
    // a near-zero vector is (3 - 0.4 - ...) * Theta_P * Theta_R, well inside (1.5, 3).
    assert!(
        report.best_fitness > 1.5 && report.best_fitness < 3.0,
        "{}",
        report.best_fitness
    );

    let pso_best: serde_json::Value =
        serde_json::from_str(&read(&dir, RunDir::PSO_BEST_PARAMS)).unwrap();
    assert_eq!(pso_best["params"].as_array().unwrap().len(), 68);
    assert_eq!(pso_best["fitness"].as_f64().unwrap(), report.best_fitness);
    // best_params.json is the validation's choice: the first row of validation.csv, whose
    // validation fitness is the highest of the race's finalists (those that played every
    // validation world; the candidate knocked out after 2 worlds comes last).
    assert_eq!(
        params_file::load_params(&dir.join(RunDir::BEST_PARAMS)).unwrap(),
        report.best_params
    );
    let validation = read(&dir, RunDir::VALIDATION);
    let rows: Vec<(f64, usize)> = validation
        .lines()
        .skip(1)
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[3].parse().unwrap(), cells[5].parse().unwrap())
        })
        .collect();
    assert_eq!(
        rows.iter().map(|r| r.1).collect::<Vec<_>>(),
        [3, 3, 2],
        "{validation}"
    );
    assert!(rows[1].0 <= rows[0].0, "{validation}");
    let archive = validation::BestArchive::load(&dir.join(RunDir::BEST_HISTORY)).unwrap();
    assert_eq!(archive.entries.last().unwrap().fitness, report.best_fitness);

    let svg = read(&dir, RunDir::PLOT);
    assert!(svg.starts_with("<svg"));
    for series in ["max", "mean", "min", "best so far"] {
        assert!(
            svg.lines().any(|l| l.trim() == series),
            "fitness.svg lacks `{series}`"
        );
    }
    let summary = read(&dir, RunDir::SUMMARY);
    assert_mentions(&summary, &["status:        finished", "slope / gyro"]);
    assert!(optim::Checkpoint::load(&dir.join(RunDir::CHECKPOINT)).is_ok());
    // Nothing half-written is left.
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn one_and_two_workers_write_identical_results() {
    let tmp = TempDir::new("workers");
    let (a, b) = (tmp.join("one"), tmp.join("two"));
    run(&small_config(1), &a, Start::Fresh, false);
    run(&small_config(2), &b, Start::Fresh, false);
    assert_same_files(&a, &b, &RESULTS);
}

/// The files of a run directory that hold its results.
const RESULTS: [&str; 5] = [
    RunDir::HISTORY,
    RunDir::BEST_PARAMS,
    RunDir::BEST_HISTORY,
    RunDir::VALIDATION,
    RunDir::PLOT,
];

/// Asserts that the run directories `a` and `b` hold the same `files`, byte for byte.
fn assert_same_files(a: &Path, b: &Path, files: &[&str]) {
    for f in files {
        assert_eq!(read(a, f), read(b, f), "{f} differs");
    }
}

#[test]
fn stop_then_resume_equals_the_uninterrupted_run() {
    let tmp = TempDir::new("resume");
    let (full, cut) = (tmp.join("full"), tmp.join("cut"));
    run(&small_config(2), &full, Start::Fresh, false);
    // The stop flag is already up: the run stops after iteration 0's checkpoint.
    let stopped = run(&small_config(2), &cut, Start::Fresh, true);
    assert_eq!(stopped.status, RunStatus::Stopped { next_iteration: 1 });
    assert_eq!(read(&cut, RunDir::HISTORY).lines().count(), 2);
    assert!(read(&cut, RunDir::SUMMARY).contains("--resume"));
    // Resume as the binary does: the config comes from the run directory; fewer workers.
    let (_, mut cfg) = RunDir::open_for_resume(&cut).unwrap();
    cfg.pso.workers = 1;
    run(&cfg, &cut, Start::Resume, false);
    assert_same_files(&full, &cut, &RESULTS);
    // A resumed run also ends with the uninterrupted one's checkpoint and PSO best.
    assert_same_files(&full, &cut, &[RunDir::CHECKPOINT, RunDir::PSO_BEST_PARAMS]);
}

/// [`small_config`] trained by `optimizer` with small iterations: ARS with 3 directions (6
/// evaluations), sep-CMA-ES with 5 candidates (and its re-evaluations).
fn small_config_of(optimizer: OptimizerName, workers: usize) -> RunConfig {
    let mut c = small_config(workers);
    c.optimizer = optimizer;
    c.ars.directions = 3;
    c.ars.top = 2;
    c.sep_cma.population = 5;
    c
}

/// What a run directory holds that must not depend on how (or in how many sessions) it ran.
const RUN_FILES: [&str; 7] = [
    RunDir::HISTORY,
    RunDir::BEST_PARAMS,
    RunDir::PSO_BEST_PARAMS,
    RunDir::BEST_HISTORY,
    RunDir::VALIDATION,
    RunDir::CHECKPOINT,
    RunDir::PLOT,
];

#[test]
fn ars_and_sep_cma_es_runs_are_the_same_on_one_or_two_workers_and_after_a_resume() {
    for optimizer in [OptimizerName::Ars, OptimizerName::SepCmaEs] {
        let tmp = TempDir::new(&format!("optimizer-{optimizer}"));
        let (one, two, cut) = (tmp.join("one"), tmp.join("two"), tmp.join("cut"));
        let report = run(&small_config_of(optimizer, 1), &one, Start::Fresh, false);
        run(&small_config_of(optimizer, 2), &two, Start::Fresh, false);
        let stopped = run(&small_config_of(optimizer, 2), &cut, Start::Fresh, true);
        assert_eq!(stopped.status, RunStatus::Stopped { next_iteration: 1 });
        let (_, mut cfg) = RunDir::open_for_resume(&cut).unwrap();
        assert_eq!(cfg.optimizer, optimizer, "config.toml keeps the optimizer");
        cfg.pso.workers = 1;
        run(&cfg, &cut, Start::Resume, false);
        for f in RUN_FILES {
            assert_eq!(
                read(&one, f),
                read(&two, f),
                "{optimizer}: {f} differs (1 vs 2 workers)"
            );
            assert_eq!(
                read(&one, f),
                read(&cut, f),
                "{optimizer}: {f} differs after a resume"
            );
        }
        let summary = read(&one, RunDir::SUMMARY);
        assert!(
            summary.contains(&format!("search:        {optimizer}, ")),
            "{summary}"
        );
        // The candidates: recommendations spread over the run's second half (the last one
        // included), then the best single evaluation.
        let validation = read(&one, RunDir::VALIDATION);
        for source in [
            "recommendation after iteration 5",
            "recommendation after iteration 3",
            "personal best of particle 0",
        ] {
            assert!(
                validation.contains(source),
                "{optimizer}: no {source}: {validation}"
            );
        }
        assert_eq!(report.status, RunStatus::Finished);
        let history = read(&one, RunDir::HISTORY);
        assert_eq!(history.lines().count(), 1 + cfg.pso.iterations, "{history}");
    }
}

#[test]
fn resuming_with_another_optimizer_is_refused_naming_both() {
    let tmp = TempDir::new("optimizer-mismatch");
    let dir = tmp.join("run");
    run(
        &small_config_of(OptimizerName::Ars, 1),
        &dir,
        Start::Fresh,
        true,
    );
    let cfg = small_config_of(OptimizerName::SepCmaEs, 1);
    let rd = RunDir::open_for_resume(&dir).unwrap().0;
    let err = train_on(&FakeSimulation::new(&cfg), &cfg, &rd, Start::Resume, false)
        .unwrap_err()
        .to_string();
    assert_mentions(&err, &["ars", "sep-cma-es"]);
}

#[test]
fn resuming_with_another_problem_is_refused() {
    let tmp = TempDir::new("mismatch");
    let dir = tmp.join("run");
    run(&small_config(1), &dir, Start::Fresh, true);
    let mut cfg = small_config(1);
    cfg.draw.as_mut().unwrap().per_evaluation = 1;
    let sim = FakeSimulation::new(&cfg);
    let rd = RunDir::open_for_resume(&dir).unwrap().0;
    let err = train_on(&sim, &cfg, &rd, Start::Resume, false)
        .unwrap_err()
        .to_string();
    assert_mentions(&err, &["different run", "`problem`", "checkpoint.json"]);
}

#[test]
fn a_broken_runner_stops_the_run_with_its_message_and_a_fall_does_not() {
    let tmp = TempDir::new("broken");
    let cfg = small_config(2);
    let mut sim = FakeSimulation::new(&cfg);
    sim.fail_on_call = Some(30);
    let rd = RunDir::create(&tmp.join("run")).unwrap();
    let err = train_on(&sim, &cfg, &rd, Start::Fresh, false).unwrap_err();
    let msg = format!("{err:#}");
    assert_mentions(&msg, &["refused fmi2DoStep", "episode in world"]);
    assert!(msg.contains("evaluation of particle"), "{msg}");

    // A robot that falls is scored (about half the distance), not an error.
    let sim = FakeSimulation::new(&cfg);
    let mut params = vec![0.0; cfg.parameter_count()];
    params[0] = 0.9;
    let worlds = [World::Slope {
        angle_rad: 0.4,
        course_m: 3.9,
    }];
    let fell = generalization::evaluate_in_worlds(&sim, &Pool::Threads, &cfg, &params, &worlds, 0)
        .unwrap();
    params[0] = 0.0;
    let walked =
        generalization::evaluate_in_worlds(&sim, &Pool::Threads, &cfg, &params, &worlds, 0)
            .unwrap();
    assert!(fell[0].fallen && !walked[0].fallen);
    assert!(
        fell[0].score.rho < 0.6 * walked[0].score.rho,
        "{:?} vs {:?}",
        fell[0].score,
        walked[0].score
    );
}

/// Two processes on one run directory would append to one history (seen here: a `--resume`
/// started while the first process was still finishing its iteration after SIGTERM): the
/// directory is locked while a run holds it, across processes.
#[test]
fn a_run_directory_in_use_is_refused_until_its_holder_ends() {
    let tmp = TempDir::new("in-use");
    let dir = tmp.join("run");
    run(&small_config(1), &dir, Start::Fresh, true);
    let held = RunDir::open_for_resume(&dir).unwrap().0;
    let err = RunDir::open_for_resume(&dir).unwrap_err().to_string();
    assert_mentions(&err, &["in use by another process", "wait"]);
    let (code, _, err) = support::orchestrate_args(
        [
            "--pso",
            "--resume",
            dir.to_str().unwrap(),
            "--controller",
            "native",
        ],
        tmp.path(),
    );
    assert_eq!(code, 1, "{err}");
    assert_mentions(&err, &["in use by another process"]);
    let history = read(&dir, RunDir::HISTORY);
    drop(held);
    let report = run(&small_config(1), &dir, Start::Resume, false);
    assert_eq!(report.status, RunStatus::Finished);
    assert!(read(&dir, RunDir::HISTORY).starts_with(&history));
}

/// A finished run chooses its controller again when resumed with other validation settings
/// (`--resume DIR --config FILE` with a `[validation]` table); anything else is refused by name.
#[test]
fn a_resume_may_change_the_validation_and_nothing_else() {
    let tmp = TempDir::new("revalidate");
    let dir = tmp.join("run");
    tmp.write(
        "small.toml",
        "optimizer = \"pso\"\n[pso]\nparticles = 4\niterations = 2\n[network]\nhidden = 2\n\
         [episode]\nduration_s = 0.6\n[draw]\nper_evaluation = 1\n\
         [validation]\nworlds = 3\ncandidates = 3\n",
    );
    let (code, _, err) = support::orchestrate(
        "--pso --experiment slope --config small.toml --controller native --out run",
        tmp.path(),
    );
    assert_eq!(code, 0, "{err}");
    let history = read(&dir, RunDir::HISTORY);
    let resume_with = |file: &str| {
        support::orchestrate_args(
            [
                "--pso",
                "--resume",
                dir.to_str().unwrap(),
                "--config",
                file,
                "--controller",
                "native",
            ],
            tmp.path(),
        )
    };
    tmp.write("fitness.toml", "[fitness]\nbeta_roll = 0.5\n");
    let (code, _, err) = resume_with("fitness.toml");
    assert_eq!(code, 1, "{err}");
    assert_mentions(
        &err,
        &[
            "`fitness.beta_roll` cannot be changed when resuming",
            "[validation]",
        ],
    );
    tmp.write(
        "validation.toml",
        "[validation]\nworlds = 4\ncandidates = 2\n",
    );
    let (code, _, err) = resume_with("validation.toml");
    assert_eq!(code, 0, "{err}");
    let cfg = RunConfig::from_resolved_file(&dir.join(RunDir::CONFIG)).unwrap();
    assert_eq!((cfg.validation.worlds, cfg.validation.candidates), (4, 2));
    let csv = read(&dir, RunDir::VALIDATION);
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "{csv}");
    assert!(
        rows[0].ends_with(",4"),
        "the chosen one is scored on all 4 worlds: {csv}"
    );
    assert_eq!(
        read(&dir, RunDir::HISTORY),
        history,
        "no training on a finished run"
    );
}

#[test]
fn a_directory_with_a_run_is_not_overwritten() {
    let tmp = TempDir::new("exists");
    let dir = tmp.join("run");
    run(&small_config(1), &dir, Start::Fresh, true);
    let err = RunDir::create(&dir).unwrap_err().to_string();
    assert_mentions(&err, &["already holds a run", "--resume"]);
    std::fs::write(tmp.join("file"), "x").unwrap();
    let err = RunDir::open_for_resume(&tmp.join("nothing-here"))
        .unwrap_err()
        .to_string();
    assert_mentions(&err, &["not a run directory", "config.toml"]);
}

#[test]
fn held_out_tests_draw_the_papers_worlds_and_compare_with_the_open_loop() {
    let slope = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
    let worlds = generalization::test_worlds(&slope, 50, 3);
    assert_eq!(worlds, generalization::test_worlds(&slope, 50, 3));
    assert_ne!(worlds, generalization::test_worlds(&slope, 50, 4));
    for w in &worlds {
        let World::Slope {
            angle_rad,
            course_m,
        } = *w
        else {
            panic!("{w:?}")
        };
        assert!((0.3..=0.5).contains(&angle_rad) && course_m == 5.0);
    }
    // No test world is a training or validation world (height maps: the seeds).
    let maps = RunConfig::preset(Experiment::HeightMap, Sensor::Gyro);
    let seed_of = |w: &World| match *w {
        World::HeightMap { seed, .. } => seed,
        _ => panic!(),
    };
    let training: std::collections::HashSet<u64> = (0..100)
        .flat_map(|i| maps.training_worlds(i))
        .chain(maps.validation_worlds())
        .map(|w| seed_of(&w))
        .collect();
    for w in generalization::test_worlds(&maps, 100, maps.pso.seed) {
        let World::HeightMap {
            h_max_m, course_m, ..
        } = w
        else {
            panic!()
        };
        assert!((0.04..=0.06).contains(&h_max_m) && course_m == 2.9);
        assert!(!training.contains(&seed_of(&w)));
    }
    let mut cfg = small_config(1);
    cfg.test.distribution = experiments::worlds::WorldDistribution::Flat { course_m: None };
    let sim = FakeSimulation::new(&cfg);
    // A vector at the fake optimum (0.3 everywhere, but params[1] tilts the trunk).
    let mut good = vec![0.3; cfg.parameter_count()];
    good[1] = 0.0;
    let g = generalization::generalize(&sim, &Pool::Threads, &cfg, &good, 10, 1).unwrap();
    assert_eq!(g.closed_loop.len(), 10);
    assert_eq!(g.closed_at_least_open(), 1.0);
    assert!(g
        .closed_loop
        .iter()
        .zip(&g.open_loop)
        .all(|(c, o)| c.seed == o.seed));
    let f = g.figures(&[]);
    assert_eq!((f.closed_at_least_open, f.closed_better), (1.0, 1.0));
    assert!(f.distance_m.0 > f.distance_m.1);
}

#[test]
fn validation_chooses_the_candidate_that_is_best_on_new_worlds() {
    let cfg = small_config(2);
    let sim = FakeSimulation::new(&cfg);
    let n = cfg.parameter_count();
    // The fake walks farthest at 0.3 everywhere: the candidate listed last with the worst
    // training fitness is the one validation must choose.
    let candidates = vec![
        ("lucky".to_string(), 9.0, vec![0.0; n]),
        ("far off".to_string(), 5.0, vec![-0.5; n]),
        ("good".to_string(), 1.0, vec![0.3; n]),
    ];
    let scored = validation::validate_candidates(&sim, &Pool::Threads, &cfg, candidates).unwrap();
    assert_eq!(scored[0].source, "good");
    assert_eq!(scored.len(), 3);
    assert!(scored[0].validation_fitness > scored[1].validation_fitness);
    // One or two workers: the same scores, bit for bit.
    let mut one = cfg.clone();
    one.pso.workers = 1;
    let again = validation::validate_candidates(
        &sim,
        &Pool::Threads,
        &one,
        vec![("good".to_string(), 1.0, vec![0.3; n])],
    )
    .unwrap();
    assert_eq!(
        again[0].validation_fitness.to_bits(),
        scored[0].validation_fitness.to_bits()
    );
}
