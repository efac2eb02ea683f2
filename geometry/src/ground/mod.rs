//! The terrain surface, defined once: the ground the ODE plant collides with (physics-ode
//! builds its plane or trimesh from it) and the ground the trunk camera images (vision ray
//! casts and rasterizes it).
//!
//! Three shapes, each a height function `z(x, y)` with a single value everywhere:
//! - [`Plane`]: `z = const` (flat worlds; ODE's plane geom);
//! - [`Profile`]: a piecewise-linear `z(x)`, constant in y and beyond its ends (slopes);
//! - [`HeightGrid`]: a regular grid of node heights split into two triangles per cell along
//!   the lower-left to upper-right diagonal, the plane z = 0 outside (height maps).
//!
//! [`Ground`] is the enum of the three, and [`TriangleMesh`] the triangles of a finite piece of
//! a profile or a grid (the trimesh handed to ODE, the mesh a replay draws).

mod grid;
mod profile;

pub use grid::HeightGrid;
pub use profile::Profile;

use crate::math::{Point, Vector};

/// A bad surface description; the message names the value and what a valid one looks like.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SurfaceError {
    /// A profile or grid that is not a valid height function.
    #[error("invalid terrain surface: {reason}")]
    Invalid {
        /// What is wrong, with the offending value.
        reason: String,
    },
}

/// The horizontal plane `z = z` everywhere.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Plane {
    /// Height of the plane, metres.
    pub z: f64,
}

/// The ground of a world: one of the three shapes.
#[derive(Debug, Clone, PartialEq)]
pub enum Ground {
    /// Flat worlds.
    Plane(Plane),
    /// Slope worlds.
    Profile(Profile),
    /// Height maps.
    Grid(HeightGrid),
}

impl Ground {
    /// Ground height z at (x, y).
    #[inline]
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        match self {
            Ground::Plane(p) => p.z,
            Ground::Profile(p) => p.height_at(x),
            Ground::Grid(g) => g.height_at(x, y),
        }
    }

    /// Unit normal of the ground's large-scale surface at x (the reference for a tilt test):
    /// the profile's normal on slopes, +z on planes and on height maps, whose random field has
    /// no mean slope.
    #[inline]
    pub fn reference_normal(&self, x: f64) -> Vector {
        match self {
            Ground::Profile(p) => p.normal_at(x),
            _ => Vector::z(),
        }
    }
}

/// Triangles over shared vertices, counter-clockwise seen from above (normals point up).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TriangleMesh {
    /// Vertices (m).
    pub vertices: Vec<Point>,
    /// Vertex indices of each triangle.
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleMesh {
    /// The vertices as x, y, z triples and the indices as one array, three per triangle: the
    /// buffers a trimesh collider or a vertex buffer takes.
    pub fn into_buffers(self) -> (Vec<f64>, Vec<u32>) {
        let v = self.vertices.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
        let t = self.triangles.into_iter().flatten().collect();
        (v, t)
    }

    /// The corner points of triangle `i`.
    pub fn triangle(&self, i: usize) -> [Point; 3] {
        self.triangles[i].map(|k| self.vertices[k as usize])
    }

    /// Appends `other`'s vertices and triangles (its indices shifted past ours).
    pub fn append(&mut self, other: TriangleMesh) {
        let base = self.vertices.len() as u32;
        self.vertices.extend(other.vertices);
        self.triangles
            .extend(other.triangles.into_iter().map(|t| t.map(|k| k + base)));
    }
}

/// Height at (x, y) of the plane through triangle `t`, if (x, y) lies in the triangle's
/// footprint (barycentric coordinates, 1e-12 slack on its edges); `None` otherwise or for a
/// vertical triangle.
pub fn triangle_height(t: &[Point; 3], x: f64, y: f64) -> Option<f64> {
    let [a, b, c] = t;
    let det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if det == 0.0 {
        return None;
    }
    let u = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det;
    let v = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
    let eps = 1e-12;
    (u >= -eps && v >= -eps && u + v <= 1.0 + eps).then(|| a.z + u * (b.z - a.z) + v * (c.z - a.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shape_answers_through_the_enum() {
        let plane = Ground::Plane(Plane { z: 0.25 });
        assert_eq!(plane.height_at(3.0, -7.0), 0.25);
        assert_eq!(plane.reference_normal(1.0), Vector::z());
        let slope = Ground::Profile(Profile::descending_slope(1.0, 0.4, 2.0).unwrap());
        assert!((slope.height_at(2.0, 9.0) + 0.4f64.tan()).abs() < 1e-12);
        let n = slope.reference_normal(1.5);
        assert!((n.x - 0.4f64.sin()).abs() < 1e-12 && (n.z - 0.4f64.cos()).abs() < 1e-12);
    }

    #[test]
    fn buffers_keep_the_triangles() {
        let g = HeightGrid::new((0.0, 0.0), 0.5, 3, 2, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0]).unwrap();
        let m = g.mesh();
        let (v, t) = m.clone().into_buffers();
        assert_eq!(
            (v.len(), t.len()),
            (3 * m.vertices.len(), 3 * m.triangles.len())
        );
        for (i, tri) in t.chunks(3).enumerate() {
            let p = |k: u32| {
                Point::new(
                    v[3 * k as usize],
                    v[3 * k as usize + 1],
                    v[3 * k as usize + 2],
                )
            };
            assert_eq!([p(tri[0]), p(tri[1]), p(tri[2])], m.triangle(i));
        }
    }
}
