//! `--plant fmu`: the plant FMU (OncillaPlant.fmu, loaded with the FMI importer) in place of the
//! in-process plant gives bit-identical episodes and the same PSO history.
//!
//! The FMU's copy of physics-ode and this program's share one libode; they run side by side in
//! this binary's threads (physics-ode's one trimesh lock for every copy in a process).

use crate::support;

use cosim::CosimBackend;
use cosim::World;
use experiments::config::{Experiment, RunConfig, Sensor};
use experiments::training::Start;
use experiments::Backend;
use physics_ode::Observation;
use support::{assert_mentions, read, train_in, TempDir};

fn with_plant_fmu() -> CosimBackend {
    CosimBackend::native()
        .with_plant_fmu(&support::packaged("OncillaPlant.fmu"))
        .unwrap()
}

/// What both plants report (the FMU has no noise-free rate output).
fn reported(o: &Observation) -> Vec<u64> {
    let mut v: Vec<f64> = vec![o.time];
    v.extend(
        o.position
            .iter()
            .chain(&o.rpy)
            .chain(&o.velocity)
            .chain(&o.gyro),
    );
    v.extend(o.joints.iter().chain(&o.targets).chain(&o.foot_forces));
    v.extend(o.contacts.iter().map(|&c| f64::from(u8::from(c))));
    v.into_iter().map(f64::to_bits).collect()
}

#[test]
fn plant_fmu_episodes_are_bit_identical_to_the_in_process_plant() {
    let native = CosimBackend::native();
    let fmu = with_plant_fmu();
    for (sensor, world) in [
        (Sensor::Gyro, "slope:0.4:3.9"),
        (Sensor::Gyro, "heightmap:0.05:3:2"),
        (Sensor::Both, "flat"),
        // the foot contacts and forces reach the controller through the plant FMU's outputs
        (Sensor::All, "heightmap:0.05:4:2"),
        (Sensor::Reflex, "heightmap:0.05:5:2"),
    ] {
        let mut cfg = RunConfig::preset(Experiment::Slope, sensor);
        cfg.episode.duration_s = 1.5;
        cfg.episode.gyro_noise_rad_s = 0.02;
        cfg.episode.start_offset_m = 0.05;
        let world: World = world.parse().unwrap();
        let mut params = native.open_loop_params(&cfg);
        let n = params.len() - 6;
        for (k, w) in params[..n].iter_mut().enumerate() {
            *w = 0.8 * ((k as f64) * 0.37).sin();
        }
        let spec = experiments::episode_spec(&cfg, 11);
        let mut runs = Vec::new();
        for backend in [&native, &fmu] {
            let mut runner = backend.make_runner(0, &cfg).unwrap();
            let mut obs = Vec::new();
            let out = runner
                .run_observed(&params, &world, &spec, &mut |o| obs.push(reported(o)))
                .unwrap();
            runs.push((out, obs));
        }
        let (a, b) = (&runs[0], &runs[1]);
        assert!(a.1.len() > 100, "{world}: {} steps", a.1.len());
        assert_eq!(a.1, b.1, "{world} ({sensor:?}): trajectories differ");
        assert_eq!(a.0.recording, b.0.recording, "{world}");
        assert_eq!(a.0.fallen, b.0.fallen, "{world}");
    }
}

#[test]
fn pso_over_plant_fmu_instances_gives_the_in_process_history() {
    let mut cfg = support::small_slope_config(4, (4, 2), 2, 5, 1.2);
    cfg.episode.start_offset_m = 0.05;
    cfg.episode.gyro_noise_rad_s = 0.02;
    let tmp = TempDir::new("plant-fmu");
    let (native_dir, fmu_dir) = (tmp.join("native"), tmp.join("fmu"));
    train_in(
        &CosimBackend::native(),
        &cfg,
        &native_dir,
        Start::Fresh,
        false,
    );
    train_in(&with_plant_fmu(), &cfg, &fmu_dir, Start::Fresh, false);
    let history = read(&native_dir, "history.csv");
    assert!(history.lines().count() >= 3, "{history}");
    assert_eq!(history, read(&fmu_dir, "history.csv"));
    assert_eq!(
        read(&native_dir, "best_params.json"),
        read(&fmu_dir, "best_params.json")
    );
}

/// The plant FMU is checked like the controller FMU (the same archive checks), each refusal
/// naming the file and what is wrong.
#[test]
fn unusable_plant_fmus_are_refused_with_their_name() {
    let refuse = |path: &std::path::Path| {
        format!(
            "{:#}",
            CosimBackend::native().with_plant_fmu(path).unwrap_err()
        )
    };
    let tmp = TempDir::new("bad-plant-fmu");
    let missing = refuse(&tmp.join("none.fmu"));
    assert_mentions(&missing, &["none.fmu", "not found"]);
    // the controller FMU is an FMI 2.0 Co-Simulation FMU, but another model
    let controller = refuse(&support::packaged("CpgFeedbackController.fmu"));
    assert_mentions(&controller, &["CpgFeedbackController.fmu", "has GUID"]);
    std::fs::write(tmp.join("junk.fmu"), b"not a zip").unwrap();
    let junk = refuse(&tmp.join("junk.fmu"));
    assert_mentions(&junk, &["junk.fmu", "not an FMI 2.0 FMU"]);
}
