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
//!   and a pixel whose ray misses all triangles sees that plane or the sky (the renderer
//!   intersects it with z = 0 directly);
//! - the camera is above the highest node, or all four image-corner rays point down. Above
//!   the nodes, the visible ground within range is bounded by the hits on z = 0 and on the
//!   highest node of the rays along the image border that descend steeply enough to reach
//!   it within range (see [`visible_bounds`]); the others, and all rising rays, see the sky or
//!   the plane beyond range. Otherwise the corner rays' hits on both planes bound it.
//!
//! Triangles that straddle the camera's image plane (right beside or under the camera) are
//! clipped to their part in front of it before projection.
//!
//! Why a descending ray that hits a triangle cannot hit the outer plane z = 0 first: after
//! reaching z = 0 it stays below 0, and every node is at or above 0.

use geometry::{HeightGrid, Point, Rotation, Vector};

/// Per-frame buffers of the rasterizer, kept between frames (no allocation once warm).
#[derive(Debug, Default)]
pub(crate) struct RasterScratch {
    /// Nearest hit parameter per pixel (infinity: no triangle).
    pub t: Vec<f64>,
    /// Triangle of that hit: an index into `ids` and `normals`.
    pub tri: Vec<u32>,
    /// The frame's rasterized triangles: `2 * (iy * (nx - 1) + ix) + k` ...
    pub ids: Vec<u32>,
    /// ... and their unit normals ([`HeightGrid::triangle_normal`], computed once per
    /// triangle here rather than per run of pixels by the renderer).
    pub normals: Vec<Vector>,
    /// Projected nodes of the frame's cell range.
    nodes: Vec<ProjectedNode>,
}

/// A grid node as the camera sees it.
#[derive(Debug, Clone, Copy)]
struct ProjectedNode {
    /// Pixel x and y of its projection (0 when not in front).
    x: f64,
    y: f64,
    /// Whether it lies in front of the image plane (by more than [`NEAR`]).
    front: bool,
    /// Its out-code (see [`out_code`]); 0 when not in front.
    code: u8,
}

/// The camera of one frame, as the rasterizer needs it.
#[derive(Debug, Clone)]
pub(crate) struct View {
    /// Camera centre (world).
    pub origin: Point,
    /// Camera-to-world rotation (columns: optical axis, image left, image up).
    pub orientation: Rotation,
    /// Focal length, pixels.
    pub focal: f64,
    /// Image width, pixels.
    pub width: usize,
    /// Image height, pixels.
    pub height: usize,
    /// Rays longer than this (m) see the sky.
    pub max_range: f64,
}

impl View {
    /// Camera coordinates (x along the optical axis) of a world point.
    #[inline]
    fn camera_coordinates(&self, p: Point) -> Vector {
        self.orientation
            .inverse_transform_vector(&(p - self.origin))
    }

    /// Pixel coordinates of camera coordinates `c` (in front: `c.x > 0`).
    #[inline]
    fn project(&self, c: Vector) -> (f64, f64) {
        let (cx, cy) = (0.5 * self.width as f64, 0.5 * self.height as f64);
        (cx - self.focal * c.y / c.x, cy - self.focal * c.z / c.x)
    }
}

/// Nodes closer to the image plane than this (metres along the optical axis) count as not in
/// front: their projection would be numerically wild.
const NEAR: f64 = 1e-4;

/// Widening of a triangle's per-row span of pixel centres (pixels) before the exact
/// per-pixel test: far beyond the rounding error of the span's bounds (relative ~1e-15 of
/// coordinates that stay below ~1e6 pixels).
const SPAN_MARGIN: f64 = 1e-3;

/// Out-code of a projected node in front of the camera: bit 0 / 1 / 2 / 3 set if it lies left
/// of / above / right of / below every pixel centre (by more than 1e-6 px). A cell or triangle
/// whose nodes are all in front and share a bit covers no pixel centre: its bounding box misses
/// them all (the test of [`Triangle2d::new`], done once per node instead of once per cell).
#[inline]
fn out_code(x: f64, y: f64, width: usize, height: usize) -> u8 {
    u8::from(x < 0.5 - 1e-6)
        | u8::from(y < 0.5 - 1e-6) << 1
        | u8::from(x > width as f64 - 0.5 + 1e-6) << 2
        | u8::from(y > height as f64 - 0.5 + 1e-6) << 3
}

/// The (x, y) box of the ground a frame can see: `(x_lo, x_hi, y_lo, y_hi)`.
#[derive(Debug, Clone, Copy)]
struct GroundBox {
    x_lo: f64,
    x_hi: f64,
    y_lo: f64,
    y_hi: f64,
}

impl GroundBox {
    fn empty() -> Self {
        Self {
            x_lo: f64::INFINITY,
            x_hi: f64::NEG_INFINITY,
            y_lo: f64::INFINITY,
            y_hi: f64::NEG_INFINITY,
        }
    }

    fn include(&mut self, p: Point) {
        (self.x_lo, self.x_hi) = (self.x_lo.min(p.x), self.x_hi.max(p.x));
        (self.y_lo, self.y_hi) = (self.y_lo.min(p.y), self.y_hi.max(p.y));
    }
}

/// Fills `scratch.t` / `scratch.tri` with the nearest triangle hit of every pixel ray, or
/// returns `false` if the frame must be ray cast (see the module doc).
///
/// `rays` is the unit world ray of every pixel (row-major), `corner_rays` those through the
/// image's corners (top left, top right, bottom left, bottom right).
pub(crate) fn grid_hits(
    grid: &HeightGrid,
    view: &View,
    rays: &[Vector],
    corner_rays: &[Vector; 4],
    scratch: &mut RasterScratch,
) -> bool {
    if !grid.has_flat_border() {
        return false;
    }
    let Some(visible) = visible_bounds(grid, view, corner_rays) else {
        return false;
    };
    let n_pix = view.width * view.height;
    scratch.t.clear();
    scratch.t.resize(n_pix, f64::INFINITY);
    scratch.tri.clear();
    scratch.tri.resize(n_pix, u32::MAX);
    scratch.ids.clear();
    scratch.normals.clear();
    let (gx0, gy0) = grid.origin();
    let (Some((ix0, ix1)), Some((iy0, iy1))) = (
        cell_range(grid, visible.x_lo, visible.x_hi, gx0, grid.nx()),
        cell_range(grid, visible.y_lo, visible.y_hi, gy0, grid.ny()),
    ) else {
        // The grid is out of view: every pixel is ray cast (plane or sky).
        return true;
    };
    let cnx = ix1 - ix0 + 2;
    project_nodes(
        grid,
        view,
        (ix0, cnx),
        (iy0, iy1 - iy0 + 2),
        &mut scratch.nodes,
    );
    for iy in iy0..=iy1 {
        for ix in ix0..=ix1 {
            let node =
                |dx: usize, dy: usize| scratch.nodes[(iy - iy0 + dy) * cnx + (ix - ix0 + dx)];
            let corners = [node(0, 0), node(1, 0), node(0, 1), node(1, 1)];
            // Most cells of the range project outside the image: if all four nodes are in
            // front and their bounding box holds no pixel centre, neither triangle covers one
            // (a common out-code bit; nodes not in front have code 0).
            if corners.iter().fold(0xff, |c, n| c & n.code) != 0 {
                continue;
            }
            for k in 0..2 {
                rasterize_triangle(grid, view, rays, (ix, iy, k), &corners, scratch);
            }
        }
    }
    true
}

/// The (x, y) box of the ground within range that the frame can see, or `None` if the frame
/// must be ray cast (the camera inside the slab of the nodes with a corner ray not pointing
/// down).
fn visible_bounds(grid: &HeightGrid, view: &View, corner_rays: &[Vector; 4]) -> Option<GroundBox> {
    let origin = view.origin;
    let z_top = grid.max_height();
    let mut visible = GroundBox::empty();
    if origin.z <= z_top {
        // The camera inside the slab of the nodes: the visible ground is the hull of the
        // camera centre and the corner rays' hits on both planes, if all of them point down.
        if corner_rays.iter().any(|d| d.z >= -1e-9) {
            return None;
        }
        visible.include(origin);
        for d in corner_rays {
            for z in [0.0, z_top] {
                let t = (z - origin.z) / d.z;
                if t > 0.0 {
                    visible.include(origin + d * t);
                }
            }
        }
        return Some(visible);
    }
    bounds_above_nodes(view, corner_rays, z_top, &mut visible);
    Some(visible)
}

/// [`visible_bounds`] for a camera above every node.
///
/// A ray can only meet a triangle within range if it descends by at least `delta` per metre
/// (it has to come down to z_top within max_range); the others see the sky or ground beyond
/// range, which the renderer gets from the plane z = 0. Directions linearly interpolated
/// between the (unit) corner rays, as across the image, are at least `cos_a` long (the
/// distance of their rectangle from the centre), so every pixel that can see a triangle lies
/// where the interpolated direction w has -w_z >= delta * cos_a: the image rectangle clipped
/// by that line, a convex polygon whose vertices' hits on z = 0 and z = z_top bound the
/// visible ground.
fn bounds_above_nodes(view: &View, corner_rays: &[Vector; 4], z_top: f64, visible: &mut GroundBox) {
    let origin = view.origin;
    let delta = (origin.z - z_top) / view.max_range;
    let axis = view.orientation.matrix().column(0).into_owned();
    let cos_a = corner_rays
        .iter()
        .map(|d| d.dot(&axis))
        .fold(f64::INFINITY, f64::min)
        .clamp(0.0, 1.0);
    let bound = (delta * cos_a).max(1e-12);
    // Corners in cyclic order around the image.
    let quad = [
        corner_rays[0],
        corner_rays[1],
        corner_rays[3],
        corner_rays[2],
    ];
    let g = |w: &Vector| -w.z - bound;
    let mut vertex = |w: Vector| {
        for z in [0.0, z_top] {
            visible.include(origin + w * ((z - origin.z) / w.z));
        }
    };
    for v in 0..4 {
        let (a, b) = (quad[v], quad[(v + 1) % 4]);
        let (ga, gb) = (g(&a), g(&b));
        if ga > 0.0 {
            vertex(a);
        }
        if (ga > 0.0) != (gb > 0.0) {
            let f = ga / (ga - gb);
            vertex(Vector::from_fn(|k, _| a[k] + f * (b[k] - a[k])));
        }
    }
}

/// The cells (first, last) along one axis whose span meets `[lo, hi]`, or `None`.
fn cell_range(grid: &HeightGrid, lo: f64, hi: f64, g0: f64, n: usize) -> Option<(usize, usize)> {
    let s = grid.spacing();
    let (a, b) = ((lo - g0) / s, (hi - g0) / s);
    if b < 0.0 || a > (n - 1) as f64 {
        return None;
    }
    let first = a.max(0.0) as usize;
    let last = (b.max(0.0) as usize).min(n - 2);
    Some((first.min(n - 2), last))
}

/// Projects the nodes `(ix0 .. ix0 + cnx) x (iy0 .. iy0 + cny)` once, row-major, into `out`.
fn project_nodes(
    grid: &HeightGrid,
    view: &View,
    (ix0, cnx): (usize, usize),
    (iy0, cny): (usize, usize),
    out: &mut Vec<ProjectedNode>,
) {
    out.clear();
    for iy in iy0..iy0 + cny {
        for ix in ix0..ix0 + cnx {
            let c = view.camera_coordinates(grid.node(ix, iy));
            out.push(if c.x > NEAR {
                let (x, y) = view.project(c);
                ProjectedNode {
                    x,
                    y,
                    front: true,
                    code: out_code(x, y, view.width, view.height),
                }
            } else {
                // Out-code 0: a cell with a node behind the camera is never culled by codes.
                ProjectedNode {
                    x: 0.0,
                    y: 0.0,
                    front: false,
                    code: 0,
                }
            });
        }
    }
}

/// Rasterizes triangle `k` of cell (ix, iy) (`corners`: its cell's projected nodes 00, 10,
/// 01, 11) into the z-buffer.
fn rasterize_triangle(
    grid: &HeightGrid,
    view: &View,
    rays: &[Vector],
    (ix, iy, k): (usize, usize, usize),
    corners: &[ProjectedNode; 4],
    scratch: &mut RasterScratch,
) {
    // The corner index (into 00, 10, 01, 11) of each vertex of the triangle.
    let offs = HeightGrid::CELL_TRIANGLES[k];
    let verts = offs.map(|(dx, dy)| corners[dx + 2 * dy]);
    let front = verts.iter().filter(|v| v.front).count();
    if front == 0 {
        return; // entirely behind the camera: no pixel ray reaches it
    }
    if verts[0].code & verts[1].code & verts[2].code != 0 {
        return; // in front, and its bounding box misses every pixel centre
    }
    let world = grid.triangle(ix, iy, k);
    // The projected triangle, or for one that straddles the image plane, the projection of
    // its part in front of the camera (clipped at `NEAR`: a pixel ray cannot meet it
    // closer), a triangle or a quadrilateral split in two.
    let mut parts = [[(0.0, 0.0); 3]; 2];
    let n_parts = if front == 3 {
        parts[0] = verts.map(|v| (v.x, v.y));
        1
    } else {
        clip_to_front(view, &world, &verts, &mut parts)
    };
    let id = (2 * ((iy * (grid.nx() - 1)) + ix) + k) as u32;
    let mut plane: Option<(Vector, f64, u32)> = None;
    for v2 in &parts[..n_parts] {
        // Most triangles of the range project outside the image: reject them before any 3D
        // work.
        let Some(tri2d) = Triangle2d::new(*v2, view.width, view.height) else {
            continue;
        };
        let (normal, plane_d, local) = *plane.get_or_insert_with(|| {
            let normal = (world[1] - world[0]).cross(&(world[2] - world[0]));
            scratch.ids.push(id);
            scratch.normals.push(grid.triangle_normal(ix, iy, k));
            (
                normal,
                normal.dot(&(world[0] - view.origin)),
                scratch.ids.len() as u32 - 1,
            )
        });
        let (best, tri) = (&mut scratch.t, &mut scratch.tri);
        tri2d.for_each_pixel(view.width, |pix| {
            let denom = normal.dot(&rays[pix]);
            if denom == 0.0 {
                return;
            }
            let t = plane_d / denom;
            if t > 0.0 && t < best[pix] {
                best[pix] = t;
                tri[pix] = local;
            }
        });
    }
}

/// The projection of the part in front of the image plane (`x >= NEAR` in camera
/// coordinates) of a triangle with some vertices behind it, as one or two triangles in
/// `parts`; returns how many.
fn clip_to_front(
    view: &View,
    world: &[Point; 3],
    verts: &[ProjectedNode; 3],
    parts: &mut [[(f64, f64); 3]; 2],
) -> usize {
    let cc = world.map(|p| view.camera_coordinates(p));
    let (mut poly, mut n) = ([(0.0, 0.0); 4], 0);
    for v in 0..3 {
        let (a, b) = (cc[v], cc[(v + 1) % 3]);
        if verts[v].front {
            poly[n] = (verts[v].x, verts[v].y);
            n += 1;
        }
        if verts[v].front != verts[(v + 1) % 3].front {
            let f = (NEAR - a.x) / (b.x - a.x);
            let q = Vector::new(NEAR, a.y + f * (b.y - a.y), a.z + f * (b.z - a.z));
            poly[n] = view.project(q);
            n += 1;
        }
    }
    for m in 0..n - 2 {
        parts[m] = [poly[0], poly[m + 1], poly[m + 2]];
    }
    n - 2
}

/// The first pixel index whose centre (i + 0.5) is at or above `lo` (a hair wider for the
/// rasterizer's tolerance), at least 0. Ceil by truncation (a libm call on baseline x86-64).
#[inline]
fn first_centre(lo: f64) -> f64 {
    let x = lo - 0.5 - 1e-6;
    if x > 0.0 {
        let t = x as i64 as f64;
        if t < x {
            t + 1.0
        } else {
            t
        }
    } else {
        0.0
    }
}

/// The last pixel index (below `n`) whose centre is at or below `hi` (a hair wider), or -1.
/// Floor by truncation.
#[inline]
fn last_centre(hi: f64, n: usize) -> f64 {
    let x = hi - 0.5 + 1e-6;
    if x >= 0.0 {
        (x as i64 as f64).min(n as f64 - 1.0)
    } else {
        -1.0
    }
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
        let (i0, i1) = (first_centre(xmin), last_centre(xmax, width));
        let (j0, j1) = (first_centre(ymin), last_centre(ymax, height));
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
    ///
    /// Per row, the span of pixel centres inside is bounded first (each edge function is
    /// linear in i), widened by [`SPAN_MARGIN`] for rounding, and only that span is tested
    /// pixel by pixel: most of a triangle's bounding box lies outside it.
    fn for_each_pixel(&self, width: usize, mut visit: impl FnMut(usize)) {
        let (a, b, c, tol) = (self.a, self.b, self.c, -self.tol);
        // Edge k bounds i from below (a[k] > 0) or above (a[k] < 0) at
        // i = (tol - c[k] - b[k] j) / a[k]; an edge with a[k] = 0 bounds nothing in i (the
        // per-pixel test handles it). Bounds that do not apply are infinite.
        let (mut lo_p, mut lo_q) = ([f64::NEG_INFINITY; 3], [0.0; 3]);
        let (mut hi_p, mut hi_q) = ([f64::INFINITY; 3], [0.0; 3]);
        // (One division per edge: the bounds are widened by SPAN_MARGIN anyway, and the
        // per-pixel test below is exact.)
        for k in 0..3 {
            if a[k] != 0.0 {
                let inv = 1.0 / a[k];
                let (p, q) = ((tol - c[k]) * inv, -b[k] * inv);
                if a[k] > 0.0 {
                    (lo_p[k], lo_q[k]) = (p - SPAN_MARGIN, q);
                } else {
                    (hi_p[k], hi_q[k]) = (p + SPAN_MARGIN, q);
                }
            }
        }
        let (i0f, i1f) = (self.i0 as f64, self.i1 as f64);
        for j in self.j0..=self.j1 {
            let jf = j as f64;
            let lo = (0..3).fold(i0f, |m, k| m.max(lo_p[k] + lo_q[k] * jf));
            let hi = (0..3).fold(i1f, |m, k| m.min(hi_p[k] + hi_q[k] * jf));
            if lo > hi {
                continue;
            }
            // 0 <= i0 <= lo <= hi <= i1 < width: truncation (through i32, cheaper than the
            // saturating conversion to usize) is floor (ceil if it was not integral).
            let s0 = {
                let t = lo as i32 as usize;
                t + usize::from((t as f64) < lo)
            };
            let s1 = hi as i32 as usize;
            let s0f = s0 as f64;
            // Edge k at pixel i: a[k] i + b[k] j + c[k] >= tol.
            let mut e: [f64; 3] = std::array::from_fn(|k| a[k] * s0f + (b[k] * jf + c[k]));
            for i in s0..=s1 {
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
    use crate::demo::{demo_height_grid, plant_like_height_grid};
    use crate::surface::{RayHit, Surface};
    use geometry::{pose_from_roll_pitch_yaw, Pose};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The rasterizer's inputs for a pose, as the renderer builds them.
    fn frame(cam: &Camera, pose: &Pose) -> (View, Vec<Vector>, [Vector; 4]) {
        let mut rays = Vec::new();
        cam.world_rays(pose, &mut rays);
        let (w, h) = (cam.width() as f64, cam.height() as f64);
        let corners = [(0.0, 0.0), (w, 0.0), (0.0, h), (w, h)].map(|(x, y)| cam.ray(pose, x, y).1);
        let view = View {
            origin: cam.center(pose),
            orientation: cam.orientation(pose),
            focal: cam.focal_px(),
            width: cam.width(),
            height: cam.height(),
            max_range: 20.0,
        };
        (view, rays, corners)
    }

    /// Checks one rasterized pixel against the ray cast; returns whether it hit a triangle.
    fn check_pixel(
        grid: &HeightGrid,
        scratch: &RasterScratch,
        cast: Option<RayHit>,
        i: usize,
    ) -> bool {
        let t = scratch.t[i];
        if !t.is_finite() {
            // Missed every triangle: the ray caster must agree that the ray ends on the plane
            // outside the grid or in the sky.
            if let Some(c) = cast {
                assert!(
                    c.point.z.abs() < 1e-9 && !strictly_inside(grid, c.point),
                    "pixel {i}: ray hits the grid at {:?}",
                    c.point
                );
            }
            return false;
        }
        let c = cast.unwrap_or_else(|| panic!("pixel {i}: raster hit, ray missed"));
        assert!((c.t - t).abs() < 1e-9, "pixel {i}: t {t} vs {}", c.t);
        let id = scratch.ids[scratch.tri[i] as usize] as usize;
        let n = grid.triangle_normal(
            (id / 2) % (grid.nx() - 1),
            (id / 2) / (grid.nx() - 1),
            id % 2,
        );
        assert_eq!(scratch.normals[scratch.tri[i] as usize], n);
        assert!(n.dot(&c.normal) > 1.0 - 1e-9, "pixel {i}: normal");
        true
    }

    #[test]
    fn rasterized_hits_are_the_ray_casters_hits() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let grid = plant_like_height_grid(0.06, 4).unwrap();
        assert!(grid.has_flat_border());
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut scratch = RasterScratch::default();
        let (mut frames, mut hits, mut fallbacks) = (0, 0usize, 0usize);
        for _ in 0..300 {
            // Walking poses over the grid, some near or beyond its border, trunk bobbing,
            // pitching, rolling and turning.
            let position = Point::new(
                rng.gen_range(-0.3..5.8),
                rng.gen_range(-1.1..1.1),
                rng.gen_range(0.12..0.3),
            );
            let rpy = Vector::new(
                rng.gen_range(-0.3..0.3),
                rng.gen_range(-0.3..0.4),
                rng.gen_range(-3.2..3.2),
            );
            let pose = pose_from_roll_pitch_yaw(&position, &rpy);
            let (view, rays, corners) = frame(&cam, &pose);
            if view.origin.z <= grid.height_at(view.origin.x, view.origin.y)
                || !grid_hits(&grid, &view, &rays, &corners, &mut scratch)
            {
                continue;
            }
            frames += 1;
            for (i, d) in rays.iter().enumerate() {
                let cast = grid.raycast(view.origin, *d, 20.0);
                if check_pixel(&grid, &scratch, cast, i) {
                    hits += 1;
                } else {
                    fallbacks += 1;
                }
            }
        }
        println!("{frames} frames rasterized, {hits} triangle hits, {fallbacks} ray-cast pixels");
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
        fn raycast(&self, o: Point, d: Vector, max_t: f64) -> Option<RayHit> {
            self.0.raycast(o, d, max_t)
        }
    }

    #[test]
    fn rasterized_frames_equal_ray_cast_frames() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let tex = crate::texture::Texture::new(crate::texture::TextureSpec::default()).unwrap();
        let grid = plant_like_height_grid(0.05, 8).unwrap();
        let path = crate::demo::WalkingPath::default();
        let mut worst = 0.0f32;
        // Along a walk, and the same walk 0.9 m to the left (the grid's side border in view).
        for side in [0.0, 0.9] {
            for i in 0..60 {
                let mut pose = path.pose(i as f64 * 0.02);
                pose.translation.vector.y += side;
                let a = cam.render(&grid, &tex, &pose).unwrap();
                let b = cam.render(&RayCastOnly(&grid), &tex, &pose).unwrap();
                for (x, y) in a.data.iter().zip(&b.data) {
                    worst = worst.max((x - y).abs());
                }
            }
        }
        assert!(worst < 1e-5, "largest pixel difference {worst}");
    }

    fn strictly_inside(g: &HeightGrid, p: Point) -> bool {
        let (x0, y0) = g.origin();
        p.x > x0 + 1e-9 && p.x < g.x_max() - 1e-9 && p.y > y0 + 1e-9 && p.y < g.y_max() - 1e-9
    }

    #[test]
    fn grids_with_walls_are_left_to_the_ray_caster() {
        let cam = Camera::new(CameraSpec::default()).unwrap();
        let grid = demo_height_grid(0.06, 7).unwrap();
        assert!(!grid.has_flat_border());
        let (view, rays, corners) = frame(&cam, &Pose::translation(0.5, 0.0, 0.2));
        let mut scratch = RasterScratch::default();
        assert!(!grid_hits(&grid, &view, &rays, &corners, &mut scratch));
    }
}
