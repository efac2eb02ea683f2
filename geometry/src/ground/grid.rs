//! A regular grid of node heights and its one triangulation: the height maps.

use super::{SurfaceError, TriangleMesh};
use crate::math::{Point, Vector};
use std::ops::RangeInclusive;

/// A regular grid of node heights, triangulated, with the plane `z = 0` outside its
/// footprint.
///
/// Node (ix, iy) sits at `(x0 + ix * spacing, y0 + iy * spacing)` with height
/// `heights[iy * nx + ix]`. Cell (ix, iy) is split along its (ix, iy)-(ix+1, iy+1) diagonal into
/// triangle 0, (ix,iy),(ix+1,iy),(ix+1,iy+1) (below the diagonal), and triangle 1,
/// (ix,iy),(ix+1,iy+1),(ix,iy+1) ([`Self::CELL_TRIANGLES`]). In cell coordinates
/// `fx, fy` in [0, 1] triangle k is the plane `z = h00 + a fx + b fy` with `(a, b)` of
/// [`Self::triangle_gradient`]: every user of the surface (height, ray cast, rasterizer, mesh)
/// goes through these, so they all see the same triangles.
///
/// The grid also keeps the bounds a ray caster needs (highest node of each cell and of the
/// grid), computed once here.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightGrid {
    origin: (f64, f64),
    spacing: f64,
    nx: usize,
    ny: usize,
    heights: Vec<f64>,
    /// Highest node of each cell, index `iy * (nx - 1) + ix`.
    cell_max: Vec<f64>,
    max_height: f64,
    inv_spacing: f64,
    /// No node below 0 and every border node at 0.
    flat_border: bool,
}

/// Largest accepted number of nodes, to catch unit mistakes (a 1 mm grid of a 10 m world)
/// before they allocate gigabytes.
const MAX_GRID_NODES: usize = 4_000_000;

impl HeightGrid {
    /// The two triangles of a cell as node offsets (dx, dy) from its corner (ix, iy),
    /// counter-clockwise seen from above.
    pub const CELL_TRIANGLES: [[(usize, usize); 3]; 2] =
        [[(0, 0), (1, 0), (1, 1)], [(0, 0), (1, 1), (0, 1)]];

    /// A grid of `nx * ny` nodes (each at least 2) with origin (x0, y0), node spacing
    /// `spacing` (m) and the given heights (`heights.len() == nx * ny`, index `iy * nx + ix`).
    pub fn new(
        origin: (f64, f64),
        spacing: f64,
        nx: usize,
        ny: usize,
        heights: Vec<f64>,
    ) -> Result<Self, SurfaceError> {
        validate(origin, spacing, nx, ny, &heights)?;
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

    /// Grid origin (x0, y0): the world position of node (0, 0).
    #[inline]
    pub fn origin(&self) -> (f64, f64) {
        self.origin
    }
    /// Node spacing, metres.
    #[inline]
    pub fn spacing(&self) -> f64 {
        self.spacing
    }
    /// `1 / spacing` (world to cell coordinates is a multiply).
    #[inline]
    pub fn inv_spacing(&self) -> f64 {
        self.inv_spacing
    }
    /// Number of nodes along x.
    #[inline]
    pub fn nx(&self) -> usize {
        self.nx
    }
    /// Number of nodes along y.
    #[inline]
    pub fn ny(&self) -> usize {
        self.ny
    }
    /// Node heights, index `iy * nx + ix`.
    #[inline]
    pub fn heights(&self) -> &[f64] {
        &self.heights
    }
    /// Height of node (ix, iy).
    #[inline]
    pub fn height(&self, ix: usize, iy: usize) -> f64 {
        self.heights[iy * self.nx + ix]
    }
    /// World position of node (ix, iy).
    #[inline]
    pub fn node(&self, ix: usize, iy: usize) -> Point {
        Point::new(
            self.origin.0 + ix as f64 * self.spacing,
            self.origin.1 + iy as f64 * self.spacing,
            self.height(ix, iy),
        )
    }
    /// x of the last node column.
    #[inline]
    pub fn x_max(&self) -> f64 {
        self.origin.0 + (self.nx - 1) as f64 * self.spacing
    }
    /// y of the last node row.
    #[inline]
    pub fn y_max(&self) -> f64 {
        self.origin.1 + (self.ny - 1) as f64 * self.spacing
    }
    /// Whether (x, y) lies on the grid's footprint (border included).
    #[inline]
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.origin.0 && x <= self.x_max() && y >= self.origin.1 && y <= self.y_max()
    }
    /// Highest node, metres (at least 0, the surrounding plane).
    #[inline]
    pub fn max_height(&self) -> f64 {
        self.max_height
    }
    /// Highest node of cell `iy * (nx - 1) + ix`.
    #[inline]
    pub fn cell_max_height(&self, cell: usize) -> f64 {
        self.cell_max[cell]
    }
    /// Whether no node is below 0 and every border node is 0: the grid then meets the plane
    /// z = 0 around it without a step (no walls), as the plant builds its height maps.
    #[inline]
    pub fn has_flat_border(&self) -> bool {
        self.flat_border
    }

    /// The four corner heights of cell (ix, iy): `[h00, h10, h01, h11]`.
    #[inline]
    pub fn cell_heights(&self, ix: usize, iy: usize) -> [f64; 4] {
        [
            self.height(ix, iy),
            self.height(ix + 1, iy),
            self.height(ix, iy + 1),
            self.height(ix + 1, iy + 1),
        ]
    }

    /// `(a, b)` of triangle `k` (0: below the diagonal, 1: above) of a cell with corner
    /// heights `[h00, h10, h01, h11]`: the triangle is `z = h00 + a fx + b fy` in cell
    /// coordinates.
    #[inline]
    pub fn triangle_gradient(cell: [f64; 4], k: usize) -> (f64, f64) {
        let [h00, h10, h01, h11] = cell;
        if k == 0 {
            (h10 - h00, h11 - h10)
        } else {
            (h11 - h01, h01 - h00)
        }
    }

    /// Unit upward normal of triangle `k` of cell (ix, iy).
    #[inline]
    pub fn triangle_normal(&self, ix: usize, iy: usize, k: usize) -> Vector {
        let (a, b) = Self::triangle_gradient(self.cell_heights(ix, iy), k);
        let s = self.spacing;
        Vector::new(-a / s, -b / s, 1.0).normalize()
    }

    /// The corner points of triangle `k` of cell (ix, iy), counter-clockwise from above.
    pub fn triangle(&self, ix: usize, iy: usize, k: usize) -> [Point; 3] {
        Self::CELL_TRIANGLES[k].map(|(dx, dy)| self.node(ix + dx, iy + dy))
    }

    /// Height at (x, y) on the grid's triangles; z = 0 outside the footprint.
    #[inline]
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        if !self.contains(x, y) {
            return 0.0;
        }
        let gx = (x - self.origin.0) * self.inv_spacing;
        let gy = (y - self.origin.1) * self.inv_spacing;
        // On the footprint gx, gy >= 0, so truncation is floor.
        let ix = (gx as usize).min(self.nx - 2);
        let iy = (gy as usize).min(self.ny - 2);
        let (fx, fy) = (gx - ix as f64, gy - iy as f64);
        let cell = self.cell_heights(ix, iy);
        let (a, b) = Self::triangle_gradient(cell, usize::from(fx < fy));
        cell[0] + fx * a + fy * b
    }

    /// The triangles of the whole grid.
    pub fn mesh(&self) -> TriangleMesh {
        self.mesh_of_nodes(0..=self.nx - 1, 0..=self.ny - 1)
    }

    /// The triangles of the cells between the given node columns and rows (each range at
    /// least two nodes): vertices row-major over the range, triangles in the order of
    /// [`Self::CELL_TRIANGLES`], cell by cell.
    pub fn mesh_of_nodes(
        &self,
        columns: RangeInclusive<usize>,
        rows: RangeInclusive<usize>,
    ) -> TriangleMesh {
        let (ix0, iy0) = (*columns.start(), *rows.start());
        let nx = columns.clone().count();
        let mut mesh = TriangleMesh::default();
        for iy in rows.clone() {
            mesh.vertices
                .extend(columns.clone().map(|ix| self.node(ix, iy)));
        }
        let id = |ix: usize, iy: usize| ((iy - iy0) * nx + (ix - ix0)) as u32;
        for iy in iy0..*rows.end() {
            for ix in ix0..*columns.end() {
                for tri in Self::CELL_TRIANGLES {
                    mesh.triangles
                        .push(tri.map(|(dx, dy)| id(ix + dx, iy + dy)));
                }
            }
        }
        mesh
    }

    /// The whole grid and the plane z = 0 around it out to a square of half-size `skirt`
    /// (m) about the grid's centre, as one mesh: 8 large triangles between the grid's outline
    /// and that square. A collider then never sees a mesh and a plane overlap. Meant for
    /// grids with a flat border ([`Self::has_flat_border`]): the T-junctions along the
    /// outline leave no gap or step.
    pub fn mesh_with_skirt(&self, skirt: f64) -> TriangleMesh {
        let mut mesh = self.mesh();
        let base = mesh.vertices.len() as u32;
        let (x0, y0, x1, y1) = (self.origin.0, self.origin.1, self.x_max(), self.y_max());
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let inner = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)];
        let outer = [
            (cx - skirt, cy - skirt),
            (cx + skirt, cy - skirt),
            (cx + skirt, cy + skirt),
            (cx - skirt, cy + skirt),
        ];
        mesh.vertices.extend(
            inner
                .iter()
                .chain(&outer)
                .map(|&(x, y)| Point::new(x, y, 0.0)),
        );
        for k in 0..4u32 {
            let (i0, i1) = (base + k, base + (k + 1) % 4);
            let (o0, o1) = (base + 4 + k, base + 4 + (k + 1) % 4);
            // counter-clockwise seen from above (outer ring around the inner one)
            mesh.triangles.extend([[o0, o1, i1], [o0, i1, i0]]);
        }
        mesh
    }
}

/// Checks a grid's numbers, naming the bad one.
fn validate(
    origin: (f64, f64),
    spacing: f64,
    nx: usize,
    ny: usize,
    heights: &[f64],
) -> Result<(), SurfaceError> {
    let bad = |reason: String| Err(SurfaceError::Invalid { reason });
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
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ground::triangle_height;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn rejects_bad_shapes() {
        assert!(HeightGrid::new((0.0, 0.0), 0.1, 1, 5, vec![0.0; 5]).is_err());
        assert!(HeightGrid::new((0.0, 0.0), 0.1, 2, 2, vec![0.0; 3]).is_err());
        assert!(HeightGrid::new((0.0, 0.0), 0.0, 2, 2, vec![0.0; 4]).is_err());
        let e = HeightGrid::new((0.0, 0.0), 0.1, 2, 2, vec![0.0, 0.0, f64::NAN, 0.0]).unwrap_err();
        assert!(e.to_string().contains("height [2]"), "{e}");
    }

    #[test]
    fn height_interpolates_nodes_and_the_stated_triangles() {
        let g = HeightGrid::new((0.0, 0.0), 1.0, 2, 2, vec![0.0, 1.0, 2.0, 4.0]).unwrap();
        assert_eq!(g.height_at(0.0, 0.0), 0.0);
        assert_eq!(g.height_at(1.0, 0.0), 1.0);
        assert_eq!(g.height_at(0.0, 1.0), 2.0);
        assert_eq!(g.height_at(1.0, 1.0), 4.0);
        // below the diagonal: the plane through (0,0,0), (1,0,1), (1,1,4)
        assert!((g.height_at(0.75, 0.25) - (0.75 + 0.25 * 3.0)).abs() < 1e-12);
        // above the diagonal: the plane through (0,0,0), (1,1,4), (0,1,2)
        assert!((g.height_at(0.25, 0.75) - (0.25 * 2.0 + 0.75 * 2.0)).abs() < 1e-12);
        assert_eq!(g.height_at(-0.1, 0.5), 0.0);
        let m = g.mesh();
        assert_eq!(m.triangles, vec![[0, 1, 3], [0, 3, 2]]);
    }

    /// The triangles of the mesh, the normals and `height_at` describe one surface: every
    /// random point's height is the barycentric interpolation on the mesh triangle above it,
    /// and each triangle faces up along its normal.
    #[test]
    fn mesh_normals_and_heights_are_one_surface() {
        let mut r = ChaCha8Rng::seed_from_u64(4);
        let heights = (0..7 * 5).map(|_| r.gen_range(0.0..0.06)).collect();
        let g = HeightGrid::new((-0.3, -0.2), 0.1, 7, 5, heights).unwrap();
        let m = g.mesh();
        assert_eq!(m.triangles.len(), 2 * 6 * 4);
        for iy in 0..4 {
            for ix in 0..6 {
                for k in 0..2 {
                    let [a, b, c] = g.triangle(ix, iy, k);
                    assert_eq!([a, b, c], m.triangle(2 * (iy * 6 + ix) + k));
                    let n = (b - a).cross(&(c - a)).normalize();
                    assert!((n - g.triangle_normal(ix, iy, k)).norm() < 1e-12);
                }
            }
        }
        for _ in 0..2000 {
            let (x, y) = (r.gen_range(-0.3..0.3), r.gen_range(-0.2..0.2));
            let h = (0..m.triangles.len())
                .find_map(|i| triangle_height(&m.triangle(i), x, y))
                .expect("a point of the footprint lies on a triangle");
            assert!((h - g.height_at(x, y)).abs() < 1e-12);
        }
    }

    #[test]
    fn skirt_surrounds_the_grid_at_zero_and_faces_up() {
        let g = HeightGrid::new(
            (0.0, -0.1),
            0.1,
            3,
            3,
            vec![0.0, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.0],
        )
        .unwrap();
        assert!(g.has_flat_border());
        let m = g.mesh_with_skirt(50.0);
        assert_eq!(m.triangles.len(), 8 + 8);
        for i in 0..m.triangles.len() {
            let [a, b, c] = m.triangle(i);
            assert!((b - a).cross(&(c - a)).z > 0.0, "triangle {i} faces up");
        }
        assert!(m.vertices[9..].iter().all(|v| v.z == 0.0));
        assert_eq!(m.vertices[13].x, 0.1 - 50.0);
    }

    #[test]
    fn a_sub_mesh_is_the_same_cells() {
        let heights = (0..20).map(|i| i as f64 * 0.01).collect();
        let g = HeightGrid::new((0.0, 0.0), 0.1, 5, 4, heights).unwrap();
        let sub = g.mesh_of_nodes(1..=3, 2..=3);
        assert_eq!(sub.vertices.len(), 3 * 2);
        assert_eq!(sub.triangle(0), g.triangle(1, 2, 0));
        assert_eq!(sub.triangle(3), g.triangle(2, 2, 1));
    }
}
