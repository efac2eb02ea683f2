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

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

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
#[derive(Debug, Clone)]
pub struct Texture {
    spec: TextureSpec,
    octaves: Vec<Octave>,
    /// Lattice values in [-0.5, 0.5), `TABLE x TABLE`, row-major.
    table: Vec<f32>,
    /// Scale mapping the octave sum's deviation onto `contrast`.
    gain: f32,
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
    /// Builds the texture; rejects non-finite or non-positive parameters.
    pub fn new(spec: TextureSpec) -> Result<Self, VisionError> {
        let check = |field, v: f64, ok: bool, expected| {
            if ok && v.is_finite() {
                Ok(())
            } else {
                Err(VisionError::InvalidParameter {
                    field,
                    value: v,
                    expected,
                })
            }
        };
        check(
            "texture.base_wavelength",
            spec.base_wavelength,
            spec.base_wavelength > 1e-4,
            "a positive length in metres (default 0.32)",
        )?;
        check(
            "texture.octaves",
            spec.octaves as f64,
            (1..=16).contains(&spec.octaves),
            "an integer in 1..=16 (default 5)",
        )?;
        check(
            "texture.persistence",
            spec.persistence,
            spec.persistence > 0.0 && spec.persistence <= 2.0,
            "a ratio in (0, 2] (default 0.8)",
        )?;
        check(
            "texture.contrast",
            spec.contrast,
            spec.contrast >= 0.0 && spec.contrast <= 1.0,
            "a standard deviation in [0, 1] (default 0.2)",
        )?;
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
        let table = (0..TABLE * TABLE).map(|_| rng.gen::<f32>() - 0.5).collect();
        let gain = (spec.contrast / var.sqrt()) as f32;
        Ok(Self {
            spec,
            octaves,
            table,
            gain,
        })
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
            let (a, b) = (self.table[r0 + i0], self.table[r0 + i1]);
            let (c, d) = (self.table[r1 + i0], self.table[r1 + i1]);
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
