//! The ask-tell interface as a user sees it: the PSO through the [`Driver`] is the [`Solver`]'s
//! run bit for bit; ARS evaluates its pairs on common random numbers, descends, stays in its
//! bounds; every driver run is the same on any threads, executor and after a resume; foreign
//! checkpoints are refused by name.

mod common;

use std::collections::HashMap;
use std::sync::Mutex;

use common::{
    assert_identical, bits, check_bounds, check_determinism, noise, on_benchmark_box, refusal,
    ContextFn, Crash, Noisy, StopAt, TempDir, Watch,
};
use optim::benchmarks::sphere;
use optim::{
    Ars, ArsConfig, Direction, Driver, EvalContext, FnProblem, OptimError, Problem, Pso, PsoConfig,
    RunResult, SearchSpace, Solver,
};

fn pso_config(workers: usize, reevaluate_bests: bool) -> PsoConfig {
    PsoConfig {
        particles: 13,
        iterations: 25,
        seed: 11,
        workers,
        reevaluate_bests,
        ..PsoConfig::default()
    }
}

#[test]
fn the_pso_through_the_driver_is_the_solvers_run_bit_for_bit() {
    let space = SearchSpace::uniform(5, -5.12, 5.12).unwrap();
    for reevaluate in [false, true] {
        let mut by_solver = Watch::default();
        let solver = Solver::new(pso_config(2, reevaluate), space.clone())
            .unwrap()
            .with_observer(&mut by_solver)
            .run(&Noisy)
            .unwrap();
        let mut by_driver = Watch::default();
        let pso = Pso::new(pso_config(1, reevaluate), space.clone()).unwrap();
        let mut driver = Driver::new(pso, 25)
            .with_workers(3)
            .with_observer(&mut by_driver);
        let driven = driver.run(&Noisy).unwrap();
        assert_identical(&solver, &driven);
        assert_eq!(&solver.state, driver.optimizer().state());
        drop(driver);
        assert_eq!(by_solver.iterations, by_driver.iterations);
        assert_eq!(by_driver.iterations.len(), 25);
        let expected = if reevaluate { 13 + 24 * 26 } else { 13 * 25 };
        assert_eq!(driven.evaluations, expected);
    }
}

#[test]
fn the_pso_driver_resumes_bit_for_bit_too() {
    check_determinism(
        || {
            Pso::new(
                pso_config(1, true),
                SearchSpace::uniform(4, -5.12, 5.12).unwrap(),
            )
            .unwrap()
        },
        12,
    );
}

/// Positions by (iteration, particle) of their evaluation context.
type PositionsByContext = HashMap<(usize, usize), Vec<Vec<f64>>>;

fn ars(directions: usize, top: usize, seed: u64, dim: usize) -> Ars {
    let config = ArsConfig {
        directions,
        top,
        step: 0.02,
        noise: 0.02,
        seed,
        ..ArsConfig::default()
    };
    on_benchmark_box(config, dim)
}

#[test]
fn ars_evaluates_each_antithetic_pair_in_one_context_and_pairs_in_contexts_of_their_own() {
    // Records, per evaluation context, the positions evaluated with it.
    let seen = Mutex::new(PositionsByContext::new());
    let problem = ContextFn(|x: &[f64], ctx: EvalContext| {
        seen.lock()
            .unwrap()
            .entry((ctx.iteration, ctx.particle))
            .or_default()
            .push(x.to_vec());
        // A "world" drawn from the context: common to both members of a pair.
        sphere(x) + 10.0 * noise(ctx)
    });
    let mut driver = Driver::new(ars(6, 3, 1, 4), 5).with_workers(2);
    driver.run(&problem).unwrap();
    let seen = seen.into_inner().unwrap();
    // 5 iterations x 6 directions, each context used by exactly two positions.
    assert_eq!(seen.len(), 5 * 6);
    for ((iteration, k), xs) in &seen {
        assert!(*k < 6, "iteration {iteration}: context {k} is not a pair");
        assert_eq!(xs.len(), 2, "pair {k} of iteration {iteration}: {xs:?}");
        assert_ne!(bits(&xs[0]), bits(&xs[1]));
    }
    // The members are theta +- nu s delta: their midpoint is theta, the same for all pairs of
    // an iteration (here the box is wide enough that nothing is clamped).
    for it in 0..5 {
        let mids: Vec<Vec<f64>> = (0..6)
            .map(|k| {
                let xs = &seen[&(it, k)];
                xs[0]
                    .iter()
                    .zip(&xs[1])
                    .map(|(a, b)| 0.5 * (a + b))
                    .collect()
            })
            .collect();
        for m in &mids {
            for (a, b) in m.iter().zip(&mids[0]) {
                assert!(
                    (a - b).abs() < 1e-12,
                    "iteration {it}: {m:?} vs {:?}",
                    mids[0]
                );
            }
        }
    }
    // The first iteration's midpoint is theta_0.
    let xs = &seen[&(0, 0)];
    assert!(xs[0]
        .iter()
        .zip(&xs[1])
        .all(|(a, b)| (0.5 * (a + b) - 3.0).abs() < 1e-12));
}

#[test]
fn common_random_numbers_make_the_steps_direction_blind_to_the_pairs_world() {
    // Each pair gets a "world" that adds its own large offset to both members' fitness. With
    // every direction used (b = N) the ranking plays no part, the offsets cancel in r+ - r-,
    // and theta moves in exactly the direction it takes on the bare function (only the
    // length changes, through sigma_R). Were the members evaluated in different contexts,
    // the offsets would swamp the differences.
    let worlds_problem = ContextFn(|x: &[f64], ctx| sphere(x) + 1000.0 * noise(ctx));
    let step = |problem: &dyn Fn(&mut Driver<'_, Ars>) -> RunResult| {
        let mut d = Driver::new(ars(8, 8, 2, 6), 1);
        problem(&mut d);
        let t: Vec<f64> = d.optimizer().theta().iter().map(|t| t - 3.0).collect();
        let norm = t.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(norm > 0.0, "theta never moved");
        t.iter().map(|v| v / norm).collect::<Vec<f64>>()
    };
    let plain = step(&|d| d.run(&FnProblem::new(sphere)).unwrap());
    let worlds = step(&|d| d.run(&worlds_problem).unwrap());
    for (a, b) in plain.iter().zip(&worlds) {
        assert!((a - b).abs() < 1e-9, "{plain:?} vs {worlds:?}");
    }
}

#[test]
fn ars_descends_on_sphere_and_maximize_mirrors_minimize() {
    let space = SearchSpace::uniform(10, -5.12, 5.12).unwrap();
    let config = ArsConfig {
        step: 0.05,
        noise: 0.02,
        seed: 3,
        ..ArsConfig::default()
    };
    let start = vec![3.0; 10];
    let mut min = Driver::new(
        Ars::new(config.clone(), space.clone(), start.clone(), None).unwrap(),
        150,
    );
    let r = min.run(&FnProblem::new(sphere)).unwrap();
    let theta = min.optimizer().theta().to_vec();
    // From 90 to about 1: ARS's fixed step leaves it a floor of that order.
    assert!(sphere(&theta) < 0.03 * sphere(&start), "{}", sphere(&theta));
    assert_eq!(r.evaluations, 150 * 32);
    assert!(r.best_fitness <= r.history[0].min);
    let mut max = Driver::new(
        Ars::new(
            ArsConfig {
                direction: Direction::Maximize,
                ..config
            },
            space,
            start,
            None,
        )
        .unwrap(),
        150,
    );
    let m = max.run(&FnProblem::new(|x: &[f64]| -sphere(x))).unwrap();
    assert_eq!(bits(max.optimizer().theta()), bits(&theta));
    assert_eq!(m.best_fitness, -r.best_fitness);
    assert_eq!(
        bits(&m.state.positions[0]),
        bits(&theta),
        "the swarm view holds theta"
    );
}

#[test]
fn ars_is_the_same_run_on_any_threads_executor_and_after_a_resume() {
    check_determinism(|| ars(7, 3, 5, 6), 12);
}

#[test]
fn ars_keeps_every_evaluated_position_and_theta_in_the_bounds() {
    let big_steps = ArsConfig {
        step: 0.5,
        noise: 0.5,
        ..ArsConfig::default()
    };
    // ARS's recommendation is theta.
    check_bounds::<Ars>("ars", big_steps);
}

#[test]
fn checkpoints_of_another_optimizer_or_setting_are_refused_by_name() {
    let dir = TempDir::new("mismatch");
    let path = dir.path("cp.json");
    Driver::new(ars(4, 2, 0, 3), 2)
        .with_checkpoint(&path)
        .with_problem_tag("slope/gyro")
        .run(&FnProblem::new(sphere))
        .unwrap();
    let pso = || {
        Pso::new(
            pso_config(1, false),
            SearchSpace::uniform(3, -1.0, 1.0).unwrap(),
        )
        .unwrap()
    };
    let e = Driver::new(pso(), 4)
        .resume(&FnProblem::new(sphere), &path)
        .unwrap_err()
        .to_string();
    assert!(e.contains("\"ars\"") && e.contains("\"pso\""), "{e}");
    let e = Driver::new(ars(4, 2, 1, 3), 4)
        .with_problem_tag("slope/gyro")
        .resume(&FnProblem::new(sphere), &path)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`config.seed` is 0 in the checkpoint but 1 in this run"),
        "{e}"
    );
    let e = Driver::new(ars(4, 2, 0, 3), 4)
        .with_problem_tag("heightmap/gyro")
        .resume(&FnProblem::new(sphere), &path)
        .unwrap_err()
        .to_string();
    assert!(e.contains("`problem`") && e.contains("cp.json"), "{e}");
    // A Solver checkpoint is not a driver checkpoint, and says so.
    let solver_cp = dir.path("solver.json");
    Solver::new(
        pso_config(1, false),
        SearchSpace::uniform(3, -1.0, 1.0).unwrap(),
    )
    .unwrap()
    .with_checkpoint(&solver_cp)
    .run(&FnProblem::new(sphere))
    .unwrap();
    let e = Driver::new(pso(), 30)
        .resume(&FnProblem::new(sphere), &solver_cp)
        .unwrap_err();
    assert!(matches!(e, OptimError::CheckpointCorrupt { .. }), "{e}");
    assert!(e.to_string().contains("`format`"), "{e}");
}

#[test]
fn bad_ars_settings_name_the_setting() {
    let refusal = refusal::<Ars>;
    let e = refusal(|c| c.top = 20, vec![0.0; 2], None);
    assert!(e.contains("`top`") && e.contains("1..=16"), "{e}");
    let e = refusal(|_| (), vec![0.0, 2.0], None);
    assert!(e.contains("`start`") && e.contains("dimension 1"), "{e}");
    let e = refusal(|_| (), vec![0.0; 2], Some(vec![1.0, -1.0]));
    assert!(e.contains("`scale`") && e.contains("dimension 1"), "{e}");
}

#[test]
fn observers_see_every_ars_iteration_its_shape_and_the_restored_history() {
    let dir = TempDir::new("observer");
    let path = dir.path("cp.json");
    let (flag, stop) = StopAt::flag(2);
    let mut seen = Watch::default();
    let first = Driver::new(ars(5, 2, 0, 3), 8)
        .with_checkpoint(&path)
        .with_stop_flag(flag)
        .with_observer(&mut seen)
        .with_observer(stop)
        .run(&Noisy)
        .unwrap();
    assert_eq!(
        first.status,
        optim::RunStatus::Stopped { next_iteration: 3 }
    );
    let mut resumed = Driver::new(ars(5, 2, 0, 3), 8).with_observer(&mut seen);
    let second = resumed.resume(&Noisy, &path).unwrap();
    let theta = resumed.optimizer().theta().to_vec();
    drop(resumed);
    // Observers see theta, ARS's result, beside its best single evaluation.
    assert_eq!(seen.recommendation, theta);
    assert_ne!(theta, second.best_position);
    // A progress bar sized by `particles x iterations` counts ARS's 2 N evaluations.
    assert_eq!(seen.starts, vec![(0, 0, 10, 8), (3, 3, 10, 8)]);
    assert_eq!(seen.finished, 2);
    assert_eq!(seen.iterations, second.history);
    assert!(seen.totals.iter().all(|&total| total == 8));
    assert_eq!(second.evaluations, 8 * 10);
    // The auxiliary figure (the noise in [0, 1)) is averaged over both members of every pair.
    assert!(second
        .history
        .iter()
        .all(|s| s.aux_mean.len() == 1 && (0.0..1.0).contains(&s.aux_mean[0])));
}

/// Fails at (iteration 2, particle 3) for the member of the pair whose first coordinate is
/// below 3: theta has moved little from theta_0 = 3 by then, so that is one member of the pair,
/// in the `+` or the `-` block depending on the sign of delta.
struct FailsOnePairMember;

impl Problem for FailsOnePairMember {
    type Worker = ();
    type Error = Crash;
    fn make_worker(&self, _: usize) -> Result<(), Crash> {
        Ok(())
    }
    fn evaluate(&self, _: &mut (), x: &[f64], ctx: EvalContext) -> Result<f64, Crash> {
        if (ctx.iteration, ctx.particle) == (2, 3) && x[0] < 3.0 {
            return Err(Crash);
        }
        Ok(sphere(x))
    }
}

#[test]
fn a_failure_in_either_block_stops_the_run_naming_the_pair() {
    let e = Driver::new(ars(6, 3, 4, 2), 5)
        .with_workers(2)
        .run(&FailsOnePairMember)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("particle 3 at iteration 2") && e.contains("simulator crashed"),
        "{e}"
    );
}
