//! The co-simulation master with the real plant: FMU against native controller, determinism
//! across workers and resume, falls, broken controllers, and FMUs that must be refused.

use crate::support;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use controller::ControllerConfig;
use cosim::fmu::{expected_guid, ControllerFmu, FmuError};
use cosim::World;
use cosim::{CosimBackend, CosimController, CosimRunner, StepFailure};
use cosim::{EpisodeRunner, EpisodeSpec};
use cpg_feedback_controller::variables::FMU_INPUTS;
use experiments::config::{Experiment, RunConfig, Sensor};
use experiments::params_file;
use experiments::rundir::RunDir;
use experiments::training::Start;
use experiments::Backend;
use optim::RunStatus;
use support::{assert_mentions, read, train_in, TempDir};

/// The FMU `make fmu` packages, found from this crate's directory (the workspace's target/).
fn packaged_fmu() -> PathBuf {
    support::packaged("CpgFeedbackController.fmu")
}

/// A gyro network of 4 hidden neurons, short episodes, noise and a random start.
fn small_config(workers: usize) -> RunConfig {
    let mut c = support::small_slope_config(4, (4, 2), workers, 5, 1.2);
    c.episode.start_offset_m = 0.05;
    c.episode.gyro_noise_rad_s = 0.02;
    c
}

/// Weights in +-`scale`, default gains: feedback strong enough to change the gait.
fn random_params(config: &RunConfig, scale: f64, seed: u64) -> Vec<f64> {
    let mut p = CosimBackend::native().open_loop_params(config);
    let n = p.len() - 6;
    let mut rng = seeds::rng(&[seed]);
    for w in &mut p[..n] {
        *w = scale * (2.0 * seeds::unit(&mut rng) - 1.0);
    }
    p
}

fn trajectory(
    runner: &mut CosimRunner<'_>,
    params: &[f64],
    world: &World,
    spec: &EpisodeSpec,
) -> (cosim::EpisodeOutcome, Vec<physics_ode::Observation>) {
    let mut obs = Vec::new();
    let out = runner
        .run_observed(params, world, spec, &mut |o| obs.push(o.clone()))
        .unwrap();
    (out, obs)
}

#[test]
fn fmu_and_native_controller_give_bit_identical_episodes() {
    let fmu = CosimBackend::with_fmu(&packaged_fmu()).unwrap();
    let native = CosimBackend::native();
    let mut cfg = small_config(1);
    cfg.episode.duration_s = 3.0;
    let spec = experiments::episode_spec(&cfg, 77);
    let mut fr = fmu.make_runner(0, &cfg).unwrap();
    let mut nr = native.make_runner(0, &cfg).unwrap();
    let params = random_params(&cfg, 0.5, 1);
    let open = native.open_loop_params(&cfg);
    let worlds = [
        World::Slope {
            angle_rad: 0.4,
            course_m: 3.9,
        },
        World::HeightMap {
            h_max_m: 0.05,
            seed: 2,
            course_m: 2.0,
        },
    ];
    for world in &worlds {
        // Twice on the same instance: the FMU is reset between episodes.
        for _ in 0..2 {
            let (a, ta) = trajectory(&mut fr, &params, world, &spec);
            let (b, tb) = trajectory(&mut nr, &params, world, &spec);
            assert_eq!(a, b, "{world}");
            assert_eq!(ta, tb, "{world}: trajectories differ");
            let sa = experiments::fitness::score(&a.recording, world.finish_m(), cfg.fitness);
            let sb = experiments::fitness::score(&b.recording, world.finish_m(), cfg.fitness);
            assert_eq!(sa.fitness.to_bits(), sb.fitness.to_bits());
            assert!(a.recording.distance_m > 0.2, "{world}: {a:?}");
        }
        // The feedback acts: the open loop walks differently.
        let (o, _) = trajectory(&mut nr, &open, world, &spec);
        assert_ne!(
            o.recording,
            trajectory(&mut nr, &params, world, &spec).0.recording
        );
    }
}

/// The contact, force and phase inputs and the reflexes couple through the FMU (contacts as
/// Boolean inputs) exactly as in-process, and they change the walk.
#[test]
fn foot_sensors_phases_and_reflexes_give_bit_identical_episodes_through_the_fmu() {
    let fmu = CosimBackend::with_fmu(&packaged_fmu()).unwrap();
    let native = CosimBackend::native();
    let world = World::HeightMap {
        h_max_m: 0.05,
        seed: 3,
        course_m: 2.0,
    };
    for sensor in [
        Sensor::GyroContacts,
        Sensor::GyroPhase,
        Sensor::All,
        Sensor::Reflex,
    ] {
        let mut cfg = small_config(1);
        cfg.sensor = sensor;
        cfg.episode.duration_s = 2.0;
        let spec = experiments::episode_spec(&cfg, 78);
        let mut fr = fmu.make_runner(0, &cfg).unwrap();
        let mut nr = native.make_runner(0, &cfg).unwrap();
        let params = random_params(&cfg, 0.5, 2);
        let (a, ta) = trajectory(&mut fr, &params, &world, &spec);
        let (b, tb) = trajectory(&mut nr, &params, &world, &spec);
        assert_eq!(a, b, "{sensor:?}");
        assert_eq!(ta, tb, "{sensor:?}: trajectories differ");
        assert!(
            ta.iter().any(|o| o.contacts.iter().any(|&c| c))
                && ta.iter().any(|o| o.foot_forces[0] > 1.0),
            "{sensor:?}: the feet touch the ground"
        );
        let open = native.open_loop_params(&cfg);
        assert_ne!(
            trajectory(&mut nr, &open, &world, &spec).1,
            tb,
            "{sensor:?}"
        );
    }
}

#[test]
fn training_with_the_real_plant_is_identical_for_1_and_2_workers_and_after_resume() {
    let backend = CosimBackend::native();
    let tmp = TempDir::new("determinism");
    let (one, two, cut) = (tmp.join("one"), tmp.join("two"), tmp.join("cut"));
    let a = train_in(&backend, &small_config(1), &one, Start::Fresh, false);
    train_in(&backend, &small_config(2), &two, Start::Fresh, false);
    for f in [RunDir::HISTORY, RunDir::BEST_PARAMS, RunDir::CHECKPOINT] {
        assert_eq!(
            read(&one, f),
            read(&two, f),
            "{f} differs between 1 and 2 workers"
        );
    }
    // Stopped after iteration 0, resumed with the other worker count.
    let stopped = train_in(&backend, &small_config(2), &cut, Start::Fresh, true);
    assert_eq!(stopped.status, RunStatus::Stopped { next_iteration: 1 });
    let (_, mut cfg) = RunDir::open_for_resume(&cut).unwrap();
    cfg.pso.workers = 1;
    train_in(&backend, &cfg, &cut, Start::Resume, false);
    for f in [RunDir::HISTORY, RunDir::BEST_PARAMS, RunDir::CHECKPOINT] {
        assert_eq!(read(&one, f), read(&cut, f), "{f} differs after resume");
    }
    // Real episodes: the robot walks forward on the flat run-up, less than the gait's speed
    // allows in 1.2 s.
    assert!(
        a.best_fitness > 0.1 && a.best_fitness < 1.2,
        "{}",
        a.best_fitness
    );
    // best_params.json is a controller configuration: the FMU's parameter file.
    let text = read(&one, RunDir::BEST_PARAMS);
    let cfg: ControllerConfig = serde_json::from_str(&text).unwrap();
    assert_eq!(cfg.param_vector(), a.best_params);
    assert_eq!(cfg.network.hidden, 4);
    cpg_feedback_controller::package::model_description_for(&cfg).unwrap();
    assert_eq!(
        params_file::load_params(&one.join(RunDir::BEST_PARAMS)).unwrap(),
        a.best_params
    );
}

/// `network.normalize_inputs`: training measures the open loop's input spreads once, records
/// them in config.toml and best_params.json, and the FMU runs the normalized network bit for
/// bit (its nn.input_offset / nn.input_scale carry it); a parameter file brings its
/// normalization to the commands that test it.
#[test]
fn normalized_inputs_are_measured_recorded_and_run_by_the_fmu_bit_for_bit() {
    let mut cfg = small_config(2);
    cfg.optimizer = experiments::OptimizerName::Ars;
    cfg.ars.directions = 2;
    cfg.ars.top = 1;
    cfg.network.normalize_inputs = true;
    let tmp = TempDir::new("normalized");
    let (native_dir, fmu_dir) = (tmp.join("native"), tmp.join("fmu"));
    let fmu = CosimBackend::with_fmu(&packaged_fmu()).unwrap();
    let a = train_in(
        &CosimBackend::native(),
        &cfg,
        &native_dir,
        Start::Fresh,
        false,
    );
    train_in(&fmu, &cfg, &fmu_dir, Start::Fresh, false);
    for f in [RunDir::HISTORY, RunDir::BEST_PARAMS] {
        assert_eq!(
            read(&native_dir, f),
            read(&fmu_dir, f),
            "{f}: the FMU's normalized network differs from the native one"
        );
    }
    let recorded = RunConfig::from_resolved_file(&native_dir.join(RunDir::CONFIG)).unwrap();
    let n = &recorded.network.input_normalization;
    assert_eq!((n.offset.len(), n.scale.len()), (3, 3), "{n:?}");
    // gyro rates of a trotting robot with a random start: spreads of a fraction of a rad/s
    // to a few rad/s, none left at the identity's 1 exactly
    for &s in &n.scale {
        assert!(s > 0.02 && s < 10.0 && s != 1.0, "{n:?}");
    }
    assert!(n.offset.iter().all(|o| o.abs() < 2.0), "{n:?}");
    let file: ControllerConfig =
        serde_json::from_str(&read(&native_dir, RunDir::BEST_PARAMS)).unwrap();
    assert_eq!(&file.input_normalization, n);
    // the file brings its normalization to a configuration that has none
    let mut plain = small_config(1);
    let params =
        params_file::load_params_for(&native_dir.join(RunDir::BEST_PARAMS), &mut plain).unwrap();
    assert_eq!(params, a.best_params);
    assert_eq!(&plain.network.input_normalization, n);
}

#[test]
fn falls_end_the_episode_and_are_scored() {
    let backend = CosimBackend::native();
    let mut cfg = small_config(1);
    cfg.episode.duration_s = 6.0;
    let mut runner = backend.make_runner(0, &cfg).unwrap();
    let open = backend.open_loop_params(&cfg);
    // A 63 degree slope: nothing walks down that.
    let steep = World::Slope {
        angle_rad: 1.1,
        course_m: 5.0,
    };
    let spec = experiments::episode_spec(&cfg, 3);
    let out = runner.run(&open, &steep, &spec).unwrap();
    assert!(out.fallen, "{out:?}");
    assert!(out.recording.duration_s() < 6.0);
    let note = out.note.unwrap();
    assert!(note.contains(" at t = "), "{note}");
    // The finish line ends an episode as success: flat ground, a 0.5 m course.
    let short = World::Flat {
        course_m: Some(0.5),
    };
    let out = runner.run(&open, &short, &spec).unwrap();
    let s = experiments::fitness::score(&out.recording, short.finish_m(), cfg.fitness);
    assert!(!out.fallen && s.finished && s.rho == 0.5, "{out:?}");
    assert!(out.recording.duration_s() < 5.0);
}

/// A controller that diverges, breaks, or sends NaN after `after` steps.
struct Faulty {
    after: usize,
    steps: usize,
    mode: u8,
}

impl CosimController for Faulty {
    fn start(&mut self, _: &ControllerConfig) -> anyhow::Result<()> {
        self.steps = 0;
        Ok(())
    }
    fn targets(&mut self) -> anyhow::Result<[f64; 12]> {
        let nan = self.mode == 2 && self.steps >= self.after;
        Ok([if nan { f64::NAN } else { 0.0 }; 12])
    }
    fn step(&mut self, _: f64, _: f64, _: &[f64; FMU_INPUTS]) -> Result<(), StepFailure> {
        self.steps += 1;
        match self.mode {
            0 if self.steps > self.after => Err(StepFailure::Diverged("diverged (test)".into())),
            1 if self.steps > self.after => {
                Err(StepFailure::Broken(anyhow::anyhow!("broken (test)")))
            }
            _ => Ok(()),
        }
    }
}

#[test]
fn a_diverging_controller_or_nan_targets_fall_and_a_broken_one_is_an_error() {
    let backend = CosimBackend::native();
    let cfg = small_config(1);
    let params = backend.open_loop_params(&cfg);
    let world = World::Flat { course_m: None };
    let spec = experiments::episode_spec(&cfg, 0);
    let faulty = |mode| {
        Box::new(Faulty {
            after: 50,
            steps: 0,
            mode,
        })
    };
    let mut r = CosimRunner::with_controller(&backend, faulty(0));
    let out = r.run(&params, &world, &spec).unwrap();
    assert!(out.fallen && out.recording.samples == 50, "{out:?}");
    assert!(out.note.unwrap().contains("diverged (test)"));
    let mut r = CosimRunner::with_controller(&backend, faulty(2));
    let out = r.run(&params, &world, &spec).unwrap();
    assert!(out.fallen, "{out:?}");
    assert!(out.note.unwrap().contains("not finite"));
    assert!(out.recording.duration_s() < 0.31 + 1e-9);
    let mut r = CosimRunner::with_controller(&backend, faulty(1));
    let e = r.run(&params, &world, &spec).unwrap_err();
    assert!(e.to_string().contains("broken (test)"));
}

/// Writes an archive holding `files`.
fn write_zip(path: &Path, files: &[(&str, &[u8])]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, data) in files {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(data).unwrap();
    }
    z.finish().unwrap();
}

fn packaged_model_description() -> String {
    let mut z = zip::ZipArchive::new(std::fs::File::open(packaged_fmu()).unwrap()).unwrap();
    let mut s = String::new();
    z.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut s)
        .unwrap();
    s
}

fn load_error(path: &Path) -> String {
    let e: FmuError = ControllerFmu::load(path).unwrap_err();
    e.to_string()
}

#[test]
fn unusable_fmus_are_refused_with_their_name_and_the_fix() {
    let tmp = TempDir::new("bad-fmus");
    let missing = tmp.join("Missing.fmu");
    let e = load_error(&missing);
    assert_mentions(&e, &["Missing.fmu", "make fmu"]);

    let not_zip = tmp.join("NotZip.fmu");
    std::fs::write(&not_zip, "hello").unwrap();
    let e = load_error(&not_zip);
    assert_mentions(&e, &["NotZip.fmu", "not a usable FMU"]);

    let md = packaged_model_description();
    assert!(
        md.contains(&expected_guid()),
        "the packaged FMU is stale: run make fmu"
    );
    let fmi3 = tmp.join("Fmi3.fmu");
    let md3 = md.replacen("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"", 1);
    write_zip(&fmi3, &[("modelDescription.xml", md3.as_bytes())]);
    let e = load_error(&fmi3);
    assert_mentions(&e, &["Fmi3.fmu", "FMI 3.0"]);

    let me = tmp.join("ModelExchange.fmu");
    let start = md.find("<CoSimulation").unwrap();
    let end = start + md[start..].find("/>").unwrap() + 2;
    let md_me = format!(
        "{}<ModelExchange modelIdentifier=\"CpgFeedbackController\"/>{}",
        &md[..start],
        &md[end..]
    );
    write_zip(&me, &[("modelDescription.xml", md_me.as_bytes())]);
    let e = load_error(&me);
    assert_mentions(&e, &["ModelExchange.fmu", "Co-Simulation"]);

    let other = tmp.join("Other.fmu");
    let md_guid = md.replacen(
        &expected_guid(),
        "{00000000-0000-0000-0000-000000000000}",
        1,
    );
    write_zip(&other, &[("modelDescription.xml", md_guid.as_bytes())]);
    let e = load_error(&other);
    assert_mentions(
        &e,
        &[
            "Other.fmu",
            "built from another version; run make fmu",
            "{00000000",
        ],
    );

    // A variable renamed: value references are looked up by name, so this is refused.
    let renamed = tmp.join("Renamed.fmu");
    let md_renamed = md.replacen("name=\"LF.knee\"", "name=\"LF.knie\"", 1);
    assert_ne!(md_renamed, md);
    write_zip(&renamed, &[("modelDescription.xml", md_renamed.as_bytes())]);
    let e = load_error(&renamed);
    assert_mentions(&e, &["Renamed.fmu", "`LF.knee`"]);
}

#[test]
fn one_fmu_serves_parallel_workers() {
    let fmu = CosimBackend::with_fmu(&packaged_fmu()).unwrap();
    let mut cfg = small_config(2);
    cfg.worlds = vec![World::Flat { course_m: None }];
    let params = random_params(&cfg, 0.3, 9);
    let world = World::Flat { course_m: None };
    let results: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|w| {
                let (fmu, cfg, params, world) = (&fmu, &cfg, &params, &world);
                s.spawn(move || {
                    let mut r = fmu.make_runner(w, cfg).unwrap();
                    r.run(params, world, &experiments::episode_spec(cfg, 4))
                        .unwrap()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(results[0], results[1]);
    assert!(results[0].recording.distance_m > 0.2);
}

#[test]
fn an_fmu_call_answering_an_error_status_is_named() {
    let fmu = ControllerFmu::load(&packaged_fmu()).unwrap();
    let mut c = fmu.instantiate("early").unwrap();
    // Outputs before initialization: the FMU answers fmi2Error (FMI 2.0 state machine).
    let e = c.targets().unwrap_err().to_string();
    assert_mentions(&e, &["CpgFeedbackController.fmu", "`early`", "fmi2GetReal"]);
    // The same instance still starts an episode after that.
    c.start(&ControllerConfig::paper_open_loop()).unwrap();
    assert!(c.targets().unwrap().iter().all(|t| t.is_finite()));
}

/// With no start offset and no noise, the simulator's seed is the run's: the same vector scores
/// the same in every evaluation (as in the paper); `resample_solver` draws it per evaluation.
#[test]
fn fitness_is_a_function_of_the_parameters_unless_the_solver_is_resampled() {
    let native = CosimBackend::native();
    let mut cfg = small_config(1);
    cfg.episode.start_offset_m = 0.0;
    cfg.episode.gyro_noise_rad_s = 0.0;
    cfg.episode.duration_s = 2.0;
    cfg.episode.resample_solver = false;
    let world = World::Slope {
        angle_rad: 0.4,
        course_m: 3.9,
    };
    let params = random_params(&cfg, 0.5, 3);
    let mut runner = native.make_runner(0, &cfg).unwrap();
    let mut outcomes = |cfg: &RunConfig| -> Vec<_> {
        // evaluation seeds as (iteration, particle) pairs would give them
        (0..4u64)
            .map(|k| {
                runner
                    .run(
                        &params,
                        &world,
                        &experiments::episode_spec(cfg, seeds::mix(&[9, k])),
                    )
                    .unwrap()
            })
            .collect()
    };
    let fixed = outcomes(&cfg);
    assert!(
        fixed.windows(2).all(|w| w[0] == w[1]),
        "fixed solver seed: evaluations differ"
    );
    cfg.episode.resample_solver = true;
    let resampled = outcomes(&cfg);
    assert!(
        resampled.windows(2).any(|w| w[0] != w[1]),
        "resampled solver seeds gave identical episodes"
    );
}

/// The plant's camera flow reaches the network: FMU and native agree bit for bit, and the
/// flow-fed network walks differently from the open loop.
#[test]
fn camera_flow_feeds_the_network_through_fmu_and_native_alike() {
    let fmu = CosimBackend::with_fmu(&packaged_fmu()).unwrap();
    let native = CosimBackend::native();
    let mut cfg = RunConfig::preset(Experiment::HeightMap, Sensor::Camera);
    cfg.network.hidden = 4;
    cfg.episode.duration_s = 1.5;
    let spec = experiments::episode_spec(&cfg, 11);
    let world = World::HeightMap {
        h_max_m: 0.04,
        seed: 1,
        course_m: 2.0,
    };
    let params = random_params(&cfg, 1.0, 2);
    let (a, ta) = trajectory(
        &mut fmu.make_runner(0, &cfg).unwrap(),
        &params,
        &world,
        &spec,
    );
    let (b, tb) = trajectory(
        &mut native.make_runner(0, &cfg).unwrap(),
        &params,
        &world,
        &spec,
    );
    assert_eq!(a, b);
    assert_eq!(ta, tb, "FMU and native trajectories differ with the camera");
    let open = native.open_loop_params(&cfg);
    let (_, to) = trajectory(
        &mut native.make_runner(0, &cfg).unwrap(),
        &open,
        &world,
        &spec,
    );
    assert_ne!(
        ta, to,
        "the flow-fed network walked exactly like the open loop"
    );
}
