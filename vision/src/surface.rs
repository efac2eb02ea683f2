//! Ray casting the terrain the camera images: the [`Surface`] trait and its implementations
//! for the ground shapes of the `geometry` crate ([`Plane`], [`Profile`], [`HeightGrid`] and
//! the [`Ground`] enum of the three), which the plant collides with too.
//!
//! Every ray cast here is exact for the piecewise-planar geometry it describes (no fixed-step
//! marching), so an image pixel sees the same point an ODE ray against the plant's
//! plane/trimesh would see.

use geometry::{Ground, HeightGrid, Plane, Point, Profile, Vector};

/// Where a ray met the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    /// Ray parameter: the hit is at `origin + t * dir` (so `t` is a distance
    /// in metres when `dir` is a unit vector).
    pub t: f64,
    /// The hit point in world coordinates.
    pub point: Point,
    /// Unit surface normal at the hit, pointing out of the ground.
    pub normal: Vector,
}

/// A terrain surface in world coordinates (x forward, y left, z up) that
/// can be ray cast and queried for its height.
pub trait Surface: Send + Sync {
    /// Ground height z at world (x, y).
    fn height_at(&self, x: f64, y: f64) -> f64;

    /// First intersection of the ray `origin + t * dir`, `0 <= t <= max_t`,
    /// with the ground, entering it from above. `dir` need not be unit
    /// length. A ray that starts inside the ground hits at `t = 0`.
    fn raycast(&self, origin: Point, dir: Vector, max_t: f64) -> Option<RayHit>;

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

/// A reference to a surface, or a box holding one, is that surface: every method forwards,
/// the defaults included (a wrapped grid or plane keeps the camera's fast paths).
macro_rules! forward_surface {
    ($($pointer:ty),+) => {$(
        impl<S: Surface + ?Sized> Surface for $pointer {
            fn height_at(&self, x: f64, y: f64) -> f64 {
                (**self).height_at(x, y)
            }
            fn raycast(&self, origin: Point, dir: Vector, max_t: f64) -> Option<RayHit> {
                (**self).raycast(origin, dir, max_t)
            }
            fn as_height_grid(&self) -> Option<&HeightGrid> {
                (**self).as_height_grid()
            }
            fn as_flat(&self) -> Option<f64> {
                (**self).as_flat()
            }
        }
    )+};
}

forward_surface!(&S, Box<S>);

/// The plant's ground, whichever shape it is (enum dispatch: the renderer's per-pixel ray
/// cast is a direct call).
impl Surface for Ground {
    fn height_at(&self, x: f64, y: f64) -> f64 {
        Ground::height_at(self, x, y)
    }
    fn raycast(&self, origin: Point, dir: Vector, max_t: f64) -> Option<RayHit> {
        match self {
            Ground::Plane(s) => s.raycast(origin, dir, max_t),
            Ground::Profile(s) => s.raycast(origin, dir, max_t),
            Ground::Grid(s) => s.raycast(origin, dir, max_t),
        }
    }
    fn as_height_grid(&self) -> Option<&HeightGrid> {
        match self {
            Ground::Grid(g) => Some(g),
            _ => None,
        }
    }
    fn as_flat(&self) -> Option<f64> {
        match self {
            Ground::Plane(p) => Some(p.z),
            _ => None,
        }
    }
}

/// `v / |v|`, or `v` itself when it is zero.
fn unit_or_zero(v: Vector) -> Vector {
    v.try_normalize(0.0).unwrap_or(v)
}

/// Intersection with the horizontal plane `z = h` on `[t0, t1]`.
fn plane_hit(origin: Point, dir: Vector, h: f64, t0: f64, t1: f64) -> Option<RayHit> {
    if origin.z + t0 * dir.z <= h {
        // Already at or below the plane at the start of the interval.
        let t = t0.max(0.0);
        return Some(RayHit {
            t,
            point: origin + dir * t,
            normal: Vector::z(),
        });
    }
    if dir.z >= 0.0 {
        return None;
    }
    let t = (h - origin.z) / dir.z;
    (t >= t0 && t <= t1).then(|| RayHit {
        t,
        point: origin + dir * t,
        normal: Vector::z(),
    })
}

impl Surface for Plane {
    fn height_at(&self, _x: f64, _y: f64) -> f64 {
        self.z
    }
    fn raycast(&self, origin: Point, dir: Vector, max_t: f64) -> Option<RayHit> {
        plane_hit(origin, dir, self.z, 0.0, max_t)
    }
    fn as_flat(&self) -> Option<f64> {
        Some(self.z)
    }
}

impl Surface for Profile {
    fn height_at(&self, x: f64, _y: f64) -> f64 {
        Profile::height_at(self, x)
    }

    fn raycast(&self, origin: Point, dir: Vector, max_t: f64) -> Option<RayHit> {
        // g(t) = ray z - ground z is linear in t between the t's at which the
        // ray crosses the profile's knots, so the first sign change is found
        // exactly by walking those breakpoints in order.
        let g = |t: f64| origin.z + t * dir.z - Profile::height_at(self, origin.x + t * dir.x);
        let finish = |t: f64, t0: f64, t1: f64| RayHit {
            t,
            point: origin + dir * t,
            normal: self.normal_at(origin.x + 0.5 * (t0 + t1) * dir.x),
        };
        let g0 = g(0.0);
        if g0 <= 0.0 {
            return Some(finish(0.0, 0.0, 0.0));
        }
        let points = self.points();
        let n = points.len();
        let knot_t = |k: usize| {
            // Knots in the order the ray meets them.
            let p = if dir.x > 0.0 {
                points[k]
            } else {
                points[n - 1 - k]
            };
            (p.0 - origin.x) / dir.x
        };
        let knots = if dir.x == 0.0 { 0 } else { n };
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

/// Where the grid seen as a solid block (its footprint extruded down from the node heights)
/// meets a ray: a ray that passes under the mesh is stopped by the vertical side walls
/// where the border heights differ from 0, so it cannot pass under the terrain.
impl Surface for HeightGrid {
    fn as_height_grid(&self) -> Option<&HeightGrid> {
        Some(self)
    }

    fn height_at(&self, x: f64, y: f64) -> f64 {
        HeightGrid::height_at(self, x, y)
    }

    fn raycast(&self, origin: Point, dir: Vector, max_t: f64) -> Option<RayHit> {
        if origin.z <= self.max_height()
            && self.contains(origin.x, origin.y)
            && origin.z <= self.height_at(origin.x, origin.y)
        {
            return Some(RayHit {
                t: 0.0,
                point: origin,
                normal: Vector::z(),
            });
        }
        let Some(span) = footprint_span(self, origin, dir, max_t) else {
            return plane_hit(origin, dir, 0.0, 0.0, max_t);
        };
        // Outside the footprint before entering it: the plane z = 0, or the side wall.
        if span.t_in > 0.0 {
            if let Some(hit) = plane_hit(origin, dir, 0.0, 0.0, span.t_in) {
                return Some(hit);
            }
            let p = origin + dir * span.t_in;
            if p.z < self.height_at(p.x, p.y) {
                // Entering through the side of the block: a vertical wall.
                let mut normal = Vector::zeros();
                if let Some(a) = span.enter_axis {
                    normal[a] = -dir[a].signum();
                }
                return Some(RayHit {
                    t: span.t_in,
                    point: p,
                    normal,
                });
            }
        }
        // Over the grid: skip to where the ray comes down to the highest
        // node, then walk the cells with a 2D DDA and test both triangles.
        let mut t = span.t_in;
        if origin.z + t * dir.z > self.max_height() {
            if dir.z >= 0.0 {
                t = f64::INFINITY;
            } else {
                t = t.max((self.max_height() - origin.z) / dir.z);
            }
        }
        if t <= span.t_out {
            if let Some(hit) = dda(self, origin, dir, t, span.t_out) {
                return Some(hit);
            }
        }
        if span.t_out >= max_t {
            return None;
        }
        leaving_hit(self, origin, dir, span.t_out, max_t)
    }
}

/// The ray's parameter interval over a grid's footprint.
struct FootprintSpan {
    t_in: f64,
    t_out: f64,
    /// The axis (0: x, 1: y) whose boundary the ray crosses last on entering, if any.
    enter_axis: Option<usize>,
}

/// The parameter interval `[t_in, t_out]` (within `[0, max_t]`) in which the ray's (x, y)
/// lies over the grid's footprint; `None` if it never does.
fn footprint_span(g: &HeightGrid, origin: Point, dir: Vector, max_t: f64) -> Option<FootprintSpan> {
    let (x0, y0) = g.origin();
    let mut span = FootprintSpan {
        t_in: 0.0,
        t_out: max_t,
        enter_axis: None,
    };
    for (axis, lo, hi) in [(0usize, x0, g.x_max()), (1, y0, g.y_max())] {
        if dir[axis] == 0.0 {
            if origin[axis] < lo || origin[axis] > hi {
                span.t_out = -1.0;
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
        if ta > span.t_in {
            span.t_in = ta;
            span.enter_axis = Some(axis);
        }
        span.t_out = span.t_out.min(tb);
    }
    (span.t_in <= span.t_out).then_some(span)
}

/// The hit of a ray that leaves the footprint at `t_out` without meeting a triangle: below
/// z = 0 it meets the inner side of the step up to the surrounding plane, else the plane.
fn leaving_hit(
    g: &HeightGrid,
    origin: Point,
    dir: Vector,
    t_out: f64,
    max_t: f64,
) -> Option<RayHit> {
    let p = origin + dir * t_out;
    if p.z < 0.0 {
        let (x0, y0) = g.origin();
        let mut normal = Vector::zeros();
        for (a, (lo, hi)) in [(x0, g.x_max()), (y0, g.y_max())].into_iter().enumerate() {
            if (p[a] - lo).abs() < 1e-9 || (p[a] - hi).abs() < 1e-9 {
                normal[a] = -dir[a].signum();
            }
        }
        return Some(RayHit {
            t: t_out,
            point: p,
            normal: unit_or_zero(normal),
        });
    }
    plane_hit(origin, dir, 0.0, t_out, max_t)
}

/// First hit of the ray on the two triangles of cell (ix, iy), for the ray's stretch
/// `[t0, t1]` over that cell. Each triangle is a plane `z = h00 + a fx + b fy` in cell
/// coordinates (fx, fy in [0, 1], [`HeightGrid::triangle_gradient`]); the ray meets it at one
/// t, which counts if it lies in the stretch and on the triangle's side of the diagonal
/// (fx >= fy for the first). Exact, and a few multiplies instead of two general ray/triangle
/// tests.
#[inline]
fn cell_hit(
    g: &HeightGrid,
    ix: usize,
    iy: usize,
    origin: Point,
    dir: Vector,
    t0: f64,
    t1: f64,
) -> Option<RayHit> {
    const EPS: f64 = 1e-9;
    let s = g.spacing();
    let cell = g.cell_heights(ix, iy);
    let inv = g.inv_spacing();
    let (gx0, gy0) = g.origin();
    let fx0 = (origin.x - (gx0 + ix as f64 * s)) * inv;
    let fy0 = (origin.y - (gy0 + iy as f64 * s)) * inv;
    let (dfx, dfy) = (dir.x * inv, dir.y * inv);
    let mut best: Option<(f64, f64, f64)> = None;
    for k in 0..2 {
        let (a, b) = HeightGrid::triangle_gradient(cell, k);
        let denom = dir.z - a * dfx - b * dfy;
        if denom.abs() < 1e-300 {
            continue;
        }
        let num = cell[0] + a * fx0 + b * fy0 - origin.z;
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
        let side = if k == 0 { fx - fy } else { fy - fx };
        if side < -EPS || fx < -EPS || fy < -EPS || fx > 1.0 + EPS || fy > 1.0 + EPS {
            continue;
        }
        if best.is_none_or(|bst| t < bst.0) {
            best = Some((t, a, b));
        }
    }
    best.map(|(t, a, b)| RayHit {
        t,
        point: origin + dir * t,
        // Gradient of z = h00 + a fx + b fy is (a/s, b/s).
        normal: Vector::new(-a / s, -b / s, 1.0).normalize(),
    })
}

/// Walks the cells the ray crosses for `t` in `[t0, t1]` (Amanatides-Woo traversal) and
/// returns the first triangle hit.
fn dda(g: &HeightGrid, origin: Point, dir: Vector, t0: f64, t1: f64) -> Option<RayHit> {
    let s = g.spacing();
    let (gx0, gy0) = g.origin();
    let (nx, ny) = (g.nx(), g.ny());
    let p = origin + dir * t0;
    let gx = (p.x - gx0) * g.inv_spacing();
    let gy = (p.y - gy0) * g.inv_spacing();
    // Truncation of a non-negative value is its floor (and, unlike
    // f64::floor on baseline x86-64, not a libm call).
    let mut ix = (gx.max(0.0) as usize).min(nx - 2) as isize;
    let mut iy = (gy.max(0.0) as usize).min(ny - 2) as isize;
    let step_x: isize = if dir.x > 0.0 { 1 } else { -1 };
    let step_y: isize = if dir.y > 0.0 { 1 } else { -1 };
    let next_boundary = |i: isize, step: isize, o: f64, d: f64, org: f64| -> (f64, f64) {
        if d == 0.0 {
            return (f64::INFINITY, f64::INFINITY);
        }
        let inv = 1.0 / d;
        let edge = org + (i + if step > 0 { 1 } else { 0 }) as f64 * s;
        ((edge - o) * inv, s * inv.abs())
    };
    let (mut t_max_x, dt_x) = next_boundary(ix, step_x, origin.x, dir.x, gx0);
    let (mut t_max_y, dt_y) = next_boundary(iy, step_y, origin.y, dir.y, gy0);
    let mut t_cell = t0;
    loop {
        let t_next = t_max_x.min(t_max_y).min(t1);
        let cell = iy as usize * (nx - 1) + ix as usize;
        let z_lo = (origin.z + t_cell * dir.z).min(origin.z + t_next * dir.z);
        if z_lo <= g.cell_max_height(cell) + 1e-12 {
            if let Some(hit) = cell_hit(g, ix as usize, iy as usize, origin, dir, t_cell, t_next) {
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
        if ix < 0 || iy < 0 || ix as usize > nx - 2 || iy as usize > ny - 2 {
            return None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::ops::Range;

    fn unit(x: f64, y: f64, z: f64) -> Vector {
        Vector::new(x, y, z).normalize()
    }

    /// A point drawn uniformly from the box of the three coordinate ranges (x, y, z, drawn
    /// in that order).
    fn random_point(rng: &mut ChaCha8Rng, [x, y, z]: [Range<f64>; 3]) -> Point {
        Point::new(rng.gen_range(x), rng.gen_range(y), rng.gen_range(z))
    }

    /// The direction of a vector drawn as [`random_point`] draws a point.
    fn random_unit(rng: &mut ChaCha8Rng, [x, y, z]: [Range<f64>; 3]) -> Vector {
        unit(rng.gen_range(x), rng.gen_range(y), rng.gen_range(z))
    }

    /// `n` rays from seed `seed`: each an origin drawn from the box `origins` (as
    /// [`random_point`] draws), then a direction drawn from the box `directions` (as
    /// [`random_unit`] draws).
    fn random_rays(
        seed: u64,
        n: usize,
        origins: [Range<f64>; 3],
        directions: [Range<f64>; 3],
    ) -> impl Iterator<Item = (Point, Vector)> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(move |_| {
            let o = random_point(&mut rng, origins.clone());
            (o, random_unit(&mut rng, directions.clone()))
        })
    }

    /// Dense sampling of the ray from `o` along `d`, at `samples - 1` points before its hit at
    /// `t`, stays above the ground of `height`.
    fn assert_above_ground_before_hit(
        o: Point,
        d: Vector,
        t: f64,
        samples: usize,
        height: impl Fn(&Point) -> f64,
    ) {
        for j in 1..samples {
            let q = o + d * (t * j as f64 / samples as f64);
            assert!(q.z >= height(&q) - 1e-9, "ray passed through the ground");
        }
    }

    #[test]
    fn flat_ground_hit_is_exact() {
        let g = Plane { z: 0.0 };
        let o = Point::new(0.0, 0.0, 0.2);
        let hit = g.raycast(o, Vector::new(1.0, 0.0, -1.0), 10.0).unwrap();
        assert!((hit.t - 0.2).abs() < 1e-12);
        assert!(g.raycast(o, Vector::new(1.0, 0.0, 0.1), 10.0).is_none());
        assert!(g.raycast(o, Vector::new(1.0, 0.0, -1.0), 0.1).is_none());
    }

    #[test]
    fn profile_ray_hits_the_slope_exactly() {
        let p = Profile::descending_slope(1.0, 0.4, 2.0).unwrap();
        // Rays from just before the crest: steeper than the slope (hits it),
        // very steep (hits the run-up), shallow (flies over onto the run-out).
        for &(dz, expect_slope) in &[(-0.6, true), (-3.0, false), (-0.05, false)] {
            let o = Point::new(0.9, 0.0, 0.2);
            let hit = p.raycast(o, unit(1.0, 0.0, dz), 100.0).unwrap();
            let ground = p.height_at(hit.point.x);
            assert!((hit.point.z - ground).abs() < 1e-9, "{hit:?}");
            let on_slope = hit.point.x > 1.0 && hit.point.x < 3.0;
            assert_eq!(on_slope, expect_slope, "{hit:?}");
            if on_slope {
                assert!(hit.normal.x > 0.0, "slope normal leans forward");
            }
        }
    }

    #[test]
    fn profile_ray_hits_lie_on_the_profile_in_every_direction() {
        let p = Profile::new(vec![(0.5, 0.0), (1.0, -0.2), (1.5, -0.1), (2.5, -0.3)]).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for k in 0..5000 {
            let o = random_point(&mut rng, [-0.5..3.5, -1.0..1.0, 0.0..0.4]);
            let d = if k % 10 == 0 {
                Vector::new(0.0, 0.3, -1.0) // no x component
            } else {
                random_unit(&mut rng, [-1.0..1.0, -1.0..1.0, -1.0..-0.05])
            };
            let hit = p.raycast(o, d, 100.0).expect("downward rays hit");
            assert!(
                (hit.point.z - p.height_at(hit.point.x)).abs() < 1e-9,
                "{o:?} {d:?} {hit:?}"
            );
            assert_above_ground_before_hit(o, d, hit.t, 100, |q| p.height_at(q.x));
        }
    }

    /// A 60 x 20-cell grid of random heights whose border is not at 0 (walls).
    fn grid() -> HeightGrid {
        crate::demo::demo_height_grid(0.06, 7).unwrap()
    }

    #[test]
    fn grid_ray_hits_lie_on_height_at() {
        let g = grid();
        let mut n_grid = 0;
        let origins = [-1.0..7.5, -1.5..1.5, 0.07..0.4];
        for (o, d) in random_rays(1, 20_000, origins, [-1.0..1.0, -1.0..1.0, -1.0..-0.05]) {
            let hit = g.raycast(o, d, 50.0).expect("a downward ray hits");
            let ground = g.height_at(hit.point.x, hit.point.y);
            let on_wall = hit.normal.z == 0.0;
            if !on_wall {
                assert!(
                    (hit.point.z - ground).abs() < 1e-9,
                    "{o:?} {d:?} {hit:?} ground {ground}"
                );
            }
            if g.contains(hit.point.x, hit.point.y) && !on_wall {
                n_grid += 1;
            }
            assert_above_ground_before_hit(o, d, hit.t, 200, |q| g.height_at(q.x, q.y));
        }
        assert!(n_grid > 5000, "most rays land on the grid ({n_grid})");
    }

    /// Independent reference: Moller-Trumbore against a triangle.
    fn ray_triangle(o: Point, d: Vector, tri: &[Point; 3]) -> Option<f64> {
        let (e1, e2) = (tri[1] - tri[0], tri[2] - tri[0]);
        let p = d.cross(&e2);
        let det = e1.dot(&p);
        if det.abs() < 1e-15 {
            return None;
        }
        let s = o - tri[0];
        let u = s.dot(&p) / det;
        let q = s.cross(&e1);
        let v = d.dot(&q) / det;
        if !(0.0..=1.0).contains(&u) || v < 0.0 || u + v > 1.0 {
            return None;
        }
        Some(e2.dot(&q) / det)
    }

    #[test]
    fn grid_raycast_matches_brute_force_over_all_triangles() {
        let g = grid();
        let mut compared = 0;
        // Rays from a camera-like height that land well inside the grid.
        let origins = [0.0..5.5, -0.7..0.7, 0.07..0.3];
        for (o, d) in random_rays(2, 300, origins, [0.2..1.0, -0.3..0.3, -1.0..-0.1]) {
            let mut best = f64::INFINITY;
            for iy in 0..g.ny() - 1 {
                for ix in 0..g.nx() - 1 {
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
            let p = o + d * best;
            if g.contains(p.x, p.y) {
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
        let hit = g
            .raycast(Point::new(1.0, 0.0, -0.01), Vector::x(), 1.0)
            .unwrap();
        assert_eq!(hit.t, 0.0);
    }

    #[test]
    fn the_ground_enum_forwards_every_shape() {
        let g = Ground::Grid(crate::demo::plant_like_height_grid(0.05, 1).unwrap());
        assert!(g.as_height_grid().is_some() && g.as_flat().is_none());
        let o = Point::new(1.0, 0.1, 0.3);
        let d = unit(0.5, 0.1, -1.0);
        assert_eq!(
            g.raycast(o, d, 9.0),
            g.as_height_grid().unwrap().raycast(o, d, 9.0)
        );
        let p = Ground::Plane(Plane { z: 0.1 });
        assert_eq!(p.as_flat(), Some(0.1));
    }
}
