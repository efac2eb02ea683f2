//! Terrain specifications ([`TerrainSpec`]) and the worlds they build ([`Terrain`]): a
//! [`Ground`] of the `geometry` crate, independent of ODE, and a finish line.
//!
//! The plant builds its collision geometry from [`Terrain::ground`] and the camera (crate
//! `vision`) ray casts the same [`Ground`], so the two see one surface:
//! - flat worlds are the plane z = 0 (ODE's plane geom);
//! - slope worlds are a piecewise-linear profile z(x), constant in y and beyond its ends
//!   ([`Profile::descending_slope`]); ODE gets a strip of it as a trimesh;
//! - height maps are a regular grid of 10 cm cells ([`Terrain::height_grid`], triangulated as
//!   [`HeightGrid`] says); outside the grid the ground is z = 0, and the border nodes are kept
//!   at 0 so that the two meet without a step; ODE gets the grid and a skirt of z = 0 around
//!   it as one trimesh.
//!
//! All randomness comes from an explicitly seeded `ChaCha8Rng`.

use geometry::{Ground, HeightGrid, Plane, Profile, SurfaceError, TriangleMesh, Vector};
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
        match *self {
            TerrainSpec::Flat => Ok(()),
            TerrainSpec::Slope {
                angle,
                run_up,
                length,
                finish,
            } => validate_slope(angle, run_up, length, finish),
            TerrainSpec::Heightmap {
                h_max,
                length,
                width,
                flat_until,
                x_start,
                finish,
                ..
            } => validate_heightmap(h_max, length, width, x_start, flat_until, finish),
        }
    }
}

/// `Err` naming `what` (the field and its allowed range) and the value given.
fn bad(what: &'static str, value: f64) -> Result<(), TerrainError> {
    Err(TerrainError::Invalid { what, value })
}

fn validate_slope(angle: f64, run_up: f64, length: f64, finish: f64) -> Result<(), TerrainError> {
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

fn validate_heightmap(
    h_max: f64,
    length: f64,
    width: f64,
    x_start: f64,
    flat_until: f64,
    finish: Option<f64>,
) -> Result<(), TerrainError> {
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
    /// The surface built from a valid spec was refused (a bug: the spec checks should have
    /// caught it).
    #[error(transparent)]
    Surface(#[from] SurfaceError),
}

/// Half-size (m) of the square of a flat world that counts as its ground ([`Terrain::extent`]).
pub const FLAT_HALF_EXTENT: f64 = 1000.0;

/// An axis-aligned box of the ground plane: x and y ranges (m), inclusive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extent {
    /// Lowest and highest x.
    pub x: (f64, f64),
    /// Lowest and highest y.
    pub y: (f64, f64),
}

impl Extent {
    /// Whether (x, y) lies at least `margin` inside the box (false for non-finite points).
    pub fn contains(&self, x: f64, y: f64, margin: f64) -> bool {
        (self.x.0 + margin..=self.x.1 - margin).contains(&x)
            && (self.y.0 + margin..=self.y.1 - margin).contains(&y)
    }
}

impl std::fmt::Display for Extent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "x in [{}, {}] m, y in [{}, {}] m",
            self.x.0, self.x.1, self.y.0, self.y.1
        )
    }
}

/// A built terrain: its ground, its finish line and the spec it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Terrain {
    spec: TerrainSpec,
    ground: Ground,
    finish: Option<f64>,
}

impl Terrain {
    /// Builds the geometry of a spec (deterministic: height maps use `ChaCha8Rng::seed_from_u64(seed)`).
    pub fn new(spec: &TerrainSpec) -> Result<Terrain, TerrainError> {
        spec.validate()?;
        let (ground, finish) = match *spec {
            TerrainSpec::Flat => (Ground::Plane(Plane { z: 0.0 }), None),
            TerrainSpec::Slope {
                angle,
                run_up,
                length,
                finish,
            } => (
                Ground::Profile(Profile::descending_slope(run_up, angle, length)?),
                Some(finish),
            ),
            TerrainSpec::Heightmap { finish, .. } => (Ground::Grid(height_map(spec)?), finish),
        };
        Ok(Terrain {
            spec: spec.clone(),
            ground,
            finish,
        })
    }

    /// The spec this terrain was built from.
    pub fn spec(&self) -> &TerrainSpec {
        &self.spec
    }

    /// The ground: what the plant collides with and the camera images.
    pub fn ground(&self) -> &Ground {
        &self.ground
    }

    /// For height maps: the grid (see [`HeightGrid`]). `None` otherwise.
    pub fn height_grid(&self) -> Option<&HeightGrid> {
        match &self.ground {
            Ground::Grid(g) => Some(g),
            _ => None,
        }
    }

    /// Ground height at (x, y), on exactly the triangles the plant collides with.
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        self.ground.height_at(x, y)
    }

    /// Unit normal of the terrain's large-scale surface at x, used for the tilt-based fall
    /// test: the profile's normal on flat and slope worlds; +z on height maps, whose random
    /// field has no mean slope (its 40-60 % local slopes would make the test noisy).
    pub fn reference_normal(&self, x: f64) -> Vector {
        self.ground.reference_normal(x)
    }

    /// x of the finish line, if the world has one.
    pub fn finish_line(&self) -> Option<f64> {
        self.finish
    }

    /// The collision mesh (counter-clockwise triangles seen from above). `None` for flat
    /// ground, which is an infinite plane.
    pub fn collision_mesh(&self) -> Option<TriangleMesh> {
        match &self.ground {
            Ground::Plane(_) => None,
            Ground::Grid(g) => Some(g.mesh_with_skirt(SKIRT)),
            Ground::Profile(p) => {
                // From behind the start (x = 0) to past the slope's end and the finish line.
                let Extent { x, y } = self.extent();
                Some(p.mesh(x.0, x.1, y.0, y.1))
            }
        }
    }

    /// The box (x range, y range, m) over which the world has ground: the collision mesh's
    /// extent on slopes and height maps; on flat worlds, whose plane is infinite,
    /// +-[`FLAT_HALF_EXTENT`] around the origin, so that no body is ever simulated where
    /// double precision and ODE's solver would lose the robot's millimetres. A robot that
    /// leaves it has left the world (the plant ends the episode).
    pub fn extent(&self) -> Extent {
        match &self.ground {
            Ground::Plane(_) => Extent {
                x: (-FLAT_HALF_EXTENT, FLAT_HALF_EXTENT),
                y: (-FLAT_HALF_EXTENT, FLAT_HALF_EXTENT),
            },
            Ground::Grid(g) => {
                let (cx, cy) = (
                    (g.origin().0 + g.x_max()) / 2.0,
                    (g.origin().1 + g.y_max()) / 2.0,
                );
                Extent {
                    x: (cx - SKIRT, cx + SKIRT),
                    y: (cy - SKIRT, cy + SKIRT),
                }
            }
            Ground::Profile(p) => {
                let last = p.points()[p.points().len() - 1].0;
                let end = self.finish.unwrap_or(last).max(last) + SLOPE_MARGIN;
                Extent {
                    x: (-SLOPE_MARGIN, end),
                    y: (-SLOPE_HALF_WIDTH, SLOPE_HALF_WIDTH),
                }
            }
        }
    }

    /// Whether the collision ground is the infinite plane z = 0 (flat worlds only).
    pub fn is_plane(&self) -> bool {
        matches!(self.ground, Ground::Plane(_))
    }
}

/// The grid of a height-map spec: 10 cm cells of uniform random heights in [0, h_max], the
/// border nodes and the start zone (x < `flat_until`) at 0.
fn height_map(spec: &TerrainSpec) -> Result<HeightGrid, TerrainError> {
    let TerrainSpec::Heightmap {
        h_max,
        seed,
        length,
        width,
        x_start,
        flat_until,
        ..
    } = *spec
    else {
        unreachable!("height_map is called with height-map specs only");
    };
    let spacing = 0.1;
    let nx = (length / spacing).round() as usize + 1;
    let ny = (width / spacing).round() as usize + 1;
    let (x0, y0) = (x_start, -0.5 * (ny - 1) as f64 * spacing);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut heights = vec![0.0; nx * ny];
    // Draw every node in a fixed order (even the ones forced to 0) so that a given seed gives
    // the same field whatever the flat zone.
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
    Ok(HeightGrid::new((x0, y0), spacing, nx, ny, heights)?)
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
            a.height_grid().unwrap().heights(),
            c.height_grid().unwrap().heights()
        );
        let g = a.height_grid().unwrap();
        assert!(g.heights().iter().all(|&h| (0.0..=0.05).contains(&h)));
        let max = g.heights().iter().cloned().fold(0.0, f64::max);
        assert!(
            max > 0.045,
            "uniform heights should come close to h_max, got {max}"
        );
        // border nodes are 0, and so is the flat start zone
        assert!(g.has_flat_border());
        assert_eq!(a.height_at(0.0, 0.0), 0.0);
        assert_eq!(a.height_at(-3.0, 0.3), 0.0);
        assert_eq!(g.spacing(), 0.1);
    }

    #[test]
    fn slope_profile_and_normal() {
        let t = Terrain::new(&TerrainSpec::slope_training(0.4)).unwrap();
        let Ground::Profile(p) = t.ground() else {
            panic!("a slope world is a profile")
        };
        assert_eq!(p.points()[0], (1.0, 0.0));
        assert!((t.height_at(2.0, 5.0) + 1.0 * 0.4f64.tan()).abs() < 1e-12);
        assert_eq!(t.finish_line(), Some(3.9));
        let n = t.reference_normal(1.5);
        assert!((n.x - 0.4f64.sin()).abs() < 1e-12 && (n.z - 0.4f64.cos()).abs() < 1e-12);
        assert_eq!(t.reference_normal(0.0), Vector::z());
    }

    #[test]
    fn slope_mesh_spans_the_course_and_lies_on_the_profile() {
        let t = Terrain::new(&TerrainSpec::slope_test(0.4)).unwrap();
        let m = t.collision_mesh().unwrap();
        let xs: Vec<f64> = m.vertices.iter().map(|v| v.x).collect();
        assert_eq!(
            xs.iter().cloned().fold(f64::INFINITY, f64::min),
            -SLOPE_MARGIN
        );
        assert_eq!(xs.iter().cloned().fold(0.0, f64::max), 5.0 + SLOPE_MARGIN);
        assert!(m.vertices.iter().all(|v| v.z == t.height_at(v.x, v.y)));
        assert!(Terrain::new(&TerrainSpec::Flat)
            .unwrap()
            .collision_mesh()
            .is_none());
    }

    #[test]
    fn bad_specs_are_named() {
        let e = Terrain::new(&TerrainSpec::heightmap(f64::NAN, 1)).unwrap_err();
        assert!(e.to_string().contains("h_max"));
    }

    #[test]
    fn specs_round_trip_through_their_serde_tags() {
        for spec in [
            TerrainSpec::Flat,
            TerrainSpec::slope_test(0.3),
            TerrainSpec::heightmap(0.05, 3),
        ] {
            let json = serde_json::to_string(&spec).unwrap();
            assert!(json.contains("\"kind\""), "{json}");
            assert_eq!(serde_json::from_str::<TerrainSpec>(&json).unwrap(), spec);
        }
        // Missing fields take their defaults.
        let s: TerrainSpec = serde_json::from_str(r#"{"kind": "slope", "angle": 0.3}"#).unwrap();
        assert_eq!(s, TerrainSpec::slope_training(0.3));
    }
}
