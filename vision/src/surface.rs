//! Terrain geometry the camera images: the [`Surface`] trait and the three
//! terrains of the plant (flat ground, an x-profile for slopes, a height grid).
//!
//! Every ray cast here is exact for the piecewise-planar geometry it
//! describes (no fixed-step marching), so an image pixel sees the same point
//! an ODE ray against the plant's plane/trimesh would see.

use crate::pose::{add_scaled, normalize, Vec3};
use crate::VisionError;
use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Where a ray met the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    /// Ray parameter: the hit is at `origin + t * dir` (so `t` is a distance
    /// in metres when `dir` is a unit vector).
    pub t: f64,
    /// The hit point in world coordinates.
    pub point: Vec3,
    /// Unit surface normal at the hit, pointing out of the ground.
    pub normal: Vec3,
}

/// A terrain surface in world coordinates (x forward, y left, z up) that
/// can be ray cast and queried for its height.
pub trait Surface: Send + Sync {
    /// Ground height z at world (x, y).
    fn height_at(&self, x: f64, y: f64) -> f64;

    /// First intersection of the ray `origin + t * dir`, `0 <= t <= max_t`,
    /// with the ground, entering it from above. `dir` need not be unit
    /// length. A ray that starts inside the ground hits at `t = 0`.
    fn raycast(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Option<RayHit>;

    /// The surface as a [`HeightGrid`], if it is one. The camera then rasterizes the grid's
    /// triangles instead of casting one ray per pixel (the same hits, several times
    /// cheaper); surfaces that wrap a grid should forward it. Default: `None`.
    fn as_height_grid(&self) -> Option<&HeightGrid> {
        None
    }

    /// The height `z` if the surface is the horizontal plane `z = const` everywhere. The
    /// camera then intersects the pixel rays with it directly instead of calling
    /// [`Self::raycast`] per pixel (the same hits); surfaces that wrap a plane should forward
    /// it. Default: `None`.
    fn as_flat(&self) -> Option<f64> {
        None
    }
}

impl<S: Surface + ?Sized> Surface for &S {
    fn height_at(&self, x: f64, y: f64) -> f64 {
        (**self).height_at(x, y)
    }
    fn raycast(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Option<RayHit> {
        (**self).raycast(origin, dir, max_t)
    }
    fn as_height_grid(&self) -> Option<&HeightGrid> {
        (**self).as_height_grid()
    }
    fn as_flat(&self) -> Option<f64> {
        (**self).as_flat()
    }
}

impl<S: Surface + ?Sized> Surface for Box<S> {
    fn height_at(&self, x: f64, y: f64) -> f64 {
        (**self).height_at(x, y)
    }
    fn raycast(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Option<RayHit> {
        (**self).raycast(origin, dir, max_t)
    }
    fn as_height_grid(&self) -> Option<&HeightGrid> {
        (**self).as_height_grid()
    }
    fn as_flat(&self) -> Option<f64> {
        (**self).as_flat()
    }
}

const UP: Vec3 = [0.0, 0.0, 1.0];

/// Intersection with the horizontal plane `z = h` on `[t0, t1]`.
fn plane_hit(origin: Vec3, dir: Vec3, h: f64, t0: f64, t1: f64) -> Option<RayHit> {
    if origin[2] + t0 * dir[2] <= h {
        // Already at or below the plane at the start of the interval.
        let t = t0.max(0.0);
        return Some(RayHit {
            t,
            point: add_scaled(origin, t, dir),
            normal: UP,
        });
    }
    if dir[2] >= 0.0 {
        return None;
    }
    let t = (h - origin[2]) / dir[2];
    (t >= t0 && t <= t1).then(|| RayHit {
        t,
        point: add_scaled(origin, t, dir),
        normal: UP,
    })
}

/// Flat ground `z = z` everywhere (the plant's flat world uses `z = 0`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlatGround {
    /// Height of the ground plane, metres.
    pub z: f64,
}

impl Surface for FlatGround {
    fn height_at(&self, _x: f64, _y: f64) -> f64 {
        self.z
    }
    fn raycast(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Option<RayHit> {
        plane_hit(origin, dir, self.z, 0.0, max_t)
    }
    fn as_flat(&self) -> Option<f64> {
        Some(self.z)
    }
}

/// A piecewise-linear height profile `z(x)`, constant in y and constant
/// beyond its first and last points: how the plant describes its flat and
/// slope worlds (flat run-up, descending slope, flat run-out).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    points: Vec<(f64, f64)>,
}

impl Profile {
    /// A profile through `points` = (x, z) pairs, strictly increasing in x.
    pub fn new(points: Vec<(f64, f64)>) -> Result<Self, VisionError> {
        if points.is_empty() {
            return Err(VisionError::InvalidTerrain {
                reason: "a profile needs at least one (x, z) point".into(),
            });
        }
        if let Some(p) = points
            .iter()
            .find(|p| !(p.0.is_finite() && p.1.is_finite()))
        {
            return Err(VisionError::InvalidTerrain {
                reason: format!("profile point {p:?} is not finite"),
            });
        }
        if let Some(w) = points.windows(2).find(|w| w[1].0 <= w[0].0) {
            return Err(VisionError::InvalidTerrain {
                reason: format!(
                    "profile points must be sorted by strictly increasing x, but {:?} is followed by {:?}",
                    w[0], w[1]
                ),
            });
        }
        Ok(Self { points })
    }

    /// The slope world: flat at `z = 0` up to `x_start`, then descending at
    /// `angle` radians over the horizontal `length`, then flat again.
    pub fn descending_slope(x_start: f64, angle: f64, length: f64) -> Result<Self, VisionError> {
        Self::new(vec![
            (x_start, 0.0),
            (x_start + length, -length * angle.tan()),
        ])
    }

    /// The (x, z) points.
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    /// Index of the segment [i, i+1] containing x, or None beyond the ends.
    fn segment(&self, x: f64) -> Option<usize> {
        let n = self.points.len();
        if n < 2 || x <= self.points[0].0 || x >= self.points[n - 1].0 {
            return None;
        }
        Some(self.points.partition_point(|p| p.0 <= x) - 1)
    }

    fn slope_at(&self, x: f64) -> f64 {
        match self.segment(x) {
            None => 0.0,
            Some(i) => {
                let (a, b) = (self.points[i], self.points[i + 1]);
                (b.1 - a.1) / (b.0 - a.0)
            }
        }
    }
}

impl Surface for Profile {
    fn height_at(&self, x: f64, _y: f64) -> f64 {
        let n = self.points.len();
        if x <= self.points[0].0 {
            return self.points[0].1;
        }
        if x >= self.points[n - 1].0 {
            return self.points[n - 1].1;
        }
        let i = self.segment(x).unwrap_or(0);
        let (a, b) = (self.points[i], self.points[i + 1]);
        a.1 + (x - a.0) * (b.1 - a.1) / (b.0 - a.0)
    }

    fn raycast(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Option<RayHit> {
        // g(t) = ray z - ground z is linear in t between the t's at which the
        // ray crosses the profile's knots, so the first sign change is found
        // exactly by walking those breakpoints in order.
        let g = |t: f64| origin[2] + t * dir[2] - self.height_at(origin[0] + t * dir[0], 0.0);
        let normal_between = |t0: f64, t1: f64| {
            let s = self.slope_at(origin[0] + 0.5 * (t0 + t1) * dir[0]);
            normalize([-s, 0.0, 1.0])
        };
        let finish = |t: f64, t0: f64, t1: f64| RayHit {
            t,
            point: add_scaled(origin, t, dir),
            normal: normal_between(t0, t1),
        };
        let g0 = g(0.0);
        if g0 <= 0.0 {
            return Some(finish(0.0, 0.0, 0.0));
        }
        let n = self.points.len();
        let knot_t = |k: usize| {
            // Knots in the order the ray meets them.
            let p = if dir[0] > 0.0 {
                self.points[k]
            } else {
                self.points[n - 1 - k]
            };
            (p.0 - origin[0]) / dir[0]
        };
        let knots = if dir[0] == 0.0 { 0 } else { n };
        let (mut t_prev, mut g_prev) = (0.0, g0);
        for k in 0..=knots {
            let t = if k < knots { knot_t(k) } else { max_t };
            if k < knots && !(t > 0.0 && t < max_t) {
                continue;
            }
            let gt = g(t);
            if gt <= 0.0 {
                let th = t_prev + g_prev / (g_prev - gt) * (t - t_prev);
                return Some(finish(th, t_prev, t));
            }
            (t_prev, g_prev) = (t, gt);
        }
        None
    }
}

/// A regular grid of node heights, triangulated as the plant's trimesh is,
/// with the plane `z = 0` outside the grid's footprint.
///
/// Node (ix, iy) sits at `(x0 + ix * spacing, y0 + iy * spacing)` with height
/// `heights[iy * nx + ix]`; cell (ix, iy) is split into the triangles
/// (ix,iy),(ix+1,iy),(ix+1,iy+1) and (ix,iy),(ix+1,iy+1),(ix,iy+1). Where the
/// edge heights differ from 0 the footprint boundary acts as a vertical wall
/// (the terrain is seen as a solid block), so no ray passes under the mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightGrid {
    origin: (f64, f64),
    spacing: f64,
    nx: usize,
    ny: usize,
    heights: Vec<f64>,
    /// Highest node of each cell, for skipping cells the ray passes above.
    cell_max: Vec<f64>,
    max_height: f64,
    inv_spacing: f64,
    /// No node below 0 and every border node at 0: the surface is the triangles plus the
    /// plane z = 0 outside, with no walls (what the rasterizing renderer handles).
    flat_border: bool,
}

/// Largest accepted number of nodes, to catch unit mistakes (a 1 mm grid of
/// a 10 m world) before they allocate gigabytes.
const MAX_GRID_NODES: usize = 4_000_000;

impl HeightGrid {
    /// A grid of `nx * ny` nodes (each at least 2) with the given heights
    /// (`heights.len() == nx * ny`, index `iy * nx + ix`).
    pub fn new(
        origin: (f64, f64),
        spacing: f64,
        nx: usize,
        ny: usize,
        heights: Vec<f64>,
    ) -> Result<Self, VisionError> {
        let bad = |reason: String| Err(VisionError::InvalidTerrain { reason });
        if !(spacing.is_finite() && spacing > 0.0) {
            return bad(format!(
                "height grid spacing {spacing} must be a positive number of metres"
            ));
        }
        if !(origin.0.is_finite() && origin.1.is_finite()) {
            return bad(format!("height grid origin {origin:?} is not finite"));
        }
        if nx < 2 || ny < 2 || nx.saturating_mul(ny) > MAX_GRID_NODES {
            return bad(format!(
                "height grid of {nx}x{ny} nodes: need at least 2x2 and at most {MAX_GRID_NODES} nodes"
            ));
        }
        if heights.len() != nx * ny {
            return bad(format!(
                "height grid of {nx}x{ny} nodes needs {} heights, got {}",
                nx * ny,
                heights.len()
            ));
        }
        if let Some(i) = heights.iter().position(|h| !h.is_finite()) {
            return bad(format!(
                "height grid height [{i}] = {} is not finite",
                heights[i]
            ));
        }
        let mut cell_max = Vec::with_capacity((nx - 1) * (ny - 1));
        for iy in 0..ny - 1 {
            for ix in 0..nx - 1 {
                let i = iy * nx + ix;
                let m = heights[i]
                    .max(heights[i + 1])
                    .max(heights[i + nx])
                    .max(heights[i + nx + 1]);
                cell_max.push(m);
            }
        }
        let max_height = heights.iter().copied().fold(0.0, f64::max);
        let border = |i: usize| {
            let (ix, iy) = (i % nx, i / nx);
            ix == 0 || iy == 0 || ix == nx - 1 || iy == ny - 1
        };
        let flat_border = heights
            .iter()
            .enumerate()
            .all(|(i, &h)| h >= 0.0 && (h == 0.0 || !border(i)));
        Ok(Self {
            origin,
            spacing,
            nx,
            ny,
            heights,
            cell_max,
            max_height,
            inv_spacing: 1.0 / spacing,
            flat_border,
        })
    }

    /// A grid of uniform random heights in `[0, max_height]`, drawn in index
    /// order from `ChaCha8Rng::seed_from_u64(seed)`. A convenience for tests
    /// and examples; the plant may build its own heights and call [`Self::new`].
    pub fn random_uniform(
        origin: (f64, f64),
        spacing: f64,
        nx: usize,
        ny: usize,
        max_height: f64,
        seed: u64,
    ) -> Result<Self, VisionError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let n = nx.saturating_mul(ny).min(MAX_GRID_NODES + 1);
        let heights = (0..n).map(|_| rng.gen::<f64>() * max_height).collect();
        Self::new(origin, spacing, nx, ny, heights)
    }

    /// Grid origin (x0, y0): the world position of node (0, 0).
    pub fn origin(&self) -> (f64, f64) {
        self.origin
    }
    /// Node spacing, metres.
    pub fn spacing(&self) -> f64 {
        self.spacing
    }
    /// Number of nodes along x.
    pub fn nx(&self) -> usize {
        self.nx
    }
    /// Number of nodes along y.
    pub fn ny(&self) -> usize {
        self.ny
    }
    /// Node heights, index `iy * nx + ix`.
    pub fn heights(&self) -> &[f64] {
        &self.heights
    }

    pub(crate) fn h(&self, ix: usize, iy: usize) -> f64 {
        self.heights[iy * self.nx + ix]
    }

    /// Highest node, metres (at least 0, the surrounding plane).
    pub fn max_height(&self) -> f64 {
        self.max_height
    }

    /// Whether no node is below 0 and every border node is 0 (then the border has no walls).
    pub fn has_flat_border(&self) -> bool {
        self.flat_border
    }

    /// Unit upward normal of triangle `k` (0: below the diagonal, 1: above) of cell
    /// (ix, iy), computed as the ray caster computes it.
    pub(crate) fn triangle_normal(&self, ix: usize, iy: usize, k: usize) -> Vec3 {
        let (h00, h10) = (self.h(ix, iy), self.h(ix + 1, iy));
        let (h01, h11) = (self.h(ix, iy + 1), self.h(ix + 1, iy + 1));
        let (a, b) = if k == 0 {
            (h10 - h00, h11 - h10)
        } else {
            (h11 - h01, h01 - h00)
        };
        let s = self.spacing;
        normalize([-a / s, -b / s, 1.0])
    }

    fn x_max(&self) -> f64 {
        self.origin.0 + (self.nx - 1) as f64 * self.spacing
    }
    fn y_max(&self) -> f64 {
        self.origin.1 + (self.ny - 1) as f64 * self.spacing
    }

    fn inside(&self, x: f64, y: f64) -> bool {
        x >= self.origin.0 && x <= self.x_max() && y >= self.origin.1 && y <= self.y_max()
    }

    /// The 3 corner points of triangle `k` (0 or 1) of cell (ix, iy).
    #[cfg(test)]
    fn triangle(&self, ix: usize, iy: usize, k: usize) -> [Vec3; 3] {
        let s = self.spacing;
        let (x, y) = (self.origin.0 + ix as f64 * s, self.origin.1 + iy as f64 * s);
        let p00 = [x, y, self.h(ix, iy)];
        let p11 = [x + s, y + s, self.h(ix + 1, iy + 1)];
        if k == 0 {
            [p00, [x + s, y, self.h(ix + 1, iy)], p11]
        } else {
            [p00, p11, [x, y + s, self.h(ix, iy + 1)]]
        }
    }
}

impl Surface for HeightGrid {
    fn as_height_grid(&self) -> Option<&HeightGrid> {
        Some(self)
    }

    fn height_at(&self, x: f64, y: f64) -> f64 {
        if !self.inside(x, y) {
            return 0.0;
        }
        let gx = (x - self.origin.0) * self.inv_spacing;
        let gy = (y - self.origin.1) * self.inv_spacing;
        // Inside the footprint gx, gy >= 0, so truncation is floor.
        let ix = (gx as usize).min(self.nx - 2);
        let iy = (gy as usize).min(self.ny - 2);
        let (fx, fy) = (gx - ix as f64, gy - iy as f64);
        let h00 = self.h(ix, iy);
        let h10 = self.h(ix + 1, iy);
        let h01 = self.h(ix, iy + 1);
        let h11 = self.h(ix + 1, iy + 1);
        if fx >= fy {
            h00 + fx * (h10 - h00) + fy * (h11 - h10)
        } else {
            h00 + fx * (h11 - h01) + fy * (h01 - h00)
        }
    }

    fn raycast(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Option<RayHit> {
        let (x0, y0, x1, y1) = (self.origin.0, self.origin.1, self.x_max(), self.y_max());
        if origin[2] <= self.max_height
            && self.inside(origin[0], origin[1])
            && origin[2] <= self.height_at(origin[0], origin[1])
        {
            return Some(RayHit {
                t: 0.0,
                point: origin,
                normal: UP,
            });
        }
        // Parameter interval in which the ray's (x, y) lies over the grid.
        let mut t_in = 0.0f64;
        let mut t_out = max_t;
        let mut enter_axis = None;
        for (axis, lo, hi) in [(0usize, x0, x1), (1, y0, y1)] {
            if dir[axis] == 0.0 {
                if origin[axis] < lo || origin[axis] > hi {
                    t_out = -1.0;
                }
                continue;
            }
            let (mut ta, mut tb) = (
                (lo - origin[axis]) / dir[axis],
                (hi - origin[axis]) / dir[axis],
            );
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
            }
            if ta > t_in {
                t_in = ta;
                enter_axis = Some(axis);
            }
            t_out = t_out.min(tb);
        }
        if t_in > t_out {
            return plane_hit(origin, dir, 0.0, 0.0, max_t);
        }
        // Outside the footprint before entering it: the plane z = 0.
        if t_in > 0.0 {
            if let Some(hit) = plane_hit(origin, dir, 0.0, 0.0, t_in) {
                return Some(hit);
            }
            let p = add_scaled(origin, t_in, dir);
            if p[2] < self.height_at(p[0], p[1]) {
                // Entering through the side of the block: a vertical wall.
                let mut normal = [0.0; 3];
                if let Some(a) = enter_axis {
                    normal[a] = -dir[a].signum();
                }
                return Some(RayHit {
                    t: t_in,
                    point: p,
                    normal,
                });
            }
        }
        // Over the grid: skip to where the ray comes down to the highest
        // node, then walk the cells with a 2D DDA and test both triangles.
        let z_at = |t: f64| origin[2] + t * dir[2];
        let mut t = t_in;
        if z_at(t) > self.max_height {
            if dir[2] >= 0.0 {
                t = f64::INFINITY;
            } else {
                t = t.max((self.max_height - origin[2]) / dir[2]);
            }
        }
        if t <= t_out {
            if let Some(hit) = self.dda(origin, dir, t, t_out) {
                return Some(hit);
            }
        }
        if t_out >= max_t {
            return None;
        }
        // Leaving the footprint: below z = 0 means we hit the inner side of
        // the step up to the surrounding plane.
        let p = add_scaled(origin, t_out, dir);
        if p[2] < 0.0 {
            let mut normal = [0.0; 3];
            for (a, (lo, hi)) in [(x0, x1), (y0, y1)].into_iter().enumerate() {
                if (p[a] - lo).abs() < 1e-9 || (p[a] - hi).abs() < 1e-9 {
                    normal[a] = -dir[a].signum();
                }
            }
            return Some(RayHit {
                t: t_out,
                point: p,
                normal: normalize(normal),
            });
        }
        plane_hit(origin, dir, 0.0, t_out, max_t)
    }
}

impl HeightGrid {
    /// First hit of the ray on the two triangles of cell (ix, iy), for the
    /// ray's stretch `[t0, t1]` over that cell. Each triangle is a plane
    /// `z = h00 + a fx + b fy` in cell coordinates (fx, fy in [0, 1]); the
    /// ray meets it at one t, which counts if it lies in the stretch and on
    /// the triangle's side of the diagonal (fx >= fy for the first). Exact,
    /// and a few multiplies instead of two general ray/triangle tests.
    fn cell_hit(
        &self,
        ix: usize,
        iy: usize,
        origin: Vec3,
        dir: Vec3,
        t0: f64,
        t1: f64,
    ) -> Option<RayHit> {
        const EPS: f64 = 1e-9;
        let s = self.spacing;
        let (h00, h10) = (self.h(ix, iy), self.h(ix + 1, iy));
        let (h01, h11) = (self.h(ix, iy + 1), self.h(ix + 1, iy + 1));
        let inv = self.inv_spacing;
        let fx0 = (origin[0] - (self.origin.0 + ix as f64 * s)) * inv;
        let fy0 = (origin[1] - (self.origin.1 + iy as f64 * s)) * inv;
        let (dfx, dfy) = (dir[0] * inv, dir[1] * inv);
        let mut best: Option<(f64, f64, f64)> = None;
        // (a, b, lower): lower = true for the triangle below the diagonal.
        for (a, b, lower) in [(h10 - h00, h11 - h10, true), (h11 - h01, h01 - h00, false)] {
            let denom = dir[2] - a * dfx - b * dfy;
            if denom.abs() < 1e-300 {
                continue;
            }
            let num = h00 + a * fx0 + b * fy0 - origin[2];
            // t = num / denom must lie in the stretch: test it without the
            // division first (most candidates fail here).
            let (lo, hi) = ((t0 - EPS).max(0.0), t1 + EPS);
            let inside = if denom > 0.0 {
                num >= lo * denom && num <= hi * denom
            } else {
                num <= lo * denom && num >= hi * denom
            };
            if !inside {
                continue;
            }
            let t = num / denom;
            let (fx, fy) = (fx0 + t * dfx, fy0 + t * dfy);
            let side = if lower { fx - fy } else { fy - fx };
            if side < -EPS || fx < -EPS || fy < -EPS || fx > 1.0 + EPS || fy > 1.0 + EPS {
                continue;
            }
            if best.map_or(true, |bst| t < bst.0) {
                best = Some((t, a, b));
            }
        }
        best.map(|(t, a, b)| RayHit {
            t,
            point: add_scaled(origin, t, dir),
            // Gradient of z = h00 + a fx + b fy is (a/s, b/s).
            normal: normalize([-a / s, -b / s, 1.0]),
        })
    }

    /// Walks the cells the ray crosses for `t` in `[t0, t1]` (Amanatides-Woo
    /// traversal) and returns the first triangle hit.
    fn dda(&self, origin: Vec3, dir: Vec3, t0: f64, t1: f64) -> Option<RayHit> {
        let s = self.spacing;
        let p = add_scaled(origin, t0, dir);
        let gx = (p[0] - self.origin.0) * self.inv_spacing;
        let gy = (p[1] - self.origin.1) * self.inv_spacing;
        // Truncation of a non-negative value is its floor (and, unlike
        // f64::floor on baseline x86-64, not a libm call).
        let mut ix = (gx.max(0.0) as usize).min(self.nx - 2) as isize;
        let mut iy = (gy.max(0.0) as usize).min(self.ny - 2) as isize;
        let step_x: isize = if dir[0] > 0.0 { 1 } else { -1 };
        let step_y: isize = if dir[1] > 0.0 { 1 } else { -1 };
        let next_boundary = |i: isize, step: isize, o: f64, d: f64, org: f64| -> (f64, f64) {
            if d == 0.0 {
                return (f64::INFINITY, f64::INFINITY);
            }
            let inv = 1.0 / d;
            let edge = org + (i + if step > 0 { 1 } else { 0 }) as f64 * s;
            ((edge - o) * inv, s * inv.abs())
        };
        let (mut t_max_x, dt_x) = next_boundary(ix, step_x, origin[0], dir[0], self.origin.0);
        let (mut t_max_y, dt_y) = next_boundary(iy, step_y, origin[1], dir[1], self.origin.1);
        let mut t_cell = t0;
        loop {
            let t_next = t_max_x.min(t_max_y).min(t1);
            let cell = iy as usize * (self.nx - 1) + ix as usize;
            let z_lo = (origin[2] + t_cell * dir[2]).min(origin[2] + t_next * dir[2]);
            if z_lo <= self.cell_max[cell] + 1e-12 {
                if let Some(hit) =
                    self.cell_hit(ix as usize, iy as usize, origin, dir, t_cell, t_next)
                {
                    return Some(hit);
                }
            }
            if t_next >= t1 {
                return None;
            }
            if t_max_x < t_max_y {
                ix += step_x;
                t_cell = t_max_x;
                t_max_x += dt_x;
            } else {
                iy += step_y;
                t_cell = t_max_y;
                t_max_y += dt_y;
            }
            if ix < 0 || iy < 0 || ix as usize > self.nx - 2 || iy as usize > self.ny - 2 {
                return None;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_ground_hit_is_exact() {
        let g = FlatGround { z: 0.0 };
        let hit = g.raycast([0.0, 0.0, 0.2], [1.0, 0.0, -1.0], 10.0).unwrap();
        assert!((hit.t - 0.2).abs() < 1e-12);
        assert!(g.raycast([0.0, 0.0, 0.2], [1.0, 0.0, 0.1], 10.0).is_none());
        assert!(g.raycast([0.0, 0.0, 0.2], [1.0, 0.0, -1.0], 0.1).is_none());
    }

    #[test]
    fn profile_rejects_unsorted_and_hits_slope_exactly() {
        assert!(Profile::new(vec![(1.0, 0.0), (0.5, 0.0)]).is_err());
        assert!(Profile::new(vec![]).is_err());
        let p = Profile::descending_slope(1.0, 0.4, 2.0).unwrap();
        assert_eq!(p.height_at(0.0, 5.0), 0.0);
        assert!((p.height_at(2.0, 0.0) + 0.4f64.tan()).abs() < 1e-12);
        // Rays from just before the crest: steeper than the slope (hits it),
        // very steep (hits the run-up), shallow (flies over onto the run-out).
        for &(dz, expect_slope) in &[(-0.6, true), (-3.0, false), (-0.05, false)] {
            let o = [0.9, 0.0, 0.2];
            let d = normalize([1.0, 0.0, dz]);
            let hit = p.raycast(o, d, 100.0).unwrap();
            let ground = p.height_at(hit.point[0], 0.0);
            assert!((hit.point[2] - ground).abs() < 1e-9, "{hit:?}");
            let on_slope = hit.point[0] > 1.0 && hit.point[0] < 3.0;
            assert_eq!(on_slope, expect_slope, "{hit:?}");
            if on_slope {
                assert!(hit.normal[0] > 0.0, "slope normal leans forward");
            }
        }
    }

    #[test]
    fn profile_ray_hits_lie_on_the_profile_in_every_direction() {
        let p = Profile::new(vec![(0.5, 0.0), (1.0, -0.2), (1.5, -0.1), (2.5, -0.3)]).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for k in 0..5000 {
            let o = [
                rng.gen_range(-0.5..3.5),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(0.0..0.4),
            ];
            let d = if k % 10 == 0 {
                [0.0, 0.3, -1.0] // no x component
            } else {
                normalize([
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..-0.05),
                ])
            };
            let hit = p.raycast(o, d, 100.0).expect("downward rays hit");
            assert!(
                (hit.point[2] - p.height_at(hit.point[0], 0.0)).abs() < 1e-9,
                "{o:?} {d:?} {hit:?}"
            );
            for j in 1..100 {
                let q = add_scaled(o, hit.t * j as f64 / 100.0, d);
                assert!(
                    q[2] >= p.height_at(q[0], 0.0) - 1e-9,
                    "ray passed through the ground"
                );
            }
        }
    }

    fn grid() -> HeightGrid {
        HeightGrid::random_uniform((0.5, -1.0), 0.1, 61, 21, 0.06, 7).unwrap()
    }

    #[test]
    fn grid_rejects_bad_shapes() {
        assert!(HeightGrid::new((0.0, 0.0), 0.1, 1, 5, vec![0.0; 5]).is_err());
        assert!(HeightGrid::new((0.0, 0.0), 0.1, 2, 2, vec![0.0; 3]).is_err());
        assert!(HeightGrid::new((0.0, 0.0), 0.0, 2, 2, vec![0.0; 4]).is_err());
        assert!(HeightGrid::new((0.0, 0.0), 0.1, 2, 2, vec![0.0, 0.0, f64::NAN, 0.0]).is_err());
    }

    #[test]
    fn grid_height_interpolates_nodes_and_triangles() {
        let g = HeightGrid::new((0.0, 0.0), 1.0, 2, 2, vec![0.0, 1.0, 2.0, 4.0]).unwrap();
        // Nodes.
        assert_eq!(g.height_at(0.0, 0.0), 0.0);
        assert_eq!(g.height_at(1.0, 0.0), 1.0);
        assert_eq!(g.height_at(0.0, 1.0), 2.0);
        assert_eq!(g.height_at(1.0, 1.0), 4.0);
        // Lower-right triangle (00, 10, 11) at (0.75, 0.25).
        assert!((g.height_at(0.75, 0.25) - (0.75 + 0.25 * 3.0)).abs() < 1e-12);
        // Upper-left triangle (00, 11, 01) at (0.25, 0.75).
        assert!((g.height_at(0.25, 0.75) - (0.25 * 2.0 + 0.75 * 2.0)).abs() < 1e-12);
        assert_eq!(g.height_at(-0.1, 0.5), 0.0);
    }

    #[test]
    fn grid_ray_hits_lie_on_height_at() {
        let g = grid();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut n_grid = 0;
        for _ in 0..20_000 {
            let o = [
                rng.gen_range(-1.0..7.5),
                rng.gen_range(-1.5..1.5),
                rng.gen_range(0.07..0.4),
            ];
            let d = normalize([
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..-0.05),
            ]);
            let hit = g.raycast(o, d, 50.0).expect("a downward ray hits");
            let ground = g.height_at(hit.point[0], hit.point[1]);
            let on_wall = hit.normal[2] == 0.0;
            if !on_wall {
                assert!(
                    (hit.point[2] - ground).abs() < 1e-9,
                    "{o:?} {d:?} {hit:?} ground {ground}"
                );
            }
            if g.inside(hit.point[0], hit.point[1]) && !on_wall {
                n_grid += 1;
            }
            // Dense sampling along the ray before the hit stays above ground.
            for k in 1..200 {
                let t = hit.t * k as f64 / 200.0;
                let p = add_scaled(o, t, d);
                assert!(
                    p[2] >= g.height_at(p[0], p[1]) - 1e-9,
                    "ray passed through the ground"
                );
            }
        }
        assert!(n_grid > 5000, "most rays land on the grid ({n_grid})");
    }

    /// Independent reference: Moller-Trumbore against a triangle.
    fn ray_triangle(o: Vec3, d: Vec3, tri: &[Vec3; 3]) -> Option<f64> {
        use crate::pose::{cross, dot, sub};
        let (e1, e2) = (sub(tri[1], tri[0]), sub(tri[2], tri[0]));
        let p = cross(d, e2);
        let det = dot(e1, p);
        if det.abs() < 1e-15 {
            return None;
        }
        let s = sub(o, tri[0]);
        let u = dot(s, p) / det;
        let q = cross(s, e1);
        let v = dot(d, q) / det;
        if !(0.0..=1.0).contains(&u) || v < 0.0 || u + v > 1.0 {
            return None;
        }
        Some(dot(e2, q) / det)
    }

    #[test]
    fn grid_raycast_matches_brute_force_over_all_triangles() {
        let g = grid();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut compared = 0;
        for _ in 0..300 {
            // Rays from a camera-like height that land well inside the grid.
            let o = [
                rng.gen_range(0.0..5.5),
                rng.gen_range(-0.7..0.7),
                rng.gen_range(0.07..0.3),
            ];
            let d = normalize([
                rng.gen_range(0.2..1.0),
                rng.gen_range(-0.3..0.3),
                rng.gen_range(-1.0..-0.1),
            ]);
            let mut best = f64::INFINITY;
            for iy in 0..g.ny - 1 {
                for ix in 0..g.nx - 1 {
                    for k in 0..2 {
                        if let Some(t) = ray_triangle(o, d, &g.triangle(ix, iy, k)) {
                            if t >= 0.0 {
                                best = best.min(t);
                            }
                        }
                    }
                }
            }
            let hit = g.raycast(o, d, 50.0).unwrap();
            let p = add_scaled(o, best, d);
            if g.inside(p[0], p[1]) {
                assert!(
                    (hit.t - best).abs() < 1e-9,
                    "dda {} vs brute force {best}",
                    hit.t
                );
                compared += 1;
            }
        }
        assert!(compared > 250);
    }

    #[test]
    fn ray_from_inside_ground_hits_at_zero() {
        let g = grid();
        let hit = g.raycast([1.0, 0.0, -0.01], [1.0, 0.0, 0.0], 1.0).unwrap();
        assert_eq!(hit.t, 0.0);
    }
}
