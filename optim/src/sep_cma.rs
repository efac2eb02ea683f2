//! sep-CMA-ES (Ros and Hansen 2008) with uncertainty handling (Hansen, Niederberger, Guzzella
//! and Koumoutsakos 2009): [`SepCma`], an [`Optimizer`].
//!
//! The CMA-ES of Hansen's tutorial with a diagonal covariance matrix: `O(n)` per sample instead
//! of `O(n^2)`, and a covariance learning rate `(n + 2) / 3` times larger (Ros and Hansen's
//! `c_cov_sep`), so it learns the scales of a 100-dimensional network in far fewer evaluations
//! than the full matrix would. The defaults are the paper's: `lambda = 4 + floor(3 ln n)`,
//! `mu = lambda / 2` log-weights, `c_sigma = (mu_eff + 2) / (n + mu_eff + 5)`, `c_c = 4 / (n + 4)`.
//! Coordinates are scaled per dimension by `s` (the width of the bounds unless given): the
//! initial distribution is `N(m_0, (sigma_0 s)^2)` per coordinate.
//!
//! Noise: **uncertainty handling** (UH-CMA-ES), not learning-rate adaptation (Nomura et al.
//! 2023), because
//! - it is defined for any CMA-ES, the separable one included, whereas LRA-CMA-ES is derived and
//!   published for the full covariance matrix only (CyberAgent's `cmaes` offers it for `CMA`,
//!   not for `SepCMA`);
//! - its peer exists: pycma's `CMA_diagonal` with its `NoiseHandler` is the same algorithm, so
//!   the cross-check (tests/python) compares like with like;
//! - its measure is of the ranking itself, the only thing CMA-ES uses, and it costs a fixed,
//!   small share of the episodes (about 2 per iteration for `lambda < 20`).
//!
//! Each iteration re-evaluates the first `lambda_reev = f_pr(max(0.1 lambda, 2))` candidates
//! (positions `lambda..` of the block, so with episodes of their own), measures how much their
//! ranks change against the changes expected of random ranks (pycma's `NoiseHandler` rule, theta
//! 0.2, smoothing 0.3), and when the smoothed measure is positive multiplies sigma by
//! `1 + 2 / (n + 10)`: a step size that keeps the ranking above the noise. The update itself
//! ranks the first evaluations, as pycma does.
//!
//! Bounds: a candidate is clamped into the box, and the update uses the clamped candidate (as
//! CyberAgent's `cmaes` does after its resampling), so the mean, a weighted mean of candidates,
//! never leaves the box.

use serde::{Deserialize, Serialize};

use crate::config::{Direction, SearchSpace};
use crate::error::OptimError;
use crate::executor::Evaluated;
use crate::observer::IterationStats;
use crate::optimizer::{self, Ask, Optimizer, SinglePoint, Told};
use crate::seed;

/// The largest step `sigma sqrt(C_dd)`, in units of the per-dimension scale.
const SIGMA_MAX: f64 = 1e3;

/// sep-CMA-ES's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SepCmaConfig {
    /// Candidates per iteration `lambda` (0: the default `4 + floor(3 ln n)`, at least 4).
    pub population: usize,
    /// Initial step size `sigma_0`, in units of the per-dimension scale.
    pub sigma: f64,
    /// Run seed: the samples and every evaluation's randomness derive from it.
    pub seed: u64,
    /// Minimize or maximize.
    pub direction: Direction,
    /// Uncertainty handling (Hansen et al. 2009): re-evaluate a few candidates each iteration
    /// and raise sigma when the noise reorders them.
    pub noise_handling: bool,
}

impl Default for SepCmaConfig {
    fn default() -> Self {
        SepCmaConfig {
            population: 0,
            sigma: 0.2,
            seed: 0,
            direction: Direction::Minimize,
            noise_handling: false,
        }
    }
}

impl SepCmaConfig {
    /// Checks every value; the error names the setting and what would be accepted.
    pub fn validate(&self) -> Result<(), OptimError> {
        if self.population != 0 && self.population < 4 {
            return Err(OptimError::InvalidConfig {
                field: "population",
                reason: format!(
                    "is {}; must be at least 4 (or 0 for 4 + floor(3 ln n))",
                    self.population
                ),
            });
        }
        if !(self.sigma > 0.0 && self.sigma <= SIGMA_MAX) {
            return Err(OptimError::InvalidConfig {
                field: "sigma",
                reason: format!(
                    "is {}; must be > 0 and at most {SIGMA_MAX} (in units of the scale)",
                    self.sigma
                ),
            });
        }
        Ok(())
    }

    /// `lambda` in dimension `n`.
    pub fn lambda(&self, n: usize) -> usize {
        if self.population > 0 {
            self.population
        } else {
            (4 + (3.0 * (n as f64).ln()).floor() as usize).max(4)
        }
    }
}

/// The strategy parameters of dimension `n` and population `lambda` (Ros and Hansen 2008).
struct Params {
    mu: usize,
    weights: Vec<f64>,
    mu_eff: f64,
    c_sigma: f64,
    d_sigma: f64,
    c_c: f64,
    c_cov: f64,
    chi_n: f64,
}

impl Params {
    fn new(n: usize, lambda: usize) -> Self {
        let nf = n as f64;
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=mu)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let total: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / total).collect();
        let mu_eff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let c_sigma = (mu_eff + 2.0) / (nf + mu_eff + 5.0);
        let d_sigma = 1.0 + 2.0 * (((mu_eff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + c_sigma;
        let c_c = 4.0 / (nf + 4.0);
        let mu_cov = mu_eff;
        let c_cov_full = (1.0 / mu_cov) * 2.0 / (nf + std::f64::consts::SQRT_2).powi(2)
            + (1.0 - 1.0 / mu_cov)
                * ((2.0 * mu_cov - 1.0) / ((nf + 2.0).powi(2) + mu_cov)).min(1.0);
        let c_cov = ((nf + 2.0) / 3.0 * c_cov_full).min(1.0);
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        Params {
            mu,
            weights,
            mu_eff,
            c_sigma,
            d_sigma,
            c_c,
            c_cov,
            chi_n,
        }
    }
}

/// sep-CMA-ES's whole state; see the module documentation.
///
/// ```
/// use optim::{benchmarks, Driver, FnProblem, SearchSpace, SepCma, SepCmaConfig};
/// let space = SearchSpace::uniform(10, -5.12, 5.12).unwrap();
/// let cma = SepCma::new(SepCmaConfig::default(), space, vec![3.0; 10], None).unwrap();
/// let mut driver = Driver::new(cma, 300);
/// let result = driver.run(&FnProblem::new(benchmarks::sphere)).unwrap();
/// assert!(result.best_fitness < 1e-8);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SepCma {
    config: SepCmaConfig,
    space: SearchSpace,
    scale: Vec<f64>,
    start: Vec<f64>,
    mean: Vec<f64>,
    sigma: f64,
    /// The diagonal of C, in scaled coordinates (1 at the start).
    variances: Vec<f64>,
    path_sigma: Vec<f64>,
    path_c: Vec<f64>,
    /// Uncertainty handling's smoothed rank-change measure (positive: noise dominates).
    noise_measure: f64,
    best_position: Vec<f64>,
    #[serde(with = "crate::json_f64")]
    best_fitness: f64,
    history: Vec<IterationStats>,
}

impl SepCma {
    /// sep-CMA-ES from mean `start` on `space`, coordinate `d` in units of `scale[d]` (default:
    /// the width of its bounds).
    pub fn new(
        config: SepCmaConfig,
        space: SearchSpace,
        start: Vec<f64>,
        scale: Option<Vec<f64>>,
    ) -> Result<Self, OptimError> {
        config.validate()?;
        let scale = optimizer::checked_scale(&space, &start, scale)?;
        let n = space.dimension();
        Ok(SepCma {
            sigma: config.sigma,
            best_fitness: config.direction.worst(),
            config,
            space,
            scale,
            mean: start.clone(),
            best_position: start.clone(),
            start,
            variances: vec![1.0; n],
            path_sigma: vec![0.0; n],
            path_c: vec![0.0; n],
            noise_measure: 0.0,
            history: Vec::new(),
        })
    }

    /// The settings.
    pub fn config(&self) -> &SepCmaConfig {
        &self.config
    }

    /// The distribution's mean (sep-CMA-ES's result).
    pub fn mean(&self) -> &[f64] {
        &self.mean
    }

    /// The step size, in units of the per-dimension scale.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The diagonal of the covariance matrix, in units of the per-dimension scale squared (all 1
    /// at the start): coordinate `d` is sampled with spread `sigma sqrt(C_dd) scale[d]`.
    pub fn variances(&self) -> &[f64] {
        &self.variances
    }

    /// Uncertainty handling's smoothed measure (> 0: the noise reorders the candidates).
    pub fn noise_measure(&self) -> f64 {
        self.noise_measure
    }

    fn lambda(&self) -> usize {
        self.config.lambda(self.space.dimension())
    }

    /// The candidates of iteration `iteration` and how many of them are re-evaluated.
    fn sample(&self, iteration: usize) -> (Vec<Vec<f64>>, usize) {
        let mut rng = seed::rng(&[self.config.seed, seed::SEP_CMA, iteration as u64]);
        let candidates = (0..self.lambda())
            .map(|_| {
                let mut x: Vec<f64> = (0..self.mean.len())
                    .map(|d| {
                        let z = seed::normal(&mut rng);
                        self.mean[d] + self.sigma * self.scale[d] * self.variances[d].sqrt() * z
                    })
                    .collect();
                optimizer::clamp_into(&self.space, &mut x);
                x
            })
            .collect::<Vec<_>>();
        let reevaluated = if self.config.noise_handling {
            // f_pr: the integer part, plus one with the probability of the fractional part.
            let share = (0.1 * candidates.len() as f64).max(2.0);
            let extra = seed::unit(&mut rng) < share.fract();
            (share.floor() as usize + usize::from(extra)).min(candidates.len())
        } else {
            0
        };
        (candidates, reevaluated)
    }
}

impl Optimizer for SepCma {
    fn kind(&self) -> &'static str {
        "sep-cma-es"
    }

    fn ask(&self) -> Ask {
        let (mut block, reevaluated) = self.sample(self.next_iteration());
        block.extend_from_within(..reevaluated);
        Ask {
            seed: self.config.seed,
            iteration: self.next_iteration(),
            blocks: vec![block],
        }
    }

    fn recommendation(&self) -> &[f64] {
        &self.mean
    }

    optimizer::single_point_methods!();
}

impl SinglePoint for SepCma {
    fn evaluations_per_iteration(&self) -> usize {
        self.lambda() + self.sample(self.next_iteration()).1
    }

    fn own_rows(&self) -> Vec<(&'static str, &[f64])> {
        vec![
            ("mean", &self.mean[..]),
            ("variances", &self.variances[..]),
            ("path_sigma", &self.path_sigma[..]),
            ("path_c", &self.path_c[..]),
        ]
    }

    fn check_own(&self) -> Result<(), String> {
        // 0 is reachable: a long run on a deterministic function shrinks sigma to underflow.
        if !(0.0..=SIGMA_MAX).contains(&self.sigma) {
            return Err(format!(
                "`sigma` is {}, outside [0, {SIGMA_MAX}]",
                self.sigma
            ));
        }
        Ok(())
    }

    fn step(&mut self, evaluated: Vec<Evaluated>) -> Result<Told, OptimError> {
        let iteration = self.next_iteration();
        let (candidates, reevaluated) = self.sample(iteration);
        let lambda = candidates.len();
        optimizer::check_blocks(iteration, &evaluated, &[lambda + reevaluated])?;
        let Evaluated {
            mut fitness,
            mut aux,
        } = evaluated.into_iter().next().expect("one block, checked");
        optimizer::refuse_nan(iteration, &fitness)?;
        let again = fitness.split_off(lambda);
        aux.truncate(lambda);
        // CMA-ES minimizes: a maximized fitness is negated.
        let sign = match self.config.direction {
            Direction::Minimize => 1.0,
            Direction::Maximize => -1.0,
        };
        let cost: Vec<f64> = fitness.iter().map(|f| sign * f).collect();
        let n = self.mean.len();
        let p = Params::new(n, lambda);
        let mut order: Vec<usize> = (0..lambda).collect();
        order.sort_by(|&a, &b| cost[a].total_cmp(&cost[b]));
        // Steps in scaled coordinates, from the clamped candidates.
        let step = |x: &[f64], d: usize| {
            let unit = self.sigma * self.scale[d];
            if unit > 0.0 {
                (x[d] - self.mean[d]) / unit
            } else {
                0.0
            }
        };
        let mut y_w = vec![0.0; n];
        let mut rank_mu = vec![0.0; n];
        for (w, &k) in p.weights.iter().zip(&order[..p.mu]) {
            for d in 0..n {
                let y = step(&candidates[k], d);
                y_w[d] += w * y;
                rank_mu[d] += w * y * y;
            }
        }
        for d in 0..n {
            self.mean[d] += self.sigma * self.scale[d] * y_w[d];
        }
        optimizer::clamp_into(&self.space, &mut self.mean);
        let cs = (p.c_sigma * (2.0 - p.c_sigma) * p.mu_eff).sqrt();
        for d in 0..n {
            let z_w = y_w[d] / self.variances[d].sqrt();
            self.path_sigma[d] = (1.0 - p.c_sigma) * self.path_sigma[d] + cs * z_w;
        }
        let norm = self.path_sigma.iter().map(|v| v * v).sum::<f64>().sqrt();
        let correction = (1.0 - (1.0 - p.c_sigma).powi(2 * (iteration as i32 + 1))).sqrt();
        let h_sigma = norm / correction < (1.4 + 2.0 / (n as f64 + 1.0)) * p.chi_n;
        let cc = (p.c_c * (2.0 - p.c_c) * p.mu_eff).sqrt();
        let h = f64::from(u8::from(h_sigma));
        let c1 = p.c_cov / p.mu_eff;
        let c_mu = p.c_cov * (1.0 - 1.0 / p.mu_eff);
        for d in 0..n {
            self.path_c[d] = (1.0 - p.c_c) * self.path_c[d] + h * cc * y_w[d];
            let lost = (1.0 - h) * p.c_c * (2.0 - p.c_c) * self.variances[d];
            self.variances[d] = (1.0 - p.c_cov) * self.variances[d]
                + c1 * (self.path_c[d].powi(2) + lost)
                + c_mu * rank_mu[d];
        }
        self.sigma *= ((p.c_sigma / p.d_sigma) * (norm / p.chi_n - 1.0)).exp();
        if reevaluated > 0 {
            let again: Vec<f64> = again.iter().map(|f| sign * f).collect();
            let measure = rank_change(&cost, &again);
            self.noise_measure += 0.3 * (measure - self.noise_measure);
            if self.noise_measure > 0.0 {
                self.sigma *= 1.0 + 2.0 / (n as f64 + 10.0);
            }
        }
        // Under noise alone the step would grow without end (and an infinite step times a zero
        // sample is NaN); beyond a few widths every candidate is clamped to the bounds anyway.
        // The cap is on the widest step, sigma sqrt(C_dd): sigma alone drifts against C.
        let widest = self.variances.iter().fold(0.0f64, |m, &v| m.max(v)).sqrt();
        if self.sigma * widest > SIGMA_MAX {
            self.sigma = SIGMA_MAX / widest;
        }
        Ok(Told {
            evaluations: lambda + reevaluated,
            positions: candidates,
            fitness,
            aux,
        })
    }
}

/// Uncertainty handling's measure of one iteration (pycma's `NoiseHandler.update_measure`):
/// `first` are the costs of all candidates, `again` the re-evaluations of the first
/// `again.len()` of them. Each re-evaluated candidate's rank change in the joint ranking of
/// both lists, less the change expected by chance (the theta = 0.2 percentile of the changes a
/// random rank would make, at least 1); their mean.
fn rank_change(first: &[f64], again: &[f64]) -> f64 {
    let lambda = first.len();
    let mut second = first.to_vec();
    second[..again.len()].copy_from_slice(again);
    let joint: Vec<f64> = first.iter().chain(&second).copied().collect();
    let mut order: Vec<usize> = (0..joint.len()).collect();
    order.sort_by(|&a, &b| joint[a].total_cmp(&joint[b]));
    let mut rank = vec![0i64; joint.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[i] = r as i64;
    }
    let others: Vec<i64> = (1..2 * lambda as i64).collect();
    let limit = |own: i64, other: i64| {
        let centre = own + 1 - i64::from(own > other);
        let mut gaps: Vec<f64> = others.iter().map(|r| (r - centre).abs() as f64).collect();
        gaps.sort_by(f64::total_cmp);
        percentile(&gaps, 0.2 * 50.0)
    };
    let total: f64 = (0..again.len())
        .map(|i| {
            let (r0, r1) = (rank[i], rank[lambda + i]);
            let delta = (r0 - r1 - (r0 - r1).signum()).abs() as f64;
            let expected = 0.5 * (limit(r0, r1) + limit(r1, r0));
            delta - expected.max(1.0)
        })
        .sum();
    total / again.len() as f64
}

/// Percentile `p` (0-100) of sorted `data`, interpolated as pycma's `Mh.prctile` does.
fn percentile(data: &[f64], p: f64) -> f64 {
    let n = data.len();
    let fi = p * n as f64 / 100.0 - 0.5;
    if fi <= 0.0 {
        data[0]
    } else if fi >= (n - 1) as f64 {
        data[n - 1]
    } else {
        let i = fi as usize;
        (i as f64 + 1.0 - fi) * data[i] + (fi - i as f64) * data[i + 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_parameters_are_ros_and_hansens() {
        let p = Params::new(30, SepCmaConfig::default().lambda(30));
        // lambda = 4 + floor(3 ln 30) = 14, mu = 7.
        assert_eq!(p.mu, 7);
        assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(p.weights.windows(2).all(|w| w[0] > w[1]));
        assert!((p.c_c - 4.0 / 34.0).abs() < 1e-15);
        // c_cov_sep is (n + 2) / 3 times the full matrix's rate.
        assert!(p.c_cov > 0.0 && p.c_cov < 1.0);
        assert!((p.chi_n - 30f64.sqrt() * (1.0 - 1.0 / 120.0 + 1.0 / 18900.0)).abs() < 1e-12);
    }

    #[test]
    fn rank_change_sees_noise_and_not_a_deterministic_function() {
        // Re-evaluations equal to the first: no rank changes beyond chance.
        let first: Vec<f64> = (0..14).map(|i| i as f64).collect();
        assert!(rank_change(&first, &first[..2]) < 0.0);
        // The best two swap with the worst: far beyond chance.
        assert!(rank_change(&first, &[20.0, 19.0]) > 0.0);
    }

    #[test]
    fn the_widest_step_is_capped() {
        // A run whose step has run away (as uncertainty handling on noise alone can make it):
        // one more iteration brings sigma sqrt(C_dd) back to the cap, and no candidate is NaN.
        let space = SearchSpace::uniform(3, -1.0, 1.0).unwrap();
        let config = SepCmaConfig {
            noise_handling: true,
            ..SepCmaConfig::default()
        };
        let mut cma = SepCma::new(config, space, vec![0.0; 3], None).unwrap();
        cma.sigma = 1e200;
        cma.variances = vec![1.0, 4.0, 1e-10];
        let ask = cma.ask();
        assert!(ask.blocks[0].iter().flatten().all(|x| x.is_finite()));
        let n = ask.len();
        let fitness: Vec<f64> = (0..n).map(|k| ((k * 7) % n) as f64).collect();
        cma.tell(vec![Evaluated {
            fitness,
            aux: vec![Vec::new(); n],
        }])
        .unwrap();
        let widest = cma.sigma * cma.variances.iter().fold(0.0f64, |m, &v| m.max(v)).sqrt();
        assert!((widest - SIGMA_MAX).abs() <= 1e-9 * SIGMA_MAX, "{widest}");
        assert!(cma.check().is_ok());
    }
}
