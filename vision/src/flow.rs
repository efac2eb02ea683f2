//! Dense optical flow: pyramidal, iterative Lucas-Kanade with a Gaussian
//! window, evaluated at every pixel of the finest level solved (by default
//! half resolution, interpolated up to full: [`FlowParams::finest_level`]).
//!
//! Why Lucas-Kanade and not Horn-Schunck: the sensor only needs the mean
//! flow over K large image parts. LK's per-pixel least-squares estimate is
//! unbiased wherever the texture is rich (and the ground texture is made
//! rich on purpose), whereas Horn-Schunck's global smoothness term shrinks
//! the flow's magnitude and needs on the order of a hundred sweeps to
//! converge. LK is local, cheap (a handful of separable blurs per
//! iteration) and, run coarse-to-fine over a 3-level pyramid with warping,
//! recovers displacements of several pixels to a few hundredths of a pixel.
//!
//! Per pyramid level (coarsest first, each initialised with the doubled
//! flow of the level above) and per iteration, with `I1` the earlier frame,
//! `I2` the later one, `g = grad I1` and `w` the current flow:
//!
//! ```text
//! It(y) = I2(y + w(y)) - I1(y)                 bilinear warp, 0 off-frame
//! r(y)  = It(y) - g(y) . w(y)                  residual, linearised about w(y)
//! S(x)  = G * (g g^T)                          window sums, G: Gaussian window
//! (S(x) + l I) w_new(x) = -G * (g r) + l w(x)  per pixel 2x2 solve
//! ```
//!
//! The window equation of pixel x combines its neighbours' residuals, each
//! re-expressed about x's own flow to first order; without that term the
//! dense variant diverges where the flow varies. `S` comes from `I1` alone,
//! so its (damped) inverse is computed once per level (Gauss-Newton with a
//! fixed Hessian). The damping `l` (1% of the mean gradient energy) pulls
//! towards the current estimate, not towards zero: textured pixels converge
//! to the LK solution, untextured ones (a uniform sky) keep the coarse
//! flow. Steps are clamped to 1 pixel per iteration.
//!
//! Frames are pre-smoothed (Gaussian, sigma 1 px) because central
//! differences and bilinear warping are only accurate for content well below
//! the sampling frequency, and a rendered frame has texture up to it.

use serde::{Deserialize, Serialize};

use crate::error::check_param;
use crate::image::{FlowField, Image};
use crate::VisionError;

/// Tuning of the flow estimator (serializable, with defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlowParams {
    /// Pyramid levels including full resolution (fewer are used if the image
    /// is too small: the coarsest level keeps at least 8 pixels per side).
    /// Each level doubles the largest displacement that converges; 3 levels
    /// cover about 8 pixels per frame.
    pub levels: u32,
    /// Gauss-Newton iterations per level.
    pub iterations: u32,
    /// Standard deviation of the Gaussian LK window, pixels.
    pub window_sigma: f64,
    /// Standard deviation of the Gaussian pre-smoothing of both frames,
    /// pixels (0 = none, the default). Derivatives and bilinear warping are
    /// only accurate for content well below the sampling frequency, and a
    /// rendered frame has texture up to it: solving at full resolution
    /// (`finest_level` 0) wants 1. At the default half resolution the
    /// pyramid's own binomial blur already does this job, and pre-smoothing
    /// only costs time and accuracy (the `flow_tuning` example measures both;
    /// figures in the crate README).
    pub presmooth_sigma: f64,
    /// Finest pyramid level that is solved (0 = full resolution; the
    /// default is 1, half resolution). Above 0, the flow of that level is
    /// interpolated up to full resolution: each level skipped divides the
    /// estimator's cost by about four, at some accuracy. 1 is the default
    /// because the camera has to cost well under the physics of an episode
    /// (the trade-off as `flow_tuning` measures it: crate README).
    pub finest_level: u32,
}

impl Default for FlowParams {
    fn default() -> Self {
        Self {
            levels: 3,
            iterations: 3,
            window_sigma: 1.5,
            presmooth_sigma: 0.0,
            finest_level: 1,
        }
    }
}

impl FlowParams {
    /// Checks the ranges (levels 1..=8, iterations 1..=50, sigma 0.5..=10).
    pub fn validate(&self) -> Result<(), VisionError> {
        check_param(
            "flow.levels",
            self.levels as f64,
            (1..=8).contains(&self.levels),
            "an integer in 1..=8 (default 3)",
        )?;
        check_param(
            "flow.iterations",
            self.iterations as f64,
            (1..=50).contains(&self.iterations),
            "an integer in 1..=50 (default 3)",
        )?;
        check_param(
            "flow.window_sigma",
            self.window_sigma,
            (0.5..=10.0).contains(&self.window_sigma),
            "a window size in pixels in 0.5..=10 (default 1.5)",
        )?;
        check_param(
            "flow.presmooth_sigma",
            self.presmooth_sigma,
            (0.0..=5.0).contains(&self.presmooth_sigma),
            "a blur in pixels in 0..=5 (default 0; 1 with finest_level 0)",
        )?;
        check_param(
            "flow.finest_level",
            self.finest_level as f64,
            self.finest_level < self.levels,
            "a level below flow.levels (0 = full resolution; default 1, half resolution)",
        )
    }
}

/// Buffers of one pyramid level.
#[derive(Debug, Clone)]
struct Level {
    w: usize,
    h: usize,
    i1: Vec<f32>,
    i2: Vec<f32>,
    gx: Vec<f32>,
    gy: Vec<f32>,
    sxx: Vec<f32>,
    sxy: Vec<f32>,
    syy: Vec<f32>,
    sxt: Vec<f32>,
    syt: Vec<f32>,
    /// Per-pixel products before window summing.
    px: Vec<f32>,
    py: Vec<f32>,
    u: Vec<f32>,
    v: Vec<f32>,
    tmp: Vec<f32>,
}

impl Level {
    fn new(w: usize, h: usize) -> Self {
        let z = || vec![0.0f32; w * h];
        Self {
            w,
            h,
            i1: z(),
            i2: z(),
            gx: z(),
            gy: z(),
            sxx: z(),
            sxy: z(),
            syy: z(),
            sxt: z(),
            syt: z(),
            px: z(),
            py: z(),
            u: z(),
            v: z(),
            tmp: z(),
        }
    }
}

/// A reusable dense-flow estimator for images of one size. All buffers are
/// allocated once, so a call costs no allocation.
#[derive(Debug, Clone)]
pub struct DenseFlow {
    params: FlowParams,
    width: usize,
    height: usize,
    kernel: Vec<f32>,
    presmooth: Option<Vec<f32>>,
    levels: Vec<Level>,
    pad: Vec<f32>,
    out: FlowField,
    /// Whether the `i2` pyramids hold a frame pushed by [`Self::push`].
    has_frame: bool,
}

/// Normalized Gaussian taps of standard deviation `sigma`, truncated at
/// 2 sigma (7 taps for the default window): a window, not a precise
/// Gaussian, is what LK needs, and each tap costs a pass over the image.
fn gaussian_kernel(sigma: f64) -> Vec<f32> {
    let r = (2.0 * sigma).ceil() as i64;
    let taps: Vec<f64> = (-r..=r)
        .map(|i| (-(i * i) as f64 / (2.0 * sigma * sigma)).exp())
        .collect();
    let s: f64 = taps.iter().sum();
    taps.iter().map(|t| (t / s) as f32).collect()
}

/// Lanes per block in the convolution loops: the accumulators of a block
/// stay in registers across all taps (two SSE registers on baseline x86-64).
const LANES: usize = 8;

/// Horizontal pass on one row: `out[x] = sum_j k[j] * p[x + j]`, `p` being
/// the row padded by the kernel radius on both sides. The default window's 7 taps get
/// a copy of the loop with the tap count known at compile time (fully unrolled).
#[inline]
fn convolve_row(out: &mut [f32], p: &[f32], k: &[f32]) {
    // Tap j of a row starts j pixels into the padded row.
    match k.len() {
        7 => {
            let k7: &[f32; 7] = k.try_into().expect("7 taps");
            convolve_taps(out, p, k7.iter().copied().zip(0..))
        }
        _ => convolve_taps(out, p, k.iter().copied().zip(0..)),
    }
}

/// Vertical pass for one output row: `out[x] = sum_j k[j] * rows[j][x]` (as
/// [`convolve_row`], with copies for 7 taps and for the 6 of [`downsample`]).
#[inline]
fn convolve_rows(out: &mut [f32], src: &[f32], starts: &[usize], k: &[f32]) {
    match k.len() {
        7 => {
            let k7: &[f32; 7] = k.try_into().expect("7 taps");
            let s7: &[usize; 7] = starts.try_into().expect("7 rows");
            convolve_taps(out, src, k7.iter().copied().zip(s7.iter().copied()))
        }
        6 => {
            let k6: &[f32; 6] = k.try_into().expect("6 taps");
            let s6: &[usize; 6] = starts.try_into().expect("6 rows");
            convolve_taps(out, src, k6.iter().copied().zip(s6.iter().copied()))
        }
        _ => convolve_taps(out, src, k.iter().copied().zip(starts.iter().copied())),
    }
}

/// The loop of both passes: `out[x] = sum over taps (k, start) of k * src[start + x]`, the
/// taps summed in their order, in blocks of [`LANES`] and then one by one. A row's taps start
/// at 0, 1, 2, ... of its padded copy, a column's at the offsets of its rows.
#[inline(always)]
fn convolve_taps(out: &mut [f32], src: &[f32], taps: impl Iterator<Item = (f32, usize)> + Clone) {
    let n = out.len();
    let mut x = 0;
    while x + LANES <= n {
        let mut acc = [0.0f32; LANES];
        for (kj, st) in taps.clone() {
            let s = &src[st + x..st + x + LANES];
            for l in 0..LANES {
                acc[l] += kj * s[l];
            }
        }
        out[x..x + LANES].copy_from_slice(&acc);
        x += LANES;
    }
    for (xi, o) in out.iter_mut().enumerate().skip(x) {
        *o = taps.clone().map(|(kj, st)| kj * src[st + xi]).sum();
    }
}

/// Separable convolution with replicated borders. `pad` is scratch of at
/// least `max(w, h) + kernel.len()`.
fn blur(
    src: &[f32],
    dst: &mut [f32],
    tmp: &mut [f32],
    pad: &mut [f32],
    w: usize,
    h: usize,
    k: &[f32],
) {
    let r = k.len() / 2;
    // Horizontal pass into tmp, from a border-padded copy of each row.
    for y in 0..h {
        let row = &src[y * w..(y + 1) * w];
        let p = &mut pad[..w + 2 * r];
        p[..r].fill(row[0]);
        p[r..r + w].copy_from_slice(row);
        p[r + w..].fill(row[w - 1]);
        convolve_row(&mut tmp[y * w..(y + 1) * w], p, k);
    }
    // Vertical pass into dst: tap j of output row y reads row y + j - r.
    let mut starts = [0usize; 64];
    let starts = &mut starts[..k.len()];
    for y in 0..h {
        for (j, s) in starts.iter_mut().enumerate() {
            *s = (y + j).saturating_sub(r).min(h - 1) * w;
        }
        convolve_rows(&mut dst[y * w..(y + 1) * w], tmp, starts, k);
    }
}

/// Halves an image: binomial blur, then the mean of each 2x2 block, so the
/// coarse pixel i is centred on fine coordinate 2i + 0.5.
///
/// The blur (taps 1 4 6 4 1 / 16, replicated borders) and the 2x2 mean are one separable
/// filter with taps 1 5 10 10 5 1 / 32 evaluated at every other pixel, so it is computed that
/// way: a vertical pass at the coarse rows only, then a horizontal one at the coarse columns
/// (a third of the work of blurring at full resolution).
fn downsample(src: &[f32], w: usize, h: usize, dst: &mut [f32], scratch: &mut [f32]) {
    const TAPS: [f32; 6] = [
        1.0 / 32.0,
        5.0 / 32.0,
        10.0 / 32.0,
        10.0 / 32.0,
        5.0 / 32.0,
        1.0 / 32.0,
    ];
    let (cw, ch) = (w / 2, h / 2);
    let clamp = |i: isize, n: usize| i.clamp(0, n as isize - 1) as usize;
    // Vertical: coarse row y of `scratch` (full width) from fine rows 2y - 2 ..= 2y + 3.
    let mut starts = [0usize; 6];
    for y in 0..ch {
        for (m, st) in starts.iter_mut().enumerate() {
            *st = clamp(2 * y as isize + m as isize - 2, h) * w;
        }
        convolve_rows(&mut scratch[y * w..(y + 1) * w], src, &starts, &TAPS);
    }
    // Horizontal: coarse column x from fine columns 2x - 2 ..= 2x + 3.
    for y in 0..ch {
        let row = &scratch[y * w..(y + 1) * w];
        let out = &mut dst[y * cw..(y + 1) * cw];
        for (x, o) in out.iter_mut().enumerate() {
            let c = 2 * x as isize - 2;
            *o = if c >= 0 && (c as usize) + 5 < w {
                let p = &row[c as usize..c as usize + 6];
                TAPS.iter().zip(p).map(|(k, v)| k * v).sum()
            } else {
                (0..6)
                    .map(|m| TAPS[m] * row[clamp(c + m as isize, w)])
                    .sum()
            };
        }
    }
}

/// Bilinear sample with coordinates clamped to the image (the reference for
/// the upsampler's test).
#[cfg(test)]
fn sample(img: &[f32], w: usize, h: usize, x: f32, y: f32) -> f32 {
    let x = x.clamp(0.0, (w - 1) as f32);
    let y = y.clamp(0.0, (h - 1) as f32);
    let x0 = (x as usize).min(w.saturating_sub(2));
    let y0 = (y as usize).min(h.saturating_sub(2));
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    let i = y0 * w + x0;
    let top = img[i] + fx * (img[i + 1] - img[i]);
    let bot = img[i + w] + fx * (img[i + w + 1] - img[i + w]);
    top + fy * (bot - top)
}

/// Bilinear sample at a point known to lie inside the image.
#[inline]
fn sample_inside(img: &[f32], w: usize, h: usize, x: f32, y: f32) -> f32 {
    // 0 <= x, y < 2^31: truncation through i32 is floor, and cheaper than the saturating
    // conversion to usize.
    let x0 = (x as i32 as usize).min(w - 2);
    let y0 = (y as i32 as usize).min(h - 2);
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    let i = y0 * w + x0;
    let (a, b) = (img[i], img[i + 1]);
    let (c, d) = (img[i + w], img[i + w + 1]);
    let top = a + fx * (b - a);
    top + fy * (c + fx * (d - c) - top)
}

impl DenseFlow {
    /// An estimator for `width x height` images (each side at least 8).
    pub fn new(width: usize, height: usize, params: FlowParams) -> Result<Self, VisionError> {
        params.validate()?;
        if width < 8 || height < 8 {
            return Err(VisionError::InvalidResolution {
                width: width as u32,
                height: height as u32,
                min: 8,
                max: u32::MAX,
            });
        }
        let mut levels = vec![Level::new(width, height)];
        while levels.len() < params.levels as usize {
            let last = levels.last().expect("level 0 exists");
            let (w, h) = (last.w / 2, last.h / 2);
            if w < 8 || h < 8 {
                break;
            }
            levels.push(Level::new(w, h));
        }
        let kernel = gaussian_kernel(params.window_sigma);
        let presmooth =
            (params.presmooth_sigma > 0.0).then(|| gaussian_kernel(params.presmooth_sigma));
        let longest = kernel
            .len()
            .max(presmooth.as_ref().map_or(0, Vec::len))
            .max(5);
        let pad = vec![0.0; width.max(height) + longest + 1];
        Ok(Self {
            params,
            width,
            height,
            kernel,
            presmooth,
            levels,
            pad,
            out: FlowField::zeros(width, height),
            has_frame: false,
        })
    }

    /// The parameters in use.
    pub fn params(&self) -> &FlowParams {
        &self.params
    }

    /// The field computed by the last call of [`Self::compute`] (zeros
    /// before the first).
    pub fn last(&self) -> &FlowField {
        &self.out
    }

    /// Number of pyramid levels actually used.
    pub fn level_count(&self) -> usize {
        self.levels.len()
    }

    /// Dense flow from `prev` to `next` (pixels; u to the right, v down).
    pub fn compute(&mut self, prev: &Image, next: &Image) -> Result<&FlowField, VisionError> {
        prev.check_same_size(self.width, self.height)?;
        next.check_same_size(self.width, self.height)?;
        self.load_frame(prev);
        self.swap_frames();
        self.load_frame(next);
        self.has_frame = true;
        Ok(self.solve())
    }

    /// Streaming use: feeds the next frame of a sequence and returns the
    /// flow from the previously pushed frame to it (None for the first
    /// frame). Cheaper than [`Self::compute`]: the previous frame's pyramid
    /// is reused.
    pub fn push(&mut self, next: &Image) -> Result<Option<&FlowField>, VisionError> {
        next.check_same_size(self.width, self.height)?;
        self.swap_frames();
        self.load_frame(next);
        if !std::mem::replace(&mut self.has_frame, true) {
            return Ok(None);
        }
        Ok(Some(self.solve()))
    }

    /// Forgets the frame kept by [`Self::push`].
    pub fn reset(&mut self) {
        self.has_frame = false;
    }

    fn solve(&mut self) -> &FlowField {
        let n = self.levels.len();
        let finest = (self.params.finest_level as usize).min(n - 1);
        for l in (0..n).rev() {
            if l + 1 < n {
                let (fine, coarse) = self.levels.split_at_mut(l + 1);
                upsample_flow(&coarse[0], &mut fine[l]);
            } else {
                let lv = &mut self.levels[l];
                lv.u.fill(0.0);
                lv.v.fill(0.0);
            }
            if l >= finest {
                self.refine_level(l);
            }
        }
        // Swapped, not copied: the next solve overwrites every pixel of level 0's flow (the
        // upsampling, or zeros for a single level) before reading it.
        let l0 = &mut self.levels[0];
        std::mem::swap(&mut self.out.u, &mut l0.u);
        std::mem::swap(&mut self.out.v, &mut l0.v);
        &self.out
    }

    /// The later frame's pyramid becomes the earlier one's.
    fn swap_frames(&mut self) {
        for lv in &mut self.levels {
            std::mem::swap(&mut lv.i1, &mut lv.i2);
        }
    }

    /// Builds the pyramid of `img` (pre-smoothed) into the `i2` buffers.
    fn load_frame(&mut self, img: &Image) {
        let l0 = &mut self.levels[0];
        match &self.presmooth {
            Some(k) => {
                let (w, h) = (l0.w, l0.h);
                blur(&img.data, &mut l0.i2, &mut l0.tmp, &mut self.pad, w, h, k);
            }
            None => l0.i2.copy_from_slice(&img.data),
        }
        for l in 1..self.levels.len() {
            let (fine, coarse) = self.levels.split_at_mut(l);
            let (f, c) = (&mut fine[l - 1], &mut coarse[0]);
            downsample(&f.i2, f.w, f.h, &mut c.i2, &mut f.gx);
        }
    }

    /// Lucas-Kanade on level `l`, starting from its current flow: the gradients and the
    /// damped structure tensor once, then the configured number of iterations.
    fn refine_level(&mut self, l: usize) {
        let (k, pad) = (&self.kernel, &mut self.pad);
        let lv = &mut self.levels[l];
        lv.gradients();
        let reg = lv.inverse_structure_tensor(k, pad);
        for _ in 0..self.params.iterations {
            lv.lucas_kanade_step(reg, k, pad);
        }
    }
}

impl Level {
    /// Central-difference gradients of I1 (one-sided at the border) into `gx`, `gy`. A
    /// 5-point stencil was tried: no more accurate here, and dearer.
    fn gradients(&mut self) {
        let (w, h) = (self.w, self.h);
        // (The spans are 1 or 2 pixels: multiplying by 1 or 0.5 is exactly the division.)
        for y in 0..h {
            let (ym, yp) = (y.saturating_sub(1), (y + 1).min(h - 1));
            let sy = 1.0 / (yp - ym) as f32;
            let row = &self.i1[y * w..(y + 1) * w];
            let (up, down) = (
                &self.i1[ym * w..(ym + 1) * w],
                &self.i1[yp * w..(yp + 1) * w],
            );
            let (gx, gy) = (
                &mut self.gx[y * w..(y + 1) * w],
                &mut self.gy[y * w..(y + 1) * w],
            );
            gx[0] = row[1] - row[0];
            for x in 1..w - 1 {
                gx[x] = (row[x + 1] - row[x - 1]) * 0.5;
            }
            gx[w - 1] = row[w - 1] - row[w - 2];
            for x in 0..w {
                gy[x] = (down[x] - up[x]) * sy;
            }
        }
    }

    /// The window sums of the structure tensor (fixed for the level), damped by a Tikhonov
    /// weight and inverted in place into `sxx`, `sxy`, `syy`; returns the weight.
    fn inverse_structure_tensor(&mut self, k: &[f32], pad: &mut [f32]) -> f32 {
        let (w, h) = (self.w, self.h);
        for (p, &a) in self.px.iter_mut().zip(&self.gx) {
            *p = a * a;
        }
        blur(&self.px, &mut self.sxx, &mut self.tmp, pad, w, h, k);
        for (p, (&a, &b)) in self.px.iter_mut().zip(self.gx.iter().zip(&self.gy)) {
            *p = a * b;
        }
        blur(&self.px, &mut self.sxy, &mut self.tmp, pad, w, h, k);
        for (p, &b) in self.px.iter_mut().zip(&self.gy) {
            *p = b * b;
        }
        blur(&self.px, &mut self.syy, &mut self.tmp, pad, w, h, k);
        // Tikhonov weight: 1% of the mean gradient energy, so a pixel whose
        // window has far less texture than average gets a damped (not a
        // wild) increment; at convergence the increment is zero anyway.
        let mean_energy = self
            .sxx
            .iter()
            .zip(&self.syy)
            .map(|(a, b)| a + b)
            .sum::<f32>()
            / (w * h) as f32;
        let reg = 0.01 * mean_energy + 1e-9;
        // The damped 2x2 matrix is fixed for the level: invert it once.
        // (Zipped slices, not indices: no bounds checks, so these loops vectorize.)
        for ((sxx, sxy), syy) in self
            .sxx
            .iter_mut()
            .zip(self.sxy.iter_mut())
            .zip(self.syy.iter_mut())
        {
            let (a, b, c) = (*sxx + reg, *sxy, *syy + reg);
            let inv_det = 1.0 / (a * c - b * b);
            *sxx = c * inv_det;
            *sxy = -b * inv_det;
            *syy = a * inv_det;
        }
        reg
    }

    /// One iteration: the residuals about each pixel's own flow, their window sums, and the
    /// damped update of `u`, `v`.
    fn lucas_kanade_step(&mut self, reg: f32, k: &[f32], pad: &mut [f32]) {
        let (w, h) = (self.w, self.h);
        // Residual of the linearised brightness constancy about each
        // pixel's own flow, r = It - grad I . w; with it the window
        // equations of pixel x read S(x) w_new(x) = -G * (grad I r),
        // i.e. every neighbour's residual is re-expressed about x's
        // flow (first order), which is what makes the dense variant a
        // real Lucas-Kanade step.
        let (xmax, ymax) = ((w - 1) as f32, (h - 1) as f32);
        for y in 0..h {
            let row = y * w..(y + 1) * w;
            let (us, vs) = (&self.u[row.clone()], &self.v[row.clone()]);
            let (gxs, gys, i1s) = (
                &self.gx[row.clone()],
                &self.gy[row.clone()],
                &self.i1[row.clone()],
            );
            let (pxs, pys) = (&mut self.px[row.clone()], &mut self.py[row]);
            for x in 0..w {
                let (u, v) = (us[x], vs[x]);
                let (xs, ys) = (x as f32 + u, y as f32 + v);
                // A sample outside the frame carries no information:
                // It = 0 makes the pixel merely agree with its own flow.
                let it = if xs >= 0.0 && ys >= 0.0 && xs <= xmax && ys <= ymax {
                    sample_inside(&self.i2, w, h, xs, ys) - i1s[x]
                } else {
                    0.0
                };
                let r = it - gxs[x] * u - gys[x] * v;
                pxs[x] = gxs[x] * r;
                pys[x] = gys[x] * r;
            }
        }
        blur(&self.px, &mut self.sxt, &mut self.tmp, pad, w, h, k);
        blur(&self.py, &mut self.syt, &mut self.tmp, pad, w, h, k);
        // Levenberg damping towards the current estimate: untextured
        // pixels keep their (coarse-level) flow, textured ones are
        // unaffected at the fixed point. At most one pixel of change per
        // iteration: a larger step is beyond the linearisation's range.
        let n = w * h;
        let tensor = self.sxx[..n].iter().zip(&self.sxy[..n]).zip(&self.syy[..n]);
        let rhs = self.sxt[..n].iter().zip(&self.syt[..n]);
        let flow = self.u[..n].iter_mut().zip(self.v[..n].iter_mut());
        for ((((&gxx, &gxy), &gyy), (&sxt, &syt)), (u, v)) in tensor.zip(rhs).zip(flow) {
            let (u0, v0) = (*u, *v);
            let (rx, ry) = (reg * u0 - sxt, reg * v0 - syt);
            let un = gxx * rx + gxy * ry;
            let vn = gxy * rx + gyy * ry;
            *u = u0 + (un - u0).clamp(-1.0, 1.0);
            *v = v0 + (vn - v0).clamp(-1.0, 1.0);
        }
    }
}

/// Initializes a level's flow from the next coarser one: bilinear
/// interpolation at the matching coordinates (fine pixel x sits at coarse
/// `(x - 0.5) / 2`, clamped to the coarse image), doubled.
///
/// The coarse coordinate of an even fine pixel 2i is i - 1/4 and of an odd
/// one 2i + 1 is i + 1/4, so the weights are fixed (3/4, 1/4): the
/// interpolation is done separably, a row pair at a time, which costs a few
/// operations per pixel instead of a general bilinear sample (it matters at
/// full resolution, 3072 pixels, when the finest level solved is 1).
fn upsample_flow(coarse: &Level, fine: &mut Level) {
    let (cw, ch) = (coarse.w, coarse.h);
    // The fine level's scratch holds the two interpolated coarse rows (no allocation).
    let (row_u, rest) = fine.tmp.split_at_mut(cw);
    let row_v = &mut rest[..cw];
    let fw = fine.w;
    for y in 0..fine.h {
        let (ya, yb, wy) = upsample_taps(y, ch);
        let (ra, rb) = (ya * cw, yb * cw);
        for cx in 0..cw {
            row_u[cx] = coarse.u[ra + cx] + wy * (coarse.u[rb + cx] - coarse.u[ra + cx]);
            row_v[cx] = coarse.v[ra + cx] + wy * (coarse.v[rb + cx] - coarse.v[ra + cx]);
        }
        upsample_row(row_u, &mut fine.u[y * fw..(y + 1) * fw]);
        upsample_row(row_v, &mut fine.v[y * fw..(y + 1) * fw]);
    }
}

/// The coarse index pair and the weight of the second for fine coordinate `f` over `c`
/// coarse pixels (see [`upsample_flow`]).
#[inline]
fn upsample_taps(f: usize, c: usize) -> (usize, usize, f32) {
    let i = f / 2;
    if i >= c {
        // Beyond the coarse image (odd fine sizes): clamped to its last pixel.
        (c - 1, c - 1, 0.0)
    } else if f.is_multiple_of(2) {
        (i, i.saturating_sub(1), 0.25)
    } else {
        (i, (i + 1).min(c - 1), 0.25)
    }
}

/// One fine row of an upsampled flow component from its interpolated coarse row, doubled.
/// Fine pixels 2i and 2i + 1 blend coarse pixel i with its left and right neighbour
/// (clamped); straight-line code over pairs, which the compiler vectorizes, instead of a
/// per-pixel tap lookup.
#[inline]
fn upsample_row(row: &[f32], out: &mut [f32]) {
    let cw = row.len();
    let pairs = (out.len() / 2).min(cw);
    let pair = |out: &mut [f32], i: usize, l: f32, c: f32, r: f32| {
        out[2 * i] = 2.0 * (c + 0.25 * (l - c));
        out[2 * i + 1] = 2.0 * (c + 0.25 * (r - c));
    };
    if pairs > 0 {
        // The first and last pairs clamp; the interior reads three neighbours.
        pair(out, 0, row[0], row[0], row[1.min(cw - 1)]);
        if pairs > 1 {
            let last = pairs - 1;
            pair(
                out,
                last,
                row[last - 1],
                row[last],
                row[(last + 1).min(cw - 1)],
            );
        }
        let interior = &mut out[2..2 * pairs.max(2) - 2];
        for (o, w3) in interior.chunks_exact_mut(2).zip(row.windows(3)) {
            let (l, c, r) = (w3[0], w3[1], w3[2]);
            o[0] = 2.0 * (c + 0.25 * (l - c));
            o[1] = 2.0 * (c + 0.25 * (r - c));
        }
    }
    // Odd fine widths and fine pixels beyond the coarse image: clamped.
    for (x, o) in out.iter_mut().enumerate().skip(2 * pairs) {
        let (xa, xb, wx) = upsample_taps(x, cw);
        *o = 2.0 * (row[xa] + wx * (row[xb] - row[xa]));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernel_is_normalized_and_symmetric() {
        let k = gaussian_kernel(1.5);
        assert_eq!(k.len(), 7);
        assert!((k.iter().sum::<f32>() - 1.0).abs() < 1e-6);
        assert!((k[0] - k[6]).abs() < 1e-9);
    }

    #[test]
    fn blur_keeps_constants_and_matches_direct_convolution() {
        let (w, h) = (21, 10);
        let src = vec![0.3f32; w * h];
        let mut dst = vec![0.0; w * h];
        let mut tmp = vec![0.0; w * h];
        let mut pad = vec![0.0; 64];
        let k = gaussian_kernel(2.0);
        blur(&src, &mut dst, &mut tmp, &mut pad, w, h, &k);
        assert!(dst.iter().all(|v| (v - 0.3).abs() < 1e-6));
        // An impulse spreads into the separable kernel (rows 0..h, no border).
        let mut src = vec![0.0f32; w * h];
        src[5 * w + 10] = 1.0;
        blur(&src, &mut dst, &mut tmp, &mut pad, w, h, &k);
        let r = k.len() / 2;
        for y in 0..h {
            for x in 0..w {
                let (dy, dx) = (y as i64 - 5 + r as i64, x as i64 - 10 + r as i64);
                let want = if (0..k.len() as i64).contains(&dy) && (0..k.len() as i64).contains(&dx)
                {
                    k[dy as usize] * k[dx as usize]
                } else {
                    0.0
                };
                assert!((dst[y * w + x] - want).abs() < 1e-7, "({x}, {y})");
            }
        }
    }

    #[test]
    fn upsampler_matches_general_bilinear_sampling() {
        for (fw, fh) in [(64, 48), (33, 17)] {
            let mut coarse = Level::new(fw / 2, fh / 2);
            for (i, (u, v)) in coarse.u.iter_mut().zip(&mut coarse.v).enumerate() {
                (*u, *v) = ((i as f32 * 0.37).sin(), (i as f32 * 0.11).cos());
            }
            let mut fine = Level::new(fw, fh);
            upsample_flow(&coarse, &mut fine);
            for y in 0..fh {
                for x in 0..fw {
                    let (cx, cy) = ((x as f32 - 0.5) * 0.5, (y as f32 - 0.5) * 0.5);
                    let u = 2.0 * sample(&coarse.u, coarse.w, coarse.h, cx, cy);
                    let v = 2.0 * sample(&coarse.v, coarse.w, coarse.h, cx, cy);
                    let i = y * fw + x;
                    assert!((fine.u[i] - u).abs() < 1e-5 && (fine.v[i] - v).abs() < 1e-5);
                }
            }
        }
    }

    #[test]
    fn bad_params_rejected() {
        let p = FlowParams {
            levels: 0,
            ..FlowParams::default()
        };
        assert!(DenseFlow::new(64, 48, p).is_err());
        assert!(DenseFlow::new(4, 48, FlowParams::default()).is_err());
    }
}
