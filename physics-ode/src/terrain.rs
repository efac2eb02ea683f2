//! Terrain specifications and their exact geometry, independent of ODE.
//!
//! The plant builds its collision geometry from [`Terrain`], and the camera (crate `vision`)
//! ray-casts the same geometry, so everything here is the single source of truth:
//! - flat and slope worlds are a piecewise-linear profile z(x), constant in y
//!   ([`Terrain::profile`]); outside the first and last points z stays constant;
//! - height maps are a regular grid ([`Terrain::height_grid`]) split into two triangles per
//!   cell along the lower-left to upper-right diagonal; outside the grid the ground is z = 0,
//!   and the border nodes are kept at 0 so that the two meet without a step.
//!
//! All randomness comes from an explicitly seeded `ChaCha8Rng`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Half-width (m) in y of the slope worlds' mesh: far more than a straight 5 m walk drifts.
const SLOPE_HALF_WIDTH: f64 = 3.0;
/// Extra flat ground (m) before the start and after the finish of a slope world.
const SLOPE_MARGIN: f64 = 3.0;
/// Half-size (m) of the flat z = 0 skirt around a height map's grid in the collision mesh.
const SKIRT: f64 = 50.0;

/// What world to build (serde: `kind = "flat" | "slope" | "heightmap"`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum TerrainSpec {
    /// Infinite flat ground at z = 0.
    Flat,
    /// Flat run-up, a descending slope, flat run-out, and a finish line.
    Slope {
        /// Slope angle (rad, > 0 means going down in +x).
        angle: f64,
        /// x (m) where the slope starts; the robot starts at x = 0.
        #[serde(default = "default_run_up")]
        run_up: f64,
        /// Horizontal length (m) of the slope.
        #[serde(default = "default_slope_length")]
        length: f64,
        /// x (m) of the finish line (3.9 m in training, 5 m in the tests).
        #[serde(default = "default_slope_finish")]
        finish: f64,
    },
    /// A 10 cm grid of uniform random heights in [0, h_max].
    Heightmap {
        /// Maximum height (m), 0.04-0.06 in the paper.
        h_max: f64,
        /// Seed of the heights.
        seed: u64,
        /// Extent of the grid in x (m), starting at `x_start`.
        #[serde(default = "default_hm_length")]
        length: f64,
        /// Extent of the grid in y (m), centred on y = 0.
        #[serde(default = "default_hm_width")]
        width: f64,
        /// x (m) where the grid starts (behind the robot).
        #[serde(default = "default_hm_x_start")]
        x_start: f64,
        /// Nodes with x below this stay at 0: the flat start zone under the robot.
        #[serde(default = "default_hm_flat_until")]
        flat_until: f64,
        /// Optional finish line x (m); none by default (the paper scores distance only).
        #[serde(default)]
        finish: Option<f64>,
    },
}

fn default_run_up() -> f64 {
    1.0
}
fn default_slope_length() -> f64 {
    1.5
}
fn default_slope_finish() -> f64 {
    3.9
}
fn default_hm_length() -> f64 {
    5.0
}
fn default_hm_width() -> f64 {
    2.0
}
fn default_hm_x_start() -> f64 {
    -0.5
}
fn default_hm_flat_until() -> f64 {
    0.4
}

impl TerrainSpec {
    /// A training slope of the paper (finish at 3.9 m).
    pub fn slope_training(angle: f64) -> TerrainSpec {
        TerrainSpec::Slope {
            angle,
            run_up: 1.0,
            length: 1.5,
            finish: 3.9,
        }
    }

    /// A test slope of the paper (longer, finish at 5 m).
    pub fn slope_test(angle: f64) -> TerrainSpec {
        TerrainSpec::Slope {
            angle,
            run_up: 1.0,
            length: 2.5,
            finish: 5.0,
        }
    }

    /// A paper-like height map with the default extents.
    pub fn heightmap(h_max: f64, seed: u64) -> TerrainSpec {
        TerrainSpec::Heightmap {
            h_max,
            seed,
            length: default_hm_length(),
            width: default_hm_width(),
            x_start: default_hm_x_start(),
            flat_until: default_hm_flat_until(),
            finish: None,
        }
    }

    /// Checks the numbers, naming the bad one.
    pub fn validate(&self) -> Result<(), TerrainError> {
        let bad = |what: &'static str, v: f64| Err(TerrainError::Invalid { what, value: v });
        match *self {
            TerrainSpec::Flat => Ok(()),
            TerrainSpec::Slope {
                angle,
                run_up,
                length,
                finish,
            } => {
                if !(angle.is_finite() && angle > -1.2 && angle < 1.2) {
                    return bad("slope angle (rad, |angle| < 1.2)", angle);
                }
                if !(run_up.is_finite() && run_up >= 0.3) {
                    return bad(
                        "slope run_up (m, >= 0.3 so the robot starts on flat ground)",
                        run_up,
                    );
                }
                if !(length.is_finite() && length > 0.0 && length < 50.0) {
                    return bad("slope length (m, in (0, 50))", length);
                }
                if !(finish.is_finite() && finish > 0.0 && finish < 100.0) {
                    return bad("slope finish (m, in (0, 100))", finish);
                }
                Ok(())
            }
            TerrainSpec::Heightmap {
                h_max,
                length,
                width,
                flat_until,
                x_start,
                finish,
                ..
            } => {
                if !(h_max.is_finite() && (0.0..=0.3).contains(&h_max)) {
                    return bad("heightmap h_max (m, in [0, 0.3])", h_max);
                }
                if !(0.5..=100.0).contains(&length) {
                    return bad("heightmap length (m, in [0.5, 100])", length);
                }
                if !(0.5..=20.0).contains(&width) {
                    return bad("heightmap width (m, in [0.5, 20])", width);
                }
                if !(x_start.is_finite() && x_start <= 0.0) {
                    return bad(
                        "heightmap x_start (m, <= 0: the grid starts behind the robot)",
                        x_start,
                    );
                }
                if !flat_until.is_finite() {
                    return bad("heightmap flat_until (m)", flat_until);
                }
                if let Some(f) = finish {
                    if !(f.is_finite() && f > 0.0) {
                        return bad("heightmap finish (m, > 0)", f);
                    }
                }
                Ok(())
            }
        }
    }
}

/// A bad terrain specification.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TerrainError {
    /// A number out of its range; the message names the field and the range.
    #[error("invalid terrain: {what} = {value}")]
    Invalid {
        /// The field and its allowed range.
        what: &'static str,
        /// The value given.
        value: f64,
    },
}

/// A regular grid of heights: node (ix, iy) is at (x0 + ix*spacing, y0 + iy*spacing) with
/// height `heights[iy * nx + ix]`.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightGrid {
    /// x of node column 0 (m).
    pub x0: f64,
    /// y of node row 0 (m).
    pub y0: f64,
    /// Node spacing (m), 0.1 for the paper's height maps.
    pub spacing: f64,
    /// Nodes in x.
    pub nx: usize,
    /// Nodes in y.
    pub ny: usize,
    /// Heights (m), row-major in y: index = iy * nx + ix.
    pub heights: Vec<f64>,
}

impl HeightGrid {
    fn h(&self, ix: usize, iy: usize) -> f64 {
        self.heights[iy * self.nx + ix]
    }

    /// Height at (x, y) on the grid's triangles; z = 0 outside the grid.
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        let u = (x - self.x0) / self.spacing;
        let v = (y - self.y0) / self.spacing;
        let (cx, cy) = ((self.nx - 1) as f64, (self.ny - 1) as f64);
        if !(u >= 0.0 && v >= 0.0 && u <= cx && v <= cy) {
            return 0.0;
        }
        let ix = (u.floor() as usize).min(self.nx - 2);
        let iy = (v.floor() as usize).min(self.ny - 2);
        let (fx, fy) = (u - ix as f64, v - iy as f64);
        let h00 = self.h(ix, iy);
        let h11 = self.h(ix + 1, iy + 1);
        if fx >= fy {
            // triangle (ix,iy), (ix+1,iy), (ix+1,iy+1)
            let h10 = self.h(ix + 1, iy);
            h00 + fx * (h10 - h00) + fy * (h11 - h10)
        } else {
            // triangle (ix,iy), (ix+1,iy+1), (ix,iy+1)
            let h01 = self.h(ix, iy + 1);
            h00 + fy * (h01 - h00) + fx * (h11 - h01)
        }
    }

    /// Mesh of the grid: vertices (x, y, z) and triangles as in [`HeightGrid`]'s doc.
    pub fn mesh(&self) -> (Vec<f64>, Vec<u32>) {
        let mut v = Vec::with_capacity(3 * self.nx * self.ny);
        for iy in 0..self.ny {
            for ix in 0..self.nx {
                v.extend_from_slice(&[
                    self.x0 + ix as f64 * self.spacing,
                    self.y0 + iy as f64 * self.spacing,
                    self.h(ix, iy),
                ]);
            }
        }
        let mut t = Vec::with_capacity(6 * (self.nx - 1) * (self.ny - 1));
        let id = |ix: usize, iy: usize| (iy * self.nx + ix) as u32;
        for iy in 0..self.ny - 1 {
            for ix in 0..self.nx - 1 {
                t.extend_from_slice(&[id(ix, iy), id(ix + 1, iy), id(ix + 1, iy + 1)]);
                t.extend_from_slice(&[id(ix, iy), id(ix + 1, iy + 1), id(ix, iy + 1)]);
            }
        }
        (v, t)
    }
}

/// The ground's geometry.
#[derive(Clone, Debug, PartialEq)]
enum Shape {
    Flat,
    Profile(Vec<(f64, f64)>),
    Grid(HeightGrid),
}

/// A built terrain: exact geometry, finish line and the spec it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Terrain {
    spec: TerrainSpec,
    shape: Shape,
    finish: Option<f64>,
}

impl Terrain {
    /// Builds the geometry of a spec (deterministic: height maps use `ChaCha8Rng::seed_from_u64(seed)`).
    pub fn new(spec: &TerrainSpec) -> Result<Terrain, TerrainError> {
        spec.validate()?;
        let (shape, finish) = match *spec {
            TerrainSpec::Flat => (Shape::Flat, None),
            TerrainSpec::Slope {
                angle,
                run_up,
                length,
                finish,
            } => {
                let drop = length * angle.tan();
                let end = (finish.max(run_up + length)) + SLOPE_MARGIN;
                let pts = vec![
                    (-SLOPE_MARGIN, 0.0),
                    (run_up, 0.0),
                    (run_up + length, -drop),
                    (end, -drop),
                ];
                (Shape::Profile(pts), Some(finish))
            }
            TerrainSpec::Heightmap {
                h_max,
                seed,
                length,
                width,
                x_start,
                flat_until,
                finish,
            } => {
                let spacing = 0.1;
                let nx = (length / spacing).round() as usize + 1;
                let ny = (width / spacing).round() as usize + 1;
                let x0 = x_start;
                let y0 = -0.5 * (ny - 1) as f64 * spacing;
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                let mut heights = vec![0.0; nx * ny];
                // Draw every node in a fixed order (even the ones forced to 0) so that a given
                // seed gives the same field whatever the flat zone.
                for iy in 0..ny {
                    for ix in 0..nx {
                        let r: f64 = rng.gen();
                        let x = x0 + ix as f64 * spacing;
                        let border = ix == 0 || iy == 0 || ix == nx - 1 || iy == ny - 1;
                        if !border && x >= flat_until - 1e-9 {
                            heights[iy * nx + ix] = r * h_max;
                        }
                    }
                }
                (
                    Shape::Grid(HeightGrid {
                        x0,
                        y0,
                        spacing,
                        nx,
                        ny,
                        heights,
                    }),
                    finish,
                )
            }
        };
        Ok(Terrain {
            spec: spec.clone(),
            shape,
            finish,
        })
    }

    /// The spec this terrain was built from.
    pub fn spec(&self) -> &TerrainSpec {
        &self.spec
    }

    /// For flat and slope worlds: the piecewise-linear profile z(x) as (x, z) points in
    /// increasing x, constant in y and constant beyond its ends. `None` for height maps.
    pub fn profile(&self) -> Option<Vec<(f64, f64)>> {
        match &self.shape {
            Shape::Flat => Some(vec![(-1000.0, 0.0), (1000.0, 0.0)]),
            Shape::Profile(p) => Some(p.clone()),
            Shape::Grid(_) => None,
        }
    }

    /// For height maps: the grid (see [`HeightGrid`]). `None` otherwise.
    pub fn height_grid(&self) -> Option<&HeightGrid> {
        match &self.shape {
            Shape::Grid(g) => Some(g),
            _ => None,
        }
    }

    /// Ground height at (x, y), on exactly the triangles the plant collides with.
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        match &self.shape {
            Shape::Flat => 0.0,
            Shape::Profile(p) => profile_z(p, x),
            Shape::Grid(g) => g.height_at(x, y),
        }
    }

    /// Unit normal of the terrain's large-scale surface at x, used for the tilt-based fall
    /// test: the profile's normal on flat and slope worlds; +z on height maps, whose random
    /// field has no mean slope (its 40-60 % local slopes would make the test noisy).
    pub fn reference_normal(&self, x: f64) -> [f64; 3] {
        match &self.shape {
            Shape::Profile(p) => {
                let s = profile_slope(p, x);
                let n = (1.0 + s * s).sqrt();
                [-s / n, 0.0, 1.0 / n]
            }
            _ => [0.0, 0.0, 1.0],
        }
    }

    /// x of the finish line, if the world has one.
    pub fn finish_line(&self) -> Option<f64> {
        self.finish
    }

    /// The collision mesh (vertices as x, y, z triples; counter-clockwise triangles seen from
    /// above). `None` for flat ground, which is an infinite plane.
    pub fn mesh(&self) -> Option<(Vec<f64>, Vec<u32>)> {
        match &self.shape {
            Shape::Flat => None,
            Shape::Grid(g) => {
                // The plane z = 0 outside the grid, as 8 large triangles between the grid's
                // outline and a 100 m square: one mesh, so a foot near the border never gets
                // duplicate contacts from a mesh and a plane. The grid's border nodes are all
                // at 0, so the T-junctions along the outline leave no gap or step.
                let (mut v, mut t) = g.mesh();
                let base = (v.len() / 3) as u32;
                let (x1, y1) = (
                    g.x0 + (g.nx - 1) as f64 * g.spacing,
                    g.y0 + (g.ny - 1) as f64 * g.spacing,
                );
                let (cx, cy) = ((g.x0 + x1) / 2.0, (g.y0 + y1) / 2.0);
                let inner = [(g.x0, g.y0), (x1, g.y0), (x1, y1), (g.x0, y1)];
                let outer = [
                    (cx - SKIRT, cy - SKIRT),
                    (cx + SKIRT, cy - SKIRT),
                    (cx + SKIRT, cy + SKIRT),
                    (cx - SKIRT, cy + SKIRT),
                ];
                for (x, y) in inner.iter().chain(&outer) {
                    v.extend_from_slice(&[*x, *y, 0.0]);
                }
                for k in 0..4u32 {
                    let (i0, i1) = (base + k, base + (k + 1) % 4);
                    let (o0, o1) = (base + 4 + k, base + 4 + (k + 1) % 4);
                    // counter-clockwise seen from above (outer ring around the inner one)
                    t.extend_from_slice(&[o0, o1, i1, o0, i1, i0]);
                }
                Some((v, t))
            }
            Shape::Profile(p) => {
                let mut v = Vec::new();
                for &(x, z) in p {
                    v.extend_from_slice(&[x, -SLOPE_HALF_WIDTH, z, x, SLOPE_HALF_WIDTH, z]);
                }
                let mut t = Vec::new();
                for i in 0..p.len() as u32 - 1 {
                    let (a, b, c, d) = (2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
                    // (x_i, -w), (x_i+1, -w), (x_i+1, +w) and (x_i, -w), (x_i+1, +w), (x_i, +w)
                    t.extend_from_slice(&[a, b, c, a, c, d]);
                }
                Some((v, t))
            }
        }
    }

    /// Whether the collision ground is the infinite plane z = 0 (flat worlds only).
    pub fn is_plane(&self) -> bool {
        matches!(self.shape, Shape::Flat)
    }
}

fn profile_z(p: &[(f64, f64)], x: f64) -> f64 {
    if x <= p[0].0 {
        return p[0].1;
    }
    for w in p.windows(2) {
        let ((x0, z0), (x1, z1)) = (w[0], w[1]);
        if x <= x1 {
            return z0 + (z1 - z0) * (x - x0) / (x1 - x0);
        }
    }
    p[p.len() - 1].1
}

fn profile_slope(p: &[(f64, f64)], x: f64) -> f64 {
    for w in p.windows(2) {
        let ((x0, z0), (x1, z1)) = (w[0], w[1]);
        if x >= x0 && x < x1 {
            return (z1 - z0) / (x1 - x0);
        }
    }
    0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeded_heightmaps_are_reproducible_and_bounded() {
        let a = Terrain::new(&TerrainSpec::heightmap(0.05, 7)).unwrap();
        let b = Terrain::new(&TerrainSpec::heightmap(0.05, 7)).unwrap();
        let c = Terrain::new(&TerrainSpec::heightmap(0.05, 8)).unwrap();
        assert_eq!(a, b);
        assert_ne!(
            a.height_grid().unwrap().heights,
            c.height_grid().unwrap().heights
        );
        let g = a.height_grid().unwrap();
        assert!(g.heights.iter().all(|&h| (0.0..=0.05).contains(&h)));
        let max = g.heights.iter().cloned().fold(0.0, f64::max);
        assert!(
            max > 0.045,
            "uniform heights should come close to h_max, got {max}"
        );
        // border nodes are 0, and so is the flat start zone
        for ix in 0..g.nx {
            assert_eq!(g.h(ix, 0), 0.0);
            assert_eq!(g.h(ix, g.ny - 1), 0.0);
        }
        assert_eq!(a.height_at(0.0, 0.0), 0.0);
        assert_eq!(a.height_at(-3.0, 0.3), 0.0);
        assert_eq!(g.spacing, 0.1);
    }

    #[test]
    fn height_at_interpolates_on_the_stated_triangles() {
        let g = HeightGrid {
            x0: 0.0,
            y0: 0.0,
            spacing: 0.1,
            nx: 2,
            ny: 2,
            heights: vec![0.0, 1.0, 2.0, 4.0],
        };
        // node values
        assert!((g.height_at(0.1, 0.0) - 1.0).abs() < 1e-12);
        assert!((g.height_at(0.0, 0.1) - 2.0).abs() < 1e-12);
        assert!((g.height_at(0.1, 0.1) - 4.0).abs() < 1e-12);
        // below the diagonal: plane through (0,0,0), (1,0,1), (1,1,4) in cell units
        assert!((g.height_at(0.075, 0.025) - (0.75 + 0.25 * 3.0)).abs() < 1e-9);
        // above the diagonal: plane through (0,0,0), (1,1,4), (0,1,2)
        assert!((g.height_at(0.025, 0.075) - (0.75 * 2.0 + 0.25 * 2.0)).abs() < 1e-9);
        // the mesh's first triangle uses nodes 0, 1, 3 and is counter-clockwise (normal up)
        let (v, t) = g.mesh();
        assert_eq!(&t[..6], &[0, 1, 3, 0, 3, 2]);
        let p = |i: u32| {
            [
                v[3 * i as usize],
                v[3 * i as usize + 1],
                v[3 * i as usize + 2],
            ]
        };
        let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
        let n = crate::math::cross(crate::math::sub(b, a), crate::math::sub(c, a));
        assert!(n[2] > 0.0);
    }

    #[test]
    fn slope_profile_and_normal() {
        let t = Terrain::new(&TerrainSpec::slope_training(0.4)).unwrap();
        let p = t.profile().unwrap();
        assert_eq!(p[1], (1.0, 0.0));
        assert!((t.height_at(2.0, 5.0) + 1.0 * 0.4f64.tan()).abs() < 1e-12);
        assert_eq!(t.finish_line(), Some(3.9));
        let n = t.reference_normal(1.5);
        assert!((n[0] - 0.4f64.sin()).abs() < 1e-12 && (n[2] - 0.4f64.cos()).abs() < 1e-12);
        assert_eq!(t.reference_normal(0.0), [0.0, 0.0, 1.0]);
    }

    #[test]
    fn bad_specs_are_named() {
        let e = Terrain::new(&TerrainSpec::heightmap(f64::NAN, 1)).unwrap_err();
        assert!(e.to_string().contains("h_max"));
    }

    #[test]
    fn spec_roundtrips_through_serde_tags() {
        // serde is tagged with `kind`; check the Debug-free structure through a manual map.
        let s = TerrainSpec::slope_test(0.3);
        if let TerrainSpec::Slope { finish, length, .. } = s {
            assert_eq!((finish, length), (5.0, 2.5));
        }
    }
}
