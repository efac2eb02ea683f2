//! The MuJoCo plant against the ODE plant and the Python MuJoCo plant (mujoco-plant/).

use physics_mujoco::{MujocoError, MujocoPlant};
use physics_ode::{FallReason, Joints, Plant, PlantConfig, RobotSpec, Status, TerrainSpec};
use std::path::PathBuf;
use std::process::Command;

/// Control step (s), the co-simulation's.
const CONTROL_DT: f64 = 0.006;

/// The paper's open loop (controller crate, feedback off): its targets for `seconds`, one per
/// control step. The open loop reads no sensor, so every plant gets the same sequence.
fn open_loop(seconds: f64) -> Vec<Joints> {
    let mut ctl =
        controller::Controller::new(&controller::ControllerConfig::paper_open_loop()).unwrap();
    (0..(seconds / CONTROL_DT).round() as usize)
        .map(|_| {
            let t = ctl.targets();
            ctl.step(CONTROL_DT, &[], false).unwrap();
            t.into()
        })
        .collect()
}

/// What a walk ended with: distance (m), final trunk height (m), status, mean height (m).
struct Walk {
    distance: f64,
    status: Status,
    mean_z: f64,
}

macro_rules! walk {
    ($plant:expr, $targets:expr) => {{
        let p = &mut $plant;
        let x0 = p.observe().position.x;
        let mut z = 0.0;
        for t in $targets {
            p.set_targets(*t);
            p.advance(CONTROL_DT);
            let o = p.observe();
            z += o.position.z;
            if o.status != Status::Running {
                break;
            }
        }
        let o = p.observe();
        Walk {
            distance: o.position.x - x0,
            status: o.status,
            mean_z: z / $targets.len() as f64,
        }
    }};
}

fn mujoco(terrain: &TerrainSpec, cfg: &PlantConfig) -> MujocoPlant {
    MujocoPlant::new(&RobotSpec::default(), terrain, cfg).unwrap()
}

/// Standing height (m) of the trunk centre after `seconds` with all targets 0.
fn standing_height(mut step: impl FnMut() -> f64) -> f64 {
    let mut z = 0.0;
    for _ in 0..(1.0 / CONTROL_DT) as usize {
        z = step();
    }
    z
}

#[test]
fn it_stands_at_the_ode_plants_height_on_four_feet() {
    let cfg = PlantConfig::default();
    let mut mj = mujoco(&TerrainSpec::Flat, &cfg);
    let h_mj = standing_height(|| {
        mj.advance(CONTROL_DT);
        mj.observe().position.z
    });
    let mut ode = Plant::new(&RobotSpec::default(), &TerrainSpec::Flat, &cfg).unwrap();
    let h_ode = standing_height(|| {
        ode.advance(CONTROL_DT);
        ode.observe().position.z
    });
    let o = mj.observe();
    println!("standing trunk height: MuJoCo (Rust) {h_mj:.4} m, ODE {h_ode:.4} m");
    assert_eq!(o.status, Status::Running);
    assert_eq!(o.contacts, [true; 4]);
    // the four feet carry the robot's weight, each a share
    let weight = RobotSpec::default().total_mass() * 9.81;
    let total: f64 = o.foot_forces.iter().sum();
    assert!(
        (total - weight).abs() < 0.02 * weight,
        "{:?} vs {weight}",
        o.foot_forces
    );
    assert!(
        o.foot_forces.iter().all(|&f| f > 0.15 * weight),
        "{:?}",
        o.foot_forces
    );
    assert!((h_mj - h_ode).abs() < 0.03 * h_ode, "{h_mj} vs {h_ode}");
    // at rest, level, at time 1 s
    assert!(o.velocity.norm() < 1e-3 && o.gyro.norm() < 1e-3, "{o:?}");
    assert!(o.rpy.x.abs() < 1e-3 && o.rpy.y.abs() < 0.02, "{:?}", o.rpy);
    assert!((o.time - 1.0).abs() < 1e-9 + CONTROL_DT, "{}", o.time);
}

#[test]
fn the_open_loop_walks_flat_ground_at_the_ode_plants_speed() {
    let targets = open_loop(10.0);
    let cfg = PlantConfig::default();
    let mj = walk!(mujoco(&TerrainSpec::Flat, &cfg), &targets);
    let ode = walk!(
        Plant::new(&RobotSpec::default(), &TerrainSpec::Flat, &cfg).unwrap(),
        &targets
    );
    println!(
        "open loop, 10 s flat: MuJoCo (Rust) {:.3} m/s, ODE {:.3} m/s, ratio {:.3}; mean trunk height {:.4} / {:.4} m",
        mj.distance / 10.0,
        ode.distance / 10.0,
        mj.distance / ode.distance,
        mj.mean_z,
        ode.mean_z
    );
    assert_eq!(mj.status, Status::Running);
    assert_eq!(ode.status, Status::Running);
    assert!(mj.distance > 1.0 && ode.distance > 1.0);
    let ratio = mj.distance / ode.distance;
    assert!(1.0 / 1.5 < ratio && ratio < 1.5, "{ratio}");
}

/// The workspace's Python venv (`make venv`), which the crate's build needs as well.
fn python() -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin/python");
    assert!(p.exists(), "no Python venv: run `make venv`");
    p
}

/// The Python MuJoCo plant (mujoco-plant/oncilla_mujoco.py) driven with `targets`: its
/// final distance, trunk height after 1 s standing, and status.
fn python_walk(targets: &[Joints], world: &str) -> (f64, f64, i64) {
    let dir = std::env::temp_dir().join(format!("physics-mujoco-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("targets-{world}.txt"));
    let text: String = targets
        .iter()
        .map(|t| {
            t.0.iter()
                .map(|v| format!("{v:e}"))
                .collect::<Vec<_>>()
                .join(" ")
                + "\n"
        })
        .collect();
    std::fs::write(&file, text).unwrap();
    let script = r#"
import sys, numpy as np
sys.path.insert(0, sys.argv[1])
import oncilla_mujoco as om
world = {"flat": {}, "slope": {"terrain.kind": 1, "terrain.slope.angle": 0.3}}[sys.argv[3]]
stand = om.MujocoPlant(world)
stand.do_step(1.0)
p = om.MujocoPlant(world)
for row in np.loadtxt(sys.argv[2], ndmin=2):
    p.set_targets(row)
    p.do_step(0.006)
    if p.status != om.RUNNING:
        break
print(p.get("distance"), stand.get("trunk.z"), p.status)
"#;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = Command::new(python())
        .arg("-c")
        .arg(script)
        .arg(root.join("mujoco-plant"))
        .arg(&file)
        .arg(world)
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = String::from_utf8(out.stdout).unwrap();
    let v: Vec<f64> = s.split_whitespace().map(|x| x.parse().unwrap()).collect();
    (v[0], v[1], v[2] as i64)
}

#[test]
fn it_agrees_with_the_python_mujoco_plant() {
    let targets = open_loop(10.0);
    let cfg = PlantConfig::default();
    for (world, terrain) in [
        ("flat", TerrainSpec::Flat),
        ("slope", TerrainSpec::slope_training(0.3)),
    ] {
        let mut stand = mujoco(&terrain, &cfg);
        stand.advance(1.0);
        let h_rust = stand.observe().position.z;
        let rust = walk!(mujoco(&terrain, &cfg), &targets);
        let (d_py, h_py, status_py) = python_walk(&targets, world);
        println!(
            "{world}: standing height Rust {h_rust:.5} m, Python {h_py:.5} m; open loop 10 s: Rust {:.4} m ({:?}), Python {d_py:.4} m (status {status_py})",
            rust.distance, rust.status
        );
        assert!((h_rust - h_py).abs() < 0.01 * h_py, "{h_rust} vs {h_py}");
        assert!(
            (rust.distance - d_py).abs() < 0.03 * d_py.abs().max(0.5),
            "{} vs {d_py}",
            rust.distance
        );
        let code = match rust.status {
            Status::Running => 0,
            Status::Fallen(_) => 1,
            Status::Finished => 2,
        };
        assert_eq!(code, status_py);
    }
}

#[test]
fn a_slope_worlds_ground_is_the_terrains_profile() {
    // The training slope (0.3 rad from x = 1 m over 1.5 m): the open loop walks onto it and
    // down, its trunk at standing height above physics_ode's profile wherever it is (the
    // MuJoCo boxes are where the terrain says the ground is), its feet on that ground.
    let terrain = TerrainSpec::slope_training(0.3);
    let mut p = mujoco(&terrain, &PlantConfig::default());
    let ground = physics_ode::Terrain::new(&terrain).unwrap();
    let mut lowest = f64::MAX;
    for t in &open_loop(10.0) {
        p.set_targets(*t);
        p.advance(CONTROL_DT);
        let o = p.observe();
        if o.status != Status::Running {
            break;
        }
        let above = o.position.z - ground.height_at(o.position.x, o.position.y);
        assert!((0.15..0.26).contains(&above), "{above} at {:?}", o.position);
        lowest = lowest.min(o.position.z);
    }
    let o = p.observe();
    println!(
        "slope 0.3 rad: {:.2} m, {:?}, lowest trunk z {lowest:.3} m",
        o.position.x, o.status
    );
    // down the slope by at least half its drop
    assert!(o.position.x > 1.75, "{:?}", o.position);
    assert!(lowest < 0.21 - 0.5 * 1.5 * 0.3f64.tan(), "{lowest}");
}

#[test]
fn a_height_map_is_a_height_field_of_the_same_surface() {
    // The ground MuJoCo collides with, found by rays, is physics_ode's grid: on nodes, on both
    // triangles of cells, on the flat start zone and the skirt around the grid.
    let terrain = TerrainSpec::heightmap(0.06, 7);
    let p = mujoco(&terrain, &PlantConfig::default());
    let ground = physics_ode::Terrain::new(&terrain).unwrap();
    let mut worst: f64 = 0.0;
    let mut highest: f64 = 0.0;
    for i in 0..2000 {
        // a low-discrepancy walk over the grid (x -0.5..4.5, y -1..1) and past its edges
        let (u, v) = ((i as f64 * 0.618_034) % 1.0, (i as f64 * 0.754_878) % 1.0);
        let (x, y) = (-1.0 + 6.0 * u, -1.5 + 3.0 * v);
        let want = ground.height_at(x, y);
        let got = p.ground_height(x, y).unwrap();
        worst = worst.max((got - want).abs());
        highest = highest.max(want);
    }
    println!("height field: largest difference {worst:e} m, highest node {highest:.4} m");
    // MuJoCo stores heights as 32-bit floats
    assert!(worst < 1e-6, "{worst}");
    assert!(highest > 0.04, "{highest}");
    // the robot stands on it (the start zone is flat)
    let mut p = mujoco(&terrain, &PlantConfig::default());
    p.advance(1.0);
    assert_eq!(*p.status(), Status::Running);
    assert!(p.observe().contacts.iter().all(|&c| c));
    // on 2 cm bumps, the open loop walks 5 s in either engine, as far within x1.5
    let bumps = TerrainSpec::heightmap(0.02, 1);
    let targets = open_loop(5.0);
    let mj = walk!(mujoco(&bumps, &PlantConfig::default()), &targets);
    let ode = walk!(
        Plant::new(&RobotSpec::default(), &bumps, &PlantConfig::default()).unwrap(),
        &targets
    );
    println!(
        "height map 2 cm: open loop 5 s: MuJoCo {:.2} m ({:?}), ODE {:.2} m ({:?})",
        mj.distance, mj.status, ode.distance, ode.status
    );
    assert_eq!(mj.status, Status::Running);
    let ratio = mj.distance / ode.distance;
    assert!(
        mj.distance > 1.0 && (1.0 / 1.5..1.5).contains(&ratio),
        "{ratio}"
    );
    // a grid all at 0 is the flat floor
    let flat = TerrainSpec::heightmap(0.0, 1);
    let p = mujoco(&flat, &PlantConfig::default());
    assert_eq!(p.ground_height(1.0, 0.3), Some(0.0));
}

#[test]
fn the_episode_ends_as_the_ode_plants_does() {
    let cfg = PlantConfig::default();
    // a non-finite target, before the step
    let mut p = mujoco(&TerrainSpec::Flat, &cfg);
    let mut t = Joints::default();
    t.0[4] = f64::NAN;
    p.set_targets(t);
    assert_eq!(p.advance(0.006), 1);
    assert_eq!(*p.status(), Status::Fallen(FallReason::NonFiniteTarget(4)));
    let steps = p.steps();
    p.advance(0.1);
    assert_eq!(p.steps(), steps, "no step after the end");
    // walking off a slope world's side: left the terrain (it is 3 m wide each side)
    let cfg = PlantConfig {
        start_y: 2.4,
        start_yaw: std::f64::consts::FRAC_PI_2,
        ..PlantConfig::default()
    };
    let mut p = mujoco(&TerrainSpec::slope_training(0.3), &cfg);
    let w = walk!(p, &open_loop(10.0));
    match w.status {
        Status::Fallen(FallReason::LeftTerrain { y, .. }) => assert!(y > 3.0, "{y}"),
        other => panic!("{other:?}"),
    }
    // dropped upright from 5 cm, it lands on its feet and stands
    let cfg = PlantConfig {
        start_height: 0.05,
        ..PlantConfig::default()
    };
    let mut p = mujoco(&TerrainSpec::Flat, &cfg);
    p.advance(1.0);
    assert_eq!(*p.status(), Status::Running);
    assert!(p.observe().contacts.iter().all(|&c| c));
}

#[test]
fn what_it_cannot_build_is_refused_by_name() {
    let spec = RobotSpec::default();
    let cfg = PlantConfig::default();
    let camera = PlantConfig {
        camera: Some(physics_ode::CameraSpec::default()),
        ..cfg.clone()
    };
    let e = MujocoPlant::new(&spec, &TerrainSpec::Flat, &camera)
        .err()
        .unwrap();
    assert!(e.to_string().contains("camera"), "{e}");
    let off = PlantConfig {
        start_y: 2.8,
        ..cfg.clone()
    };
    let e = MujocoPlant::new(&spec, &TerrainSpec::slope_training(0.3), &off)
        .err()
        .unwrap();
    assert!(
        matches!(e, MujocoError::Config(_)) && e.to_string().contains("start"),
        "{e}"
    );
    let dt = PlantConfig { dt: 0.0, ..cfg };
    let e = MujocoPlant::new(&spec, &TerrainSpec::Flat, &dt)
        .err()
        .unwrap();
    assert!(e.to_string().contains("dt"), "{e}");
}

#[test]
fn plants_in_parallel_threads_equal_their_serial_runs() {
    // What a co-simulation's workers do: one plant per episode, on its own thread.
    let targets = open_loop(3.0);
    let run = |seed: u64| {
        let cfg = PlantConfig {
            seed,
            gyro_noise: 0.02,
            ..PlantConfig::default()
        };
        let mut p = mujoco(&TerrainSpec::slope_training(0.4), &cfg);
        let mut trace = Vec::new();
        for t in &targets {
            p.set_targets(*t);
            p.advance(CONTROL_DT);
            let o = p.observe();
            trace.push([o.position.x, o.position.z, o.gyro.y].map(f64::to_bits));
        }
        trace
    };
    let serial: Vec<_> = (0..4).map(run).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4).map(|seed| s.spawn(move || run(seed))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(serial, parallel);
    // the seed draws the gyro noise: the episodes differ
    assert_ne!(serial[0], serial[1]);
}
