//! A piecewise-linear height profile `z(x)`: the flat and slope worlds.

use super::{SurfaceError, TriangleMesh};
use crate::math::{Point, Vector};

/// A piecewise-linear profile `z(x)` through (x, z) points strictly increasing in x, constant
/// in y and constant beyond its first and last points.
///
/// A knot belongs to the segment that starts there, so `z` at a knot is the knot's own value,
/// exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    points: Vec<(f64, f64)>,
}

impl Profile {
    /// A profile through `points` = (x, z) pairs, strictly increasing in x (at least one).
    pub fn new(points: Vec<(f64, f64)>) -> Result<Self, SurfaceError> {
        let bad = |reason: String| Err(SurfaceError::Invalid { reason });
        if points.is_empty() {
            return bad("a profile needs at least one (x, z) point".into());
        }
        if let Some(p) = points
            .iter()
            .find(|p| !(p.0.is_finite() && p.1.is_finite()))
        {
            return bad(format!("profile point {p:?} is not finite"));
        }
        if let Some(w) = points.windows(2).find(|w| w[1].0 <= w[0].0) {
            return bad(format!(
                "profile points must be sorted by strictly increasing x, but {:?} is followed by {:?}",
                w[0], w[1]
            ));
        }
        Ok(Self { points })
    }

    /// The slope world: flat at `z = 0` up to `x_start`, then descending at `angle` radians
    /// (positive = down in +x) over the horizontal `length`, then flat again.
    pub fn descending_slope(x_start: f64, angle: f64, length: f64) -> Result<Self, SurfaceError> {
        Self::new(vec![
            (x_start, 0.0),
            (x_start + length, -length * angle.tan()),
        ])
    }

    /// The (x, z) points.
    #[inline]
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    /// Index of the segment [i, i+1) containing x, or None beyond the ends.
    #[inline]
    fn segment(&self, x: f64) -> Option<usize> {
        let n = self.points.len();
        if n < 2 || x < self.points[0].0 || x >= self.points[n - 1].0 {
            return None;
        }
        Some(self.points.partition_point(|p| p.0 <= x) - 1)
    }

    /// Height z at x (any y).
    #[inline]
    pub fn height_at(&self, x: f64) -> f64 {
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

    /// dz/dx at x (0 beyond the ends).
    #[inline]
    pub fn slope_at(&self, x: f64) -> f64 {
        match self.segment(x) {
            None => 0.0,
            Some(i) => {
                let (a, b) = (self.points[i], self.points[i + 1]);
                (b.1 - a.1) / (b.0 - a.0)
            }
        }
    }

    /// Unit upward normal at x: `(-s, 0, 1) / |(-s, 0, 1)|` for the slope s there.
    #[inline]
    pub fn normal_at(&self, x: f64) -> Vector {
        Vector::new(-self.slope_at(x), 0.0, 1.0).normalize()
    }

    /// The surface over `x_from..x_to` and `y_from..y_to` as a strip of two triangles per
    /// segment, with a node at both ends and at every knot in between: exactly the profile
    /// there.
    pub fn mesh(&self, x_from: f64, x_to: f64, y_from: f64, y_to: f64) -> TriangleMesh {
        let mut xs = vec![x_from];
        xs.extend(
            self.points
                .iter()
                .map(|p| p.0)
                .filter(|&x| x > x_from && x < x_to),
        );
        xs.push(x_to);
        let mut mesh = TriangleMesh::default();
        for &x in &xs {
            let z = self.height_at(x);
            mesh.vertices
                .extend([Point::new(x, y_from, z), Point::new(x, y_to, z)]);
        }
        for k in 0..xs.len() as u32 - 1 {
            // (x_k, y_from), (x_k+1, y_from), (x_k+1, y_to) and (x_k, y_from), (x_k+1, y_to), (x_k, y_to)
            let (a, b, c, d) = (2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1);
            mesh.triangles.extend([[a, b, c], [a, c, d]]);
        }
        mesh
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_what_is_not_a_height_function() {
        assert!(Profile::new(vec![(1.0, 0.0), (0.5, 0.0)]).is_err());
        assert!(Profile::new(vec![]).is_err());
        let e = Profile::new(vec![(0.0, f64::NAN)]).unwrap_err();
        assert!(e.to_string().contains("not finite"), "{e}");
    }

    #[test]
    fn slope_heights_knots_and_normal() {
        let p = Profile::descending_slope(1.0, 0.4, 2.0).unwrap();
        assert_eq!(p.height_at(0.0), 0.0);
        assert!((p.height_at(2.0) + 0.4f64.tan()).abs() < 1e-12);
        // a knot has its own value exactly; beyond the ends the profile is constant
        assert_eq!(p.height_at(3.0), p.points()[1].1);
        assert_eq!(p.height_at(30.0), p.points()[1].1);
        assert_eq!(p.slope_at(0.5), 0.0);
        assert!((p.slope_at(1.0) + 0.4f64.tan()).abs() < 1e-12);
        let n = p.normal_at(1.5);
        assert!((n.x - 0.4f64.sin()).abs() < 1e-12 && (n.z - 0.4f64.cos()).abs() < 1e-12);
    }

    #[test]
    fn mesh_is_the_profile_and_faces_up() {
        let p = Profile::new(vec![(0.5, 0.0), (1.0, -0.2), (1.5, -0.1)]).unwrap();
        let m = p.mesh(-1.0, 3.0, -2.0, 2.0);
        let xs: Vec<f64> = m.vertices.iter().step_by(2).map(|v| v.x).collect();
        assert_eq!(xs, vec![-1.0, 0.5, 1.0, 1.5, 3.0]);
        for v in &m.vertices {
            assert_eq!(v.z, p.height_at(v.x));
        }
        for i in 0..m.triangles.len() {
            let [a, b, c] = m.triangle(i);
            assert!((b - a).cross(&(c - a)).z > 0.0, "triangle {i} faces up");
        }
    }
}
