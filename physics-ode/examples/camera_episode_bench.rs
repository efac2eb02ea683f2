//! Cost of the camera on real plant episodes: the same open-loop episode (paper gait, 6 ms
//! control step) with the gyro only and with the camera (default spec, 64x48, K = 4, 50 Hz),
//! on flat ground and on a height map; prints CPU ms per simulated second and the ratio.
//!
//! ```text
//! cargo run --release -p physics-ode --example camera_episode_bench -- [--seconds 10] [--repeats 5]
//!     [--spec JSON (camera spec overrides, e.g. '{"flow": {"finest_level": 0}}')] [--only flat|heightmap]
//! ```
//! A benchmark, not a test. The two variants run interleaved (gyro, camera, gyro, camera, ...)
//! and each figure is the best of the repeats of this thread's CPU time (Linux schedstat, which
//! advances in scheduler ticks of a few ms: fine for whole episodes), so other load on the
//! shared machine slows both alike and is mostly filtered out. Plant construction is timed too
//! (it is part of an episode's cost).

mod common;

use common::*;
use physics_ode::{CameraSpec, Plant, PlantConfig, RobotSpec, Status, TerrainSpec};
use std::time::Instant;

/// CPU time of this thread (s) from Linux's schedstat; wall time elsewhere.
fn cpu_seconds(wall0: Instant) -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or_else(|| wall0.elapsed().as_secs_f64(), |ns| ns * 1e-9)
}

/// Drives `plant` with the paper's open-loop CPG at the control step for `seconds` (or until
/// the episode ends). Before each step `probe` does its own work on the plant; its values and
/// the gyro's are summed into a black box so that the reading is not optimised away.
fn drive(plant: &mut Plant, seconds: f64, mut probe: impl FnMut(&Plant) -> f64) {
    let mut policy = open_loop(&controller::ControllerConfig::paper_open_loop());
    let mut sum = 0.0;
    for _ in 0..(seconds / CONTROL_DT).round() as usize {
        sum += probe(plant);
        let obs = plant.observe();
        sum += obs.gyro[0];
        plant.set_targets(policy(&obs));
        plant.advance(CONTROL_DT);
        if *plant.status() != Status::Running {
            break;
        }
    }
    std::hint::black_box(sum);
}

/// The gyro-only episode `run` with a stand-alone `CameraSensor` sampled by this loop at the
/// plant's frame times (at control steps, so the frame times differ slightly from the plant's
/// own camera): returns (CPU seconds in physics, CPU seconds in the camera, simulated
/// seconds). Shows how much of the camera's cost is its own work and how much is the
/// physics running slower after it (caches). The camera's share is wall time per frame (see
/// below), so on a loaded machine the split is rougher than the totals.
fn split_episode(run: &Episode<'_>, cam: &CameraSpec) -> (f64, f64, f64) {
    let t0 = cpu_seconds(run.wall0);
    let mut plant = run.plant();
    let terrain = physics_ode::Terrain::new(run.world).expect("terrain");
    let mut sensor = physics_ode::CameraSensor::new(
        &terrain,
        cam.clone(),
        physics_ode::TextureSpec::default(),
        0,
    )
    .expect("camera");
    let mut camera_s = 0.0;
    drive(&mut plant, run.seconds, |plant| {
        if !sensor.is_due(plant.time()) {
            return 0.0;
        }
        // Wall time for these short intervals: the schedstat CPU clock only advances at
        // scheduler ticks (4 ms), far coarser than a frame.
        let c0 = Instant::now();
        let pose = plant.trunk_pose();
        let v = sensor.sample(plant.time(), &pose).map_or(0.0, |v| v[0]);
        camera_s += c0.elapsed().as_secs_f64();
        v
    });
    let total = cpu_seconds(run.wall0) - t0;
    (total - camera_s, camera_s, plant.time())
}

/// An episode to time: the robot, its world and the plant's settings, for `seconds`; `wall0`
/// is the program's start (the clock where schedstat is missing).
struct Episode<'a> {
    spec: &'a RobotSpec,
    world: &'a TerrainSpec,
    pc: &'a PlantConfig,
    seconds: f64,
    wall0: Instant,
}

impl Episode<'_> {
    /// A new plant for the episode (its construction is part of the cost timed).
    fn plant(&self) -> Plant {
        Plant::new(self.spec, self.world, self.pc).expect("plant")
    }

    /// Runs the episode; returns (CPU seconds, simulated seconds, camera frames).
    fn time(&self) -> (f64, f64, u64) {
        let t0 = cpu_seconds(self.wall0);
        let mut plant = self.plant();
        drive(&mut plant, self.seconds, |plant| {
            plant.flow().map_or(0.0, |f| f[0])
        });
        let frames = plant.camera().map_or(0, |c| c.frames());
        (cpu_seconds(self.wall0) - t0, plant.time(), frames)
    }
}

fn main() -> Result<(), String> {
    let wall0 = Instant::now();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seconds: f64 = parsed(&args, "--seconds", 10.0)?;
    let repeats: usize = parsed(&args, "--repeats", 5)?;
    let cam: CameraSpec = match arg(&args, "--spec") {
        Some(j) => serde_json::from_str(&j).map_err(|e| format!("--spec: {e}"))?,
        None => CameraSpec::default(),
    };
    let spec = RobotSpec::default();
    let gyro = PlantConfig::default();
    let camera = PlantConfig {
        camera: Some(cam.clone()),
        ..PlantConfig::default()
    };
    println!(
        "camera {}x{}, K = {}, {} Hz, flow levels {} (finest solved {}); {seconds} s episodes, \
         best of {repeats}, interleaved",
        cam.width, cam.height, cam.parts, cam.rate_hz, cam.flow.levels, cam.flow.finest_level
    );
    let only = arg(&args, "--only");
    for (name, world) in [
        ("flat", TerrainSpec::Flat),
        ("heightmap 5 cm", TerrainSpec::heightmap(0.05, 3)),
    ] {
        if only.as_deref().is_some_and(|o| !name.starts_with(o)) {
            continue;
        }
        let (mut best_g, mut best_c) = (f64::INFINITY, f64::INFINITY);
        let (mut sim_g, mut sim_c, mut frames) = (0.0, 0.0, 0);
        let (mut best_phys, mut best_cam) = (f64::INFINITY, f64::INFINITY);
        let gyro_only = Episode {
            spec: &spec,
            world: &world,
            pc: &gyro,
            seconds,
            wall0,
        };
        let with_camera = Episode {
            pc: &camera,
            ..gyro_only
        };
        for _ in 0..repeats {
            let (phys, cam_s, sim) = split_episode(&gyro_only, &cam);
            best_phys = best_phys.min(phys / sim);
            best_cam = best_cam.min(cam_s / sim);
            let (cpu, sim, _) = gyro_only.time();
            if cpu / sim < best_g {
                (best_g, sim_g) = (cpu / sim, sim);
            }
            let (cpu, sim, n) = with_camera.time();
            if cpu / sim < best_c {
                (best_c, sim_c, frames) = (cpu / sim, sim, n);
            }
        }
        println!(
            "{name:<15} gyro only {:6.2} ms/sim s ({sim_g:.1} s) | camera {:6.2} ms/sim s \
             ({sim_c:.1} s, {frames} frames, {:.3} ms/frame extra) | ratio {:.2}x",
            best_g * 1e3,
            best_c * 1e3,
            (best_c - best_g) * sim_c * 1e3 / frames.max(1) as f64,
            best_c / best_g
        );
        println!(
            "{:<15} split: physics {:6.2} ms/sim s, camera work {:6.2} ms/sim s (stand-alone \
             sensor beside a gyro-only plant)",
            "",
            best_phys * 1e3,
            best_cam * 1e3
        );
    }
    Ok(())
}
