//! The trunk camera as a plant sensor (paper Section II-C): the `vision` crate renders the
//! plant's own terrain from the trunk pose and turns consecutive frames into 2K optical-flow
//! values.
//!
//! - The camera images the plant's [`Terrain::ground`] itself (a `geometry` [`Ground`], which
//!   `vision` ray casts and rasterizes): the very surface the collision geometry is built from.
//!   `tests` below check that ODE's trimesh holds the camera's triangles, and ODE rays against
//!   the camera's ray casts.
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
use geometry::{Ground, Pose};
use vision::{CameraSpec, FlowSensor, Texture, TextureSpec, VisionError};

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
    surface: Ground,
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
            surface: terrain.ground().clone(),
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
    pub fn sample(&mut self, time: f64, pose: &Pose) -> Result<&[f64], VisionError> {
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
    pub fn surface(&self) -> &Ground {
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
    use crate::ode::{self, ContactBuffer, Geom, TriMesh};
    use crate::terrain::TerrainSpec;
    use geometry::ground::triangle_height;
    use geometry::{Point, Vector};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use vision::Surface;

    /// The trimesh ODE collides with holds the camera's triangles: read back from ODE
    /// (`dGeomTriMeshGetTriangle`), a height map's cells are the grid's triangles, in order,
    /// rounded to single precision (OPCODE's); and at random points (a third near the grid's
    /// border) the height through the triangles handed to ODE is the height the camera's
    /// surface gives, to 1e-12.
    #[test]
    fn ode_trimesh_holds_the_cameras_triangles() {
        let mut r = ChaCha8Rng::seed_from_u64(8);
        for spec in [
            TerrainSpec::heightmap(0.06, 11),
            TerrainSpec::heightmap(0.04, 2),
            TerrainSpec::slope_training(0.5),
        ] {
            let t = Terrain::new(&spec).unwrap();
            let camera =
                CameraSensor::new(&t, CameraSpec::default(), TextureSpec::default(), 0).unwrap();
            let mesh = TriMesh::new(t.collision_mesh().unwrap());
            let (reported, given) = (mesh.triangles(), mesh.given_triangles());
            assert_eq!(reported.len(), given.len());
            let single = |p: &Point| p.map(|c| c as f32 as f64);
            if let Some(g) = t.height_grid() {
                let cells = (g.nx() - 1) * (g.ny() - 1);
                for (i, tri) in reported[..2 * cells].iter().enumerate() {
                    let (cell, k) = (i / 2, i % 2);
                    let (ix, iy) = (cell % (g.nx() - 1), cell / (g.nx() - 1));
                    let camera_tri = g.triangle(ix, iy, k);
                    assert_eq!(
                        *tri,
                        camera_tri.map(|p| single(&p)),
                        "{spec:?}: cell ({ix}, {iy}) triangle {k}"
                    );
                    assert_eq!(given[i], camera_tri);
                }
            }
            for (a, b) in reported.iter().zip(&given) {
                assert_eq!(
                    *a,
                    b.map(|p| single(&p)),
                    "ODE reports the triangles it was given"
                );
            }
            let mut worst = 0.0f64;
            for _ in 0..2000 {
                let (x, y) = probe_point(&t, &mut r);
                let through_ode = given
                    .iter()
                    .find_map(|tri| triangle_height(tri, x, y))
                    .expect("the mesh covers the course");
                worst = worst.max((through_ode - camera.surface().height_at(x, y)).abs());
            }
            assert!(worst < 1e-12, "{spec:?}: heights differ by {worst:e}");
        }
    }

    /// A point of the course, a third of them within 5 cm of a height grid's border.
    fn probe_point(t: &Terrain, r: &mut ChaCha8Rng) -> (f64, f64) {
        match t.height_grid() {
            Some(g) if r.gen_bool(0.35) => {
                let (x0, y0, x1, y1) = (g.origin().0, g.origin().1, g.x_max(), g.y_max());
                let near = |r: &mut ChaCha8Rng, e: f64| e + r.gen_range(-0.05..0.05);
                match r.gen_range(0..4) {
                    0 => (near(r, x0), r.gen_range(y0..y1)),
                    1 => (near(r, x1), r.gen_range(y0..y1)),
                    2 => (r.gen_range(x0..x1), near(r, y0)),
                    _ => (r.gen_range(x0..x1), near(r, y1)),
                }
            }
            _ => (r.gen_range(-1.0..6.0), r.gen_range(-1.5..1.5)),
        }
    }

    /// A camera-like ray near a probe point: from 7-40 cm above the point it aims at, 10-80
    /// deg down, never starting inside the ground.
    fn probe_ray(t: &Terrain, r: &mut ChaCha8Rng) -> (Point, Vector) {
        let (x, y) = probe_point(t, r);
        let d = Vector::new(
            r.gen_range(-1.0..1.0),
            r.gen_range(-1.0..1.0),
            -r.gen_range(0.18..5.7),
        )
        .normalize();
        let up = r.gen_range(0.07..0.4);
        let (ox, oy) = (x - d.x / -d.z * up, y - d.y / -d.z * up);
        let oz = (t.height_at(x, y) + up).max(t.height_at(ox, oy) + 0.01);
        (Point::new(ox, oy, oz), d)
    }

    /// First hit distance of an ODE ray (unit `dir`) on a ground geom.
    fn ode_ray(ground: &Geom, o: Point, d: Vector) -> Option<f64> {
        let ray = Geom::ray(o, d, 50.0);
        let mut buf = ContactBuffer::new(16);
        let n = buf.collide(&ray, ground);
        (0..n).map(|k| buf.depth(k)).reduce(f64::min)
    }

    /// The camera's ray casts against ODE's rays on the collision geometry (plane or
    /// trimesh), on every kind of world.
    #[test]
    fn camera_rays_meet_the_ground_where_ode_rays_do() {
        ode::ensure_thread();
        let mut r = ChaCha8Rng::seed_from_u64(5);
        for spec in [
            TerrainSpec::Flat,
            TerrainSpec::slope_training(0.5),
            TerrainSpec::heightmap(0.06, 11),
        ] {
            let t = Terrain::new(&spec).unwrap();
            let surface = t.ground();
            let mesh = t.collision_mesh().map(TriMesh::new);
            let plane = t.is_plane().then(Geom::plane_z0);
            let ground = match (&mesh, &plane) {
                (Some(m), _) => &m.geom,
                (None, Some(p)) => p,
                (None, None) => unreachable!("every world has a mesh or a plane"),
            };
            let mut worst = 0.0f64;
            for _ in 0..3000 {
                let (o, d) = probe_ray(&t, &mut r);
                let ours = surface.raycast(o, d, 50.0).expect("camera ray hits").t;
                let theirs = ode_ray(ground, o, d).expect("ODE ray hits");
                let p = o + d * ours;
                assert!(
                    (p.z - t.height_at(p.x, p.y)).abs() < 1e-9,
                    "{spec:?}: hit {p:?} off the terrain"
                );
                worst = worst.max((ours - theirs).abs());
            }
            // OPCODE (ODE's trimesh collider) works in single precision: ~1e-6 m over metres.
            assert!(worst < 2e-5, "{spec:?}: rays differ by {worst:e} m");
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
                let pose = Pose::translation(0.35 * time, 0.0, 0.17);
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
