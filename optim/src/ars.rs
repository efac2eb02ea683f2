//! Augmented Random Search, V2-t without its state normalization (Mania, Guy and Recht 2018,
//! Algorithm 1): [`Ars`], an [`Optimizer`].
//!
//! Each iteration draws `N` directions `delta_k ~ N(0, I)` and asks for the antithetic pairs
//! `theta + nu s delta_k` (block 0) and `theta - nu s delta_k` (block 1), `s` the per-dimension
//! scale (the width of the bounds unless given). Both members of pair `k` are position `k` of
//! their block, so they get the same [`crate::EvalContext`]: the same worlds, start offsets and
//! episode seeds (common random numbers), and `r+ - r-` measures the direction, not the world.
//! The `b` directions with the largest `max(r+, r-)` make the step
//!
//! `theta <- theta + alpha / (b sigma_R) sum_k (r+_k - r-_k) s delta_k`,
//!
//! `sigma_R` the standard deviation of the `2b` rewards used (rewards are the fitness when
//! maximizing, its negative when minimizing). Scaling by `s` both the perturbation and the step
//! is plain ARS in coordinates `theta / s`: a gain bounded in `[0, 2]` and a weight bounded in
//! `[-5, 5]` (the network weights) are explored in proportion to their ranges.
//!
//! Bounds: the evaluated members and `theta` are clamped into the box; the step uses the drawn
//! `delta_k` (the estimate is of the smoothed objective's gradient; the clamp projects it).
//! A zero or non-finite `sigma_R` (every reward equal, e.g. every episode fell at once) skips
//! the step rather than divide by it.
//!
//! State normalization (V2's mean and spread of the policy's inputs) belongs to the policy,
//! whose inputs the optimizer never sees: the orchestrator measures it on the open loop and
//! freezes it in the controller (`network.normalize_inputs`).

use serde::{Deserialize, Serialize};

use crate::config::{Direction, SearchSpace};
use crate::error::OptimError;
use crate::executor::Evaluated;
use crate::observer::IterationStats;
use crate::optimizer::{self, Ask, Optimizer, SinglePoint, Told};
use crate::seed;

/// ARS's settings. [`Default`] is what worked best on slope / gyro here (DESIGN, facts of
/// 2026-12-22): 16 directions, the best 8, step 0.05, noise 0.05 (the authors' HalfCheetah
/// settings were 8 directions, step 0.02, noise 0.03).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ArsConfig {
    /// Directions per iteration, `N` (an iteration costs `2 N` evaluations).
    pub directions: usize,
    /// Directions used in the step, `b` (`1 ..= N`).
    pub top: usize,
    /// Step size `alpha`.
    pub step: f64,
    /// Exploration noise `nu`, in units of the per-dimension scale.
    pub noise: f64,
    /// Run seed: the directions and every evaluation's randomness derive from it.
    pub seed: u64,
    /// Minimize or maximize.
    pub direction: Direction,
}

impl Default for ArsConfig {
    fn default() -> Self {
        ArsConfig {
            directions: 16,
            top: 8,
            step: 0.05,
            noise: 0.05,
            seed: 0,
            direction: Direction::Minimize,
        }
    }
}

impl ArsConfig {
    /// Checks every value; the error names the setting and what would be accepted.
    pub fn validate(&self) -> Result<(), OptimError> {
        let bad = |field, reason: String| Err(OptimError::InvalidConfig { field, reason });
        if self.directions == 0 {
            return bad("directions", "must be at least 1".into());
        }
        if self.top == 0 || self.top > self.directions {
            return bad(
                "top",
                format!(
                    "is {}; must be in 1..={} (the directions)",
                    self.top, self.directions
                ),
            );
        }
        for (field, v) in [("step", self.step), ("noise", self.noise)] {
            if !v.is_finite() || v <= 0.0 {
                return bad(field, format!("is {v}; must be a finite number > 0"));
            }
        }
        Ok(())
    }
}

/// ARS's whole state; see the module documentation.
///
/// ```
/// use optim::{benchmarks, Ars, ArsConfig, Driver, FnProblem, SearchSpace};
/// let space = SearchSpace::uniform(10, -5.12, 5.12).unwrap();
/// let config = ArsConfig { step: 0.05, noise: 0.02, ..ArsConfig::default() };
/// let ars = Ars::new(config, space, vec![3.0; 10], None).unwrap();
/// let mut driver = Driver::new(ars, 150);
/// driver.run(&FnProblem::new(benchmarks::sphere)).unwrap();
/// assert!(benchmarks::sphere(driver.optimizer().theta()) < 3.0); // from 90
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ars {
    config: ArsConfig,
    space: SearchSpace,
    scale: Vec<f64>,
    start: Vec<f64>,
    theta: Vec<f64>,
    best_position: Vec<f64>,
    #[serde(with = "crate::json_f64")]
    best_fitness: f64,
    history: Vec<IterationStats>,
}

impl Ars {
    /// ARS from `start` (`theta_0`, e.g. zero feedback weights with the CPG gains at their
    /// defaults) on `space`, perturbing dimension `d` in units of `scale[d]` (default: the
    /// width of its bounds; 0 freezes a dimension).
    pub fn new(
        config: ArsConfig,
        space: SearchSpace,
        start: Vec<f64>,
        scale: Option<Vec<f64>>,
    ) -> Result<Self, OptimError> {
        config.validate()?;
        let scale = optimizer::checked_scale(&space, &start, scale)?;
        Ok(Ars {
            best_fitness: config.direction.worst(),
            config,
            space,
            scale,
            theta: start.clone(),
            best_position: start.clone(),
            start,
            history: Vec::new(),
        })
    }

    /// The settings.
    pub fn config(&self) -> &ArsConfig {
        &self.config
    }

    /// The current policy `theta` (ARS's result).
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    /// The directions of iteration `iteration`, from its own stream.
    fn directions(&self, iteration: usize) -> Vec<Vec<f64>> {
        let mut rng = seed::rng(&[self.config.seed, seed::ARS, iteration as u64]);
        (0..self.config.directions)
            .map(|_| {
                (0..self.theta.len())
                    .map(|_| seed::normal(&mut rng))
                    .collect()
            })
            .collect()
    }

    /// `theta + sign nu s delta`, clamped into the box.
    fn member(&self, delta: &[f64], sign: f64) -> Vec<f64> {
        let mut x: Vec<f64> = self
            .theta
            .iter()
            .zip(delta)
            .zip(&self.scale)
            .map(|((t, d), s)| t + sign * self.config.noise * s * d)
            .collect();
        optimizer::clamp_into(&self.space, &mut x);
        x
    }
}

impl Optimizer for Ars {
    fn kind(&self) -> &'static str {
        "ars"
    }

    fn ask(&self) -> Ask {
        let deltas = self.directions(self.next_iteration());
        let plus = deltas.iter().map(|d| self.member(d, 1.0)).collect();
        let minus = deltas.iter().map(|d| self.member(d, -1.0)).collect();
        Ask {
            seed: self.config.seed,
            iteration: self.next_iteration(),
            blocks: vec![plus, minus],
        }
    }

    fn recommendation(&self) -> &[f64] {
        &self.theta
    }

    optimizer::single_point_methods!();
}

impl SinglePoint for Ars {
    fn evaluations_per_iteration(&self) -> usize {
        2 * self.config.directions
    }

    fn own_rows(&self) -> Vec<(&'static str, &[f64])> {
        vec![("theta", &self.theta[..])]
    }

    fn step(&mut self, evaluated: Vec<Evaluated>) -> Result<Told, OptimError> {
        let iteration = self.next_iteration();
        let n = self.config.directions;
        optimizer::check_blocks(iteration, &evaluated, &[n, n])?;
        for e in &evaluated {
            optimizer::refuse_nan(iteration, &e.fitness)?;
        }
        // The members evaluated, before the step moves theta (for the best so far).
        let asked = self.ask().blocks;
        let (plus, minus) = (&evaluated[0].fitness, &evaluated[1].fitness);
        let sign = match self.config.direction {
            Direction::Maximize => 1.0,
            Direction::Minimize => -1.0,
        };
        let reward = |f: f64| sign * f;
        // Best b directions by max(r+, r-); the stable sort keeps the lower index on ties.
        let mut order: Vec<usize> = (0..n).collect();
        let score = |k: usize| reward(plus[k]).max(reward(minus[k]));
        order.sort_by(|&a, &b| score(b).total_cmp(&score(a)));
        let top = &order[..self.config.top];
        let used: Vec<f64> = top
            .iter()
            .flat_map(|&k| [reward(plus[k]), reward(minus[k])])
            .collect();
        let mean = used.iter().sum::<f64>() / used.len() as f64;
        let spread =
            (used.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / used.len() as f64).sqrt();
        if spread > 0.0 && spread.is_finite() {
            let deltas = self.directions(iteration);
            let factor = self.config.step / (self.config.top as f64 * spread);
            for d in 0..self.theta.len() {
                let g: f64 = top
                    .iter()
                    .map(|&k| (reward(plus[k]) - reward(minus[k])) * deltas[k][d])
                    .sum();
                self.theta[d] += factor * self.scale[d] * g;
            }
            optimizer::clamp_into(&self.space, &mut self.theta);
        } else {
            log::warn!(
                "ARS iteration {iteration}: the rewards of the best {} directions have spread {spread}; no step taken",
                self.config.top
            );
        }
        let fitness: Vec<f64> = plus.iter().chain(minus).copied().collect();
        let positions: Vec<Vec<f64>> = asked.into_iter().flatten().collect();
        let aux: Vec<Vec<f64>> = evaluated.into_iter().flat_map(|e| e.aux).collect();
        Ok(Told {
            evaluations: fitness.len(),
            positions,
            fitness,
            aux,
        })
    }
}
