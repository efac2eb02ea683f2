//! Steps per second of (a) bare ODE stepping of the model with fixed joint targets (collision
//! and QuickStep only) and (b) the full plant (servos, spring, contact forces, health checks)
//! driven by the open-loop CPG at the 6 ms control step, on flat ground and on a height map.
//!
//! ```text
//! cargo run --release -p physics-ode --example bench [-- --seconds 20]
//! ```
//! A benchmark, not a test: figures depend on the machine and its load; each figure is the best
//! of 3 repetitions (the machine is shared, and the best run is the least disturbed one).

mod common;

use common::*;
use physics_ode::{Joints, Plant, PlantConfig, RobotSpec, Status, TerrainSpec};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seconds: f64 = arg(&args, "--seconds")
        .and_then(|s| s.parse().ok())
        .unwrap_or(20.0);
    let spec = RobotSpec::default();
    let pc = PlantConfig::default();
    let ccfg = controller_config(&args).expect("controller config");
    println!(
        "dt = {} s, {} QuickStep iterations, {seconds} s simulated per figure",
        pc.dt, pc.iterations
    );
    println!(
        "{:<10} {:<34} {:>12} {:>12}",
        "world", "what", "steps/s", "x real time"
    );
    for (name, world) in [
        ("flat", TerrainSpec::Flat),
        ("heightmap", TerrainSpec::heightmap(0.05, 3)),
    ] {
        let steps = (seconds / pc.dt).round() as u64;
        // (a) bare stepping: targets fixed at zero (standing), no per-step Rust work.
        let bare = || {
            let mut p = Plant::new(&spec, &world, &pc).expect("plant");
            p.set_targets(Joints::default());
            p.step();
            let t0 = Instant::now();
            for _ in 0..steps {
                p.step_physics_only();
            }
            steps as f64 / t0.elapsed().as_secs_f64()
        };
        let a = (0..3).map(|_| bare()).fold(0.0, f64::max);
        println!(
            "{name:<10} {:<34} {a:>12.0} {:>12.1}",
            "(a) bare ODE, fixed targets",
            a * pc.dt
        );
        // (b) the plant with the open-loop CPG.
        let full = || {
            let mut p = Plant::new(&spec, &world, &pc).expect("plant");
            let mut policy = open_loop(&ccfg);
            let sub = (CONTROL_DT / pc.dt).round() as u64;
            let t0 = Instant::now();
            let mut n = 0u64;
            while n < steps {
                let obs = p.observe();
                p.set_targets(policy(&obs));
                for _ in 0..sub {
                    p.step();
                }
                n += sub;
                if *p.status() != Status::Running {
                    // keep timing a live robot: restart the episode (falls happen on height maps)
                    p = Plant::new(&spec, &world, &pc).expect("plant");
                    policy = open_loop(&ccfg);
                }
            }
            n as f64 / t0.elapsed().as_secs_f64()
        };
        let b = (0..3).map(|_| full()).fold(0.0, f64::max);
        println!(
            "{name:<10} {:<34} {b:>12.0} {:>12.1}   (b)/(a) = {:.0} %",
            "(b) plant + open-loop CPG",
            b * pc.dt,
            100.0 * b / a
        );
    }
}
