//! The trunk camera: its spec (mount, optics, rate, flow settings) and the
//! ray-casting renderer.
//!
//! Camera model: an ideal pinhole with square pixels. Image x runs to the
//! right, image y down, pixel (i, j) covers `[i, i+1] x [j, j+1]` and is
//! sampled at its centre `(i + 0.5, j + 0.5)`; the principal point is the
//! image centre `(W/2, H/2)`. In the trunk frame the unpitched camera looks
//! along +x with image-right = -y and image-down = -z; the mount turns it
//! nose-down by `mount_pitch_deg` about the trunk's y axis and puts its
//! centre at `mount_offset`.

use serde::{Deserialize, Serialize};

use geometry::{Point, Pose, Rotation, Vector};

use crate::error::check_param;
use crate::flow::FlowParams;
use crate::image::Image;
use crate::surface::Surface;
use crate::texture::{approx_log2, BakedTexture, Texture};
use crate::VisionError;

/// Smallest accepted image side: the flow pyramid needs 8 pixels at its
/// coarsest level and each part needs room for a window.
pub const MIN_SIDE: u32 = 16;
/// Largest accepted image side: far beyond what the sensor needs, it catches
/// unit mistakes before they cost seconds per frame.
pub const MAX_SIDE: u32 = 1024;
/// Smallest part side in pixels for the K-part averaging.
pub const MIN_PART_SIDE: u32 = 4;

/// Everything that defines the camera sensor (serializable; every field has
/// a default, so a config may give only the fields it changes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CameraSpec {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Horizontal field of view, degrees (the vertical one follows from the
    /// aspect ratio with square pixels).
    pub hfov_deg: f64,
    /// Camera centre in the trunk frame (x forward, y left, z up), metres.
    pub mount_offset: [f64; 3],
    /// Downward pitch of the optical axis relative to the trunk's x axis,
    /// degrees.
    pub mount_pitch_deg: f64,
    /// Frame rate in simulated time, Hz.
    pub rate_hz: f64,
    /// Number of image parts K (a perfect square: 1, 4, 9, ...) over which
    /// the flow is averaged; the sensor gives 2K values.
    pub parts: u32,
    /// Standard deviation of the Gaussian noise added to each of the 2K
    /// values, pixels per frame.
    pub flow_noise_std: f64,
    /// Weight of the Lambert term in [0, 1]: 0 = albedo only; flat ground
    /// keeps its albedo either way, tilted facets get darker or brighter.
    pub shading: f64,
    /// Rays longer than this (metres) see the sky.
    pub max_range: f64,
    /// Intensity of the sky (a ray that hits nothing).
    pub sky: f32,
    /// Flow estimator settings.
    pub flow: FlowParams,
}

impl Default for CameraSpec {
    fn default() -> Self {
        Self {
            width: 64,
            height: 48,
            hfov_deg: 60.0,
            // Front of a ~0.3 m trunk, a little above its centre.
            mount_offset: [0.15, 0.0, 0.03],
            // With a 47 deg vertical FOV the image spans 12..58 deg below the
            // trunk's horizon: ground from ~0.15 m to ~1 m ahead at the
            // Oncilla's ~0.2 m camera height, never the sky on flat ground.
            mount_pitch_deg: 35.0,
            rate_hz: 50.0,
            parts: 4,
            flow_noise_std: 0.0,
            shading: 0.5,
            max_range: 20.0,
            sky: 0.9,
            flow: FlowParams::default(),
        }
    }
}

impl CameraSpec {
    /// Checks every field; the error names the field and its valid range.
    pub fn validate(&self) -> Result<(), VisionError> {
        let side_ok = |s: u32| (MIN_SIDE..=MAX_SIDE).contains(&s);
        if !side_ok(self.width) || !side_ok(self.height) {
            return Err(VisionError::InvalidResolution {
                width: self.width,
                height: self.height,
                min: MIN_SIDE,
                max: MAX_SIDE,
            });
        }
        parts_side(self.parts, self.width, self.height)?;
        self.validate_mount_and_optics()?;
        self.validate_output()?;
        self.flow.validate()
    }

    /// The field of view and the mount.
    fn validate_mount_and_optics(&self) -> Result<(), VisionError> {
        check_param(
            "hfov_deg",
            self.hfov_deg,
            self.hfov_deg >= 1.0 && self.hfov_deg <= 170.0,
            "a horizontal field of view in 1..=170 degrees (default 60)",
        )?;
        check_param(
            "mount_pitch_deg",
            self.mount_pitch_deg,
            self.mount_pitch_deg.abs() <= 90.0,
            "a downward pitch in -90..=90 degrees (default 35)",
        )?;
        for &c in &self.mount_offset {
            check_param("mount_offset", c, true, "finite coordinates in metres")?;
        }
        Ok(())
    }

    /// Frame rate, noise and what the rendered image looks like.
    fn validate_output(&self) -> Result<(), VisionError> {
        check_param(
            "rate_hz",
            self.rate_hz,
            self.rate_hz > 0.0 && self.rate_hz <= 10_000.0,
            "a frame rate in (0, 10000] Hz (default 50)",
        )?;
        check_param(
            "flow_noise_std",
            self.flow_noise_std,
            self.flow_noise_std >= 0.0,
            "a non-negative standard deviation in pixels per frame (default 0)",
        )?;
        check_param(
            "shading",
            self.shading,
            (0.0..=1.0).contains(&self.shading),
            "a weight in [0, 1] (default 0.5)",
        )?;
        check_param(
            "max_range",
            self.max_range,
            self.max_range > 0.0,
            "a positive distance in metres (default 20)",
        )?;
        check_param(
            "sky",
            f64::from(self.sky),
            (0.0..=1.0).contains(&self.sky),
            "an intensity in [0, 1] (default 0.9)",
        )
    }

    /// Focal length in pixels.
    pub fn focal_px(&self) -> f64 {
        0.5 * f64::from(self.width) / (0.5 * self.hfov_deg.to_radians()).tan()
    }

    /// Time between frames, seconds.
    pub fn period(&self) -> f64 {
        1.0 / self.rate_hz
    }
}

/// n with n * n = K, if K is a valid part count for the image.
pub(crate) fn parts_side(parts: u32, width: u32, height: u32) -> Result<u32, VisionError> {
    let max_side = (width.min(height) / MIN_PART_SIDE).max(1);
    let n = (f64::from(parts)).sqrt().round() as u32;
    if parts == 0 || n * n != parts || n > max_side {
        return Err(VisionError::InvalidParts {
            parts,
            max_side,
            width,
            height,
            min_part: MIN_PART_SIDE,
        });
    }
    Ok(n)
}

/// Direction of the light for the Lambert term (world frame, unit; from
/// above, a little behind and to the left), fixed so that it does not move
/// with the camera.
const LIGHT: Vector = Vector::new(-0.371_390_676, 0.278_543_007, 0.885_831_5);
/// `1 / LIGHT.z`: flat ground gets its plain albedo (a multiply; a division per pixel is
/// not free).
const INV_LIGHT_Z: f64 = 1.0 / LIGHT.data.0[0][2];
/// The normal of horizontal ground.
const UP: Vector = Vector::new(0.0, 0.0, 1.0);

/// A validated camera with its per-pixel ray directions precomputed.
#[derive(Debug, Clone)]
pub struct Camera {
    spec: CameraSpec,
    width: usize,
    height: usize,
    focal: f64,
    /// Mount rotation (camera-to-trunk): a pitch of `mount_pitch_deg` about the trunk's y.
    mount: Rotation,
    /// Unit ray direction of each pixel in the trunk frame.
    rays: Vec<Vector>,
    /// Angular size of each pixel, radians (1/f scaled by the off-axis
    /// cosine), for the texture's footprint filter.
    pixel_angle: Vec<f64>,
}

impl Camera {
    /// Validates `spec` and precomputes the pixel rays.
    pub fn new(spec: CameraSpec) -> Result<Self, VisionError> {
        spec.validate()?;
        let (width, height) = (spec.width as usize, spec.height as usize);
        let focal = spec.focal_px();
        let mount = Rotation::from_axis_angle(&Vector::y_axis(), spec.mount_pitch_deg.to_radians());
        let (cx, cy) = (0.5 * width as f64, 0.5 * height as f64);
        let mut rays = Vec::with_capacity(width * height);
        let mut pixel_angle = Vec::with_capacity(width * height);
        for j in 0..height {
            for i in 0..width {
                let xr = (i as f64 + 0.5 - cx) / focal;
                let yd = (j as f64 + 0.5 - cy) / focal;
                let cam = Vector::new(1.0, -xr, -yd).normalize();
                rays.push(mount * cam);
                pixel_angle.push(cam.x / focal);
            }
        }
        Ok(Self {
            spec,
            width,
            height,
            focal,
            mount,
            rays,
            pixel_angle,
        })
    }

    /// The spec.
    pub fn spec(&self) -> &CameraSpec {
        &self.spec
    }

    /// Image width, pixels.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Image height, pixels.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Focal length, pixels.
    pub fn focal_px(&self) -> f64 {
        self.focal
    }

    /// World position of the camera centre for a trunk pose.
    pub fn center(&self, pose: &Pose) -> Point {
        pose * Point::from(self.spec.mount_offset)
    }

    /// Camera-to-world rotation: columns are the optical axis, image-left
    /// and image-up directions (the camera's own x forward, y left, z up).
    pub fn orientation(&self, pose: &Pose) -> Rotation {
        pose.rotation * self.mount
    }

    /// World ray (origin, unit direction) through the continuous image point
    /// (px, py) (pixel centres at i + 0.5).
    pub fn ray(&self, pose: &Pose, px: f64, py: f64) -> (Point, Vector) {
        let xr = (px - 0.5 * self.width as f64) / self.focal;
        let yd = (py - 0.5 * self.height as f64) / self.focal;
        let d = self.orientation(pose) * Vector::new(1.0, -xr, -yd).normalize();
        (self.center(pose), d)
    }

    /// Image coordinates (x right, y down, continuous) of a world point, or
    /// None if it is behind the camera. The inverse of [`Self::ray`]; used to
    /// compute geometric ground-truth flow.
    pub fn project(&self, pose: &Pose, point: Point) -> Option<[f64; 2]> {
        let rel = point - self.center(pose);
        let c = self.orientation(pose).inverse_transform_vector(&rel);
        if c.x <= 1e-9 {
            return None;
        }
        Some([
            0.5 * self.width as f64 - self.focal * c.y / c.x,
            0.5 * self.height as f64 - self.focal * c.z / c.x,
        ])
    }

    /// The unit world direction of every pixel's ray (row-major) for a
    /// trunk pose; all rays start at [`Self::center`].
    pub fn world_rays(&self, pose: &Pose, out: &mut Vec<Vector>) {
        out.clear();
        out.extend(self.rays.iter().map(|r| pose.rotation * r));
    }

    /// Renders the terrain seen from `pose`; errors if the pose is invalid or
    /// the camera centre is at or below the ground.
    pub fn render<S: Surface + ?Sized>(
        &self,
        surface: &S,
        texture: &Texture,
        pose: &Pose,
    ) -> Result<Image, VisionError> {
        let mut img = Image::new(self.width, self.height);
        self.render_into(surface, texture, pose, &mut img)?;
        Ok(img)
    }

    /// As [`Self::render`], into an existing image of the camera's size (no
    /// allocation once warm: the world rays and the rasterizer's buffers are
    /// kept per thread). A horizontal plane ([`Surface::as_flat`]) is
    /// intersected with each pixel ray directly, a [`geometry::HeightGrid`]
    /// without walls ([`Surface::as_height_grid`]) is rasterized, everything
    /// else is ray cast per pixel ([`Surface::raycast`]); the texture is read
    /// from its baked pyramid ([`Texture::baked`]).
    pub fn render_into<S: Surface + ?Sized>(
        &self,
        surface: &S,
        texture: &Texture,
        pose: &Pose,
        out: &mut Image,
    ) -> Result<(), VisionError> {
        validate_pose(pose)?;
        out.check_same_size(self.width, self.height)?;
        let origin = self.center(pose);
        let ground = surface.height_at(origin.x, origin.y);
        if origin.z <= ground {
            return Err(VisionError::CameraBelowTerrain {
                x: origin.x,
                y: origin.y,
                camera_z: origin.z,
                ground_z: ground,
            });
        }
        let mut baked = texture.baked();
        if let Some(z0) = surface.as_flat() {
            self.render_plane(z0, origin, pose, &mut baked, out);
            return Ok(());
        }
        SCRATCH.with(|cell| {
            let mut scratch = cell.borrow_mut();
            let RenderScratch { rays, raster } = &mut *scratch;
            self.world_rays(pose, rays);
            let rastered = surface.as_height_grid().is_some_and(|g| {
                let (w, h) = (self.width as f64, self.height as f64);
                let corners =
                    [(0.0, 0.0), (w, 0.0), (0.0, h), (w, h)].map(|(x, y)| self.ray(pose, x, y).1);
                let view = crate::raster::View {
                    origin,
                    orientation: self.orientation(pose),
                    focal: self.focal,
                    width: self.width,
                    height: self.height,
                    max_range: self.spec.max_range,
                };
                crate::raster::grid_hits(g, &view, rays, &corners, raster)
            });
            if rastered {
                self.shade_rasterized(origin, rays, raster, &mut baked, out);
            } else {
                self.render_raycast(surface, origin, rays, &mut baked, out);
            }
        });
        Ok(())
    }

    /// A horizontal plane: each pixel ray is intersected with it directly (the hit a ray cast
    /// would give; the camera is above the plane, checked by the caller), and its normal is
    /// up, so the Lambert term is the same for every pixel.
    fn render_plane(
        &self,
        z0: f64,
        origin: Point,
        pose: &Pose,
        baked: &mut BakedTexture<'_>,
        out: &mut Image,
    ) {
        let shade_flat = lambert_shade(self.spec.shading, UP);
        let (max_t, sky) = (self.spec.max_range, self.spec.sky);
        let dz = z0 - origin.z;
        let rot = &pose.rotation;
        for ((px, r), &ang) in out.data.iter_mut().zip(&self.rays).zip(&self.pixel_angle) {
            let d = rot * r;
            *px = sky;
            if d.z < 0.0 {
                let t = dz / d.z;
                if t <= max_t {
                    let cos_inc = (-d.z).max(0.05);
                    let log2_fp = approx_log2(t * ang) - 0.5 * approx_log2(cos_inc);
                    let p = origin + d * t;
                    let albedo = baked.albedo_log2(p.x, p.y, log2_fp);
                    *px = (albedo * shade_flat).clamp(0.0, 1.0);
                }
            }
        }
    }

    /// Shades the rasterizer's hits ([`crate::raster::grid_hits`]). Neighbouring pixels mostly
    /// see the same triangle: its shading is computed once per run of pixels, from the normal
    /// the rasterizer keeps per triangle (no integer division or square root per run).
    fn shade_rasterized(
        &self,
        origin: Point,
        rays: &[Vector],
        raster: &crate::raster::RasterScratch,
        baked: &mut BakedTexture<'_>,
        out: &mut Image,
    ) {
        let (k, max_t, sky) = (self.spec.shading, self.spec.max_range, self.spec.sky);
        let (mut last_id, mut normal, mut shade) = (u32::MAX, UP, 1.0f32);
        let shade_up = lambert_shade(k, UP);
        let n = out.data.len();
        let pixels = out
            .data
            .iter_mut()
            .zip(&rays[..n])
            .zip(&self.pixel_angle[..n]);
        for (((px, &d), &ang), (&t, &id)) in pixels.zip(raster.t[..n].iter().zip(&raster.tri[..n]))
        {
            *px = if t <= max_t {
                if id != last_id {
                    normal = raster.normals[id as usize];
                    shade = lambert_shade(k, normal);
                    last_id = id;
                }
                shade_pixel(baked, origin, shade, t, normal, d, ang)
            } else {
                // No triangle (or one beyond range): the plane z = 0 around the grid, or the
                // sky. A descending ray that misses every triangle cannot meet z = 0 inside
                // the grid (its nodes are at or above 0), one whose triangle hit is beyond
                // range reaches z = 0 even later, and a rising one (only if the camera is
                // above every node, see `grid_hits`) meets nothing: what the ray caster would
                // find.
                let t = -origin.z / d.z;
                if d.z < 0.0 && t <= max_t {
                    shade_pixel(baked, origin, shade_up, t, UP, d, ang)
                } else {
                    sky
                }
            };
        }
    }

    /// One [`Surface::raycast`] per pixel.
    fn render_raycast<S: Surface + ?Sized>(
        &self,
        surface: &S,
        origin: Point,
        rays: &[Vector],
        baked: &mut BakedTexture<'_>,
        out: &mut Image,
    ) {
        let (k, max_t, sky) = (self.spec.shading, self.spec.max_range, self.spec.sky);
        for ((px, d), &ang) in out.data.iter_mut().zip(rays.iter()).zip(&self.pixel_angle) {
            *px = match surface.raycast(origin, *d, max_t) {
                None => sky,
                Some(hit) => shade_pixel(
                    baked,
                    origin,
                    lambert_shade(k, hit.normal),
                    hit.t,
                    hit.normal,
                    *d,
                    ang,
                ),
            };
        }
    }
}

/// Checks that a trunk pose is finite and its rotation orthonormal (to 1e-6), so that a
/// broken simulation state is reported rather than rendered.
pub fn validate_pose(pose: &Pose) -> Result<(), VisionError> {
    let r = pose.rotation.matrix();
    let all = pose
        .translation
        .vector
        .iter()
        .chain(r.iter())
        .all(|v| v.is_finite());
    if !all {
        return Err(VisionError::InvalidPose {
            reason: format!("non-finite entry in {pose:?}"),
        });
    }
    for i in 0..3 {
        for j in 0..3 {
            let col_dot = r.column(i).dot(&r.column(j));
            let want = if i == j { 1.0 } else { 0.0 };
            if (col_dot - want).abs() > 1e-6 {
                return Err(VisionError::InvalidPose {
                    reason: format!(
                        "rotation is not orthonormal (R^T R [{i}][{j}] = {col_dot:.3e}); \
                         pass the body-to-world rotation matrix"
                    ),
                });
            }
        }
    }
    Ok(())
}

/// Lambert shading factor of weight `k` for a unit surface normal: 1 on flat ground.
#[inline(always)]
fn lambert_shade(k: f64, normal: Vector) -> f32 {
    let lambert = normal.dot(&LIGHT).max(0.0) * INV_LIGHT_Z;
    ((1.0 - k) + k * lambert) as f32
}

/// Intensity of a pixel whose ray (unit `d`, angular size `ang`) hits the ground at
/// parameter `t` with unit `normal` of Lambert factor `shade` ([`lambert_shade`]):
/// band-limited albedo times the shading. Inlined into the pixel loops (a call per pixel
/// costs more than its body).
#[inline(always)]
fn shade_pixel(
    baked: &mut BakedTexture<'_>,
    origin: Point,
    shade: f32,
    t: f64,
    normal: Vector,
    d: Vector,
    ang: f64,
) -> f32 {
    let cos_inc = (-normal.dot(&d)).max(0.05);
    // The pixel's footprint is the geometric mean of its extent across and along the viewing
    // direction, t * ang / sqrt(cos_inc); the texture only needs its log2 (to pick mip
    // levels), taken without the square root and the division.
    let log2_fp = approx_log2(t * ang) - 0.5 * approx_log2(cos_inc);
    let p = origin + d * t;
    let albedo = baked.albedo_log2(p.x, p.y, log2_fp);
    (albedo * shade).clamp(0.0, 1.0)
}

/// Per-thread buffers of [`Camera::render_into`] (world rays, the rasterizer's z-buffer),
/// kept between frames so that rendering does not allocate.
#[derive(Debug, Default)]
struct RenderScratch {
    rays: Vec<Vector>,
    raster: crate::raster::RasterScratch,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<RenderScratch> = std::cell::RefCell::new(RenderScratch::default());
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::TextureSpec;
    use geometry::{pose_from_roll_pitch_yaw, Plane};

    fn at(x: f64, y: f64, z: f64) -> Pose {
        Pose::translation(x, y, z)
    }

    fn posed(p: [f64; 3], roll: f64, pitch: f64, yaw: f64) -> Pose {
        pose_from_roll_pitch_yaw(&Point::from(p), &Vector::new(roll, pitch, yaw))
    }

    #[test]
    fn default_spec_is_valid_and_round_trips_ray_project() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let pose = posed([0.3, -0.1, 0.17], 0.05, -0.04, 0.3);
        for &(px, py) in &[(0.5, 0.5), (32.0, 24.0), (63.5, 47.5), (10.2, 40.7)] {
            let (o, d) = cam.ray(&pose, px, py);
            let q = cam.project(&pose, o + d * 0.7).unwrap();
            assert!((q[0] - px).abs() < 1e-9 && (q[1] - py).abs() < 1e-9);
        }
    }

    #[test]
    fn default_camera_sees_ground_from_about_15cm_to_1m() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let pose = at(0.0, 0.0, 0.17);
        let g = Plane::default();
        let dist = |py: f64| {
            let (o, d) = cam.ray(&pose, 32.0, py);
            g.raycast(o, d, 100.0).unwrap().point.x
        };
        let (near, far) = (dist(48.0), dist(0.0));
        assert!(near > 0.2 && near < 0.35, "near edge {near}");
        assert!(far > 0.9 && far < 1.3, "far edge {far}");
        let img = cam
            .render(&g, &Texture::new(TextureSpec::default()).unwrap(), &pose)
            .unwrap();
        assert!(
            img.data.iter().all(|&v| v != cam.spec().sky),
            "no sky on flat ground"
        );
    }

    #[test]
    fn bad_specs_give_clear_errors() {
        let with = |f: &dyn Fn(&mut CameraSpec)| {
            let mut s = CameraSpec::default();
            f(&mut s);
            Camera::new(s).unwrap_err()
        };
        assert!(matches!(
            with(&|s| s.width = 0),
            VisionError::InvalidResolution { .. }
        ));
        assert!(matches!(
            with(&|s| s.height = 100_000),
            VisionError::InvalidResolution { .. }
        ));
        for k in [0, 2, 3, 5, 8, 169] {
            let e = with(&|s| s.parts = k);
            assert!(
                matches!(e, VisionError::InvalidParts { .. }),
                "K = {k}: {e}"
            );
            assert!(e.to_string().contains("perfect square"));
        }
        for k in [1, 4, 9, 16] {
            let s = CameraSpec {
                parts: k,
                ..CameraSpec::default()
            };
            assert!(Camera::new(s).is_ok(), "K = {k}");
        }
        assert!(matches!(
            with(&|s| s.hfov_deg = f64::NAN),
            VisionError::InvalidParameter {
                field: "hfov_deg",
                ..
            }
        ));
        assert!(matches!(
            with(&|s| s.flow_noise_std = -1.0),
            VisionError::InvalidParameter { .. }
        ));
        assert!(matches!(
            with(&|s| s.rate_hz = 0.0),
            VisionError::InvalidParameter { .. }
        ));
    }

    /// A surface seen only through `raycast` (no plane or grid shortcut).
    struct RaycastOnly<'a>(&'a dyn Surface);

    impl Surface for RaycastOnly<'_> {
        fn height_at(&self, x: f64, y: f64) -> f64 {
            self.0.height_at(x, y)
        }
        fn raycast(&self, origin: Point, dir: Vector, max_t: f64) -> Option<crate::RayHit> {
            self.0.raycast(origin, dir, max_t)
        }
    }

    #[test]
    fn plane_and_raster_shortcuts_render_what_ray_casting_renders() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let tex = Texture::new(TextureSpec::default()).unwrap();
        let flat = Plane::default();
        let grid = crate::demo::plant_like_height_grid(0.06, 3).unwrap();
        assert!(grid.has_flat_border());
        let walk = crate::demo::WalkingPath::default();
        let (mut worst, mut sky_frames) = (0.0f32, 0);
        for i in 0..40 {
            // Walking poses, and some pitched up so that the top of the image sees the sky,
            // yawed, or near the grid's edge (the plane around it in view).
            let mut pose = walk.pose(i as f64 * 0.05);
            if i % 4 == 1 {
                pose = posed(pose.translation.vector.into(), 0.1, -0.45, 0.3);
            } else if i % 4 == 2 {
                pose = posed([3.5, 0.6, 0.2], -0.1, 0.1, 1.2);
            }
            let a = cam.render(&flat, &tex, &pose).unwrap();
            let b = cam.render(&RaycastOnly(&flat), &tex, &pose).unwrap();
            assert_eq!(a.data, b.data, "flat pose {i}");
            let a = cam.render(&grid, &tex, &pose).unwrap();
            let b = cam.render(&RaycastOnly(&grid), &tex, &pose).unwrap();
            for (p, q) in a.data.iter().zip(&b.data) {
                worst = worst.max((p - q).abs());
            }
            sky_frames += usize::from(a.data.contains(&cam.spec().sky));
        }
        assert!(sky_frames >= 5, "{sky_frames} frames see the sky");
        // The rasterizer's hits are the ray caster's up to rounding.
        assert!(worst < 1e-5, "worst pixel difference {worst}");
    }

    #[test]
    fn camera_below_terrain_is_an_error() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let tex = Texture::new(TextureSpec::default()).unwrap();
        let g = Plane { z: 0.5 };
        let e = cam.render(&g, &tex, &at(0.0, 0.0, 0.2)).unwrap_err();
        assert!(matches!(e, VisionError::CameraBelowTerrain { .. }));
        assert!(e.to_string().contains("below the terrain"));
    }
}
