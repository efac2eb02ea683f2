//! PNG files for a person to look at: camera frames and flow visualisations.
//!
//! Flow colour code: hue = direction (right = red, down = yellow-green, left
//! = cyan, up = blue-violet), saturation = magnitude relative to `max_flow`,
//! so zero flow is white. Each part's mean flow is drawn as a black arrow
//! from the part's centre, `arrow_gain` output pixels long per pixel of flow.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use crate::image::{FlowField, Image};
use crate::sensor::Parts;
use crate::VisionError;

fn write_png(
    path: &Path,
    w: usize,
    h: usize,
    color: png::ColorType,
    data: &[u8],
) -> Result<(), VisionError> {
    let name = path.display().to_string();
    let file = File::create(path).map_err(|source| VisionError::Io {
        path: name.clone(),
        source,
    })?;
    let mut enc = png::Encoder::new(BufWriter::new(file), w as u32, h as u32);
    enc.set_color(color);
    enc.set_depth(png::BitDepth::Eight);
    let png_err = |source| VisionError::Png {
        path: name.clone(),
        source,
    };
    let mut writer = enc.write_header().map_err(png_err)?;
    writer.write_image_data(data).map_err(png_err)?;
    writer.finish().map_err(png_err)
}

/// Writes a grayscale frame, each pixel enlarged to `scale x scale` (scale 1
/// keeps the camera's resolution, which is what third-party tools should
/// read).
pub fn write_gray_png(path: &Path, img: &Image, scale: usize) -> Result<(), VisionError> {
    let s = scale.max(1);
    let bytes = img.to_u8();
    let (w, h) = (img.width * s, img.height * s);
    let mut data = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            data.push(bytes[(y / s) * img.width + x / s]);
        }
    }
    write_png(path, w, h, png::ColorType::Grayscale, &data)
}

/// HSV (h in turns, s and v in [0, 1]) to 8-bit RGB.
fn hsv_to_rgb(h: f32, s: f32, v: f32) -> [u8; 3] {
    let h6 = (h.rem_euclid(1.0)) * 6.0;
    let i = h6.floor();
    let f = h6 - i;
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
    let (r, g, b) = match i as u32 % 6 {
        0 => (v, t, p),
        1 => (q, v, p),
        2 => (p, v, t),
        3 => (p, q, v),
        4 => (t, p, v),
        _ => (v, p, q),
    };
    [(r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8]
}

/// Writes the colour-coded flow, enlarged `scale` times, with one arrow per
/// part for the part means `means` (the sensor layout, 2K values).
pub fn write_flow_png(
    path: &Path,
    flow: &FlowField,
    parts: &Parts,
    means: &[f64],
    max_flow: f32,
    scale: usize,
) -> Result<(), VisionError> {
    let s = scale.max(1);
    let (w, h) = (flow.width * s, flow.height * s);
    let mut rgb = vec![0u8; w * h * 3];
    for y in 0..h {
        for x in 0..w {
            let i = (y / s) * flow.width + x / s;
            let (u, v) = (flow.u[i], flow.v[i]);
            let mag = (u * u + v * v).sqrt();
            let hue = v.atan2(u) / std::f32::consts::TAU;
            let c = hsv_to_rgb(hue, (mag / max_flow.max(1e-6)).min(1.0), 1.0);
            rgb[(y * w + x) * 3..(y * w + x) * 3 + 3].copy_from_slice(&c);
        }
    }
    let arrow_gain = 4.0 * s as f64;
    for k in 0..parts.count().min(means.len() / 2) {
        let (x0, x1, y0, y1) = parts.rect(k);
        let cx = 0.5 * (x0 + x1) as f64 * s as f64;
        let cy = 0.5 * (y0 + y1) as f64 * s as f64;
        let (ex, ey) = (
            cx + arrow_gain * means[2 * k],
            cy + arrow_gain * means[2 * k + 1],
        );
        draw_line(&mut rgb, w, h, (cx, cy), (ex, ey));
        // Arrow head: two short strokes back from the tip.
        let (dx, dy) = (ex - cx, ey - cy);
        let len = (dx * dx + dy * dy).sqrt();
        if len > 2.0 {
            let (ux, uy) = (dx / len, dy / len);
            let hl = (0.3 * len).min(3.0 * s as f64);
            for sgn in [-1.0, 1.0] {
                let (bx, by) = (
                    ex - hl * (ux - sgn * 0.5 * uy),
                    ey - hl * (uy + sgn * 0.5 * ux),
                );
                draw_line(&mut rgb, w, h, (ex, ey), (bx, by));
            }
        }
        // Dot at the part centre, so a zero mean is visible too.
        draw_line(&mut rgb, w, h, (cx - 1.0, cy), (cx + 1.0, cy));
    }
    write_png(path, w, h, png::ColorType::Rgb, &rgb)
}

fn draw_line(rgb: &mut [u8], w: usize, h: usize, a: (f64, f64), b: (f64, f64)) {
    let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as usize).max(1);
    for i in 0..=steps {
        let t = i as f64 / steps as f64;
        let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        if x >= 0.0 && y >= 0.0 && (x as usize) < w && (y as usize) < h {
            let p = ((y as usize) * w + x as usize) * 3;
            rgb[p..p + 3].fill(0);
        }
    }
}

/// Writes a sensor's frames and flow visualisations into a directory as they
/// are sampled: `frame_NNNNN.png` (native resolution, for tools),
/// `view_NNNNN.png` (enlarged) and, from the second frame on,
/// `flow_NNNNN.png`. The glue behind a `--dump-frames DIR` option.
#[derive(Debug, Clone)]
pub struct FrameDumper {
    dir: std::path::PathBuf,
    index: usize,
    /// Enlargement of the `view_` and `flow_` images.
    pub scale: usize,
    /// Flow magnitude (pixels per frame) shown at full colour saturation.
    pub max_flow: f32,
}

impl FrameDumper {
    /// Creates `dir` (and parents) if needed.
    pub fn new(dir: &Path) -> Result<Self, VisionError> {
        std::fs::create_dir_all(dir).map_err(|source| VisionError::Io {
            path: dir.display().to_string(),
            source,
        })?;
        Ok(Self {
            dir: dir.to_path_buf(),
            index: 0,
            scale: 4,
            max_flow: 2.0,
        })
    }

    /// Number of frames written so far.
    pub fn count(&self) -> usize {
        self.index
    }

    /// Writes the sensor's latest frame (and flow, if any).
    pub fn write(&mut self, sensor: &crate::FlowSensor) -> Result<(), VisionError> {
        let Some(img) = sensor.last_image() else {
            return Ok(());
        };
        let i = self.index;
        write_gray_png(&self.dir.join(format!("frame_{i:05}.png")), img, 1)?;
        write_gray_png(&self.dir.join(format!("view_{i:05}.png")), img, self.scale)?;
        if let Some(flow) = sensor.last_flow() {
            write_flow_png(
                &self.dir.join(format!("flow_{i:05}.png")),
                flow,
                sensor.parts(),
                sensor.values(),
                self.max_flow,
                self.scale,
            )?;
        }
        self.index += 1;
        Ok(())
    }
}
