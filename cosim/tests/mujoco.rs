//! The MuJoCo plant in the loop (feature `mujoco`): the same episodes as the ODE plant's, run by
//! the backend's runner in MuJoCo.
#![cfg(feature = "mujoco")]

use cosim::{
    CosimBackend, EpisodeRunner, EpisodeSettings, EpisodeSpec, NetworkSettings, Sensor, World,
};

fn spec(seed: u64) -> EpisodeSpec {
    EpisodeSpec {
        seed,
        plant_seed: seed,
        episode: EpisodeSettings {
            duration_s: 10.0,
            ..EpisodeSettings::default()
        },
        sensor: Sensor::Gyro,
        network: NetworkSettings::default(),
    }
}

#[test]
fn the_open_loop_walks_in_mujoco_through_the_backend() {
    let spec = spec(1);
    let params = spec.base_controller().param_vector();
    let world = World::Flat { course_m: None };
    let ode = CosimBackend::native();
    let mujoco = CosimBackend::native().with_mujoco_plant();
    assert!(mujoco.is_mujoco() && mujoco.describe().contains("MuJoCo"));
    let o = ode.runner(0).unwrap().run(&params, &world, &spec).unwrap();
    let mut observed = 0;
    let m = mujoco
        .runner(0)
        .unwrap()
        .run_observed(&params, &world, &spec, &mut |_| observed += 1)
        .unwrap();
    println!(
        "open loop, 10 s flat, in the loop: MuJoCo {:.3} m, ODE {:.3} m",
        m.recording.distance_m, o.recording.distance_m
    );
    assert!(!m.fallen && !o.fallen, "{:?} {:?}", m.note, o.note);
    // a control step's observation each (10 s / 6 ms) and the start's
    assert_eq!(observed, 1668);
    let ratio = m.recording.distance_m / o.recording.distance_m;
    assert!(
        o.recording.distance_m > 1.0 && (1.0 / 1.5..1.5).contains(&ratio),
        "{ratio}"
    );
    // another engine: not the ODE episode
    assert_ne!(m.recording.distance_m, o.recording.distance_m);
    // and reproducible: the same episode twice
    let again = mujoco
        .runner(1)
        .unwrap()
        .run(&params, &world, &spec)
        .unwrap();
    assert_eq!(again.recording.distance_m, m.recording.distance_m);
}

#[test]
fn height_maps_run_and_what_mujoco_does_not_model_is_refused_by_name() {
    let spec = spec(2);
    let params = spec.base_controller().param_vector();
    let mujoco = CosimBackend::native().with_mujoco_plant();
    // a height map it models (its height field: physics-mujoco's tests), the camera not
    let o = mujoco
        .runner(0)
        .unwrap()
        .run(
            &params,
            &World::HeightMap {
                h_max_m: 0.02,
                seed: 1,
                course_m: 5.0,
            },
            &spec,
        )
        .unwrap();
    assert!(o.recording.distance_m > 1.0, "{o:?}");
    let e = mujoco
        .check_settings(Sensor::Camera, &NetworkSettings::default(), 0.02)
        .unwrap_err();
    assert!(e.to_string().contains("MuJoCo plant has no camera"), "{e}");
    // the 3-D replay reads the ODE plant's bodies
    let e = mujoco
        .runner(0)
        .unwrap()
        .run_inspected(
            &params,
            &World::Flat { course_m: None },
            &spec,
            &mut |_, _| {},
        )
        .unwrap_err();
    assert!(e.to_string().contains("--plant native"), "{e}");
}
