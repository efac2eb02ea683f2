//! World distributions: the populations training, validation and test sets are drawn from,
//! each set from its own seed stream ([`WorldStream`]), so a test world is never a training one.

use std::fmt;

use cosim::World;
use seeds::RngCore;
use serde::{Deserialize, Serialize};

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
        let mut rng = seeds::rng(&[seed, stream.tag(), set]);
        let between = |[lo, hi]: [f64; 2], u: f64| lo + (hi - lo) * u;
        let mut course_part: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = (seeds::unit(&mut rng) * (i + 1) as f64) as usize;
            course_part.swap(i, j.min(i));
        }
        (0..n)
            .map(|i| {
                let strata = (i as f64 + seeds::unit(&mut rng)) / n as f64;
                let course_strata = (course_part[i] as f64 + seeds::unit(&mut rng)) / n as f64;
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
