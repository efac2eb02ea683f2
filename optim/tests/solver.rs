//! Behaviour of the solver as a user sees it: convergence, determinism across worker counts,
//! checkpoint and resume, bounds, errors.

mod common;

use std::collections::HashMap;
use std::path::Path;
use std::sync::Mutex;

use common::{
    assert_identical, bits, history_bits, noise, recording, Backwards, ContextFn, Crash, Noisy,
    StopAt, TempDir, Watch,
};

use optim::benchmarks::{rastrigin, sphere};
use optim::{
    Boundary, BoxError, Checkpoint, Direction, EvalContext, FnProblem, Observer, OptimError,
    Problem, Progress, PsoConfig, RunResult, RunStatus, SearchSpace, Solver, Topology,
};

fn config(particles: usize, iterations: usize, seed: u64) -> PsoConfig {
    PsoConfig {
        particles,
        iterations,
        seed,
        ..PsoConfig::default()
    }
}

/// `config` on `workers` threads.
fn on_threads(workers: usize, config: PsoConfig) -> PsoConfig {
    PsoConfig { workers, ..config }
}

/// `config` maximizing.
fn maximizing(config: PsoConfig) -> PsoConfig {
    PsoConfig {
        direction: Direction::Maximize,
        ..config
    }
}

/// The whole run of `config` on `space` with `problem`.
fn solve(config: PsoConfig, space: SearchSpace, problem: &impl Problem) -> RunResult {
    Solver::new(config, space).unwrap().run(problem).unwrap()
}

/// [`solve`] with its checkpoint at `path`, stopped after iteration `stop_after` if given.
fn solve_checkpointed(
    config: PsoConfig,
    space: SearchSpace,
    problem: &impl Problem,
    path: &Path,
    stop_after: Option<usize>,
) -> RunResult {
    let solver = Solver::new(config, space).unwrap().with_checkpoint(path);
    let mut solver = match stop_after {
        Some(at) => {
            let (flag, stop) = StopAt::flag(at);
            solver.with_stop_flag(flag).with_observer(stop)
        }
        None => solver,
    };
    solver.run(problem).unwrap()
}

#[test]
fn converges_on_sphere_and_improves_monotonically() {
    let space = SearchSpace::uniform(10, -5.12, 5.12).unwrap();
    let result = solve(config(30, 200, 1), space, &FnProblem::new(sphere));
    assert_eq!(result.status, RunStatus::Finished);
    assert!(result.best_fitness < 1e-6, "best {}", result.best_fitness);
    assert!((result.best_fitness - sphere(&result.best_position)).abs() < 1e-15);
    assert_eq!(result.history.len(), 200);
    assert_eq!(result.evaluations, 30 * 200);
    assert!(result
        .history
        .windows(2)
        .all(|w| w[1].best_so_far <= w[0].best_so_far));
    for s in &result.history {
        assert!(s.min <= s.mean && s.mean <= s.max && s.best_so_far <= s.min);
    }
    // The initial swarm (uniform in the box) is far from the optimum: the search did the work.
    assert!(result.history[0].min > 1.0);
}

#[test]
fn ring_topology_converges_too() {
    let cfg = PsoConfig {
        topology: Topology::Ring { radius: 1 },
        ..config(30, 300, 2)
    };
    let space = SearchSpace::uniform(10, -5.12, 5.12).unwrap();
    let ring = solve(cfg, space.clone(), &FnProblem::new(sphere));
    assert!(ring.best_fitness < 1e-6, "best {}", ring.best_fitness);
    let global = solve(config(30, 300, 2), space, &FnProblem::new(sphere));
    assert_ne!(
        bits(&ring.best_position),
        bits(&global.best_position),
        "topology has no effect"
    );
}

#[test]
fn one_and_three_workers_give_bit_identical_runs() {
    let space = SearchSpace::uniform(8, -5.12, 5.12).unwrap();
    let run = |workers| {
        let cfg = PsoConfig {
            workers,
            ..config(23, 40, 7)
        };
        solve(cfg, space.clone(), &Noisy)
    };
    let one = run(1);
    let three = run(3);
    assert_identical(&one, &three);
    // And the seed matters.
    let other = solve(config(23, 40, 8), space.clone(), &Noisy);
    assert_ne!(history_bits(&one.history), history_bits(&other.history));
}

#[test]
fn resume_from_an_iteration_k_checkpoint_equals_the_uninterrupted_run() {
    let dir = TempDir::new("resume");
    let space = SearchSpace::uniform(6, -5.12, 5.12).unwrap();
    let full_path = dir.path("full.json");
    let full = solve_checkpointed(config(15, 30, 3), space.clone(), &Noisy, &full_path, None);

    let cut_path = dir.path("cut.json");
    let stopped = solve_checkpointed(
        config(15, 30, 3),
        space.clone(),
        &Noisy,
        &cut_path,
        Some(11),
    );
    assert_eq!(stopped.status, RunStatus::Stopped { next_iteration: 12 });
    assert_eq!(stopped.history.len(), 12);
    let saved = Checkpoint::load(&cut_path).unwrap();
    assert_eq!(saved.state.next_iteration, 12);
    assert!(!dir.path("cut.json.tmp").exists(), "temp file left behind");

    // Resume with another worker count: still the same run.
    let resumed = Solver::new(on_threads(2, config(15, 30, 3)), space)
        .unwrap()
        .resume(&Noisy, &cut_path)
        .unwrap();
    assert_eq!(resumed.status, RunStatus::Finished);
    assert_identical(&full, &resumed);
    // The final checkpoints agree too.
    assert_eq!(
        Checkpoint::load(&full_path).unwrap(),
        Checkpoint::load(&cut_path).unwrap()
    );
}

/// Records the warnings logged by the optim crate (the test binary's logger).
struct Warnings(Mutex<Vec<String>>);

impl log::Log for Warnings {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::Level::Warn
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            self.0.lock().unwrap().push(r.args().to_string());
        }
    }
    fn flush(&self) {}
}

static WARNINGS: Warnings = Warnings(Mutex::new(Vec::new()));

#[test]
fn a_torn_or_damaged_newest_checkpoint_resumes_from_the_previous_one_with_the_same_result() {
    let _ = log::set_logger(&WARNINGS).map(|()| log::set_max_level(log::LevelFilter::Warn));
    let dir = TempDir::new("torn");
    let space = SearchSpace::uniform(4, -5.12, 5.12).unwrap();
    let full = solve(config(9, 16, 5), space.clone(), &Noisy);
    type Damage = fn(&mut Vec<u8>);
    let damages: [(&str, Damage); 3] = [
        ("truncated", |b| b.truncate(b.len() / 3)),
        // A digit changed in the middle: still JSON, caught by the checksum only.
        ("corrupted", |b| {
            let k = (b.len() / 2..b.len())
                .find(|&k| b[k].is_ascii_digit())
                .unwrap();
            b[k] = if b[k] == b'7' { b'3' } else { b'7' };
        }),
        ("zeroed", |b| {
            let n = b.len();
            b[n / 4..n / 2].fill(0);
        }),
    ];
    for (what, damage) in damages {
        let path = dir.path(&format!("{what}.json"));
        let stopped = solve_checkpointed(config(9, 16, 5), space.clone(), &Noisy, &path, Some(7));
        assert_eq!(stopped.status, RunStatus::Stopped { next_iteration: 8 });
        let mut bytes = std::fs::read(&path).unwrap();
        damage(&mut bytes);
        std::fs::write(&path, &bytes).unwrap();
        // Only the previous checkpoint is sound: the run repeats iteration 7.
        assert_eq!(
            Checkpoint::load(&path).unwrap().state.next_iteration,
            7,
            "{what}"
        );
        let resumed = Solver::new(config(9, 16, 5), space.clone())
            .unwrap()
            .resume(&Noisy, &path)
            .unwrap();
        assert_eq!(resumed.status, RunStatus::Finished, "{what}");
        assert_identical(&full, &resumed);
        let file = format!("{what}.json");
        let warned = WARNINGS.0.lock().unwrap().clone();
        assert!(
            warned
                .iter()
                .any(|w| w.contains(&file) && w.contains(&format!("{file}.prev"))),
            "{what}: no warning naming the damaged file and the previous one: {warned:?}"
        );
    }
}

#[test]
fn resuming_with_more_iterations_extends_the_run_exactly() {
    let dir = TempDir::new("extend");
    let space = SearchSpace::uniform(4, -5.12, 5.12).unwrap();
    let path = dir.path("cp.json");
    solve_checkpointed(config(10, 15, 4), space.clone(), &Noisy, &path, None);
    let extended = Solver::new(config(10, 25, 4), space.clone())
        .unwrap()
        .resume(&Noisy, &path)
        .unwrap();
    let long = solve(config(10, 25, 4), space, &Noisy);
    assert_identical(&long, &extended);
}

#[test]
fn bounds_keep_every_evaluated_particle_inside() {
    // The optimum of `recording`'s function lies far outside the box, so the swarm presses
    // against the upper bounds all run long; large coefficients make it overshoot often.
    let lower = vec![-1.0, 0.0, 10.0];
    let upper = vec![1.0, 0.5, 10.001];
    for boundary in [Boundary::Reflect, Boundary::Periodic] {
        let seen = Mutex::default();
        let cfg = PsoConfig {
            boundary,
            chi: 1.0,
            c1: 2.5,
            c2: 2.5,
            ..config(20, 60, 5)
        };
        let space = SearchSpace::new(lower.clone(), upper.clone()).unwrap();
        let result = solve(cfg, space, &recording(&seen));
        let seen: Vec<Vec<f64>> = seen.into_inner().unwrap();
        assert_eq!(seen.len(), 20 * 60);
        for x in &seen {
            for d in 0..3 {
                assert!(
                    (lower[d]..=upper[d]).contains(&x[d]),
                    "{boundary:?}: {x:?} left the box"
                );
            }
        }
        // The swarm did try to leave: without the boundary, many positions would be outside.
        assert!(result
            .state
            .velocities
            .iter()
            .flatten()
            .any(|v| v.abs() > 1.0));
    }
    // With the anchor's coefficients, reflection lets the swarm settle against the bound.
    let space = SearchSpace::new(lower.clone(), upper.clone()).unwrap();
    let r = solve(
        config(20, 100, 5),
        space,
        &FnProblem::new(|x: &[f64]| -x.iter().sum::<f64>()),
    );
    assert!(
        r.best_position[0] > 0.999 && r.best_position[1] > 0.499,
        "{:?}",
        r.best_position
    );
}

#[test]
fn maximize_mirrors_minimize_exactly() {
    let space = SearchSpace::uniform(5, -5.12, 5.12).unwrap();
    let min = solve(config(12, 50, 9), space.clone(), &FnProblem::new(rastrigin));
    let cfg = maximizing(config(12, 50, 9));
    let max = solve(cfg, space, &FnProblem::new(|x: &[f64]| -rastrigin(x)));
    // Same decisions step by step: the same positions, with the fitness negated.
    assert_eq!(bits(&min.best_position), bits(&max.best_position));
    assert_eq!(min.best_fitness, -max.best_fitness);
    for (a, b) in min.history.iter().zip(&max.history) {
        assert_eq!(a.min, -b.max);
        assert_eq!(a.best_so_far, -b.best_so_far);
    }
    assert!(max
        .history
        .windows(2)
        .all(|w| w[1].best_so_far >= w[0].best_so_far));
}

#[test]
fn maximize_finds_a_maximum() {
    let space = SearchSpace::uniform(3, -2.0, 2.0).unwrap();
    let cfg = maximizing(config(20, 100, 10));
    let r = solve(cfg, space, &FnProblem::new(|x: &[f64]| 5.0 - sphere(x)));
    assert!((r.best_fitness - 5.0).abs() < 1e-8, "{}", r.best_fitness);
}

#[test]
fn corrupt_checkpoints_are_refused_with_the_file_named() {
    let dir = TempDir::new("corrupt");
    let space = SearchSpace::uniform(3, -1.0, 1.0).unwrap();
    let path = dir.path("checkpoint.json");
    solve_checkpointed(
        config(5, 3, 0),
        space.clone(),
        &FnProblem::new(sphere),
        &path,
        None,
    );
    let good = std::fs::read_to_string(&path).unwrap();
    let solver = || Solver::new(config(5, 6, 0), space.clone()).unwrap();
    // Without the previous checkpoint to fall back on (see the test after this one).
    std::fs::remove_file(optim::checkpoint::previous_path(&path)).unwrap();

    // Truncated.
    std::fs::write(&path, &good[..good.len() / 2]).unwrap();
    let err = solver().resume(&FnProblem::new(sphere), &path).unwrap_err();
    assert!(matches!(err, OptimError::CheckpointCorrupt { .. }), "{err}");
    let msg = err.to_string();
    assert!(
        msg.contains("checkpoint.json") && msg.contains("start a new run"),
        "{msg}"
    );

    // Valid JSON of another kind.
    std::fs::write(&path, r#"{"hello": 1}"#).unwrap();
    let err = solver().resume(&FnProblem::new(sphere), &path).unwrap_err();
    assert!(err.to_string().contains("`format`"), "{err}");

    // Right format, inconsistent content.
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["state"]["positions"][0] = serde_json::json!([0.0]);
    // Without its checksum (as files before checksums), so the shape check is what refuses it.
    v.as_object_mut().unwrap().remove("crc32").unwrap();
    std::fs::write(&path, v.to_string()).unwrap();
    let err = solver().resume(&FnProblem::new(sphere), &path).unwrap_err();
    assert!(err.to_string().contains("`positions` row 0"), "{err}");

    // Missing file.
    let err = solver()
        .resume(&FnProblem::new(sphere), &dir.path("nope.json"))
        .unwrap_err();
    assert!(
        matches!(err, OptimError::CheckpointRead { .. }) && err.to_string().contains("nope.json")
    );
}

#[test]
fn mismatched_checkpoints_name_the_differing_setting() {
    let dir = TempDir::new("mismatch");
    let path = dir.path("checkpoint.json");
    let space = SearchSpace::uniform(3, -1.0, 1.0).unwrap();
    Solver::new(config(5, 3, 0), space.clone())
        .unwrap()
        .with_problem_tag("slope/gyro")
        .with_checkpoint(&path)
        .run(&FnProblem::new(sphere))
        .unwrap();
    let try_resume = |cfg: PsoConfig, space: SearchSpace, tag: &str| {
        Solver::new(cfg, space)
            .unwrap()
            .with_problem_tag(tag)
            .resume(&FnProblem::new(sphere), &path)
            .unwrap_err()
            .to_string()
    };
    let e = try_resume(
        config(5, 6, 0),
        SearchSpace::uniform(4, -1.0, 1.0).unwrap(),
        "slope/gyro",
    );
    assert!(
        e.contains("`dimension` is 3 in the checkpoint but 4"),
        "{e}"
    );
    let e = try_resume(config(6, 6, 0), space.clone(), "slope/gyro");
    assert!(e.contains("`particles`"), "{e}");
    let e = try_resume(config(5, 6, 1), space.clone(), "slope/gyro");
    assert!(e.contains("`seed`"), "{e}");
    let e = try_resume(
        PsoConfig {
            chi: 0.7,
            ..config(5, 6, 0)
        },
        space.clone(),
        "slope/gyro",
    );
    assert!(
        e.contains("`chi` is 0.729 in the checkpoint but 0.7"),
        "{e}"
    );
    let e = try_resume(
        config(5, 6, 0),
        SearchSpace::uniform(3, -2.0, 1.0).unwrap(),
        "slope/gyro",
    );
    assert!(e.contains("lower bounds"), "{e}");
    let e = try_resume(config(5, 6, 0), space.clone(), "heightmap/gyro");
    assert!(
        e.contains("`problem`") && e.contains("checkpoint.json"),
        "{e}"
    );
    // Only iterations and workers differ: accepted.
    let ok = Solver::new(on_threads(2, config(5, 6, 0)), space)
        .unwrap()
        .with_problem_tag("slope/gyro")
        .resume(&FnProblem::new(sphere), &path)
        .unwrap();
    assert_eq!(ok.history.len(), 6);
}

/// Fails in a chosen way at (iteration 2, particle 3).
struct Failing {
    mode: &'static str,
}

impl Problem for Failing {
    type Worker = ();
    type Error = Crash;
    fn make_worker(&self, index: usize) -> Result<(), Crash> {
        match (self.mode, index) {
            ("start", 1) => Err(Crash),
            ("start-panic", 0) => panic!("no licence"),
            _ => Ok(()),
        }
    }
    fn evaluate(&self, _: &mut (), x: &[f64], ctx: EvalContext) -> Result<f64, Crash> {
        if (ctx.iteration, ctx.particle) != (2, 3) {
            return Ok(sphere(x));
        }
        match self.mode {
            "error" => Err(Crash),
            "panic" => panic!("index out of range"),
            "nan" => Ok(f64::NAN),
            _ => Ok(sphere(x)),
        }
    }
}

#[test]
fn broken_workers_stop_the_run_with_a_clear_error() {
    let space = SearchSpace::uniform(2, -1.0, 1.0).unwrap();
    let run = |mode| {
        let cfg = on_threads(2, config(6, 5, 0));
        Solver::new(cfg, space.clone())
            .unwrap()
            .run(&Failing { mode })
            .unwrap_err()
            .to_string()
    };
    let e = run("error");
    assert!(
        e.contains("particle 3 at iteration 2") && e.contains("simulator crashed"),
        "{e}"
    );
    let e = run("panic");
    assert!(
        e.contains("panicked evaluating particle 3 at iteration 2")
            && e.contains("index out of range"),
        "{e}"
    );
    let e = run("nan");
    assert!(e.contains("NaN for particle 3 at iteration 2"), "{e}");
    let e = run("start");
    assert!(
        e.contains("could not create evaluation worker 1: simulator crashed"),
        "{e}"
    );
    let e = run("start-panic");
    assert!(
        e.contains("worker 0 panicked while creating its worker: no licence"),
        "{e}"
    );
}

#[test]
fn a_failed_episode_scored_by_the_problem_does_not_stop_the_run() {
    // Maximizing a distance: the problem scores a "fall" (here: x0 > 0.5) as 0.
    let space = SearchSpace::uniform(2, -1.0, 1.0).unwrap();
    let cfg = maximizing(config(10, 30, 0));
    let r = solve(
        cfg,
        space,
        &FnProblem::new(|x: &[f64]| if x[0] > 0.5 { 0.0 } else { 2.0 + x[0] }),
    );
    assert_eq!(r.status, RunStatus::Finished);
    assert!(
        r.best_fitness > 2.49 && r.best_fitness <= 2.5,
        "{}",
        r.best_fitness
    );
}

#[test]
fn observers_see_every_iteration_and_the_restored_history() {
    let dir = TempDir::new("observer");
    let path = dir.path("cp.json");
    let space = SearchSpace::uniform(2, -1.0, 1.0).unwrap();
    let (flag, stop) = StopAt::flag(2);
    let mut seen = Watch::default();
    let first = Solver::new(config(4, 8, 0), space.clone())
        .unwrap()
        .with_checkpoint(&path)
        .with_stop_flag(flag)
        .with_observer(&mut seen)
        .with_observer(stop)
        .run(&FnProblem::new(sphere))
        .unwrap();
    assert_eq!(first.status, RunStatus::Stopped { next_iteration: 3 });
    let second = Solver::new(config(4, 8, 0), space)
        .unwrap()
        .with_observer(&mut seen)
        .resume(&FnProblem::new(sphere), &path)
        .unwrap();
    assert_eq!(seen.starts, vec![(0, 0, 4, 8), (3, 3, 4, 8)]);
    assert_eq!(seen.finished, 2);
    assert!(seen.totals.iter().all(|&total| total == 8));
    assert_eq!(
        seen.iterations
            .iter()
            .map(|s| s.iteration)
            .collect::<Vec<_>>(),
        (0..8).collect::<Vec<_>>()
    );
    assert_eq!(seen.iterations, second.history);
}

/// An observer that fails (e.g. a full disk under its CSV file).
struct Broken;

impl Observer for Broken {
    fn on_iteration(&mut self, _: &Progress<'_>) -> Result<(), BoxError> {
        Err("disk full".into())
    }
}

#[test]
fn a_failing_observer_stops_the_run_after_the_checkpoint() {
    let dir = TempDir::new("broken-observer");
    let path = dir.path("cp.json");
    let space = SearchSpace::uniform(2, -1.0, 1.0).unwrap();
    let err = Solver::new(config(4, 8, 0), space)
        .unwrap()
        .with_checkpoint(&path)
        .with_observer(Broken)
        .run(&FnProblem::new(sphere))
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "observer failed after iteration 0: disk full"
    );
    assert_eq!(Checkpoint::load(&path).unwrap().state.next_iteration, 1);
}

/// Every evaluation's fitness values by the bits of its position.
type Evaluations = Mutex<HashMap<Vec<u64>, Vec<f64>>>;

/// A noisy problem that records every evaluation into `seen`, returns one auxiliary figure
/// (the noise itself), and whose fitness does not depend on the worker.
fn recording_noisy(seen: &Evaluations) -> impl Problem + '_ {
    ContextFn(move |x: &[f64], ctx: EvalContext| {
        let noise = noise(ctx);
        let f = sphere(x) + noise;
        seen.lock().unwrap().entry(bits(x)).or_default().push(f);
        (f, vec![noise, 2.0 * noise])
    })
}

fn noise_resistant(particles: usize, iterations: usize, workers: usize) -> PsoConfig {
    PsoConfig {
        workers,
        reevaluate_bests: true,
        ..config(particles, iterations, 4)
    }
}

/// Pugh et al.'s noise-resistant PSO: a personal best's fitness is the mean of every
/// evaluation its position got, and the evaluations count the re-evaluations.
#[test]
fn reevaluated_bests_score_the_mean_of_all_their_evaluations() {
    let space = SearchSpace::uniform(3, -2.0, 2.0).unwrap();
    let seen = Evaluations::default();
    let r = solve(noise_resistant(6, 12, 2), space, &recording_noisy(&seen));
    assert_eq!(r.evaluations, 6 + 11 * 12);
    let seen = seen.lock().unwrap();
    let mut reevaluated = 0;
    for (p, f) in r.state.best_positions.iter().zip(&r.state.best_fitness) {
        let evals = &seen[&bits(p)];
        let mean = evals.iter().sum::<f64>() / evals.len() as f64;
        assert!((f - mean).abs() < 1e-12, "{f} vs mean {mean} of {evals:?}");
        reevaluated += usize::from(evals.len() > 1);
    }
    assert!(
        reevaluated > 0,
        "no personal best was kept and re-evaluated"
    );
    assert_eq!(
        r.state
            .best_evaluations
            .iter()
            .map(|&n| n as usize)
            .sum::<usize>(),
        r.state
            .best_positions
            .iter()
            .map(|p| seen[&bits(p)].len())
            .sum::<usize>()
    );
    // The auxiliary figures are the particles' means of the new positions' noise.
    for s in &r.history {
        assert_eq!(s.aux_mean.len(), 2);
        assert!((0.0..1.0).contains(&s.aux_mean[0]));
        assert_eq!(s.aux_mean[1], 2.0 * s.aux_mean[0]);
    }
}

#[test]
fn noise_resistant_runs_are_the_same_on_any_workers_and_after_a_resume() {
    let dir = TempDir::new("reeval");
    let space = SearchSpace::uniform(4, -2.0, 2.0).unwrap();
    let seen = Evaluations::default();
    let fresh = || recording_noisy(&seen);
    let one = solve(noise_resistant(7, 10, 1), space.clone(), &fresh());
    let cut = dir.path("cut.json");
    let (flag, stop) = StopAt::flag(4);
    Solver::new(noise_resistant(7, 10, 3), space.clone())
        .unwrap()
        .with_checkpoint(&cut)
        .with_stop_flag(flag)
        .with_observer(stop)
        .run(&fresh())
        .unwrap();
    let resumed = Solver::new(noise_resistant(7, 10, 2), space.clone())
        .unwrap()
        .resume(&fresh(), &cut)
        .unwrap();
    assert_identical(&one, &resumed);
    assert_eq!(one.state.best_evaluations, resumed.state.best_evaluations);
    // A plain run's checkpoint is refused by a noise-resistant solver, naming the setting.
    let plain = dir.path("plain.json");
    solve_checkpointed(config(7, 2, 4), space.clone(), &fresh(), &plain, None);
    let e = Solver::new(noise_resistant(7, 4, 1), space)
        .unwrap()
        .resume(&fresh(), &plain)
        .unwrap_err()
        .to_string();
    assert!(e.contains("reevaluate_bests"), "{e}");
}

#[test]
fn any_executor_gives_the_threads_run_and_resumes_it() {
    let space = SearchSpace::uniform(6, -5.12, 5.12).unwrap();
    let cfg = PsoConfig {
        workers: 3,
        reevaluate_bests: true,
        ..config(11, 12, 5)
    };
    let threads = solve(cfg.clone(), space.clone(), &Noisy);
    let mut backwards = Backwards::default();
    let other = Solver::new(cfg.clone(), space.clone())
        .unwrap()
        .run_on(&mut backwards)
        .unwrap();
    assert_eq!(backwards.batches, 12, "one batch per iteration");
    assert_identical(&threads, &other);
    // Stopped on threads, resumed on the other executor.
    let dir = TempDir::new("executor");
    let stopped = solve_checkpointed(
        cfg.clone(),
        space.clone(),
        &Noisy,
        &dir.path("cp.json"),
        Some(4),
    );
    assert_eq!(stopped.status, RunStatus::Stopped { next_iteration: 5 });
    let resumed = Solver::new(cfg, space)
        .unwrap()
        .resume_on(&mut backwards, &dir.path("cp.json"))
        .unwrap();
    assert_identical(&threads, &resumed);
}

/// An executor that loses a position.
struct Short;

impl optim::Executor for Short {
    fn evaluate(&mut self, batch: &optim::Batch<'_>) -> Result<optim::Evaluated, OptimError> {
        let n = batch.positions.len() - 1;
        Ok(optim::Evaluated {
            fitness: vec![1.0; n],
            aux: vec![Vec::new(); n],
        })
    }
}

#[test]
fn an_executor_that_loses_results_is_refused() {
    let space = SearchSpace::uniform(2, -1.0, 1.0).unwrap();
    let e = Solver::new(config(4, 3, 1), space)
        .unwrap()
        .run_on(&mut Short)
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("3 fitness values and 3 auxiliary rows for 4 positions"),
        "{e}"
    );
}
