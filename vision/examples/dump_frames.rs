//! Renders frames along a walking camera path and writes them, with our
//! per-part flow, for a person to look at and for the OpenCV cross-check.
//!
//! ```text
//! cargo run --release -p vision --example dump_frames -- --out DIR
//!     [--frames N (51)] [--terrain grid|flat|slope (grid)] [--seed S (3)]
//!     [--parts K (4)] [--scale X (4)] [--spec JSON (camera spec overrides)]
//! ```
//!
//! Writes into DIR: `frame_NNNNN.png` (64x48 8-bit, what third-party tools
//! should read), `view_NNNNN.png` (enlarged), `flow_NNNNN.png` (colour-coded
//! dense flow with the part means as arrows), `frames.f32` (all frames as
//! little-endian f32, N x H x W), `flow_parts.csv` (frame, then the 2K
//! sensor values from the previous frame to this one, pixels per frame) and
//! `meta.json` (sizes, rate, K, the camera spec).
//!
//! The path: forward at 0.35 m/s with 2.5 Hz height, pitch and roll bobbing
//! (see `vision::demo::WalkingPath`) over a 60 x 20 cell height map with
//! heights up to 5 cm.

use std::io::Write;
use std::path::PathBuf;

use vision::demo::{demo_height_grid, WalkingPath};
use vision::dump::FrameDumper;
use vision::geometry::{Plane, Profile};
use vision::{CameraSpec, FlowSensor, Surface, Texture, TextureSpec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (mut out, mut frames, mut terrain, mut seed, mut scale) =
        (None, 51usize, "grid".to_string(), 3u64, 4usize);
    let (mut parts, mut spec_json): (Option<u32>, Option<String>) = (None, None);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || args.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--out" => out = Some(PathBuf::from(val()?)),
            "--frames" => frames = val()?.parse()?,
            "--terrain" => terrain = val()?,
            "--seed" => seed = val()?.parse()?,
            "--parts" => parts = Some(val()?.parse()?),
            "--scale" => scale = val()?.parse()?,
            "--spec" => spec_json = Some(val()?),
            _ => return Err(format!("unknown argument {a}; see the example's doc comment").into()),
        }
    }
    let out = out.ok_or("--out DIR is required")?;
    let base: CameraSpec = match &spec_json {
        Some(j) => serde_json::from_str(j)?,
        None => CameraSpec::default(),
    };
    let grid;
    let slope;
    let surface: &dyn Surface = match terrain.as_str() {
        "grid" => {
            grid = demo_height_grid(0.05, seed)?;
            &grid
        }
        "flat" => &Plane::default(),
        "slope" => {
            slope = Profile::descending_slope(0.5, 0.4, 2.0)?;
            &slope
        }
        other => return Err(format!("unknown terrain {other}; use grid, flat or slope").into()),
    };
    let spec = CameraSpec {
        parts: parts.unwrap_or(base.parts),
        ..base
    };
    let mut sensor = FlowSensor::new(spec.clone(), seed)?;
    let texture = Texture::new(TextureSpec {
        seed,
        ..TextureSpec::default()
    })?;
    let path = WalkingPath::default();
    let mut dumper = FrameDumper::new(&out)?;
    dumper.scale = scale;
    let mut raw = std::io::BufWriter::new(std::fs::File::create(out.join("frames.f32"))?);
    let mut csv = std::io::BufWriter::new(std::fs::File::create(out.join("flow_parts.csv"))?);
    let k = sensor.parts().count();
    let header: Vec<String> = (0..k)
        .flat_map(|p| [format!("p{p}_x"), format!("p{p}_y")])
        .collect();
    writeln!(csv, "frame,{}", header.join(","))?;
    for i in 0..frames {
        let values = sensor
            .sample(surface, &texture, &path.pose(i as f64 * spec.period()))?
            .to_vec();
        dumper.write(&sensor)?;
        let img = sensor.last_image().expect("a frame was just sampled");
        for v in &img.data {
            raw.write_all(&v.to_le_bytes())?;
        }
        let row: Vec<String> = values.iter().map(|v| format!("{v:.6}")).collect();
        writeln!(csv, "{i},{}", row.join(","))?;
    }
    raw.flush()?;
    csv.flush()?;
    let meta = serde_json::json!({
        "width": spec.width,
        "height": spec.height,
        "frames": frames,
        "parts": k,
        "rate_hz": spec.rate_hz,
        "terrain": terrain,
        "seed": seed,
        "flow_unit": "pixels per frame; x right, y down; parts row-major from the top left",
        "camera": spec,
    });
    std::fs::write(out.join("meta.json"), serde_json::to_string_pretty(&meta)?)?;
    println!("wrote {frames} frames to {}", out.display());
    Ok(())
}
