//! The trunk camera as a plant sensor: frames at the camera period, values held in between,
//! flow that follows the walk, seeds, and a camera below the terrain ending the episode.

mod common;

use common::*;
use physics_ode::{
    CameraSpec, FallReason, Plant, PlantConfig, PlantError, RobotSpec, Status, TerrainSpec,
};

fn camera_config(seed: u64) -> PlantConfig {
    PlantConfig {
        seed,
        camera: Some(CameraSpec::default()),
        ..PlantConfig::default()
    }
}

/// Walks the open-loop gait for `seconds`; returns the flow seen at every control step.
fn walk(p: &mut Plant, seconds: f64) -> Vec<(f64, u64, Vec<f64>)> {
    let mut ctl =
        controller::Controller::new(&controller::ControllerConfig::paper_open_loop()).unwrap();
    let mut out = Vec::new();
    for _ in 0..(seconds / CONTROL_DT).round() as usize {
        p.set_targets(ctl.targets().into());
        ctl.step(CONTROL_DT, &[], false).unwrap();
        p.advance(CONTROL_DT);
        let frames = p.camera().unwrap().frames();
        out.push((p.time(), frames, p.flow().unwrap().to_vec()));
    }
    out
}

#[test]
fn no_camera_no_flow() {
    let p = plant_on(&TerrainSpec::Flat);
    assert!(p.flow().is_none() && p.camera().is_none());
}

#[test]
fn walking_forward_gives_held_flow_that_expands_downward() {
    let mut p = plant(&TerrainSpec::heightmap(0.04, 3), &camera_config(1));
    assert_eq!(p.camera().unwrap().frames(), 1, "frame 0 at t = 0");
    assert!(p.flow().unwrap().iter().all(|&v| v == 0.0));
    let trace = walk(&mut p, 4.0);
    assert_eq!(*p.status(), Status::Running);
    // One frame per 20 ms of simulated time, held in between.
    let (t_end, frames_end, _) = trace.last().unwrap();
    assert_eq!(*frames_end, (t_end / 0.02).floor() as u64 + 1);
    for w in trace.windows(2) {
        if w[0].1 == w[1].1 {
            assert_eq!(w[0].2, w[1].2, "values held between frames");
        }
    }
    // After the gait settles (1 s), the mean flow of the walk: the ground ahead streams down
    // the image (all parts), and away from the image centre sideways (left parts left, right
    // parts right), as for any forward motion over ground.
    let late: Vec<&Vec<f64>> = trace
        .iter()
        .filter(|(t, _, _)| *t > 1.0)
        .map(|x| &x.2)
        .collect();
    let mean: Vec<f64> = (0..8)
        .map(|c| late.iter().map(|v| v[c]).sum::<f64>() / late.len() as f64)
        .collect();
    println!("mean flow over the walk (px/frame): {mean:.3?}");
    for k in 0..4 {
        assert!(mean[2 * k + 1] > 0.2, "part {k} flows down: {mean:?}");
    }
    assert!(
        mean[4] < 0.0 && mean[6] > 0.0,
        "bottom parts diverge: {mean:?}"
    );
    assert!(
        mean[5] > mean[1] && mean[7] > mean[3],
        "nearer ground (bottom) flows faster: {mean:?}"
    );
}

#[test]
fn same_seed_same_flow_other_seed_other_texture() {
    let run = |seed| {
        let mut p = plant(&TerrainSpec::Flat, &camera_config(seed));
        walk(&mut p, 0.5)
    };
    let (a, b, c) = (run(4), run(4), run(5));
    assert_eq!(a, b);
    // The robot's motion barely depends on the seed; the ground texture does.
    assert_ne!(a.last().unwrap().2, c.last().unwrap().2);
}

#[test]
fn camera_below_the_terrain_ends_the_episode_as_fallen() {
    // A camera mounted 0.3 m under the trunk centre is below the ground from the start.
    let cfg = PlantConfig {
        camera: Some(CameraSpec {
            mount_offset: [0.15, 0.0, -0.3],
            ..CameraSpec::default()
        }),
        ..PlantConfig::default()
    };
    let mut p = plant(&TerrainSpec::Flat, &cfg);
    match p.status().clone() {
        Status::Fallen(FallReason::CameraBelowTerrain { camera_z, ground_z }) => {
            assert!(camera_z < ground_z + 1e-12, "{camera_z} vs {ground_z}");
            let msg = FallReason::CameraBelowTerrain { camera_z, ground_z }.to_string();
            assert!(msg.contains("camera went below the terrain"), "{msg}");
        }
        s => panic!("expected a camera fall, got {s:?}"),
    }
    // Stepping an ended episode does nothing (and does not panic).
    p.advance(0.1);
    assert_eq!(p.time(), 0.0);

    // A mount just under the trunk's front edge: fine while standing, below the ground
    // once the trunk drops onto it (no leg support: a start 0.05 m up with a big mount drop).
    let cfg = PlantConfig {
        camera: Some(CameraSpec {
            mount_offset: [0.15, 0.0, -0.16],
            ..CameraSpec::default()
        }),
        start_height: 0.05,
        ..PlantConfig::default()
    };
    let mut p = plant(&TerrainSpec::Flat, &cfg);
    assert_eq!(
        *p.status(),
        Status::Running,
        "camera above ground at the start"
    );
    p.set_targets([0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0].into());
    p.advance(2.0);
    assert!(
        matches!(
            p.status(),
            Status::Fallen(FallReason::CameraBelowTerrain { .. })
        ),
        "the crouching robot's camera sinks below the ground: {:?}",
        p.status()
    );
}

#[test]
fn bad_camera_spec_is_a_config_error() {
    let cfg = PlantConfig {
        camera: Some(CameraSpec {
            parts: 3,
            ..CameraSpec::default()
        }),
        ..PlantConfig::default()
    };
    let e = Plant::new(&RobotSpec::default(), &TerrainSpec::Flat, &cfg)
        .err()
        .expect("K = 3 is not a perfect square");
    assert!(matches!(e, PlantError::Camera(_)), "{e}");
    assert!(e.to_string().contains("K = 3"), "{e}");
}

#[test]
fn plant_config_parses_a_camera_from_json() {
    let cfg: PlantConfig = serde_json::from_str(r#"{"camera": {"parts": 9}}"#).unwrap();
    assert_eq!(cfg.camera.as_ref().unwrap().parts, 9);
    assert_eq!(cfg.camera.unwrap().width, 64);
    let none: PlantConfig = serde_json::from_str("{}").unwrap();
    assert!(none.camera.is_none());
}
