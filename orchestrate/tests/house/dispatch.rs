//! Rank 0's dispatcher without MPI (its own threads only): the same answers as the worker
//! threads it stands in for, for job lists and swarms, with either schedule and with several
//! job lists in its queue at once.

use std::sync::Arc;

use cosim::CosimBackend;
use distributed::{Dispatcher, Schedule};
use experiments::config::{Experiment, RunConfig, Sensor};
use experiments::jobs::{run_on_threads, world_jobs};
use experiments::training::TrainingProblem;
use experiments::Backend;

use crate::support::{assert_mentions, small_slope_config};

/// The slope preset with 2 s episodes and a small swarm: real, uneven episodes in seconds.
fn config() -> RunConfig {
    let preset = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
    let c = small_slope_config(preset.network.hidden, (6, 3), 1, preset.pso.seed, 2.0);
    c.validate().unwrap();
    c
}

#[test]
fn job_lists_on_the_dispatcher_equal_threads_with_either_schedule() {
    let backend = Arc::new(CosimBackend::native());
    let cfg = config();
    let params = backend.open_loop_params(&cfg);
    let worlds = cfg.validation_worlds();
    let jobs = world_jobs(&params, &worlds, 11);
    let threads = run_on_threads(&*backend, &cfg, &jobs, 1).unwrap();
    for schedule in [Schedule::Dynamic, Schedule::Static] {
        let d = Dispatcher::new(backend.clone(), 3, &[], schedule);
        assert_eq!(d.run_jobs(&cfg, &jobs).unwrap(), threads, "{schedule:?}");
    }
    // Two lists in the queue at once (two runs side by side) get their own answers back.
    let d = Dispatcher::new(backend.clone(), 2, &[], Schedule::Dynamic);
    let open = cfg.for_test_episodes();
    let open_threads = run_on_threads(&*backend, &open, &jobs, 1).unwrap();
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| d.run_jobs(&cfg, &jobs).unwrap());
        let b = s.spawn(|| d.run_jobs(&open, &jobs).unwrap());
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!((a, b), (threads, open_threads));
}

#[test]
fn a_swarm_on_the_dispatcher_is_the_swarm_on_threads() {
    let backend = Arc::new(CosimBackend::native());
    let cfg = config();
    let space = backend.search_space(&cfg).unwrap();
    let problem = TrainingProblem::new(&*backend, &cfg);
    let threads = optim::Solver::new(cfg.pso_config(), space.clone())
        .unwrap()
        .run(&problem)
        .unwrap();
    let d = Dispatcher::new(backend.clone(), 2, &[], Schedule::Static);
    let dispatched = optim::Solver::new(cfg.pso_config(), space)
        .unwrap()
        .run_on(&mut d.executor(&cfg))
        .unwrap();
    assert_eq!(threads.history, dispatched.history);
    assert_eq!(threads.state, dispatched.state);
}

#[test]
fn a_worker_that_cannot_run_fails_the_list_naming_itself() {
    let backend = Arc::new(CosimBackend::native());
    let mut cfg = config();
    cfg.sensor = Sensor::Camera;
    cfg.network.flow_regions = 3;
    let params = backend.open_loop_params(&config());
    let jobs = world_jobs(&params, &config().validation_worlds(), 1);
    let d = Dispatcher::new(backend, 2, &[], Schedule::Dynamic);
    let e = format!("{:#}", d.run_jobs(&cfg, &jobs).unwrap_err());
    assert_mentions(&e, &["rank 0, thread", "K = 3"]);
    // The dispatcher is still usable afterwards.
    assert_eq!(d.run_jobs(&config(), &jobs).unwrap().len(), jobs.len());
}
