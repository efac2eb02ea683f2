//! Cost of the camera sensor: one render + one flow computation per frame,
//! and per simulated second at the spec's frame rate, on the three terrains.
//!
//! `cargo run --release -p vision --example camera_bench -- [--frames N] [--repeats R] [--physics-ms P] [--only flat|slope|grid|grid0]
//!     [--spec JSON]`
//!
//! `--spec` overrides fields of the default camera spec, e.g.
//! `'{"width": 32, "height": 24, "flow": {"finest_level": 0}}'`.
//!
//! Each figure is the best of R repeats of the thread's CPU time (other
//! processes on the machine only ever make a run slower).
//!
//! `--physics-ms` is the physics' cost per simulated second to compare with
//! (default 17 ms: the plant at its 1.5 ms step, 16-18 ms per simulated
//! second on flat ground and height maps); the printed ratio estimates
//! episode cost with camera / with gyro only, assuming the gyro is free. The
//! measured ratio on real plant episodes is physics-ode's
//! `camera_episode_bench` (it also pays the texture baking of a faster walk
//! and the physics' cache misses after each frame). Timing uses the thread's
//! schedstat clock, which advances in scheduler ticks (4 ms here): use
//! enough frames (`--frames 1500`) for the per-frame figures to mean
//! something. `grid0` is the height grid with its border at 0, as the plant
//! builds it, which the camera rasterizes.

mod common;

use common::cpu_seconds;
use std::hint::black_box;
use std::time::Instant;

use vision::demo::{demo_height_grid, plant_like_height_grid, WalkingPath};
use vision::geometry::{Plane, Profile};
use vision::{Camera, CameraSpec, DenseFlow, Image, Surface, Texture, TextureSpec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let wall0 = Instant::now();
    let mut frames = 500usize;
    let mut physics_ms = 17.0f64;
    let mut repeats = 3usize;
    let mut only: Option<String> = None;
    let mut spec = CameraSpec::default();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--frames" => frames = args.next().ok_or("--frames needs a value")?.parse()?,
            "--only" => {
                only = Some(args.next().ok_or("--only needs flat, slope, grid or grid0")?)
            }
            "--spec" => spec = serde_json::from_str(&args.next().ok_or("--spec needs a JSON object")?)?,
            "--repeats" => repeats = args.next().ok_or("--repeats needs a value")?.parse()?,
            "--physics-ms" => {
                physics_ms = args.next().ok_or("--physics-ms needs a value")?.parse()?
            }
            _ => {
                return Err(format!(
                    "unknown argument {a}; use --frames N --repeats R --physics-ms P --only flat|slope|grid|grid0 --spec JSON"
                )
                .into())
            }
        }
    }
    let rate = spec.rate_hz;
    let cam = Camera::new(spec.clone())?;
    let tex = Texture::new(TextureSpec::default())?;
    let path = WalkingPath::default();
    let grid = demo_height_grid(0.06, 3)?;
    let grid0 = plant_like_height_grid(0.06, 3)?;
    let slope = Profile::descending_slope(0.6, 0.5, 2.0)?;
    let terrains: [(&str, &str, &dyn Surface); 4] = [
        ("flat", "flat", &Plane::default()),
        ("slope", "slope 0.5 rad", &slope),
        ("grid", "height grid 60x20, 6 cm", &grid),
        ("grid0", "same, border at 0 (raster)", &grid0),
    ];
    println!(
        "camera {}x{}, K = {}, {} Hz, {} frames along a 0.35 m/s walk",
        spec.width, spec.height, spec.parts, rate, frames
    );
    let mut flow = DenseFlow::new(cam.width(), cam.height(), spec.flow.clone())?;
    for (key, name, surface) in terrains {
        if only.as_deref().is_some_and(|o| o != key) {
            continue;
        }
        let mut imgs = [
            Image::new(cam.width(), cam.height()),
            Image::new(cam.width(), cam.height()),
        ];
        // Warm-up (page faults, caches).
        cam.render_into(surface, &tex, &path.pose(0.0), &mut imgs[0])?;
        let (mut render_ms, mut flow_ms, mut rays_ms) =
            (f64::INFINITY, f64::INFINITY, f64::INFINITY);
        for _ in 0..repeats {
            // Ray casting alone (the part ODE rays would replace).
            let t0 = cpu_seconds(wall0);
            let mut sum = 0.0;
            let mut dirs = Vec::new();
            for i in 0..frames {
                let pose = path.pose(i as f64 / rate);
                let o = cam.center(&pose);
                cam.world_rays(&pose, &mut dirs);
                for d in &dirs {
                    sum += surface.raycast(o, *d, spec.max_range).map_or(0.0, |h| h.t);
                }
            }
            black_box(sum);
            rays_ms = rays_ms.min((cpu_seconds(wall0) - t0) * 1e3 / frames as f64);
            let t0 = cpu_seconds(wall0);
            for i in 0..frames {
                cam.render_into(surface, &tex, &path.pose(i as f64 / rate), &mut imgs[i % 2])?;
                black_box(&imgs[i % 2]);
            }
            render_ms = render_ms.min((cpu_seconds(wall0) - t0) * 1e3 / frames as f64);
            // The sensor's streaming path: each frame's pyramid is built once.
            flow.reset();
            let t0 = cpu_seconds(wall0);
            for i in 0..frames {
                let f = flow.push(&imgs[i % 2])?;
                black_box(f);
            }
            flow_ms = flow_ms.min((cpu_seconds(wall0) - t0) * 1e3 / frames as f64);
        }
        let per_frame = render_ms + flow_ms;
        let per_sim_s = per_frame * rate;
        println!(
            "{name:>24}: rays alone {rays_ms:.3} ms; render {render_ms:.3} ms + flow {flow_ms:.3} ms = {per_frame:.3} ms/frame = {per_sim_s:.1} ms per simulated s; \
             episode cost vs gyro only ~ {:.2}x (physics {physics_ms} ms/sim s)",
            (physics_ms + per_sim_s) / physics_ms
        );
    }
    Ok(())
}
