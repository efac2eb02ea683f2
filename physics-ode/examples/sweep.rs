//! The open-loop success tables: slopes over random start offsets, and distance over random
//! height maps.
//!
//! ```text
//! cargo run --release -p physics-ode --example sweep -- slope [--runs 20] [--angles 0.2,0.25,0.3,0.4,0.5] [--test]
//! cargo run --release -p physics-ode --example sweep -- heightmap [--runs 20] [--seconds 20]
//! ```
//! Slope: each run starts at a uniform random x offset in [-0.1, 0.1] m (the paper's
//! "random value 10 cm around the position used for the training"), success = the finish
//! line crossed within 30 s. Height map: h_max uniform in [0.04, 0.06] m and a random seed;
//! the table gives the distance reached and the share reaching 2 m (the paper's success).
//! All draws come from ChaCha8Rng seeded with `--seed` (default 1).

mod common;

use common::*;
use physics_ode::{run_episode, Plant, PlantConfig, Status, TerrainSpec};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn main() {
    exit_on_error("sweep", run());
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mode = args.first().cloned().unwrap_or_default();
    let runs: usize = parsed(&args, "--runs", 20)?;
    let seed: u64 = parsed(&args, "--seed", 1)?;
    let spec = robot_spec(&args)?;
    let ccfg = controller_config(&args)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    match mode.as_str() {
        "slope" => {
            let angles: Vec<f64> = arg(&args, "--angles")
                .unwrap_or_else(|| "0.2,0.25,0.3,0.4,0.5".into())
                .split(',')
                .map(|s| s.parse::<f64>().map_err(|e| format!("--angles: {e}")))
                .collect::<Result<_, _>>()?;
            let test = flag(&args, "--test");
            println!("angle_rad angle_deg successes runs mean_distance_m falls");
            for a in angles {
                let world = if test {
                    TerrainSpec::slope_test(a)
                } else {
                    TerrainSpec::slope_training(a)
                };
                let (mut ok, mut dist) = (0, 0.0);
                let mut reasons = std::collections::BTreeMap::new();
                for r in 0..runs {
                    let pc = PlantConfig {
                        start_x: rng.gen_range(-0.1..=0.1),
                        seed: seed * 1000 + r as u64,
                        ..PlantConfig::default()
                    };
                    let mut plant = Plant::new(&spec, &world, &pc).map_err(|e| e.to_string())?;
                    let st = run_episode(&mut plant, 30.0, CONTROL_DT, open_loop(&ccfg), |_| {});
                    dist += st.distance;
                    match st.status {
                        Status::Finished => ok += 1,
                        Status::Fallen(f) => {
                            *reasons
                                .entry(format!("{f:?}").split('(').next().unwrap_or("").to_string())
                                .or_insert(0) += 1
                        }
                        Status::Running => *reasons.entry("timeout".to_string()).or_insert(0) += 1,
                    }
                }
                println!(
                    "{a:.3} {:.1} {ok} {runs} {:.2} {reasons:?}",
                    a.to_degrees(),
                    dist / runs as f64
                );
            }
        }
        "heightmap" => {
            let seconds: f64 = parsed(&args, "--seconds", 20.0)?;
            println!("run h_max_m map_seed distance_m status");
            let (mut reach2, mut total) = (0, 0.0);
            for r in 0..runs {
                // rounded to 0.1 mm so that the printed value reproduces the world exactly
                let h = (rng.gen_range(0.04..=0.06) * 1e4_f64).round() / 1e4;
                let map_seed: u64 = rng.gen();
                let world = TerrainSpec::heightmap(h, map_seed);
                let pc = PlantConfig {
                    seed: seed * 1000 + r as u64,
                    ..PlantConfig::default()
                };
                let mut plant = Plant::new(&spec, &world, &pc).map_err(|e| e.to_string())?;
                let st = run_episode(&mut plant, seconds, CONTROL_DT, open_loop(&ccfg), |_| {});
                if st.distance >= 2.0 {
                    reach2 += 1;
                }
                total += st.distance;
                println!("{r} {h:.4} {map_seed} {:.2} {:?}   (walk --world heightmap:{h}:{map_seed} --seed {})", st.distance, st.status, pc.seed);
            }
            println!(
                "reach 2 m: {reach2}/{runs}; mean distance {:.2} m",
                total / runs as f64
            );
        }
        _ => return Err("first argument: slope | heightmap".into()),
    }
    Ok(())
}
