//! What a run is: the PSO settings ([`PsoConfig`]) and the box it searches ([`SearchSpace`]).

use serde::{Deserialize, Serialize};

use crate::error::OptimError;

/// Whether the solver looks for the smallest or the largest fitness.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Smaller is better (benchmark functions, costs).
    #[default]
    Minimize,
    /// Larger is better (the paper's fitness, a travelled distance).
    Maximize,
}

impl Direction {
    /// `true` when `a` is strictly better than `b`. Ties are not improvements, so the first
    /// particle to reach a value keeps it: this makes the best deterministic.
    pub fn is_better(self, a: f64, b: f64) -> bool {
        match self {
            Direction::Minimize => a < b,
            Direction::Maximize => a > b,
        }
    }

    /// The value every real fitness beats (the start of a running best).
    pub fn worst(self) -> f64 {
        match self {
            Direction::Minimize => f64::INFINITY,
            Direction::Maximize => f64::NEG_INFINITY,
        }
    }
}

/// Which particles inform a particle's social attractor `l`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum Topology {
    /// Every particle follows the best personal best of the swarm (the anchor).
    #[default]
    Global,
    /// Particle `i` follows the best personal best among particles `i - radius ..= i + radius`
    /// (indices modulo the swarm size): slower to converge, less prone to premature collapse.
    Ring {
        /// Neighbours on each side (1 gives the classic lbest ring of 3).
        radius: usize,
    },
}

/// What happens to a coordinate that leaves the box.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Boundary {
    /// Mirror the coordinate back inside at the bound it crossed and reverse that velocity
    /// component (the anchor).
    #[default]
    Reflect,
    /// Wrap around: leaving at the upper bound re-enters at the lower one, velocity kept
    /// (pyswarms' default). Helps on functions whose optimum sits mid-box, such as Rastrigin;
    /// meaningless for parameters whose two ends are unrelated.
    Periodic,
}

/// The PSO settings. [`Default`] is the anchor: the lab framework of the paper's time at the
/// paper's scale (100 particles x 300 iterations).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PsoConfig {
    /// Swarm size.
    pub particles: usize,
    /// Number of evaluated generations; iteration 0 is the initial swarm, so a run costs
    /// `particles * iterations` evaluations (the same budget convention as pyswarms' `iters`).
    pub iterations: usize,
    /// Constriction factor chi.
    pub chi: f64,
    /// Cognitive coefficient c1 (pull towards the particle's own best).
    pub c1: f64,
    /// Social coefficient c2 (pull towards the neighbourhood's best).
    pub c2: f64,
    /// Neighbourhood topology.
    pub topology: Topology,
    /// Boundary handling.
    pub boundary: Boundary,
    /// Minimize or maximize.
    pub direction: Direction,
    /// Run seed: the swarm's and every evaluation's randomness derive from it.
    pub seed: u64,
    /// Worker threads. Never changes the result, so it is not part of the checkpoint fingerprint.
    pub workers: usize,
    /// Noise-resistant PSO (Pugh, Martinoli and Zhang, 2005): every iteration also re-evaluates
    /// each personal best, and a personal best's fitness is the mean of all its evaluations.
    /// For a noisy fitness (random worlds, start offsets), where a plain PSO keeps the luckiest
    /// score a position ever got and steers the swarm by luck. Doubles the evaluations of every
    /// iteration after the first.
    pub reevaluate_bests: bool,
}

impl Default for PsoConfig {
    fn default() -> Self {
        PsoConfig {
            particles: 100,
            iterations: 300,
            chi: 0.729,
            c1: 2.05,
            c2: 2.05,
            topology: Topology::Global,
            boundary: Boundary::Reflect,
            direction: Direction::Minimize,
            seed: 0,
            workers: 1,
            reevaluate_bests: false,
        }
    }
}

impl PsoConfig {
    /// Checks every value; the error names the setting and what would be accepted.
    pub fn validate(&self) -> Result<(), OptimError> {
        let bad = |field, reason: &str| {
            Err(OptimError::InvalidConfig {
                field,
                reason: reason.to_string(),
            })
        };
        if self.particles == 0 {
            return bad("particles", "must be at least 1");
        }
        if self.workers == 0 {
            return bad("workers", "must be at least 1 (one thread per worker)");
        }
        for (field, value) in [("chi", self.chi), ("c1", self.c1), ("c2", self.c2)] {
            if !value.is_finite() || value < 0.0 {
                return Err(OptimError::InvalidConfig {
                    field,
                    reason: format!("is {value}; must be a finite number >= 0 (anchor: chi 0.729, c1 = c2 = 2.05)"),
                });
            }
        }
        if let Topology::Ring { radius } = self.topology {
            if radius == 0 {
                return bad(
                    "topology.radius",
                    "a ring needs radius >= 1 (use `global` for a fully connected swarm)",
                );
            }
        }
        Ok(())
    }
}

/// The box the swarm searches: hard bounds, and the (possibly narrower) range the initial
/// positions are drawn from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SearchSpace {
    lower: Vec<f64>,
    upper: Vec<f64>,
    init_lower: Vec<f64>,
    init_upper: Vec<f64>,
}

impl SearchSpace {
    /// A box with per-dimension bounds; initial positions fill the whole box until
    /// [`SearchSpace::with_init_range`] narrows them.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self, OptimError> {
        check_box("lower/upper", &lower, &upper)?;
        Ok(SearchSpace {
            init_lower: lower.clone(),
            init_upper: upper.clone(),
            lower,
            upper,
        })
    }

    /// The same bounds `[lower, upper]` in each of `dimension` dimensions.
    pub fn uniform(dimension: usize, lower: f64, upper: f64) -> Result<Self, OptimError> {
        Self::new(vec![lower; dimension], vec![upper; dimension])
    }

    /// Draws initial positions from `[init_lower, init_upper]` instead of the whole box (e.g.
    /// network weights near 0). The range must lie inside the bounds.
    pub fn with_init_range(
        mut self,
        init_lower: Vec<f64>,
        init_upper: Vec<f64>,
    ) -> Result<Self, OptimError> {
        check_box("init range", &init_lower, &init_upper)?;
        if init_lower.len() != self.dimension() {
            return Err(OptimError::InvalidConfig {
                field: "init range",
                reason: format!(
                    "has {} dimensions but the bounds have {}",
                    init_lower.len(),
                    self.dimension()
                ),
            });
        }
        for d in 0..self.dimension() {
            if init_lower[d] < self.lower[d] || init_upper[d] > self.upper[d] {
                return Err(OptimError::InvalidConfig {
                    field: "init range",
                    reason: format!(
                        "dimension {d}: [{}, {}] is not inside the bounds [{}, {}]",
                        init_lower[d], init_upper[d], self.lower[d], self.upper[d]
                    ),
                });
            }
        }
        self.init_lower = init_lower;
        self.init_upper = init_upper;
        Ok(self)
    }

    /// Number of dimensions.
    pub fn dimension(&self) -> usize {
        self.lower.len()
    }
    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }
    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }
    /// Lower end of the initial range.
    pub fn init_lower(&self) -> &[f64] {
        &self.init_lower
    }
    /// Upper end of the initial range.
    pub fn init_upper(&self) -> &[f64] {
        &self.init_upper
    }
}

fn check_box(field: &'static str, lower: &[f64], upper: &[f64]) -> Result<(), OptimError> {
    let bad = |reason: String| Err(OptimError::InvalidConfig { field, reason });
    if lower.is_empty() {
        return bad("the search space needs at least one dimension".into());
    }
    if lower.len() != upper.len() {
        return bad(format!(
            "{} lower values but {} upper values",
            lower.len(),
            upper.len()
        ));
    }
    for (d, (&lo, &hi)) in lower.iter().zip(upper).enumerate() {
        if !lo.is_finite() || !hi.is_finite() || lo > hi {
            return bad(format!(
                "dimension {d}: [{lo}, {hi}] must be finite with lower <= upper"
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn direction_orders_both_ways() {
        assert!(Direction::Minimize.is_better(1.0, 2.0));
        assert!(!Direction::Minimize.is_better(2.0, 2.0));
        assert!(Direction::Maximize.is_better(2.0, 1.0));
        assert!(Direction::Maximize.is_better(0.0, Direction::Maximize.worst()));
        assert!(Direction::Minimize.is_better(1e300, Direction::Minimize.worst()));
    }

    #[test]
    fn bad_values_name_the_setting() {
        let cfg = PsoConfig {
            particles: 0,
            ..PsoConfig::default()
        };
        assert!(cfg
            .validate()
            .unwrap_err()
            .to_string()
            .contains("`particles`"));
        let cfg = PsoConfig {
            chi: f64::NAN,
            ..PsoConfig::default()
        };
        assert!(cfg.validate().unwrap_err().to_string().contains("`chi`"));
        assert!(SearchSpace::new(vec![0.0], vec![-1.0]).is_err());
        let space = SearchSpace::uniform(2, -1.0, 1.0).unwrap();
        let err = space
            .with_init_range(vec![-2.0, 0.0], vec![0.0, 0.0])
            .unwrap_err();
        assert!(err.to_string().contains("not inside the bounds"), "{err}");
    }
}
