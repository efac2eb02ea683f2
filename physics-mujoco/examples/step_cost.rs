//! The open loop (controller crate, feedback off) for 10 s on flat ground in the ODE plant and
//! the MuJoCo plant, in one sitting: speed, mean trunk height, standing height, and the wall
//! time per simulated second of the plants' steps (the fastest of `ROUNDS` rounds: the machine
//! may be shared).
//!
//!     cargo run --release -p physics-mujoco --example step_cost

use physics_mujoco::MujocoPlant;
use physics_ode::{Joints, Plant, PlantConfig, RobotSpec, TerrainSpec};
use std::time::Instant;

const CONTROL_DT: f64 = 0.006;
const SECONDS: f64 = 10.0;
const ROUNDS: usize = 5;

fn open_loop() -> Vec<Joints> {
    let mut ctl =
        controller::Controller::new(&controller::ControllerConfig::paper_open_loop()).unwrap();
    (0..(SECONDS / CONTROL_DT).round() as usize)
        .map(|_| {
            let t = ctl.targets();
            ctl.step(CONTROL_DT, &[], false).unwrap();
            t.into()
        })
        .collect()
}

macro_rules! measure {
    ($name:expr, $make:expr, $targets:expr) => {{
        let mut best = f64::MAX;
        let (mut distance, mut mean_z, mut standing) = (0.0, 0.0, 0.0);
        for _ in 0..ROUNDS {
            let mut stand = $make;
            stand.advance(1.0);
            standing = stand.observe().position.z;
            let mut p = $make;
            let x0 = p.observe().position.x;
            let mut z = 0.0;
            let start = Instant::now();
            for t in $targets {
                p.set_targets(*t);
                p.advance(CONTROL_DT);
                z += p.observe().position.z;
            }
            best = best.min(start.elapsed().as_secs_f64());
            distance = p.observe().position.x - x0;
            mean_z = z / $targets.len() as f64;
        }
        println!(
            "{:<16} speed {:.3} m/s  mean trunk height {:.4} m  standing {:.4} m  step cost {:.1} ms per simulated s ({:.0}x real time)",
            $name,
            distance / SECONDS,
            mean_z,
            standing,
            1e3 * best / SECONDS,
            SECONDS / best
        );
    }};
}

fn main() {
    let (spec, cfg) = (RobotSpec::default(), PlantConfig::default());
    let targets = open_loop();
    println!(
        "open loop, {SECONDS} s flat, dt {} s, MuJoCo {}",
        cfg.dt,
        physics_mujoco::version()
    );
    measure!(
        "ODE",
        Plant::new(&spec, &TerrainSpec::Flat, &cfg).unwrap(),
        &targets
    );
    measure!(
        "MuJoCo (Rust)",
        MujocoPlant::new(&spec, &TerrainSpec::Flat, &cfg).unwrap(),
        &targets
    );
}
