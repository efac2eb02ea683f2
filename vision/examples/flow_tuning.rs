//! Speed versus accuracy of the flow estimator's settings, against
//! geometric ground truth (each pixel's ray hit re-projected into the next
//! camera pose) on 100 frame pairs of a walk over a 6 cm height map.
//!
//! `cargo run --release -p vision --example flow_tuning [-- --spec JSON]`
//!
//! Prints, per setting, the best-of-5 CPU time per frame pair (streaming) and the rms error
//! of the per-quadrant mean flow (pixels per frame).

mod common;

use common::cpu_seconds;
use std::time::Instant;

use vision::demo::{demo_height_grid, true_flow, WalkingPath};
use vision::sensor::Parts;
use vision::{Camera, CameraSpec, DenseFlow, FlowParams, Image, Texture, TextureSpec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let wall0 = Instant::now();
    // `--spec JSON` overrides fields of the default camera spec, e.g.
    // '{"width": 32, "height": 24}'.
    let args: Vec<String> = std::env::args().skip(1).collect();
    let spec: CameraSpec = match args.iter().position(|a| a == "--spec") {
        Some(i) => serde_json::from_str(args.get(i + 1).ok_or("--spec needs a JSON object")?)?,
        None => CameraSpec::default(),
    };
    let cam = Camera::new(spec)?;
    let tex = Texture::new(TextureSpec {
        seed: 5,
        ..TextureSpec::default()
    })?;
    let parts = Parts::new(cam.spec().parts, cam.width(), cam.height())?;
    let grid = demo_height_grid(0.06, 2)?;
    let path = WalkingPath::default();
    let (n, dt) = (100, cam.spec().period());
    let imgs: Vec<Image> = (0..=n)
        .map(|i| cam.render(&grid, &tex, &path.pose(i as f64 * dt)))
        .collect::<Result<_, _>>()?;
    let truth: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            let mut o = Vec::new();
            parts.average(
                &true_flow(
                    &cam,
                    &grid,
                    &path.pose(i as f64 * dt),
                    &path.pose((i + 1) as f64 * dt),
                ),
                &mut o,
            );
            o
        })
        .collect();
    let settings = [
        (3, 3, 1.5, 1.0, 0),
        (3, 2, 1.5, 1.0, 0),
        (3, 3, 1.5, 1.0, 1),
        (3, 3, 1.5, 1.5, 1),
        (3, 3, 1.5, 2.0, 1),
        (3, 3, 1.0, 2.0, 1),
        (3, 3, 1.5, 0.0, 1),
        (3, 2, 1.5, 0.0, 1),
        (3, 4, 1.5, 0.0, 1),
        (3, 3, 1.0, 0.0, 1),
        (2, 3, 1.5, 0.0, 1),
    ];
    for (levels, iterations, window_sigma, presmooth_sigma, finest_level) in settings {
        let p = FlowParams {
            levels,
            iterations,
            window_sigma,
            presmooth_sigma,
            finest_level,
        };
        let mut flow = DenseFlow::new(cam.width(), cam.height(), p.clone())?;
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let t0 = cpu_seconds(wall0);
            flow.reset();
            for img in &imgs[..n] {
                std::hint::black_box(flow.push(img)?);
            }
            best = best.min((cpu_seconds(wall0) - t0) * 1e3 / n as f64);
        }
        let (mut se, mut cnt) = (0.0, 0.0);
        for i in 0..n {
            let mut m = Vec::new();
            parts.average(flow.compute(&imgs[i], &imgs[i + 1])?, &mut m);
            for c in 0..m.len() {
                se += (m[c] - truth[i][c]).powi(2);
                cnt += 1.0;
            }
        }
        println!("levels {levels}, iterations {iterations}, window sigma {window_sigma}, presmooth {presmooth_sigma}, finest level {finest_level}: {best:.3} ms/pair, rms quadrant error {:.4} px", (se / cnt).sqrt());
    }
    Ok(())
}
