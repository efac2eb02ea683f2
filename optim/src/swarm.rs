//! The swarm's state and the update rules: initialisation, the constriction velocity update,
//! reflecting bounds, personal and neighbourhood bests.

use serde::{Deserialize, Serialize};

use crate::config::{Boundary, Direction, PsoConfig, SearchSpace, Topology};
use crate::error::OptimError;
use crate::observer::IterationStats;
use crate::seed;

/// Everything a run needs to continue: this is what a [`crate::Checkpoint`] stores.
///
/// `positions`/`velocities` are those of the particles *to be evaluated* at `next_iteration`
/// (the swarm is moved right after each evaluation), so resuming starts with an evaluation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SwarmState {
    /// The iteration evaluated next (= number of iterations done).
    pub next_iteration: usize,
    /// Positions, one row per particle.
    pub positions: Vec<Vec<f64>>,
    /// Velocities, one row per particle.
    pub velocities: Vec<Vec<f64>>,
    /// Personal best positions.
    pub best_positions: Vec<Vec<f64>>,
    /// Personal best fitness values (with re-evaluation: the mean of the best's evaluations).
    #[serde(with = "crate::json_f64::vec")]
    pub best_fitness: Vec<f64>,
    /// How many evaluations each personal best's fitness is the mean of (empty when the run
    /// does not re-evaluate its bests).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub best_evaluations: Vec<u32>,
    /// Index of the particle holding the swarm's best personal best.
    pub global_best_particle: usize,
    /// Evaluations done so far.
    pub evaluations: u64,
    /// One record per iteration done.
    pub history: Vec<IterationStats>,
}

impl SwarmState {
    /// The initial swarm (iteration 0, nothing evaluated yet).
    ///
    /// Positions are uniform in the init range. Velocities are half the difference between the
    /// position and a second uniform point of the init range (the "half-diff" rule of SPSO
    /// 2006): they scale with the init range, so weights started near 0 also move slowly at
    /// first, and they point in every direction.
    pub fn initial(config: &PsoConfig, space: &SearchSpace) -> Self {
        let mut rng = seed::rng(&[config.seed, seed::INIT]);
        let dim = space.dimension();
        let (lo, hi) = (space.init_lower(), space.init_upper());
        let mut positions = Vec::with_capacity(config.particles);
        let mut velocities = Vec::with_capacity(config.particles);
        for _ in 0..config.particles {
            let mut x = vec![0.0; dim];
            let mut v = vec![0.0; dim];
            for d in 0..dim {
                x[d] = lo[d] + seed::unit(&mut rng) * (hi[d] - lo[d]);
                let y = lo[d] + seed::unit(&mut rng) * (hi[d] - lo[d]);
                v[d] = 0.5 * (y - x[d]);
            }
            positions.push(x);
            velocities.push(v);
        }
        SwarmState {
            next_iteration: 0,
            best_positions: positions.clone(),
            best_fitness: vec![config.direction.worst(); config.particles],
            positions,
            velocities,
            global_best_particle: 0,
            evaluations: 0,
            history: Vec::new(),
            best_evaluations: Vec::new(),
        }
    }

    /// Folds re-evaluations of the personal bests (indexed by particle) into their fitness: each
    /// becomes the mean of all the evaluations of its position (noise-resistant PSO). Call
    /// before [`SwarmState::absorb_with_aux`] of the same iteration.
    pub fn absorb_reevaluations(&mut self, fitness: &[f64]) -> Result<(), OptimError> {
        if let Some(particle) = fitness.iter().position(|f| f.is_nan()) {
            return Err(OptimError::NanFitness {
                iteration: self.next_iteration,
                particle,
            });
        }
        self.best_evaluations.resize(self.best_fitness.len(), 1);
        for (i, &f) in fitness.iter().enumerate() {
            let k = f64::from(self.best_evaluations[i]);
            self.best_fitness[i] = (self.best_fitness[i] * k + f) / (k + 1.0);
            self.best_evaluations[i] += 1;
        }
        self.evaluations += fitness.len() as u64;
        Ok(())
    }

    /// The best position found so far.
    pub fn best_position(&self) -> &[f64] {
        &self.best_positions[self.global_best_particle]
    }

    /// The best fitness found so far.
    pub fn best_fitness(&self) -> f64 {
        self.best_fitness[self.global_best_particle]
    }

    /// Takes in the fitness of every particle of iteration `next_iteration` (indexed by particle):
    /// updates personal bests and the global best, appends the iteration's statistics.
    pub fn absorb(
        &mut self,
        fitness: &[f64],
        direction: Direction,
    ) -> Result<&IterationStats, OptimError> {
        self.absorb_with_aux(fitness, &[], direction)
    }

    /// [`SwarmState::absorb`] with each particle's auxiliary figures (indexed by particle, all
    /// of one length; or none), whose particle means go into [`IterationStats::aux_mean`].
    pub fn absorb_with_aux(
        &mut self,
        fitness: &[f64],
        aux: &[Vec<f64>],
        direction: Direction,
    ) -> Result<&IterationStats, OptimError> {
        let iteration = self.next_iteration;
        if let Some(particle) = fitness.iter().position(|f| f.is_nan()) {
            return Err(OptimError::NanFitness {
                iteration,
                particle,
            });
        }
        for (i, &f) in fitness.iter().enumerate() {
            // At iteration 0 every personal best is the worst value, so the first evaluation
            // always replaces it (even an infinite one).
            if iteration == 0 || direction.is_better(f, self.best_fitness[i]) {
                self.best_fitness[i] = f;
                self.best_positions[i].clone_from(&self.positions[i]);
                if let Some(n) = self.best_evaluations.get_mut(i) {
                    *n = 1;
                }
            }
        }
        self.global_best_particle =
            best_index(&self.best_fitness, 0..self.best_fitness.len(), direction);
        self.evaluations += fitness.len() as u64;
        self.history.push(IterationStats::of(
            iteration,
            fitness,
            aux,
            self.best_fitness(),
            self.evaluations,
        ));
        Ok(self.history.last().expect("just pushed"))
    }

    /// Moves every particle once (constriction update, then reflecting bounds) and advances
    /// `next_iteration`. The random numbers come from the stream of the iteration being
    /// prepared, drawn particle by particle, dimension by dimension, `r1` before `r2`.
    pub fn advance(&mut self, config: &PsoConfig, space: &SearchSpace) {
        self.next_iteration += 1;
        let mut rng = seed::rng(&[config.seed, seed::MOVE, self.next_iteration as u64]);
        let n = self.positions.len();
        // Attractors are fixed before anyone moves (synchronous update), so the result does not
        // depend on the order particles are processed in.
        let attractors: Vec<usize> = (0..n)
            .map(|i| match config.topology {
                Topology::Global => self.global_best_particle,
                Topology::Ring { radius } => {
                    ring_best(&self.best_fitness, i, radius, config.direction)
                }
            })
            .collect();
        let (lo, hi) = (space.lower(), space.upper());
        for (i, &attractor) in attractors.iter().enumerate() {
            let (x, v) = (&mut self.positions[i], &mut self.velocities[i]);
            let p = &self.best_positions[i];
            let l = &self.best_positions[attractor];
            for d in 0..x.len() {
                let r1 = seed::unit(&mut rng);
                let r2 = seed::unit(&mut rng);
                let vd = config.chi
                    * (v[d] + config.c1 * r1 * (p[d] - x[d]) + config.c2 * r2 * (l[d] - x[d]));
                let (xd, vd) = match config.boundary {
                    Boundary::Reflect => reflect(x[d] + vd, vd, lo[d], hi[d]),
                    Boundary::Periodic => (wrap(x[d] + vd, lo[d], hi[d]), vd),
                };
                x[d] = xd;
                v[d] = vd;
            }
        }
    }

    /// Checks that the state has the shape `particles x dimension` and a coherent history.
    pub(crate) fn check_shape(&self, particles: usize, space: &SearchSpace) -> Result<(), String> {
        let dim = space.dimension();
        let rows = [
            ("positions", &self.positions),
            ("velocities", &self.velocities),
            ("best_positions", &self.best_positions),
        ];
        for (name, m) in rows {
            if m.len() != particles {
                return Err(format!(
                    "`{name}` has {} rows for {particles} particles",
                    m.len()
                ));
            }
            if let Some(r) = m.iter().position(|row| row.len() != dim) {
                return Err(format!(
                    "`{name}` row {r} has {} values for dimension {dim}",
                    m[r].len()
                ));
            }
            if m.iter().flatten().any(|v| !v.is_finite()) {
                return Err(format!("`{name}` holds a non-finite value"));
            }
        }
        self.check_counters(particles)
    }

    /// Checks the per-particle lists and the counters against each other.
    fn check_counters(&self, particles: usize) -> Result<(), String> {
        if self.best_fitness.len() != particles {
            return Err(format!(
                "`best_fitness` has {} values for {particles} particles",
                self.best_fitness.len()
            ));
        }
        if self.global_best_particle >= particles {
            return Err(format!(
                "`global_best_particle` {} is not a particle",
                self.global_best_particle
            ));
        }
        if self.history.len() != self.next_iteration {
            return Err(format!(
                "`history` has {} records but `next_iteration` is {}",
                self.history.len(),
                self.next_iteration
            ));
        }
        // Noise-resistant runs (best_evaluations kept) re-evaluate every best after iteration 0.
        let per_particle = if self.best_evaluations.is_empty() {
            self.next_iteration
        } else {
            (2 * self.next_iteration).saturating_sub(1)
        };
        if !self.best_evaluations.is_empty() && self.best_evaluations.len() != particles {
            return Err(format!(
                "`best_evaluations` has {} values for {particles} particles",
                self.best_evaluations.len()
            ));
        }
        if self.evaluations != (per_particle * particles) as u64 {
            return Err(format!(
                "`evaluations` is {} after {} iterations",
                self.evaluations, self.next_iteration
            ));
        }
        Ok(())
    }
}

/// The index of the best value among `indices` (the first one on ties).
fn best_index(values: &[f64], indices: impl Iterator<Item = usize>, direction: Direction) -> usize {
    let mut best: Option<usize> = None;
    for i in indices {
        match best {
            Some(b) if !direction.is_better(values[i], values[b]) => {}
            _ => best = Some(i),
        }
    }
    best.expect("at least one particle")
}

/// Best personal best among `i - radius ..= i + radius` (modulo the swarm size).
fn ring_best(values: &[f64], i: usize, radius: usize, direction: Direction) -> usize {
    let n = values.len();
    // Beyond n/2 the ring already covers the whole swarm (repeated indices are harmless).
    let radius = radius.min(n / 2);
    let indices = (0..=2 * radius).map(|k| (i + n - radius + k) % n);
    best_index(values, indices, direction)
}

/// Puts a coordinate that left `[lo, hi]` back inside by mirroring it at the bound it crossed
/// (folding again for an overshoot larger than the box), and reverses the velocity component.
///
/// Mirroring keeps the particle's momentum information (unlike clamping, which piles particles
/// up on the bounds) and needs no velocity clamp.
pub fn reflect(x: f64, v: f64, lo: f64, hi: f64) -> (f64, f64) {
    if (lo..=hi).contains(&x) {
        return (x, v);
    }
    let width = hi - lo;
    if width <= 0.0 || !x.is_finite() {
        // A zero-width dimension, or an overflowed velocity: pin the coordinate, stop it.
        return (if x > hi { hi } else { lo }, 0.0);
    }
    // A triangle wave of period 2 * width maps any x onto [lo, hi]: one mirror for an
    // overshoot below `width`, as many as needed beyond.
    let t = (x - lo).rem_euclid(2.0 * width);
    let folded = if t <= width {
        lo + t
    } else {
        lo + (2.0 * width - t)
    };
    (folded.clamp(lo, hi), -v)
}

/// Wraps a coordinate into `[lo, hi)` (periodic boundary).
pub fn wrap(x: f64, lo: f64, hi: f64) -> f64 {
    let width = hi - lo;
    if (lo..=hi).contains(&x) {
        x
    } else if width <= 0.0 || !x.is_finite() {
        if x > hi {
            hi
        } else {
            lo
        }
    } else {
        // rem_euclid can round up to `width` itself; clamp keeps the result in the box.
        (lo + (x - lo).rem_euclid(width)).clamp(lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflect_mirrors_at_the_crossed_bound() {
        assert_eq!(reflect(0.5, 1.0, 0.0, 1.0), (0.5, 1.0));
        let (x, v) = reflect(1.25, 0.5, 0.0, 1.0);
        assert!((x - 0.75).abs() < 1e-12 && v == -0.5);
        let (x, v) = reflect(-0.25, -0.5, 0.0, 1.0);
        assert!((x - 0.25).abs() < 1e-12 && v == 0.5);
        // Overshoot by more than the width folds twice: 2.25 -> -0.25 -> 0.25... i.e. 0.25.
        let (x, _) = reflect(2.25, 3.0, 0.0, 1.0);
        assert!((x - 0.25).abs() < 1e-12, "{x}");
        assert_eq!(reflect(f64::INFINITY, f64::INFINITY, 0.0, 1.0), (1.0, 0.0));
    }

    #[test]
    fn wrap_reenters_at_the_other_side() {
        assert!((wrap(1.25, 0.0, 1.0) - 0.25).abs() < 1e-12);
        assert!((wrap(-0.25, 0.0, 1.0) - 0.75).abs() < 1e-12);
        assert_eq!(wrap(0.5, 0.0, 1.0), 0.5);
    }

    #[test]
    fn ring_neighbourhood_wraps_around() {
        // Minimize: particle 0's neighbours are 4, 0, 1.
        let v = [5.0, 4.0, 3.0, 2.0, 1.0];
        assert_eq!(ring_best(&v, 0, 1, Direction::Minimize), 4);
        assert_eq!(ring_best(&v, 2, 1, Direction::Minimize), 3);
        assert_eq!(ring_best(&v, 2, 1, Direction::Maximize), 1);
        // A radius larger than the swarm is the whole swarm.
        assert_eq!(ring_best(&v, 0, 10, Direction::Maximize), 0);
    }

    #[test]
    fn initial_swarm_fills_the_init_range_only() {
        let space = SearchSpace::uniform(4, -5.0, 5.0)
            .unwrap()
            .with_init_range(vec![-0.1; 4], vec![0.1; 4])
            .unwrap();
        let cfg = PsoConfig {
            particles: 50,
            ..PsoConfig::default()
        };
        let s = SwarmState::initial(&cfg, &space);
        assert!(s
            .positions
            .iter()
            .flatten()
            .all(|x| (-0.1..=0.1).contains(x)));
        assert!(s.velocities.iter().flatten().all(|v| v.abs() <= 0.1));
        assert!(s.positions.iter().flatten().any(|x| x.abs() > 0.05));
    }
}
