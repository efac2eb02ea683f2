//! First hits of all pixel rays on a [`HeightGrid`] by rasterizing its triangles.
//!
//! Ray casting a height grid costs a 2D-DDA walk and triangle tests per pixel (~460
//! instructions a ray on the paper's 10 cm grids). The camera sees only the ~200 cells in
//! front of it, each covering a dozen pixels, so it is several times cheaper to project those
//! cells' triangles into the image once and, for every pixel centre inside a triangle, intersect
//! the pixel's ray with that triangle's plane, keeping the nearest: a z-buffer. The result is
//! the ray caster's, exactly (up to rounding): a pixel ray passes through a triangle if and
//! only if the pixel centre lies in its projection (all its vertices in front of the camera),
//! and the first hit is the nearest of those.
//!
//! Conditions (otherwise [`grid_hits`] returns `false` and the caller casts rays):
//! - the grid has no walls ([`HeightGrid::has_flat_border`]): outside it is the plane z = 0,
//!   and every pixel whose ray misses all triangles is ray cast (the plane, the sky);
//! - all four image-corner rays point down, so the visible ground is bounded by their hits
//!   on z = 0 and on the highest node;
//! - no triangle in that region straddles the camera's image plane (it would need clipping;
//!   such a triangle lies right under the camera, outside the usual view).
//!
//! Why a descending ray that hits a triangle cannot hit the outer plane z = 0 first: after
//! reaching z = 0 it stays below 0, and every node is at or above 0.

use crate::pose::{add_scaled, dot, mat_t_vec, sub, Mat3, Vec3};
use crate::surface::HeightGrid;

/// Per-frame buffers of the rasterizer, kept between frames (no allocation once warm).
#[derive(Debug, Default)]
pub(crate) struct RasterScratch {
    /// Nearest hit parameter per pixel (infinity: no triangle).
    pub t: Vec<f64>,
    /// Triangle of that hit: `2 * (iy * (nx - 1) + ix) + k`.
    pub tri: Vec<u32>,
    /// Projected node positions (pixel x, pixel y) and whether the node is in front.
    nodes: Vec<(f64, f64, bool)>,
}

/// Nodes closer to the image plane than this (metres along the optical axis) count as not in
/// front: their projection would be numerically wild.
const NEAR: f64 = 1e-4;

/// Fills `scratch.t` / `scratch.tri` with the nearest triangle hit of every pixel ray, or
/// returns `false` if the frame must be ray cast (see the module doc).
///
/// `cam` is the camera-to-world rotation (columns: optical axis, image left, image up),
/// `origin` the camera centre, `rays` the unit world ray of every pixel (row-major).
#[allow(clippy::too_many_arguments)]
pub(crate) fn grid_hits(
    grid: &HeightGrid,
    origin: Vec3,
    cam: &Mat3,
    focal: f64,
    width: usize,
    height: usize,
    rays: &[Vec3],
    corner_rays: &[Vec3; 4],
    scratch: &mut RasterScratch,
) -> bool {
    if !grid.has_flat_border() || corner_rays.iter().any(|d| d[2] >= -1e-9) {
        return false;
    }
    // The visible ground between z = 0 and the highest node: the hull of the camera centre
    // (if it is inside that slab) and the corner rays' hits on both planes.
    let z_top = grid.max_height();
    let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) = if origin[2] <= z_top {
        (origin[0], origin[0], origin[1], origin[1])
    } else {
        (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        )
    };
    for d in corner_rays {
        for z in [0.0, z_top] {
            let t = (z - origin[2]) / d[2];
            if t > 0.0 {
                let p = add_scaled(origin, t, *d);
                (x_lo, x_hi) = (x_lo.min(p[0]), x_hi.max(p[0]));
                (y_lo, y_hi) = (y_lo.min(p[1]), y_hi.max(p[1]));
            }
        }
    }
    let (gx0, gy0) = grid.origin();
    let (s, nx, ny) = (grid.spacing(), grid.nx(), grid.ny());
    let cell_range = |lo: f64, hi: f64, g0: f64, n: usize| -> Option<(usize, usize)> {
        let (a, b) = ((lo - g0) / s, (hi - g0) / s);
        if b < 0.0 || a > (n - 1) as f64 {
            return None;
        }
        let first = a.max(0.0) as usize;
        let last = (b.max(0.0) as usize).min(n - 2);
        Some((first.min(n - 2), last))
    };
    let n_pix = width * height;
    scratch.t.clear();
    scratch.t.resize(n_pix, f64::INFINITY);
    scratch.tri.clear();
    scratch.tri.resize(n_pix, u32::MAX);
    let (Some((ix0, ix1)), Some((iy0, iy1))) = (
        cell_range(x_lo, x_hi, gx0, nx),
        cell_range(y_lo, y_hi, gy0, ny),
    ) else {
        // The grid is out of view: every pixel is ray cast (plane or sky).
        return true;
    };
    // Project the nodes of the cell range once.
    let (cnx, cny) = (ix1 - ix0 + 2, iy1 - iy0 + 2);
    scratch.nodes.clear();
    let (cx, cy) = (0.5 * width as f64, 0.5 * height as f64);
    for iy in iy0..iy0 + cny {
        for ix in ix0..ix0 + cnx {
            let p = [gx0 + ix as f64 * s, gy0 + iy as f64 * s, grid.h(ix, iy)];
            let c = mat_t_vec(cam, sub(p, origin));
            if c[0] > NEAR {
                scratch
                    .nodes
                    .push((cx - focal * c[1] / c[0], cy - focal * c[2] / c[0], true));
            } else {
                scratch.nodes.push((0.0, 0.0, false));
            }
        }
    }
    let RasterScratch {
        t: best,
        tri,
        nodes,
    } = scratch;
    for iy in iy0..=iy1 {
        for ix in ix0..=ix1 {
            let node = |dx: usize, dy: usize| nodes[(iy - iy0 + dy) * cnx + (ix - ix0 + dx)];
            let (n00, n10, n01, n11) = (node(0, 0), node(1, 0), node(0, 1), node(1, 1));
            let world = |dx: usize, dy: usize| {
                [
                    gx0 + (ix + dx) as f64 * s,
                    gy0 + (iy + dy) as f64 * s,
                    grid.h(ix + dx, iy + dy),
                ]
            };
            // The two triangles as in the ray caster: (00, 10, 11) and (00, 11, 01).
            for (k, verts, offs) in [
                (0usize, [n00, n10, n11], [(0, 0), (1, 0), (1, 1)]),
                (1, [n00, n11, n01], [(0, 0), (1, 1), (0, 1)]),
            ] {
                let front = verts.iter().filter(|v| v.2).count();
                if front == 0 {
                    continue; // entirely behind the camera: no pixel ray reaches it
                }
                if front < 3 {
                    return false; // straddles the image plane: needs clipping
                }
                let v2 = [
                    (verts[0].0, verts[0].1),
                    (verts[1].0, verts[1].1),
                    (verts[2].0, verts[2].1),
                ];
                // Most triangles of the range project outside the image: reject them before
                // any 3D work.
                let Some(tri2d) = Triangle2d::new(v2, width, height) else {
                    continue;
                };
                let id = (2 * ((iy * (nx - 1)) + ix) + k) as u32;
                let p: [Vec3; 3] = std::array::from_fn(|v| world(offs[v].0, offs[v].1));
                let normal = crate::pose::cross(sub(p[1], p[0]), sub(p[2], p[0]));
                let plane_d = dot(normal, sub(p[0], origin));
                tri2d.for_each_pixel(width, |pix| {
                    let denom = dot(normal, rays[pix]);
                    if denom == 0.0 {
                        return;
                    }
                    let t = plane_d / denom;
                    if t > 0.0 && t < best[pix] {
                        best[pix] = t;
                        tri[pix] = id;
                    }
                });
            }
        }
    }
    true
}

/// A projected triangle clipped to the image: its edge functions (positive inside) and the
/// range of pixel centres its bounding box covers.
struct Triangle2d {
    /// Edge k's function at pixel centre (i + 0.5, j + 0.5) is `a[k] i + b[k] j + c[k]`.
    a: [f64; 3],
    b: [f64; 3],
    c: [f64; 3],
    /// Tolerance: a pixel counts as inside if every edge function is >= -tol, so that
    /// shared edges leave no cracks (relative 1e-9 of the doubled area).
    tol: f64,
    i0: usize,
    i1: usize,
    j0: usize,
    j1: usize,
}

impl Triangle2d {
    /// None if the triangle is edge-on (only grazing rays meet it, and its neighbours own
    /// those) or covers no pixel centre.
    fn new(v: [(f64, f64); 3], width: usize, height: usize) -> Option<Self> {
        let area = (v[1].0 - v[0].0) * (v[2].1 - v[0].1) - (v[1].1 - v[0].1) * (v[2].0 - v[0].0);
        if area == 0.0 || !area.is_finite() {
            return None;
        }
        let (xmin, xmax) = (
            v[0].0.min(v[1].0).min(v[2].0),
            v[0].0.max(v[1].0).max(v[2].0),
        );
        let (ymin, ymax) = (
            v[0].1.min(v[1].1).min(v[2].1),
            v[0].1.max(v[1].1).max(v[2].1),
        );
        // Pixel centres i + 0.5 within [min, max] (a hair wider for the tolerance).
        let first = |lo: f64| (lo - 0.5 - 1e-6).ceil().max(0.0);
        let last = |hi: f64, n: usize| (hi - 0.5 + 1e-6).floor().min(n as f64 - 1.0);
        let (i0, i1) = (first(xmin), last(xmax, width));
        let (j0, j1) = (first(ymin), last(ymax, height));
        if i0 > i1 || j0 > j1 {
            return None;
        }
        let sign = area.signum();
        let (mut a, mut b, mut c) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        for k in 0..3 {
            // Edge from v[k+1] to v[k+2] (opposite vertex k):
            // (q - p) x (P - p) = (qx - px)(Py - py) - (qy - py)(Px - px), with P at the
            // pixel centre (i + 0.5, j + 0.5).
            let (p, q) = (v[(k + 1) % 3], v[(k + 2) % 3]);
            let (ex, ey) = (q.0 - p.0, q.1 - p.1);
            a[k] = -sign * ey;
            b[k] = sign * ex;
            c[k] = sign * (ex * (0.5 - p.1) - ey * (0.5 - p.0));
        }
        Some(Self {
            a,
            b,
            c,
            tol: 1e-9 * area.abs(),
            i0: i0 as usize,
            i1: i1 as usize,
            j0: j0 as usize,
            j1: j1 as usize,
        })
    }

    /// Calls `visit(pixel index)` for every pixel whose centre lies in the triangle.
    fn for_each_pixel(&self, width: usize, mut visit: impl FnMut(usize)) {
        let (a, b, c, tol) = (self.a, self.b, self.c, -self.tol);
        for j in self.j0..=self.j1 {
            let (jf, i0f) = (j as f64, self.i0 as f64);
            let mut e: [f64; 3] = std::array::from_fn(|k| a[k] * i0f + b[k] * jf + c[k]);
            for i in self.i0..=self.i1 {
                if e[0] >= tol && e[1] >= tol && e[2] >= tol {
                    visit(j * width + i);
                }
                for k in 0..3 {
                    e[k] += a[k];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Camera, CameraSpec};
    use crate::pose::TrunkPose;
    use crate::surface::Surface;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A 5 m x 2 m, 10 cm grid like the plant's: random heights, border nodes at 0.
    fn plant_like_grid(h_max: f64, seed: u64) -> HeightGrid {
        let (nx, ny) = (51, 21);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let heights = (0..nx * ny)
            .map(|i| {
                let (ix, iy) = (i % nx, i / nx);
                let r: f64 = rng.gen();
                let border = ix == 0 || iy == 0 || ix == nx - 1 || iy == ny - 1;
                if border {
                    0.0
                } else {
                    r * h_max
                }
            })
            .collect();
        HeightGrid::new((-0.5, -1.0), 0.1, nx, ny, heights).unwrap()
    }

    #[test]
    fn rasterized_hits_are_the_ray_casters_hits() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let grid = plant_like_grid(0.06, 4);
        assert!(grid.has_flat_border());
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut scratch = RasterScratch::default();
        let (mut frames, mut hits, mut fallbacks, mut worst) = (0, 0usize, 0usize, 0.0f64);
        for k in 0..300 {
            // Walking poses over the grid, some near or beyond its border (x up to 4.8 m,
            // y up to +-1.1 m), trunk bobbing, pitching, rolling and turning.
            let pose = TrunkPose::from_rpy(
                [
                    rng.gen_range(-0.3..4.8),
                    rng.gen_range(-1.1..1.1),
                    rng.gen_range(0.12..0.3),
                ],
                rng.gen_range(-0.3..0.3),
                rng.gen_range(-0.3..0.4),
                rng.gen_range(-3.2..3.2),
            );
            let o = cam.center(&pose);
            if o[2] <= grid.height_at(o[0], o[1]) {
                continue;
            }
            let mut rays = Vec::new();
            cam.world_rays(&pose, &mut rays);
            let (w, h) = (cam.width() as f64, cam.height() as f64);
            let corners =
                [(0.0, 0.0), (w, 0.0), (0.0, h), (w, h)].map(|(x, y)| cam.ray(&pose, x, y).1);
            let ok = grid_hits(
                &grid,
                o,
                &cam.orientation(&pose),
                cam.focal_px(),
                cam.width(),
                cam.height(),
                &rays,
                &corners,
                &mut scratch,
            );
            if !ok {
                continue;
            }
            frames += 1;
            for (i, d) in rays.iter().enumerate() {
                let cast = grid.raycast(o, *d, 20.0);
                let t = scratch.t[i];
                if t.is_finite() {
                    let c = cast
                        .unwrap_or_else(|| panic!("pose {k} pixel {i}: raster hit, ray missed"));
                    worst = worst.max((c.t - t).abs());
                    assert!(
                        (c.t - t).abs() < 1e-9,
                        "pose {k} pixel {i}: t {t} vs {}",
                        c.t
                    );
                    let id = scratch.tri[i] as usize;
                    let n = grid.triangle_normal(
                        (id / 2) % (grid.nx() - 1),
                        (id / 2) / (grid.nx() - 1),
                        id % 2,
                    );
                    assert!(dot(n, c.normal) > 1.0 - 1e-9, "pose {k} pixel {i}: normal");
                    hits += 1;
                } else {
                    // Missed every triangle: the ray caster must agree that the ray ends on the
                    // plane outside the grid or in the sky.
                    if let Some(c) = cast {
                        assert!(
                            c.point[2].abs() < 1e-9 && !grid_contains(&grid, c.point),
                            "pose {k} pixel {i}: ray hits the grid at {:?}",
                            c.point
                        );
                    }
                    fallbacks += 1;
                }
            }
        }
        println!("{frames} frames rasterized, {hits} triangle hits, {fallbacks} ray-cast pixels, worst |dt| {worst:.2e}");
        assert!(frames > 200, "most poses rasterize ({frames})");
        // Random headings look off the grid too; still most pixels see triangles.
        assert!(hits > 2 * fallbacks, "mostly triangle hits");
    }

    /// The grid without `as_height_grid`: the renderer must ray cast it.
    struct RayCastOnly<'a>(&'a HeightGrid);
    impl Surface for RayCastOnly<'_> {
        fn height_at(&self, x: f64, y: f64) -> f64 {
            self.0.height_at(x, y)
        }
        fn raycast(&self, o: Vec3, d: Vec3, max_t: f64) -> Option<crate::surface::RayHit> {
            self.0.raycast(o, d, max_t)
        }
    }

    #[test]
    fn rasterized_frames_equal_ray_cast_frames() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let tex = crate::texture::Texture::new(crate::texture::TextureSpec::default()).unwrap();
        let grid = plant_like_grid(0.05, 8);
        let path = crate::demo::WalkingPath::default();
        let mut worst = 0.0f32;
        // Along a walk, and the same walk 0.9 m to the left (the grid's side border in view).
        for side in [0.0, 0.9] {
            for i in 0..60 {
                let mut pose = path.pose(i as f64 * 0.02);
                pose.position[1] += side;
                let a = cam.render(&grid, &tex, &pose).unwrap();
                let b = cam.render(&RayCastOnly(&grid), &tex, &pose).unwrap();
                for (x, y) in a.data.iter().zip(&b.data) {
                    worst = worst.max((x - y).abs());
                }
            }
        }
        assert!(worst < 1e-5, "largest pixel difference {worst}");
    }

    fn grid_contains(g: &HeightGrid, p: Vec3) -> bool {
        let (x0, y0) = g.origin();
        let (x1, y1) = (
            x0 + (g.nx() - 1) as f64 * g.spacing(),
            y0 + (g.ny() - 1) as f64 * g.spacing(),
        );
        p[0] > x0 + 1e-9 && p[0] < x1 - 1e-9 && p[1] > y0 + 1e-9 && p[1] < y1 - 1e-9
    }

    #[test]
    fn grids_with_walls_are_left_to_the_ray_caster() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let grid = HeightGrid::random_uniform((-0.5, -1.0), 0.1, 61, 21, 0.06, 7).unwrap();
        assert!(!grid.has_flat_border());
        let pose = TrunkPose::at([0.5, 0.0, 0.2]);
        let mut rays = Vec::new();
        cam.world_rays(&pose, &mut rays);
        let corners = [(0.0, 0.0), (64.0, 0.0), (0.0, 48.0), (64.0, 48.0)]
            .map(|(x, y)| cam.ray(&pose, x, y).1);
        let mut scratch = RasterScratch::default();
        assert!(!grid_hits(
            &grid,
            cam.center(&pose),
            &cam.orientation(&pose),
            cam.focal_px(),
            64,
            48,
            &rays,
            &corners,
            &mut scratch
        ));
    }
}
