//! The worlds an episode runs in, as the orchestrator describes them. The plant crate has its
//! own terrain type; the co-simulation master maps one onto the other
//! ([`crate::cosim::terrain_for`]), the slopes as [`World::slope_layout`] describes them.

use std::fmt;
use std::str::FromStr;

use physics_ode::TerrainSpec;
use rand_chacha::rand_core::RngCore;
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

/// A distribution of worlds, the population a training, validation or test set is drawn from.
///
/// Ranges are `[low, high]`, drawn uniformly; a range with `low == high` is a fixed value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum WorldDistribution {
    /// Flat ground (every draw is the same world; episodes differ by start offset and seed).
    Flat {
        /// Finish distance in m; none = not capped.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        course_m: Option<f64>,
    },
    /// Slopes with a random angle and a random course (so a random slope length, laid out as
    /// [`World::slope_layout`] says: the 1 m run-up, the slope, the run-out to the finish).
    Slope {
        /// Angle range, rad (paper: 0.3-0.5).
        angle_rad: [f64; 2],
        /// Course range, m (paper: 3.9 in training, 5 in the test).
        course_m: [f64; 2],
    },
    /// Random height maps with a random largest height and map seed.
    #[serde(rename = "heightmap")]
    HeightMap {
        /// Largest-height range, m (paper: 0.04-0.06).
        h_max_m: [f64; 2],
        /// Finish distance in m (paper: 2).
        course_m: f64,
    },
}

/// The disjoint seed streams worlds are drawn from: a world of one stream is never a world of
/// another (height-map seeds carry the stream in their two low bits; every other draw comes
/// from a stream keyed by a different tag).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WorldStream {
    /// What the PSO's fitness sees (drawn anew for every iteration).
    Training,
    /// What the final controller is selected on, after training.
    Validation,
    /// Held-out tests (`generalize`, the report).
    Test,
}

impl WorldStream {
    fn tag(self) -> u64 {
        match self {
            WorldStream::Training => u64::from_be_bytes(*b"wld.trn."),
            WorldStream::Validation => u64::from_be_bytes(*b"wld.val."),
            WorldStream::Test => u64::from_be_bytes(*b"gen.wrld"),
        }
    }

    /// The two low bits of every height-map seed of this stream.
    pub fn map_seed_bits(self) -> u64 {
        match self {
            WorldStream::Training => 0,
            WorldStream::Validation => 1,
            WorldStream::Test => 2,
        }
    }
}

impl WorldDistribution {
    /// Set `set` (an iteration for training, 0 otherwise) of `n` worlds of `stream`, drawn from
    /// `seed`, as a Latin hypercube: world `i` of `n` takes its first parameter (angle, largest
    /// height) from the `i`-th of `n` equal parts of its range and its course from a shuffled
    /// part, so every set spans both ranges and two sets differ less by luck than by details.
    pub fn draw(&self, stream: WorldStream, seed: u64, set: u64, n: usize) -> Vec<World> {
        let mut rng = pso::seed::rng(&[seed, stream.tag(), set]);
        let between = |[lo, hi]: [f64; 2], u: f64| lo + (hi - lo) * u;
        let mut course_part: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = (pso::seed::unit(&mut rng) * (i + 1) as f64) as usize;
            course_part.swap(i, j.min(i));
        }
        (0..n)
            .map(|i| {
                let strata = (i as f64 + pso::seed::unit(&mut rng)) / n as f64;
                let course_strata = (course_part[i] as f64 + pso::seed::unit(&mut rng)) / n as f64;
                match *self {
                    WorldDistribution::Flat { course_m } => World::Flat { course_m },
                    WorldDistribution::Slope {
                        angle_rad,
                        course_m,
                    } => World::Slope {
                        angle_rad: between(angle_rad, strata),
                        course_m: between(course_m, course_strata),
                    },
                    WorldDistribution::HeightMap { h_max_m, course_m } => World::HeightMap {
                        h_max_m: between(h_max_m, strata),
                        // TOML integers are i64: keep the seed below 2^63.
                        seed: ((rng.next_u64() >> 3) << 2) | stream.map_seed_bits(),
                        course_m,
                    },
                }
            })
            .collect()
    }

    /// Checks the ranges; the message names the key.
    pub fn validate(&self) -> Result<(), String> {
        let range = |name: &str, [lo, hi]: [f64; 2]| {
            if lo.is_finite() && hi.is_finite() && lo <= hi {
                Ok(())
            } else {
                Err(format!(
                    "`{name}` is [{lo}, {hi}]; give [low, high] with low <= high"
                ))
            }
        };
        match *self {
            WorldDistribution::Flat { course_m } => World::Flat { course_m }.validate(),
            WorldDistribution::Slope {
                angle_rad,
                course_m,
            } => {
                range("angle_rad", angle_rad)?;
                range("course_m", course_m)?;
                for (a, c) in [(angle_rad[0], course_m[0]), (angle_rad[1], course_m[1])] {
                    World::Slope {
                        angle_rad: a,
                        course_m: c,
                    }
                    .validate()?;
                }
                Ok(())
            }
            WorldDistribution::HeightMap { h_max_m, course_m } => {
                range("h_max_m", h_max_m)?;
                for h in h_max_m {
                    World::HeightMap {
                        h_max_m: h,
                        seed: 0,
                        course_m,
                    }
                    .validate()?;
                }
                Ok(())
            }
        }
    }
}

impl fmt::Display for WorldDistribution {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = |[lo, hi]: [f64; 2]| {
            if lo == hi {
                format!("{lo}")
            } else {
                format!("{lo}-{hi}")
            }
        };
        match *self {
            WorldDistribution::Flat { course_m: None } => write!(f, "flat ground"),
            WorldDistribution::Flat { course_m: Some(c) } => write!(f, "flat ground, {c} m"),
            WorldDistribution::Slope {
                angle_rad,
                course_m,
            } => write!(
                f,
                "slopes of {} rad, {} m courses",
                r(angle_rad),
                r(course_m)
            ),
            WorldDistribution::HeightMap { h_max_m, course_m } => write!(
                f,
                "height maps of {} cm, {course_m} m",
                r(h_max_m.map(|h| (h * 1000.0).round() / 10.0))
            ),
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
    fn streams_are_disjoint_and_sets_are_stratified() {
        let maps = WorldDistribution::HeightMap {
            h_max_m: [0.04, 0.06],
            course_m: 2.0,
        };
        let seeds = |stream, sets: u64| -> std::collections::HashSet<u64> {
            (0..sets)
                .flat_map(|set| maps.draw(stream, 1, set, 8))
                .map(|w| match w {
                    World::HeightMap { seed, .. } => seed,
                    _ => unreachable!(),
                })
                .collect()
        };
        let training = seeds(WorldStream::Training, 300);
        let validation = seeds(WorldStream::Validation, 1);
        let test = seeds(WorldStream::Test, 1);
        assert_eq!(training.len(), 2400, "training maps repeat");
        assert!(training.is_disjoint(&test) && training.is_disjoint(&validation));
        assert!(validation.is_disjoint(&test));
        let slopes = WorldDistribution::Slope {
            angle_rad: [0.3, 0.5],
            course_m: [3.9, 5.4],
        };
        let set = slopes.draw(WorldStream::Training, 1, 7, 4);
        for (i, w) in set.iter().enumerate() {
            let World::Slope {
                angle_rad,
                course_m,
            } = *w
            else {
                panic!()
            };
            let lo = 0.3 + 0.05 * i as f64;
            assert!((lo..lo + 0.05).contains(&angle_rad), "{i}: {angle_rad}");
            assert!((3.9..5.4).contains(&course_m));
        }
        assert_eq!(set, slopes.draw(WorldStream::Training, 1, 7, 4));
        assert_ne!(set, slopes.draw(WorldStream::Training, 1, 8, 4));
        assert_ne!(set, slopes.draw(WorldStream::Test, 1, 7, 4));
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
