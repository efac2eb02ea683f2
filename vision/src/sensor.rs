//! The camera sensor as the plant samples it: render, dense flow against the
//! previous frame, mean per image part, noise.
//!
//! Output layout (2K values, f64): part-major, `[part0.x, part0.y, part1.x,
//! part1.y, ...]`, parts in row-major order of an n x n grid over the image,
//! top-left first (for K = 4: top-left, top-right, bottom-left,
//! bottom-right). Sign convention: x positive to the image's right, y
//! positive downward. Unit: pixels per frame at the spec's resolution (to
//! get pixels per second multiply by `rate_hz`). The first frame after a
//! reset gives exact zeros (no previous frame; no noise either).

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::camera::{parts_side, Camera, CameraSpec};
use crate::flow::DenseFlow;
use crate::image::{FlowField, Image};
use crate::surface::Surface;
use crate::texture::Texture;
use crate::VisionError;
use geometry::Pose;

/// The n x n grid of image parts over which flow is averaged.
#[derive(Debug, Clone, PartialEq)]
pub struct Parts {
    n: usize,
    /// Column boundaries, n + 1 of them (part i spans x_edges[i]..x_edges[i+1]).
    x_edges: Vec<usize>,
    /// Row boundaries, n + 1 of them.
    y_edges: Vec<usize>,
}

impl Parts {
    /// The grid for K parts over a `width x height` image; K must be a
    /// perfect square and each part at least 4 pixels per side.
    pub fn new(parts: u32, width: usize, height: usize) -> Result<Self, VisionError> {
        let n = parts_side(parts, width as u32, height as u32)? as usize;
        let edges = |len: usize| (0..=n).map(|i| i * len / n).collect();
        Ok(Self {
            n,
            x_edges: edges(width),
            y_edges: edges(height),
        })
    }

    /// K, the number of parts.
    pub fn count(&self) -> usize {
        self.n * self.n
    }

    /// Pixel rectangle `(x0, x1, y0, y1)` (half-open) of part `k`.
    pub fn rect(&self, k: usize) -> (usize, usize, usize, usize) {
        let (r, c) = (k / self.n, k % self.n);
        (
            self.x_edges[c],
            self.x_edges[c + 1],
            self.y_edges[r],
            self.y_edges[r + 1],
        )
    }

    /// Mean flow per part, in the sensor's layout (part-major x, y).
    pub fn average(&self, flow: &FlowField, out: &mut Vec<f64>) {
        out.clear();
        for k in 0..self.count() {
            let (x0, x1, y0, y1) = self.rect(k);
            let (mut su, mut sv) = (0.0f64, 0.0f64);
            for y in y0..y1 {
                let row = y * flow.width;
                su += flow.u[row + x0..row + x1]
                    .iter()
                    .map(|&a| f64::from(a))
                    .sum::<f64>();
                sv += flow.v[row + x0..row + x1]
                    .iter()
                    .map(|&a| f64::from(a))
                    .sum::<f64>();
            }
            let n = ((x1 - x0) * (y1 - y0)) as f64;
            out.push(su / n);
            out.push(sv / n);
        }
    }
}

/// The optical-flow sensor: holds the camera, the previous frame and the
/// noise generator.
#[derive(Debug, Clone)]
pub struct FlowSensor {
    camera: Camera,
    flow: DenseFlow,
    parts: Parts,
    /// The most recent frame.
    frame: Image,
    /// Frames since the last reset.
    frames: u64,
    values: Vec<f64>,
    noise: Option<Normal<f64>>,
    rng: ChaCha8Rng,
}

impl FlowSensor {
    /// A sensor for `spec`; `noise_seed` seeds the flow noise
    /// (`ChaCha8Rng::seed_from_u64`), so an episode's sensor values are
    /// reproducible.
    pub fn new(spec: CameraSpec, noise_seed: u64) -> Result<Self, VisionError> {
        let camera = Camera::new(spec)?;
        let spec = camera.spec();
        let (w, h) = (camera.width(), camera.height());
        let flow = DenseFlow::new(w, h, spec.flow.clone())?;
        let parts = Parts::new(spec.parts, w, h)?;
        let noise = (spec.flow_noise_std > 0.0).then(|| {
            Normal::new(0.0, spec.flow_noise_std).expect("std validated as finite and positive")
        });
        let k = parts.count();
        Ok(Self {
            camera,
            flow,
            parts,
            frame: Image::new(w, h),
            frames: 0,
            values: vec![0.0; 2 * k],
            noise,
            rng: ChaCha8Rng::seed_from_u64(noise_seed),
        })
    }

    /// The camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The part grid.
    pub fn parts(&self) -> &Parts {
        &self.parts
    }

    /// Number of output values, 2K.
    pub fn output_len(&self) -> usize {
        2 * self.parts.count()
    }

    /// Time between frames, seconds of simulated time.
    pub fn period(&self) -> f64 {
        self.camera.spec().period()
    }

    /// Forgets the previous frame (the next sample gives zeros) and reseeds
    /// the noise.
    pub fn reset(&mut self, noise_seed: u64) {
        self.flow.reset();
        self.frames = 0;
        self.values.fill(0.0);
        self.rng = ChaCha8Rng::seed_from_u64(noise_seed);
    }

    /// Renders a frame at `pose` and returns the 2K sensor values.
    pub fn sample<S: Surface + ?Sized>(
        &mut self,
        surface: &S,
        texture: &Texture,
        pose: &Pose,
    ) -> Result<&[f64], VisionError> {
        self.camera
            .render_into(surface, texture, pose, &mut self.frame)?;
        self.process_frame()
    }

    /// Feeds an externally produced frame (of the camera's size) instead of
    /// rendering one.
    pub fn push_image(&mut self, image: &Image) -> Result<&[f64], VisionError> {
        image.check_same_size(self.camera.width(), self.camera.height())?;
        self.frame.data.copy_from_slice(&image.data);
        self.process_frame()
    }

    fn process_frame(&mut self) -> Result<&[f64], VisionError> {
        self.frames += 1;
        match self.flow.push(&self.frame)? {
            None => self.values.fill(0.0),
            Some(field) => {
                self.parts.average(field, &mut self.values);
                if let Some(n) = &self.noise {
                    for v in &mut self.values {
                        *v += n.sample(&mut self.rng);
                    }
                }
            }
        }
        Ok(&self.values)
    }

    /// Number of frames sampled (or pushed) since the last reset.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// The last 2K values (zeros before the second frame).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The most recent frame, if any since the last reset.
    pub fn last_image(&self) -> Option<&Image> {
        (self.frames > 0).then_some(&self.frame)
    }

    /// The dense flow between the two most recent frames, if there are two.
    pub fn last_flow(&self) -> Option<&FlowField> {
        (self.frames > 1).then(|| self.flow.last())
    }
}
