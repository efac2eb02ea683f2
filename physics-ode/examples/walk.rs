//! Runs the paper's open-loop CPG on one world and prints speed, distance, mean |pitch|,
//! mean |roll| and heading drift.
//!
//! ```text
//! cargo run --release -p physics-ode --example walk -- --world flat --seconds 30 [--csv traj.csv]
//!     [--start-x 0.0] [--seed 0] [--set field=value]... [--hip-offset a[,b,c,d]] [--knee-offset ..] [--psi-hk x]
//!     [--camera] [--camera-spec JSON] [--dump-frames DIR]
//! ```
//! Worlds: `flat`, `slope:ANGLE` (training, finish 3.9 m), `slope:ANGLE:test` (5 m),
//! `heightmap:HMAX:SEED`.
//!
//! `--camera` mounts the trunk camera (default spec; `--camera-spec JSON` overrides fields,
//! e.g. `'{"parts": 9}'`) and prints the mean optical flow. `--dump-frames DIR` (implies
//! `--camera`) writes every camera frame as it is taken: `frame_NNNNN.png` (native 64x48),
//! `view_NNNNN.png` (4x enlarged) and `flow_NNNNN.png` (colour-coded dense flow, hue =
//! direction, saturation = speed, with each part's mean as an arrow), see `vision::dump`.

mod common;

use common::*;
use physics_ode::{run_episode_with, Plant, PlantConfig, TrajectoryWriter};
use std::fs::File;
use std::io::BufWriter;

fn main() {
    exit_on_error("walk", run());
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let world = parse_world(&arg(&args, "--world").unwrap_or_else(|| "flat".into()))?;
    let seconds: f64 = parsed(&args, "--seconds", 30.0)?;
    let mut pc = PlantConfig::default();
    pc.start_x = parsed(&args, "--start-x", pc.start_x)?;
    pc.dt = parsed(&args, "--dt", pc.dt)?;
    pc.iterations = parsed(&args, "--iterations", pc.iterations)?;
    pc.sor_w = parsed(&args, "--sor-w", pc.sor_w)?;
    pc.seed = parsed(&args, "--seed", pc.seed)?;
    if let Some(j) = arg(&args, "--camera-spec") {
        pc.camera = Some(serde_json::from_str(&j).map_err(|e| format!("--camera-spec: {e}"))?);
    }
    let dump_dir = arg(&args, "--dump-frames");
    if pc.camera.is_none() && (flag(&args, "--camera") || dump_dir.is_some()) {
        pc.camera = Some(physics_ode::CameraSpec::default());
    }
    let mut dumper = match &dump_dir {
        Some(d) => Some(
            physics_ode::vision::dump::FrameDumper::new(std::path::Path::new(d))
                .map_err(|e| e.to_string())?,
        ),
        None => None,
    };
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
    // The observer runs at every control step (6 ms), so it sees every camera frame (one per
    // 20 ms) while it is the newest; `dumped` counts the frames already written.
    let mut dumped = 0;
    let (mut flow_sum, mut flow_n) = (Vec::new(), 0usize);
    let mut dump_err = None;
    let stats = run_episode_with(
        &mut plant,
        seconds,
        CONTROL_DT,
        open_loop(&ccfg),
        |plant, o| {
            if let Some(w) = csv.as_mut() {
                w.write(o).expect("write CSV");
            }
            let Some(cam) = plant.camera() else { return };
            if cam.frames() > dumped {
                dumped = cam.frames();
                if cam.frames() > 1 {
                    flow_sum.resize(cam.flow().len(), 0.0);
                    for (s, v) in flow_sum.iter_mut().zip(cam.flow()) {
                        *s += v;
                    }
                    flow_n += 1;
                }
                if let Some(d) = dumper.as_mut() {
                    if let Err(e) = d.write(cam.sensor()) {
                        dump_err.get_or_insert(e);
                    }
                }
            }
        },
    );
    let wall = t0.elapsed().as_secs_f64();
    if let Some(w) = csv {
        w.finish().map_err(|e| e.to_string())?;
    }
    if let Some(e) = dump_err {
        return Err(format!("--dump-frames: {e}"));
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
    if flow_n > 0 {
        let mean: Vec<String> = flow_sum
            .iter()
            .map(|s| format!("{:+.3}", s / flow_n as f64))
            .collect();
        println!(
            "camera       {dumped} frames; mean flow (px/frame, parts x,y from the top left) [{}]",
            mean.join(", ")
        );
    }
    if let (Some(d), Some(dir)) = (&dumper, &dump_dir) {
        println!("frames       {} written to {dir}", d.count());
    }
    println!(
        "wall time    {:.2} s ({:.0}x real time)",
        wall,
        stats.duration / wall
    );
    Ok(())
}
