//! The worlds an episode runs in, as the co-simulation describes them. The plant crate has its
//! own terrain type; the co-simulation master maps one onto the other
//! ([`crate::terrain_for`]), the slopes as [`World::slope_layout`] describes them.

use std::fmt;
use std::str::FromStr;

use physics_ode::TerrainSpec;
use serde::{Deserialize, Serialize};

/// A world: the terrain, and where its finish line is (the cap of the travelled distance rho).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum World {
    /// Flat ground.
    Flat {
        /// Finish distance in m; none = the distance is not capped.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        course_m: Option<f64>,
    },
    /// A flat run-up, a descending slope, a flat run-out (paper Fig. 5, left).
    Slope {
        /// Slope angle in rad (training: 0.3, 0.4, 0.5).
        angle_rad: f64,
        /// Distance from the start to the finish line in m (training 3.9, generalization 5).
        course_m: f64,
    },
    /// A 10 cm grid of random heights (paper Fig. 5, right).
    #[serde(rename = "heightmap")]
    HeightMap {
        /// Largest height in m (training: 0.04, 0.05, 0.06).
        h_max_m: f64,
        /// Seed of the random heights.
        seed: u64,
        /// Distance from the start to the finish line in m (paper: success at 2 m).
        course_m: f64,
    },
}

impl World {
    /// The layout of a slope world along its course (none for other worlds): physics-ode's
    /// slopes of the paper where the course is theirs (the 3.9 m training course: a 1.5 m
    /// slope; the 5 m test course: 2.5 m; [`TerrainSpec::slope_training`],
    /// [`TerrainSpec::slope_test`]), else the 1 m run-up and a slope ending
    /// [`SLOPE_RUN_OUT_M`] before the finish (at least 0.3 m of it).
    pub fn slope_layout(&self) -> Option<SlopeLayout> {
        let World::Slope {
            angle_rad,
            course_m,
        } = *self
        else {
            return None;
        };
        let papers = [
            TerrainSpec::slope_training(angle_rad),
            TerrainSpec::slope_test(angle_rad),
        ];
        let paper = papers.iter().find_map(|t| match *t {
            TerrainSpec::Slope {
                run_up,
                length,
                finish,
                ..
            } if finish == course_m => Some(SlopeLayout {
                run_up_m: run_up,
                slope_m: length,
            }),
            _ => None,
        });
        Some(paper.unwrap_or(SlopeLayout {
            run_up_m: SLOPE_RUN_UP_M,
            slope_m: (course_m - SLOPE_RUN_UP_M - SLOPE_RUN_OUT_M).max(0.3),
        }))
    }

    /// Where rho is capped, if anywhere.
    pub fn finish_m(&self) -> Option<f64> {
        match *self {
            World::Flat { course_m } => course_m,
            World::Slope { course_m, .. } | World::HeightMap { course_m, .. } => Some(course_m),
        }
    }

    /// Checks the numbers; the message says which and why.
    pub fn validate(&self) -> Result<(), String> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("`{name}` is {v}; it must be a finite number > 0"))
            }
        };
        match *self {
            World::Flat { course_m: Some(c) } => positive("course_m", c),
            World::Flat { course_m: None } => Ok(()),
            World::Slope {
                angle_rad,
                course_m,
            } => {
                if !(angle_rad.is_finite() && angle_rad.abs() < std::f64::consts::FRAC_PI_2) {
                    return Err(format!("`angle_rad` is {angle_rad}; it must lie in (-pi/2, pi/2) (radians, not degrees)"));
                }
                positive("course_m", course_m)
            }
            World::HeightMap {
                h_max_m, course_m, ..
            } => {
                positive("h_max_m", h_max_m)?;
                if h_max_m > 0.5 {
                    return Err(format!("`h_max_m` is {h_max_m} m; heights are in metres (the paper's maps: 0.04-0.06)"));
                }
                positive("course_m", course_m)
            }
        }
    }
}

impl fmt::Display for World {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            World::Flat { course_m: None } => write!(f, "flat"),
            World::Flat { course_m: Some(c) } => write!(f, "flat:{c}"),
            World::Slope {
                angle_rad,
                course_m,
            } => write!(f, "slope:{angle_rad}:{course_m}"),
            World::HeightMap {
                h_max_m,
                seed,
                course_m,
            } => write!(f, "heightmap:{h_max_m}:{seed}:{course_m}"),
        }
    }
}

/// The slope's run-up before it starts, m (paper Fig. 5: the robot walks on flat ground first).
pub const SLOPE_RUN_UP_M: f64 = 1.0;
/// The flat run-out from the slope's foot to the finish line of a course other than the
/// paper's two, m (as on the 3.9 m training course).
pub const SLOPE_RUN_OUT_M: f64 = 1.4;

/// A slope world's layout from the start (paper Fig. 5, left): a flat run-up, the descending
/// slope, then flat ground to the finish line and beyond.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlopeLayout {
    /// Flat ground before the slope, m.
    pub run_up_m: f64,
    /// The slope's horizontal length, m.
    pub slope_m: f64,
}

/// Finish distance of a slope given on the command line without one (the paper's test slopes).
pub const DEFAULT_SLOPE_COURSE_M: f64 = 5.0;
/// Finish distance of a height map given on the command line without one (the paper's 2 m).
pub const DEFAULT_HEIGHTMAP_COURSE_M: f64 = 2.0;

impl FromStr for World {
    type Err = String;

    /// `flat[:COURSE_M]`, `slope:ANGLE_RAD[:COURSE_M]`, `heightmap:H_MAX_M[:SEED[:COURSE_M]]`.
    fn from_str(s: &str) -> Result<Self, String> {
        let usage = "expected flat[:COURSE_M], slope:ANGLE_RAD[:COURSE_M] or heightmap:H_MAX_M[:SEED[:COURSE_M]], e.g. slope:0.4 or heightmap:0.05:7";
        let parts: Vec<&str> = s.split(':').collect();
        let num = |i: usize, name: &str| -> Result<Option<f64>, String> {
            parts
                .get(i)
                .map(|p| {
                    p.parse::<f64>()
                        .map_err(|_| format!("`{s}`: {name} `{p}` is not a number; {usage}"))
                })
                .transpose()
        };
        let world = match parts[0] {
            "flat" if parts.len() <= 2 => World::Flat {
                course_m: num(1, "COURSE_M")?,
            },
            "slope" if (2..=3).contains(&parts.len()) => World::Slope {
                angle_rad: num(1, "ANGLE_RAD")?.expect("checked length"),
                course_m: num(2, "COURSE_M")?.unwrap_or(DEFAULT_SLOPE_COURSE_M),
            },
            "heightmap" if (2..=4).contains(&parts.len()) => World::HeightMap {
                h_max_m: num(1, "H_MAX_M")?.expect("checked length"),
                seed: match parts.get(2) {
                    Some(p) => p.parse().map_err(|_| {
                        format!("`{s}`: SEED `{p}` is not an unsigned integer; {usage}")
                    })?,
                    None => 0,
                },
                course_m: num(3, "COURSE_M")?.unwrap_or(DEFAULT_HEIGHTMAP_COURSE_M),
            },
            _ => return Err(format!("`{s}`: {usage}")),
        };
        world.validate().map_err(|e| format!("`{s}`: {e}"))?;
        Ok(world)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_command_line_forms() {
        assert_eq!(
            "flat".parse::<World>().unwrap(),
            World::Flat { course_m: None }
        );
        assert_eq!(
            "slope:0.4".parse::<World>().unwrap(),
            World::Slope {
                angle_rad: 0.4,
                course_m: 5.0
            }
        );
        assert_eq!(
            "heightmap:0.05:7:2.6".parse::<World>().unwrap(),
            World::HeightMap {
                h_max_m: 0.05,
                seed: 7,
                course_m: 2.6
            }
        );
        let e = "slope:23".parse::<World>().unwrap_err();
        assert!(e.contains("radians"), "{e}");
        let e = "hill:1".parse::<World>().unwrap_err();
        assert!(e.contains("expected flat"), "{e}");
        let e = "heightmap:5".parse::<World>().unwrap_err();
        assert!(e.contains("metres"), "{e}");
        // Display gives back a parsable form.
        let w = World::HeightMap {
            h_max_m: 0.04,
            seed: 3,
            course_m: 2.0,
        };
        assert_eq!(w.to_string().parse::<World>().unwrap(), w);
    }

    #[test]
    fn finish_lines() {
        assert_eq!(World::Flat { course_m: None }.finish_m(), None);
        assert_eq!(
            World::Slope {
                angle_rad: 0.3,
                course_m: 3.9
            }
            .finish_m(),
            Some(3.9)
        );
    }
}
