//! The trunk camera as a plant sensor (paper Section II-C): the `vision` crate renders the
//! plant's own terrain from the trunk pose and turns consecutive frames into 2K optical-flow
//! values.
//!
//! - [`TerrainSurface`] is the plant's [`Terrain`] as a `vision` [`Surface`], built from the
//!   same numbers the collision geometry is built from: the plane z = 0 for flat worlds, the
//!   slope's profile for slope worlds, the height grid (same nodes, same triangle split, the
//!   plane z = 0 outside) for height maps. `tests` below check it against `Terrain::height_at`
//!   and against ODE rays on the collision mesh.
//! - [`CameraSensor`] owns that surface, the ground texture and the flow sensor, and samples
//!   at the frame times `k / rate_hz` of simulated time. The plant drives it when
//!   [`PlantConfig::camera`](crate::PlantConfig::camera) is set (see [`Plant::flow`]); it can
//!   also be used on its own with any trunk pose.
//!
//! Output: the 2K values of [`vision::FlowSensor`] (part-major `[p0.x, p0.y, p1.x, ...]`,
//! parts row-major from the top left, x to the image's right, y down), in pixels per camera
//! period. Frames land on physics steps (the first step at or after each multiple of the
//! period), so with dt = 1.5 ms and a 20 ms period consecutive frames are 19.5 or 21 ms apart.
//! The values are scaled by `period / interval` so that this jitter of the sampling instant
//! does not show up as a +-5 % modulation of the flow (with dt = 1 ms the scale is 1).
//!
//! [`Plant::flow`]: crate::Plant::flow

use crate::terrain::Terrain;
use vision::{
    CameraSpec, FlatGround, FlowSensor, Profile, RayHit, Surface, Texture, TextureSpec, TrunkPose,
    VisionError,
};

/// The plant's terrain as a `vision` surface (exactly the collision geometry; enum dispatch,
/// so the renderer's per-pixel ray cast is a direct call).
#[derive(Debug, Clone, PartialEq)]
pub enum TerrainSurface {
    /// Flat worlds: the infinite plane z = 0 (ODE's plane geom).
    Flat(FlatGround),
    /// Slope worlds: the profile z(x), constant in y.
    Profile(Profile),
    /// Height maps: the 10 cm grid, its two triangles per cell, z = 0 outside.
    Grid(vision::HeightGrid),
}

impl TerrainSurface {
    /// The surface of `terrain`.
    pub fn new(terrain: &Terrain) -> Result<TerrainSurface, VisionError> {
        if terrain.is_plane() {
            return Ok(TerrainSurface::Flat(FlatGround { z: 0.0 }));
        }
        if let Some(g) = terrain.height_grid() {
            // vision's grid has the same node layout (index iy * nx + ix) and the same split
            // of each cell along the (ix, iy)-(ix+1, iy+1) diagonal as `HeightGrid::mesh`.
            return Ok(TerrainSurface::Grid(vision::HeightGrid::new(
                (g.x0, g.y0),
                g.spacing,
                g.nx,
                g.ny,
                g.heights.clone(),
            )?));
        }
        let points = terrain
            .profile()
            .expect("a terrain that is neither a plane nor a grid has a profile");
        Ok(TerrainSurface::Profile(Profile::new(points)?))
    }
}

impl Surface for TerrainSurface {
    fn height_at(&self, x: f64, y: f64) -> f64 {
        match self {
            TerrainSurface::Flat(s) => s.height_at(x, y),
            TerrainSurface::Profile(s) => s.height_at(x, y),
            TerrainSurface::Grid(s) => s.height_at(x, y),
        }
    }

    fn raycast(&self, origin: [f64; 3], dir: [f64; 3], max_t: f64) -> Option<RayHit> {
        match self {
            TerrainSurface::Flat(s) => s.raycast(origin, dir, max_t),
            TerrainSurface::Profile(s) => s.raycast(origin, dir, max_t),
            TerrainSurface::Grid(s) => s.raycast(origin, dir, max_t),
        }
    }

    fn as_height_grid(&self) -> Option<&vision::HeightGrid> {
        match self {
            TerrainSurface::Grid(g) => Some(g),
            _ => None,
        }
    }

    fn as_flat(&self) -> Option<f64> {
        match self {
            TerrainSurface::Flat(s) => s.as_flat(),
            _ => None,
        }
    }
}

/// Seed of the ground texture for a plant seed: the texture spec's own seed mixed with the
/// plant's, so each episode (seed) sees its own ground pattern and a config can still pick
/// another family of patterns.
pub fn texture_seed(plant_seed: u64, texture_seed: u64) -> u64 {
    splitmix64(plant_seed ^ 0x7465_7874_7572_6521) ^ texture_seed
}

/// Seed of the flow noise for a plant seed (independent of the gyro noise and the texture).
pub fn flow_noise_seed(plant_seed: u64) -> u64 {
    splitmix64(plant_seed ^ 0x666c_6f77_6e6f_6973)
}

/// SplitMix64's finaliser: decorrelates seeds that differ in a few bits.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The camera on a terrain: surface, texture, flow sensor and the frame clock.
#[derive(Debug, Clone)]
pub struct CameraSensor {
    surface: TerrainSurface,
    texture: Texture,
    sensor: FlowSensor,
    /// Index of the next frame to take (frame k is due at `k * period`).
    next_frame: u64,
    /// Time of the last frame taken, if any.
    last_time: Option<f64>,
    /// The latest values, scaled to pixels per period.
    values: Vec<f64>,
}

impl CameraSensor {
    /// A camera of `spec` over `terrain`, with the ground texture of `texture` (its seed used
    /// as given) and the flow noise seeded by `noise_seed`.
    pub fn new(
        terrain: &Terrain,
        spec: CameraSpec,
        texture: TextureSpec,
        noise_seed: u64,
    ) -> Result<CameraSensor, VisionError> {
        let sensor = FlowSensor::new(spec, noise_seed)?;
        let values = vec![0.0; sensor.output_len()];
        Ok(CameraSensor {
            surface: TerrainSurface::new(terrain)?,
            texture: Texture::new(texture)?,
            sensor,
            next_frame: 0,
            last_time: None,
            values,
        })
    }

    /// Time between frames (s of simulated time).
    pub fn period(&self) -> f64 {
        self.sensor.period()
    }

    /// Time at which the next frame is due (s).
    pub fn next_frame_time(&self) -> f64 {
        self.next_frame as f64 * self.period()
    }

    /// Whether a frame is due at simulated time `time` (the first physics step at or after
    /// each multiple of the period takes it).
    #[inline]
    pub fn is_due(&self, time: f64) -> bool {
        time + 1e-9 >= self.next_frame_time()
    }

    /// Renders a frame at `pose` taken at simulated time `time`, updates the flow values and
    /// advances the frame clock past `time`. Errors (the values are left unchanged) when the
    /// camera centre is at or below the ground or the pose is not a rotation.
    pub fn sample(&mut self, time: f64, pose: &TrunkPose) -> Result<&[f64], VisionError> {
        let period = self.sensor.period();
        let raw = self.sensor.sample(&self.surface, &self.texture, pose)?;
        let scale = match self.last_time {
            Some(t0) if time > t0 => period / (time - t0),
            _ => 1.0,
        };
        for (v, r) in self.values.iter_mut().zip(raw) {
            *v = r * scale;
        }
        self.last_time = Some(time);
        // The next multiple of the period strictly after `time` (the 1e-9 matches `is_due`).
        self.next_frame = ((time + 1e-9) / period).floor() as u64 + 1;
        Ok(&self.values)
    }

    /// The latest 2K flow values (pixels per period; zeros until two frames were taken).
    pub fn flow(&self) -> &[f64] {
        &self.values
    }

    /// Number of frames taken.
    pub fn frames(&self) -> u64 {
        self.sensor.frames()
    }

    /// The flow sensor (last image and dense flow, e.g. for `vision::dump::FrameDumper`).
    pub fn sensor(&self) -> &FlowSensor {
        &self.sensor
    }

    /// The terrain as the camera sees it.
    pub fn surface(&self) -> &TerrainSurface {
        &self.surface
    }

    /// The ground texture.
    pub fn texture(&self) -> &Texture {
        &self.texture
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::{self, Geom, TriMesh};
    use crate::sys;
    use crate::terrain::TerrainSpec;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// First hit distance of an ODE ray (unit `dir`) on a ground geom.
    fn ode_ray(ground: sys::dGeomID, is_mesh: bool, o: [f64; 3], d: [f64; 3]) -> Option<f64> {
        let ray = Geom::ray(o, d, 50.0);
        let mut buf = vec![sys::dContact::default(); 16];
        let n = ode::collide(&ray, ground, is_mesh, &mut buf);
        (0..n).map(|k| buf[k].geom.depth).reduce(f64::min)
    }

    fn unit(v: [f64; 3]) -> [f64; 3] {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        [v[0] / n, v[1] / n, v[2] / n]
    }

    /// Random points and rays, a third of them within 5 cm of the height grid's border.
    fn probe(t: &Terrain, r: &mut ChaCha8Rng) -> ([f64; 3], [f64; 3]) {
        let (x, y) = match t.height_grid() {
            Some(g) if r.gen_bool(0.35) => {
                let x1 = g.x0 + (g.nx - 1) as f64 * g.spacing;
                let y1 = g.y0 + (g.ny - 1) as f64 * g.spacing;
                let near = |r: &mut ChaCha8Rng, e: f64| e + r.gen_range(-0.05..0.05);
                match r.gen_range(0..4) {
                    0 => (near(r, g.x0), r.gen_range(g.y0..y1)),
                    1 => (near(r, x1), r.gen_range(g.y0..y1)),
                    2 => (r.gen_range(g.x0..x1), near(r, g.y0)),
                    _ => (r.gen_range(g.x0..x1), near(r, y1)),
                }
            }
            _ => (r.gen_range(-1.0..6.0), r.gen_range(-1.5..1.5)),
        };
        let h = t.height_at(x, y);
        // Camera-like rays: from 7-40 cm above the point they aim near, 10-80 deg down.
        let d = unit([
            r.gen_range(-1.0..1.0),
            r.gen_range(-1.0..1.0),
            -r.gen_range(0.18..5.7),
        ]);
        let up = r.gen_range(0.07..0.4);
        let (ox, oy) = (x - d[0] / -d[2] * up, y - d[1] / -d[2] * up);
        // Never start inside the ground (uphill of the aim point on a slope).
        let oz = (h + up).max(t.height_at(ox, oy) + 0.01);
        ([ox, oy, oz], d)
    }

    #[test]
    fn vision_surface_matches_height_at_and_ode_geometry() {
        ode::ensure_thread();
        let mut r = ChaCha8Rng::seed_from_u64(5);
        for spec in [
            TerrainSpec::Flat,
            TerrainSpec::slope_training(0.5),
            TerrainSpec::heightmap(0.06, 11),
            TerrainSpec::heightmap(0.04, 2),
        ] {
            let t = Terrain::new(&spec).unwrap();
            let s = TerrainSurface::new(&t).unwrap();
            let mesh = t.mesh().map(|(v, i)| TriMesh::new(v, i));
            let plane = t.is_plane().then(Geom::plane_z0);
            let ground = mesh
                .as_ref()
                .map(|m| (m.geom.id, true))
                .or(plane.as_ref().map(|p| (p.id, false)))
                .unwrap();
            let (mut worst_h, mut worst_ray, mut border) = (0.0f64, 0.0f64, 0);
            for _ in 0..3000 {
                // Heights: vision's surface against the plant's own height_at.
                let (x, y) = (r.gen_range(-1.0..6.0), r.gen_range(-1.6..1.6));
                worst_h = worst_h.max((s.height_at(x, y) - t.height_at(x, y)).abs());
                // Rays: vision against ODE's ray on the collision geometry.
                let (o, d) = probe(&t, &mut r);
                let ours = s.raycast(o, d, 50.0).map(|h| h.t);
                let theirs = ode_ray(ground.0, ground.1, o, d);
                let (a, b) = (
                    ours.expect("vision ray hits"),
                    theirs.expect("ODE ray hits"),
                );
                // A hit point must also lie on height_at.
                let p = [o[0] + a * d[0], o[1] + a * d[1], o[2] + a * d[2]];
                assert!(
                    (p[2] - t.height_at(p[0], p[1])).abs() < 1e-9,
                    "{spec:?}: hit {p:?} off the terrain"
                );
                if let Some(g) = t.height_grid() {
                    let x1 = g.x0 + (g.nx - 1) as f64 * g.spacing;
                    let y1 = g.y0 + (g.ny - 1) as f64 * g.spacing;
                    let dist = (p[0] - g.x0)
                        .abs()
                        .min((p[0] - x1).abs())
                        .min((p[1] - g.y0).abs())
                        .min((p[1] - y1).abs());
                    if dist < 0.05 {
                        border += 1;
                    }
                }
                worst_ray = worst_ray.max((a - b).abs());
                // OPCODE works in single precision: ~1e-6 m over metres of ray.
                assert!(
                    (a - b).abs() < 2e-5,
                    "{spec:?}: ray {o:?} {d:?}: vision t = {a}, ODE t = {b}"
                );
            }
            println!(
                "{spec:?}: worst |height| difference {worst_h:.2e} m, worst ray difference \
                 {worst_ray:.2e} m, {border} hits within 5 cm of the grid border"
            );
            assert!(worst_h < 1e-12, "{spec:?}: height difference {worst_h}");
            if t.height_grid().is_some() {
                assert!(border > 500, "too few probes near the border: {border}");
            }
        }
    }

    #[test]
    fn frame_clock_takes_the_first_step_at_or_after_each_period() {
        let t = Terrain::new(&TerrainSpec::Flat).unwrap();
        let mut c =
            CameraSensor::new(&t, CameraSpec::default(), TextureSpec::default(), 0).unwrap();
        let dt = 0.0015;
        let mut taken = Vec::new();
        for k in 0..60 {
            let time = k as f64 * dt;
            if c.is_due(time) {
                let pose = TrunkPose::at([0.35 * time, 0.0, 0.17]);
                c.sample(time, &pose).unwrap();
                taken.push(k);
            }
        }
        // 0, 0.021 (first step >= 0.02), 0.0405, 0.06, 0.081
        assert_eq!(taken, vec![0, 14, 27, 40, 54]);
        assert_eq!(c.frames(), 5);
        // Uniform motion: after period scaling every interval gives the same flow.
        let v = c.flow().to_vec();
        assert!(v[5] > 0.1, "bottom-left part flows down: {v:?}");
    }
}
