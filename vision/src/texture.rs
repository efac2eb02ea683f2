//! The ground's albedo: seeded multi-octave value noise in world (x, y),
//! band-limited per pixel so that a 64x48 camera does not alias it.
//!
//! Optical flow needs texture at every scale the camera sees: from ~4 mm per
//! pixel just in front of the feet to several cm per pixel near the top of the
//! image. A sum of octaves (lattice spacings halving from `base_wavelength`)
//! provides it. Point-sampling fine octaves where a pixel covers several of
//! their cells would alias (flicker from frame to frame, i.e. false flow), so
//! each octave fades out once its lattice spacing falls below about two pixel
//! footprints, and is replaced by its mean — the analytic equivalent of
//! mip-mapping, at no extra cost.
//!
//! Rendering does not evaluate the octaves per pixel: it reads a mip pyramid of the texture
//! baked in world coordinates ([`Texture::baked`]). Level L holds [`Texture::albedo`] with the
//! footprints `s_L = 6 mm * 2^L` and `2 s_L`, sampled on a grid of spacing `s_L`; a pixel of
//! footprint `fp` in `[s_L, 2 s_L)` blends the bilinear lookups of the two, linearly in
//! `log2(fp / s_L)` (trilinear mip-mapping), so the band-limiting above is kept and varies
//! smoothly with the footprint (no flicker as the camera moves). The pyramid is baked lazily, in chunks of 16 x 16 texels, as
//! the camera first sees them: an episode pays only for the ground it looks at.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::{Mutex, MutexGuard};

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::check_param;
use crate::VisionError;

/// Parameters of the ground texture (serializable, with defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TextureSpec {
    /// Seed: the same seed gives the same texture on every machine.
    pub seed: u64,
    /// Lattice spacing of the coarsest octave, metres.
    pub base_wavelength: f64,
    /// Number of octaves; each halves the lattice spacing.
    pub octaves: u32,
    /// Amplitude ratio between successive octaves (finer / coarser).
    pub persistence: f64,
    /// Standard deviation of the albedo around its mean 0.5 (before
    /// clamping to [0.02, 0.98]).
    pub contrast: f64,
}

impl TextureSpec {
    /// Checks every field; the error names the field and its valid range.
    pub fn validate(&self) -> Result<(), VisionError> {
        check_param(
            "texture.base_wavelength",
            self.base_wavelength,
            self.base_wavelength > 1e-4,
            "a positive length in metres (default 0.32)",
        )?;
        check_param(
            "texture.octaves",
            self.octaves as f64,
            (1..=16).contains(&self.octaves),
            "an integer in 1..=16 (default 5)",
        )?;
        check_param(
            "texture.persistence",
            self.persistence,
            self.persistence > 0.0 && self.persistence <= 2.0,
            "a ratio in (0, 2] (default 0.8)",
        )?;
        check_param(
            "texture.contrast",
            self.contrast,
            self.contrast >= 0.0 && self.contrast <= 1.0,
            "a standard deviation in [0, 1] (default 0.2)",
        )
    }
}

impl Default for TextureSpec {
    fn default() -> Self {
        Self {
            seed: 0,
            base_wavelength: 0.32,
            octaves: 5,
            persistence: 0.8,
            contrast: 0.2,
        }
    }
}

#[derive(Debug, Clone)]
struct Octave {
    /// Lattice spacing, metres.
    wavelength: f64,
    amp: f32,
    /// Rotation (cos, sin) times the lattice frequency, and offset (in
    /// lattice units), so octaves' lattices do not line up.
    rot: (f64, f64),
    offset: (f64, f64),
}

/// A ready-to-sample ground texture.
#[derive(Debug)]
pub struct Texture {
    spec: TextureSpec,
    octaves: Vec<Octave>,
    /// Lattice values in [-0.5, 0.5), `TABLE x TABLE`, row-major.
    table: Box<[f32; TABLE * TABLE]>,
    /// Scale mapping the octave sum's deviation onto `contrast`.
    gain: f32,
    /// The lazily baked mip pyramid (see the module doc). A mutex, not a `RefCell`, so that a
    /// texture can be shared between threads; the renderer locks it once per frame.
    bake: Mutex<Bake>,
}

impl Clone for Texture {
    /// A texture with the same spec (the copy bakes its own pyramid).
    fn clone(&self) -> Self {
        Self {
            spec: self.spec.clone(),
            octaves: self.octaves.clone(),
            table: self.table.clone(),
            gain: self.gain,
            bake: Mutex::new(Bake::new()),
        }
    }
}

/// Texel spacing of the finest baked level, metres. The nearest pixels of the default camera
/// cover ~4 mm of ground; 6 mm texels (3.3 per lattice cell of the finest default octave,
/// 2 cm) give the same flow accuracy as 4 mm ones on the `flow_tuning` walk (rms quadrant
/// error 0.0567 px either way; 8 mm: 0.0585 px) at 2.25x less baking.
pub const BAKE_TEXEL: f64 = 0.006;
/// `approx_log2(BAKE_TEXEL)`: 0.006 = 1.536 * 2^-8 (the level selection uses the same
/// approximation of log2 for the footprint, so the two stay consistent).
const LOG2_BAKE_TEXEL: f64 = -8.0 + (1.536 - 1.0);
/// Number of baked levels: 6 mm to 0.77 m texels; beyond that every default octave is faded
/// out (a pixel seeing more than ~1.5 m of ground gets the coarsest level).
const BAKE_LEVELS: usize = 8;
/// log2 of the chunk side in texels. 16 texels (10 cm at the finest level): the walk keeps
/// bringing new ground into view (a chunk every few frames, not churn: chunks are never evicted
/// on a walk), and smaller chunks bake less ground the camera does not look at (32 texels:
/// 23% more baking on the plant's height-map episodes; 8: 6% less baking, but no fewer
/// instructions overall: more chunk switches).
const CHUNK_BITS: u32 = 4;
/// Chunk side in texels; a chunk stores one more row and column (its neighbours' first),
/// so that every bilinear lookup reads a single chunk.
const CHUNK: usize = 1 << CHUNK_BITS;
const CHUNK_STRIDE: usize = CHUNK + 1;
/// Most chunks kept per level (~2.3 KB each) before the level is dropped and rebaked: caps
/// the memory of very long walks at ~19 MB per level (a 30 s walk uses well under 1 MB).
const MAX_CHUNKS: usize = 8192;
/// 1.5 * 2^52: adding it to a double of magnitude below 2^51 rounds it to an integer held
/// in the low mantissa bits (see [`split`]).
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// `(i, f)` with `x = i + f`, `i` an integer and `f` in `[0, 1]`, for `|x| < 2^50`: `i` is
/// `x - 1/2` rounded to nearest (so `f = 1` can occur where floor would give `f = 0` and
/// `i + 1`; interpolating between `i` and `i + 1` gives the same value either way). Rust's
/// float-to-int `as` saturates and costs several instructions, and `floor` is a libm call on
/// baseline x86-64; this is two additions and a subtraction of bit patterns, in the hottest
/// loop of the renderer.
#[inline(always)]
fn split(x: f64) -> (i64, f64) {
    let r = (x - 0.5) + ROUNDER;
    let i = r.to_bits() as i64 - ROUNDER.to_bits() as i64;
    (i, x - i as f64)
}

/// The texels of one chunk, row-major with stride `CHUNK_STRIDE`; each texel holds the
/// albedo filtered for its own level's footprint and for the next coarser level's, so that a
/// trilinear lookup reads one chunk of one level (half the work of two bilinear lookups).
type Chunk = [[f32; 2]; CHUNK_STRIDE * CHUNK_STRIDE];

/// Hasher of chunk keys (two small integers): a multiply-rotate mix (as FxHash), far cheaper
/// than the default SipHash on the renderer's chunk-change path; the keys are not adversarial.
#[derive(Default)]
struct ChunkHasher(u64);

impl Hasher for ChunkHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    #[inline]
    fn write_i64(&mut self, i: i64) {
        self.write_u64(i as u64);
    }
    #[inline]
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
}

/// One level of the baked pyramid.
#[derive(Debug)]
struct BakeLevel {
    texel: f64,
    inv_texel: f64,
    index: HashMap<(i64, i64), u32, BuildHasherDefault<ChunkHasher>>,
    /// Boxed: growing the list moves pointers, not the chunks' texels.
    #[allow(clippy::vec_box)]
    chunks: Vec<Box<Chunk>>,
    /// The last chunk used (consecutive pixels mostly read the same one).
    last: Option<((i64, i64), u32)>,
}

#[derive(Debug)]
struct Bake {
    levels: Vec<BakeLevel>,
    /// Texels baked so far (statistics).
    texels: u64,
}

impl Bake {
    fn new() -> Self {
        Self {
            levels: (0..BAKE_LEVELS)
                .map(|l| {
                    let texel = BAKE_TEXEL * f64::from(1u32 << l);
                    BakeLevel {
                        texel,
                        inv_texel: 1.0 / texel,
                        index: HashMap::default(),
                        chunks: Vec::new(),
                        last: None,
                    }
                })
                .collect(),
            texels: 0,
        }
    }
}

/// A locked view of a texture's baked pyramid, for rendering a frame (see [`Texture::baked`]).
pub struct BakedTexture<'a> {
    texture: &'a Texture,
    bake: MutexGuard<'a, Bake>,
}

/// Fast, monotone, continuous approximation of log2 for positive normal numbers: exponent
/// plus mantissa - 1 (error < 0.09), enough to pick and blend mip levels.
#[inline]
pub(crate) fn approx_log2(x: f64) -> f64 {
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mant = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    exp as f64 + (mant - 1.0)
}

impl BakedTexture<'_> {
    /// The band-limited albedo at world (x, y) for a pixel footprint (metres): trilinear
    /// lookup in the baked pyramid; agrees with [`Texture::albedo`] up to the interpolation
    /// error (see the tests) and bakes the chunks it needs on first use.
    #[inline]
    pub fn albedo(&mut self, x: f64, y: f64, footprint: f64) -> f32 {
        self.albedo_log2(x, y, approx_log2(footprint.max(1e-300)))
    }

    /// As [`Self::albedo`], given (an approximation of) `log2(footprint in metres)`: the
    /// renderer computes it without a square root or a division.
    #[inline(always)]
    pub fn albedo_log2(&mut self, x: f64, y: f64, log2_footprint: f64) -> f32 {
        // Level l holds the footprints s_l and s_(l+1) = 2 s_l: beyond the last level's
        // coarser footprint the albedo stays at that footprint's value.
        let lv = (log2_footprint - LOG2_BAKE_TEXEL).clamp(0.0, BAKE_LEVELS as f64 - 1e-9);
        let (l0, frac) = split(lv);
        // split rounds lv - 1/2: an integer lv may come back as (lv - 1, 1), the same blend;
        // only lv = 0 could give level -1, which the clamp keeps at 0.
        let (l0, frac) = if l0 < 0 {
            (0, 0.0)
        } else {
            (l0 as usize, frac as f32)
        };
        let [a, b] = self.lookup(l0, x, y);
        a + (b - a) * frac
    }

    /// Texels baked so far (all levels).
    pub fn texels_baked(&self) -> u64 {
        self.bake.texels
    }

    /// Bilinear lookup in level `l` of both of its footprints.
    #[inline(always)]
    fn lookup(&mut self, l: usize, x: f64, y: f64) -> [f32; 2] {
        let bake = &mut *self.bake;
        let (levels, coarser) = bake.levels.split_at_mut(l + 1);
        let level = &mut levels[l];
        let (ix, fx) = split(x * level.inv_texel);
        let (iy, fy) = split(y * level.inv_texel);
        let (fx, fy) = (fx as f32, fy as f32);
        let key = (ix >> CHUNK_BITS, iy >> CHUNK_BITS);
        let idx = match level.last {
            Some((k, i)) if k == key => i,
            _ => {
                let i = match level.index.get(&key) {
                    Some(&i) => i,
                    None => {
                        if level.chunks.len() >= MAX_CHUNKS {
                            level.index.clear();
                            level.chunks.clear();
                        }
                        // The coarser level's chunk holding this one's coarse nodes, if baked.
                        let parent = coarser.first().and_then(|c| {
                            let pk = (key.0 >> 1, key.1 >> 1);
                            let i = *c.index.get(&pk)?;
                            let off = (
                                (key.0 & 1) as usize * CHUNK / 2,
                                (key.1 & 1) as usize * CHUNK / 2,
                            );
                            Some((&*c.chunks[i as usize], off))
                        });
                        let chunk = bake_chunk(self.texture, level.texel, key, parent);
                        bake.texels += chunk.len() as u64;
                        let i = level.chunks.len() as u32;
                        level.chunks.push(chunk);
                        level.index.insert(key, i);
                        i
                    }
                };
                level.last = Some((key, i));
                i
            }
        };
        let c: &Chunk = &level.chunks[idx as usize];
        let m = (CHUNK - 1) as i64;
        let o = (iy & m) as usize * CHUNK_STRIDE + (ix & m) as usize;
        let (a, b) = (c[o], c[o + 1]);
        let (d, e) = (c[o + CHUNK_STRIDE], c[o + CHUNK_STRIDE + 1]);
        std::array::from_fn(|k| {
            let top = a[k] + (b[k] - a[k]) * fx;
            let bot = d[k] + (e[k] - d[k]) * fx;
            top + (bot - top) * fy
        })
    }
}

/// The `(CHUNK + 1)^2` texels of chunk `key` of the level with spacing `texel`: the
/// texture filtered for a footprint of one texel at the texel nodes, and the next coarser
/// level's values (footprint of two texels, at every other node) bilinearly interpolated to
/// these nodes. The second value is therefore exactly the coarser level's own bilinear
/// lookup (a bilinear function per coarse cell is reproduced by bilinear interpolation on
/// the finer grid), so the trilinear blend is continuous where one level hands over to the
/// next: a pixel whose footprint crosses a level boundary between frames does not see the
/// texture jump (false flow).
///
/// `parent`: the next coarser level's chunk that holds this chunk's coarse nodes and their
/// offset in it, if that chunk is baked: its fine values are those nodes' values, bit for bit
/// (the same node positions and footprint: scaling by 2 is exact), so they are copied.
fn bake_chunk(
    texture: &Texture,
    texel: f64,
    key: (i64, i64),
    parent: Option<(&Chunk, (usize, usize))>,
) -> Box<Chunk> {
    const HALF: usize = CHUNK / 2 + 1;
    let (x0, y0) = (key.0 * CHUNK as i64, key.1 * CHUNK as i64);
    let node = |i: usize, j: usize| {
        (
            (x0 + i as i64) as f64 * texel,
            (y0 + j as i64) as f64 * texel,
        )
    };
    // Chunks start at an even texel index, so the coarse nodes are the even fine ones.
    let mut coarse = [0.0f32; HALF * HALF];
    for j in 0..HALF {
        for i in 0..HALF {
            coarse[j * HALF + i] = match parent {
                Some((c, (pi, pj))) => c[(pj + j) * CHUNK_STRIDE + pi + i][0],
                None => {
                    let (x, y) = node(2 * i, 2 * j);
                    texture.albedo(x, y, 2.0 * texel)
                }
            };
        }
    }
    let mut out = Box::new([[0.0f32; 2]; CHUNK_STRIDE * CHUNK_STRIDE]);
    for j in 0..CHUNK_STRIDE {
        let (cj, fy) = (j / 2, if j % 2 == 1 { 0.5f32 } else { 0.0 });
        for i in 0..CHUNK_STRIDE {
            let (x, y) = node(i, j);
            let (ci, fx) = (i / 2, if i % 2 == 1 { 0.5f32 } else { 0.0 });
            let at = |di: usize, dj: usize| {
                coarse[((cj + dj).min(HALF - 1)) * HALF + (ci + di).min(HALF - 1)]
            };
            let top = at(0, 0) + (at(1, 0) - at(0, 0)) * fx;
            let bot = at(0, 1) + (at(1, 1) - at(0, 1)) * fx;
            out[j * CHUNK_STRIDE + i] = [texture.albedo(x, y, texel), top + (bot - top) * fy];
        }
    }
    out
}

/// Side of the periodic lattice table. Each octave indexes it with its own
/// random rotation and offset, so the shared table does not make octaves
/// alike; the finest default octave repeats only every 5 m (256 x 2 cm),
/// beyond the camera's view, and the sum of rotated octaves not at all in
/// practice. A table lookup costs a fraction of a hash per lattice point.
const TABLE: usize = 256;

/// Quintic fade: C2-continuous interpolation weights, so the texture has no
/// gradient discontinuities on lattice lines (those would bias flow).
#[inline]
fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

impl Texture {
    /// Builds the texture; rejects non-finite or non-positive parameters
    /// ([`TextureSpec::validate`]).
    pub fn new(spec: TextureSpec) -> Result<Self, VisionError> {
        spec.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
        let mut octaves = Vec::new();
        let mut var = 0.0f64;
        for k in 0..spec.octaves {
            let wavelength = spec.base_wavelength / f64::from(1u32 << k.min(31));
            let amp = spec.persistence.powi(k as i32);
            // Value noise with quintic interpolation has a variance of about
            // 0.3 of its lattice variance (1/12): a fixed calibration so that
            // `contrast` is close to the real standard deviation.
            var += amp * amp * (1.0 / 12.0) * 0.3;
            let angle: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
            octaves.push(Octave {
                wavelength,
                amp: amp as f32,
                rot: (angle.cos() / wavelength, angle.sin() / wavelength),
                offset: (rng.gen_range(1.0e6..1.001e6), rng.gen_range(1.0e6..1.001e6)),
            });
        }
        let mut table = Box::new([0.0f32; TABLE * TABLE]);
        for v in table.iter_mut() {
            *v = rng.gen::<f32>() - 0.5;
        }
        let gain = (spec.contrast / var.sqrt()) as f32;
        Ok(Self {
            spec,
            octaves,
            table,
            gain,
            bake: Mutex::new(Bake::new()),
        })
    }

    /// The baked pyramid, locked for a frame's lookups (see the module doc).
    pub fn baked(&self) -> BakedTexture<'_> {
        BakedTexture {
            texture: self,
            // A panic while baking leaves at worst a missing chunk, never a torn one (chunks
            // are pushed whole): the pyramid stays usable after a poisoned lock.
            bake: self.bake.lock().unwrap_or_else(|e| e.into_inner()),
        }
    }

    /// The spec this texture was built from.
    pub fn spec(&self) -> &TextureSpec {
        &self.spec
    }

    /// Albedo in [0.02, 0.98] at world (x, y), low-pass filtered for a pixel
    /// that covers a ground patch about `footprint` metres across (pass 0 for
    /// the unfiltered texture).
    pub fn albedo(&self, x: f64, y: f64, footprint: f64) -> f32 {
        let mut sum = 0.0f32;
        let inv_fp = 1.0 / footprint.max(1e-12);
        for o in &self.octaves {
            // Full weight while the lattice spacing is >= 3 footprints, none
            // below 1.5 footprints (where it would alias), linear in between.
            let ratio = o.wavelength * inv_fp;
            let w = ((ratio - 1.5) * (1.0 / 1.5)).clamp(0.0, 1.0) as f32;
            if w == 0.0 {
                // Finer octaves only get narrower: nothing more to add.
                break;
            }
            let u = o.rot.0 * x - o.rot.1 * y + o.offset.0;
            let v = o.rot.1 * x + o.rot.0 * y + o.offset.1;
            // u, v > 0 by construction (offset), so truncation is floor; and
            // much cheaper than a libm floor call on baseline x86-64.
            let (i, j) = (u as i64, v as i64);
            let (fu, fv) = (i as f64, j as f64);
            let (tu, tv) = (fade((u - fu) as f32), fade((v - fv) as f32));
            let m = TABLE - 1;
            let (i0, i1) = (i as usize & m, (i as usize + 1) & m);
            let (r0, r1) = ((j as usize & m) * TABLE, ((j as usize + 1) & m) * TABLE);
            // The masks keep every index in the table (no bounds checks in this loop).
            let at = |k: usize| self.table[k & (TABLE * TABLE - 1)];
            let (a, b) = (at(r0 + i0), at(r0 + i1));
            let (c, d) = (at(r1 + i0), at(r1 + i1));
            let top = a + (b - a) * tu;
            let bot = c + (d - c) * tu;
            sum += w * o.amp * (top + (bot - top) * tv);
        }
        (0.5 + self.gain * sum).clamp(0.02, 0.98)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn same_seed_same_texture_and_seeds_differ() {
        let a = Texture::new(TextureSpec::default()).unwrap();
        let b = Texture::new(TextureSpec::default()).unwrap();
        let c = Texture::new(TextureSpec {
            seed: 1,
            ..TextureSpec::default()
        })
        .unwrap();
        let pts: Vec<(f64, f64)> = (0..100)
            .map(|i| (i as f64 * 0.037, i as f64 * -0.021))
            .collect();
        let va: Vec<f32> = pts.iter().map(|p| a.albedo(p.0, p.1, 0.0)).collect();
        let vb: Vec<f32> = pts.iter().map(|p| b.albedo(p.0, p.1, 0.0)).collect();
        let vc: Vec<f32> = pts.iter().map(|p| c.albedo(p.0, p.1, 0.0)).collect();
        assert_eq!(va, vb);
        assert_ne!(va, vc);
    }

    #[test]
    fn contrast_is_close_to_spec_and_footprint_filter_smooths() {
        let t = Texture::new(TextureSpec::default()).unwrap();
        let n = 20_000;
        let stats = |fp: f64| {
            let v: Vec<f64> = (0..n)
                .map(|i| {
                    let (x, y) = ((i % 200) as f64 * 0.0137, (i / 200) as f64 * 0.0191);
                    f64::from(t.albedo(x, y, fp))
                })
                .collect();
            let m = v.iter().sum::<f64>() / n as f64;
            let sd = (v.iter().map(|a| (a - m) * (a - m)).sum::<f64>() / n as f64).sqrt();
            (m, sd)
        };
        let (m0, sd0) = stats(0.0);
        assert!((m0 - 0.5).abs() < 0.05, "mean {m0}");
        assert!(sd0 > 0.12 && sd0 < 0.3, "sd {sd0}");
        let (_, sd_far) = stats(0.1);
        assert!(
            sd_far < sd0 && sd_far > 0.02,
            "filtered sd {sd_far} vs {sd0}"
        );
    }

    #[test]
    fn baked_pyramid_approximates_the_procedural_texture() {
        let t = Texture::new(TextureSpec {
            seed: 3,
            ..TextureSpec::default()
        })
        .unwrap();
        let mut baked = t.baked();
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let (mut sum, mut n, mut worst) = (0.0f64, 0.0, 0.0f32);
        for _ in 0..20_000 {
            let (x, y) = (rng.gen_range(-3.0..8.0), rng.gen_range(-2.0..2.0));
            // Footprints of the default camera's pixels: 4 mm to 10 cm.
            let fp = 0.004 * 25f64.powf(rng.gen::<f64>());
            let (a, b) = (t.albedo(x, y, fp), baked.albedo(x, y, fp));
            sum += f64::from((a - b).abs());
            n += 1.0;
            worst = worst.max((a - b).abs());
        }
        let mean = sum / n;
        println!(
            "baked vs procedural: mean |difference| {mean:.4}, worst {worst:.4} (albedo sd 0.2)"
        );
        assert!(mean < 0.02, "mean difference {mean}");
        assert!(worst < 0.15, "worst difference {worst}");
        assert!(baked.texels_baked() > 0);
        // The lookup is continuous in the footprint (no popping between mip levels).
        let (x, y) = (1.234, -0.567);
        let mut prev = baked.albedo(x, y, 0.006);
        for k in 1..=400 {
            let v = baked.albedo(x, y, 0.006 * (1.0 + k as f64 * 0.01));
            assert!((v - prev).abs() < 0.02, "jump at step {k}: {prev} -> {v}");
            prev = v;
        }
    }

    #[test]
    fn bad_spec_is_rejected() {
        let bad = TextureSpec {
            octaves: 0,
            ..TextureSpec::default()
        };
        assert!(matches!(
            Texture::new(bad),
            Err(VisionError::InvalidParameter { .. })
        ));
    }
}
