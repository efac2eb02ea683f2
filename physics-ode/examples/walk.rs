//! Runs the paper's open-loop CPG on one world and prints speed, distance, mean |pitch|,
//! mean |roll| and heading drift.
//!
//! ```text
//! cargo run --release -p physics-ode --example walk -- --world flat --seconds 30 [--csv traj.csv]
//!     [--start-x 0.0] [--seed 0] [--set field=value]... [--hip-offset a[,b,c,d]] [--knee-offset ..] [--psi-hk x]
//! ```
//! Worlds: `flat`, `slope:ANGLE` (training, finish 3.9 m), `slope:ANGLE:test` (5 m),
//! `heightmap:HMAX:SEED`.

mod common;

use common::*;
use physics_ode::{run_episode, Plant, PlantConfig, TrajectoryWriter};
use std::fs::File;
use std::io::BufWriter;

fn main() {
    if let Err(e) = run() {
        eprintln!("walk: {e}");
        std::process::exit(2);
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let world = parse_world(&arg(&args, "--world").unwrap_or_else(|| "flat".into()))?;
    let seconds: f64 = arg(&args, "--seconds")
        .map(|s| s.parse().map_err(|e| format!("--seconds: {e}")))
        .transpose()?
        .unwrap_or(30.0);
    let mut pc = PlantConfig::default();
    if let Some(s) = arg(&args, "--start-x") {
        pc.start_x = s.parse().map_err(|e| format!("--start-x: {e}"))?;
    }
    if let Some(s) = arg(&args, "--dt") {
        pc.dt = s.parse().map_err(|e| format!("--dt: {e}"))?;
    }
    if let Some(s) = arg(&args, "--iterations") {
        pc.iterations = s.parse().map_err(|e| format!("--iterations: {e}"))?;
    }
    if let Some(s) = arg(&args, "--sor-w") {
        pc.sor_w = s.parse().map_err(|e| format!("--sor-w: {e}"))?;
    }
    if let Some(s) = arg(&args, "--seed") {
        pc.seed = s.parse().map_err(|e| format!("--seed: {e}"))?;
    }
    let spec = robot_spec(&args)?;
    let ccfg = controller_config(&args)?;
    let mut plant = Plant::new(&spec, &world, &pc).map_err(|e| e.to_string())?;
    let mut csv = match arg(&args, "--csv") {
        Some(p) => Some(
            TrajectoryWriter::new(BufWriter::new(
                File::create(&p).map_err(|e| format!("{p}: {e}"))?,
            ))
            .map_err(|e| e.to_string())?,
        ),
        None => None,
    };
    let t0 = std::time::Instant::now();
    let stats = run_episode(&mut plant, seconds, CONTROL_DT, open_loop(&ccfg), |o| {
        if let Some(w) = csv.as_mut() {
            w.write(o).expect("write CSV");
        }
    });
    let wall = t0.elapsed().as_secs_f64();
    if let Some(w) = csv {
        w.finish().map_err(|e| e.to_string())?;
    }
    println!("world        {world:?}");
    println!("status       {:?}", stats.status);
    println!("duration     {:.2} s", stats.duration);
    println!("distance     {:.3} m", stats.distance);
    println!(
        "speed        {:.3} m/s (after 2 s: {:.3} m/s)",
        stats.speed, stats.steady_speed
    );
    println!("mean |pitch| {:.2} deg", stats.mean_abs_pitch.to_degrees());
    println!("mean |roll|  {:.2} deg", stats.mean_abs_roll.to_degrees());
    println!(
        "heading      travel {:.2} deg, final yaw {:.2} deg",
        stats.travel_heading.to_degrees(),
        stats.final_yaw.to_degrees()
    );
    println!(
        "wall time    {:.2} s ({:.0}x real time)",
        wall,
        stats.duration / wall
    );
    Ok(())
}
