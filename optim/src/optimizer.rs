//! The ask-tell interface every optimizer of the crate implements ([`Optimizer`]), and what an
//! iteration asks to have evaluated ([`Ask`]).
//!
//! An optimizer is its whole state: it serializes into a checkpoint ([`crate::StateCheckpoint`])
//! and [`Optimizer::ask`] is a pure function of it (every random number comes from a stream of
//! [`crate::seed`] keyed by the iteration), so a resumed run asks exactly what the uninterrupted
//! one asked. The evaluations go through the [`Executor`] seam, one [`Batch`] per block of the
//! ask, so threads and the MPI layer serve every optimizer alike.

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::config::{Direction, PsoConfig, SearchSpace};
use crate::error::OptimError;
use crate::executor::{Batch, Evaluated, Executor};
use crate::observer::IterationStats;
use crate::swarm::SwarmState;

/// What one iteration wants evaluated: one or more blocks of positions, each handed to the
/// executor as one [`Batch`] with the same run seed and iteration.
///
/// Position `k` of *every* block gets the [`crate::EvalContext`] `(seed, iteration, k)`, so
/// positions at the same index in different blocks are evaluated on the same worlds, start
/// offsets and episode seeds (common random numbers): that is how ARS pairs `theta + nu delta_k`
/// (block 0) with `theta - nu delta_k` (block 1) without the problem knowing about pairs.
/// Positions of one block always have contexts of their own.
#[derive(Clone, Debug, PartialEq)]
pub struct Ask {
    /// The run seed.
    pub seed: u64,
    /// The iteration (0 = the first).
    pub iteration: usize,
    /// The blocks of positions.
    pub blocks: Vec<Vec<Vec<f64>>>,
}

impl Ask {
    /// The blocks as the executor's batches.
    pub fn batches(&self) -> Vec<Batch<'_>> {
        self.blocks
            .iter()
            .map(|positions| Batch {
                seed: self.seed,
                iteration: self.iteration,
                positions,
            })
            .collect()
    }

    /// Number of positions in all blocks (the iteration's evaluations).
    pub fn len(&self) -> usize {
        self.blocks.iter().map(Vec::len).sum()
    }

    /// `true` when nothing is asked.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Evaluates every block on `executor` and checks that each result has one fitness value
    /// and one auxiliary row per position.
    pub fn evaluate_on(&self, executor: &mut dyn Executor) -> Result<Vec<Evaluated>, OptimError> {
        let results = executor.evaluate_all(&self.batches())?;
        if results.len() != self.blocks.len() {
            return Err(OptimError::Executor {
                source: format!(
                    "the executor returned {} results for {} batches of iteration {}",
                    results.len(),
                    self.blocks.len(),
                    self.iteration
                )
                .into(),
            });
        }
        for (r, positions) in results.iter().zip(&self.blocks) {
            if r.fitness.len() != positions.len() || r.aux.len() != positions.len() {
                return Err(OptimError::Executor {
                    source: format!(
                        "the executor returned {} fitness values and {} auxiliary rows for {} positions of iteration {}",
                        r.fitness.len(),
                        r.aux.len(),
                        positions.len(),
                        self.iteration
                    )
                    .into(),
                });
            }
        }
        Ok(results)
    }
}

/// An optimizer driven by ask and tell; see the module documentation.
///
/// The contract: [`Optimizer::ask`] is a pure function of the state; [`Optimizer::tell`] takes
/// the results of exactly that ask (one [`Evaluated`] per block, checked by
/// [`Ask::evaluate_on`]), updates the state, appends one [`IterationStats`] to the history and
/// returns it. Between a `tell` and the next `ask` the state is what a checkpoint holds.
pub trait Optimizer: Serialize + DeserializeOwned {
    /// The optimizer's name in checkpoints and logs ("pso", "ars", "sep-cma-es").
    fn kind(&self) -> &'static str;

    /// The settings that make two runs the same run (not the iteration count nor the workers,
    /// which may change on a resume), compared field by field when resuming.
    fn settings(&self) -> serde_json::Value;

    /// The search space.
    fn space(&self) -> &SearchSpace;

    /// Whether smaller or larger fitness is better.
    fn direction(&self) -> Direction;

    /// What iteration [`Optimizer::next_iteration`] wants evaluated.
    fn ask(&self) -> Ask;

    /// Takes the results of [`Optimizer::ask`] and moves to the next iteration.
    fn tell(&mut self, evaluated: Vec<Evaluated>) -> Result<&IterationStats, OptimError>;

    /// One record per iteration done.
    fn history(&self) -> &[IterationStats];

    /// The best evaluated position so far (a single, possibly lucky, evaluation for ARS and
    /// sep-CMA-ES; the noise-resistant PSO's is a mean of re-evaluations).
    fn best_position(&self) -> &[f64];

    /// The point the optimizer itself would return now: the PSO's global best, ARS's `theta`,
    /// sep-CMA-ES's mean. For a noisy fitness the last two are the better estimate.
    fn recommendation(&self) -> &[f64];

    /// Checks a state read from a checkpoint (shapes, finite values); the reason names the
    /// field.
    fn check(&self) -> Result<(), String>;

    /// The run's shape in [`PsoConfig`]'s terms, for observers written for the PSO
    /// ([`crate::RunStart::config`]): `particles` is the evaluations of one iteration, `seed`
    /// and `direction` are the run's; `iterations` and `workers` are set by the driver. The
    /// PSO returns its own configuration.
    fn run_config(&self) -> PsoConfig;

    /// The state as a [`SwarmState`], for code written for the PSO ([`crate::RunResult::state`]):
    /// the PSO's own swarm; for the others a one-particle swarm at the
    /// [`Optimizer::recommendation`] whose personal best is [`Optimizer::best_position`].
    fn swarm(&self) -> SwarmState;

    /// The iteration evaluated next (= iterations done).
    fn next_iteration(&self) -> usize {
        self.history().len()
    }

    /// Evaluations done so far.
    fn evaluations(&self) -> u64 {
        self.history().last().map_or(0, |s| s.evaluations)
    }

    /// The fitness of [`Optimizer::best_position`] (the direction's worst before any).
    fn best_fitness(&self) -> f64 {
        self.history()
            .last()
            .map_or(self.direction().worst(), |s| s.best_so_far)
    }
}

/// The first NaN of `fitness`, as the crate's error for position `particle` of `iteration`.
pub(crate) fn refuse_nan(iteration: usize, fitness: &[f64]) -> Result<(), OptimError> {
    match fitness.iter().position(|f| f.is_nan()) {
        Some(particle) => Err(OptimError::NanFitness {
            iteration,
            particle,
        }),
        None => Ok(()),
    }
}

/// Checks that `evaluated` has the block sizes `sizes` (what the optimizer asked).
pub(crate) fn check_blocks(
    iteration: usize,
    evaluated: &[Evaluated],
    sizes: &[usize],
) -> Result<(), OptimError> {
    let got: Vec<usize> = evaluated.iter().map(|e| e.fitness.len()).collect();
    let aux_ok = evaluated.iter().zip(sizes).all(|(e, &n)| e.aux.len() == n);
    if got != sizes || !aux_ok {
        return Err(OptimError::Executor {
            source: format!(
                "iteration {iteration} was told results of blocks of {got:?} positions but asked blocks of {sizes:?}"
            )
            .into(),
        });
    }
    Ok(())
}

/// A one-particle [`SwarmState`] at `position` with personal best `best` (see
/// [`Optimizer::swarm`]).
pub(crate) fn one_particle_swarm(
    position: &[f64],
    best: &[f64],
    best_fitness: f64,
    history: &[IterationStats],
) -> SwarmState {
    SwarmState {
        next_iteration: history.len(),
        positions: vec![position.to_vec()],
        velocities: vec![vec![0.0; position.len()]],
        best_positions: vec![best.to_vec()],
        best_fitness: vec![best_fitness],
        best_evaluations: Vec::new(),
        global_best_particle: 0,
        evaluations: history.last().map_or(0, |s| s.evaluations),
        history: history.to_vec(),
    }
}

/// Per-dimension scale of perturbations: `scale` if given (checked), else the width of the
/// bounds.
pub(crate) fn dimension_scale(
    space: &SearchSpace,
    scale: Option<Vec<f64>>,
) -> Result<Vec<f64>, OptimError> {
    let scale = scale.unwrap_or_else(|| {
        space
            .lower()
            .iter()
            .zip(space.upper())
            .map(|(lo, hi)| hi - lo)
            .collect()
    });
    check_length(space, "scale", &scale)?;
    if let Some(d) = scale.iter().position(|s| !s.is_finite() || *s < 0.0) {
        return Err(OptimError::InvalidConfig {
            field: "scale",
            reason: format!(
                "dimension {d} is {}; every scale must be finite and >= 0 (0 freezes the dimension)",
                scale[d]
            ),
        });
    }
    Ok(scale)
}

/// Checks a start point and returns the per-dimension scale (see [`check_start`],
/// [`dimension_scale`]), what a single-point optimizer checks before it starts.
pub(crate) fn checked_scale(
    space: &SearchSpace,
    start: &[f64],
    scale: Option<Vec<f64>>,
) -> Result<Vec<f64>, OptimError> {
    check_start(space, start)?;
    dimension_scale(space, scale)
}

/// Checks a start point: one finite value per dimension, inside the bounds.
pub(crate) fn check_start(space: &SearchSpace, start: &[f64]) -> Result<(), OptimError> {
    check_length(space, "start", start)?;
    for (d, &x) in start.iter().enumerate() {
        let (lo, hi) = (space.lower()[d], space.upper()[d]);
        if !(lo..=hi).contains(&x) {
            return Err(OptimError::InvalidConfig {
                field: "start",
                reason: format!("dimension {d}: {x} is not inside the bounds [{lo}, {hi}]"),
            });
        }
    }
    Ok(())
}

/// Checks that the setting `field` has one value per dimension of `space`.
fn check_length(
    space: &SearchSpace,
    field: &'static str,
    values: &[f64],
) -> Result<(), OptimError> {
    if values.len() != space.dimension() {
        return Err(OptimError::InvalidConfig {
            field,
            reason: format!(
                "has {} values for {} dimensions",
                values.len(),
                space.dimension()
            ),
        });
    }
    Ok(())
}

/// Clamps `x` into the bounds of `space`.
pub(crate) fn clamp_into(space: &SearchSpace, x: &mut [f64]) {
    for ((v, lo), hi) in x.iter_mut().zip(space.lower()).zip(space.upper()) {
        *v = v.clamp(*lo, *hi);
    }
}

/// Updates a running best (`None` = nothing yet) with `fitness[k]` at `positions[k]`, in order;
/// ties keep the earlier one, like the PSO.
pub(crate) fn update_best(
    best: &mut Option<(Vec<f64>, f64)>,
    positions: &[Vec<f64>],
    fitness: &[f64],
    direction: Direction,
) {
    for (x, &f) in positions.iter().zip(fitness) {
        let better = match best {
            None => true,
            Some((_, b)) => direction.is_better(f, *b),
        };
        if better {
            *best = Some((x.clone(), f));
        }
    }
}

/// The end of a tell of ARS and sep-CMA-ES: folds the iteration's evaluations (`told`, in
/// order) into the best so far `best` (position, fitness; ignored before the first
/// iteration), then appends the iteration's record, `evaluations` in all, and returns it.
pub(crate) fn record_iteration<'h>(
    history: &'h mut Vec<IterationStats>,
    best: (&mut Vec<f64>, &mut f64),
    direction: Direction,
    told: &Told,
    evaluations: u64,
) -> &'h IterationStats {
    let (best_position, best_fitness) = best;
    let mut running = (!history.is_empty()).then(|| (std::mem::take(best_position), *best_fitness));
    update_best(&mut running, &told.positions, &told.fitness, direction);
    (*best_position, *best_fitness) = running.expect("at least one evaluation");
    history.push(IterationStats::of(
        history.len(),
        &told.fitness,
        &told.aux,
        *best_fitness,
        evaluations,
    ));
    history.last().expect("just pushed")
}

/// Checks that every row of `rows` has `dim` finite values.
pub(crate) fn check_rows<'a>(
    dim: usize,
    rows: impl IntoIterator<Item = (&'static str, &'a [f64])>,
) -> Result<(), String> {
    for (name, row) in rows {
        if row.len() != dim {
            return Err(format!(
                "`{name}` has {} values for dimension {dim}",
                row.len()
            ));
        }
        if row.iter().any(|v| !v.is_finite()) {
            return Err(format!("`{name}` holds a non-finite value"));
        }
    }
    Ok(())
}

/// Checks that a history counts its iterations from 0.
pub(crate) fn check_history(history: &[IterationStats]) -> Result<(), String> {
    match history.iter().enumerate().find(|(i, s)| s.iteration != *i) {
        Some((i, s)) => Err(format!(
            "`history` row {i} is iteration {}, expected {i}",
            s.iteration
        )),
        None => Ok(()),
    }
}

/// What an iteration of a single-point optimizer evaluated, for the record
/// ([`record_iteration`]): `fitness[k]` at `positions[k]` with `aux[k]`, and how many
/// evaluations the iteration cost (more than `fitness.len()` when some were re-evaluations).
pub(crate) struct Told {
    pub(crate) positions: Vec<Vec<f64>>,
    pub(crate) fitness: Vec<f64>,
    pub(crate) aux: Vec<Vec<f64>>,
    pub(crate) evaluations: usize,
}

/// A single-point optimizer (ARS, sep-CMA-ES: one search point, and the perturbations of one
/// iteration around it): what it adds to the [`Optimizer`] methods it shares through
/// [`single_point_methods`].
pub(crate) trait SinglePoint {
    /// The evaluations one iteration asks for.
    fn evaluations_per_iteration(&self) -> usize;

    /// The state's own vectors, each checked like the shared ones (one finite value per
    /// dimension), in the order the error names the first bad one.
    fn own_rows(&self) -> Vec<(&'static str, &[f64])>;

    /// The state's other checks, after the rows.
    fn check_own(&self) -> Result<(), String> {
        Ok(())
    }

    /// The algorithm's update from the results of its ask (checked here); what was evaluated.
    fn step(&mut self, evaluated: Vec<Evaluated>) -> Result<Told, OptimError>;
}

/// The [`Optimizer`] methods ARS and sep-CMA-ES share, for a [`SinglePoint`] type with the
/// fields `config` (with `seed`, `direction` and `validate`), `space`, `scale` (per-dimension
/// units), `start`, `best_position`, `best_fitness` and `history`. What makes two runs the
/// same run is their configuration, space, scale and start; a tell is the algorithm's step,
/// then the iteration's record; the PSO-shaped views are a swarm of one particle at the
/// recommendation.
macro_rules! single_point_methods {
    () => {
        fn settings(&self) -> serde_json::Value {
            serde_json::json!({
                "config": self.config,
                "space": self.space,
                "scale": self.scale,
                "start": self.start,
            })
        }

        fn space(&self) -> &$crate::SearchSpace {
            &self.space
        }

        fn direction(&self) -> $crate::Direction {
            self.config.direction
        }

        fn tell(
            &mut self,
            evaluated: Vec<$crate::Evaluated>,
        ) -> Result<&$crate::IterationStats, $crate::OptimError> {
            let told = $crate::optimizer::SinglePoint::step(self, evaluated)?;
            let evaluations = self.evaluations() + told.evaluations as u64;
            Ok($crate::optimizer::record_iteration(
                &mut self.history,
                (&mut self.best_position, &mut self.best_fitness),
                self.config.direction,
                &told,
                evaluations,
            ))
        }

        fn history(&self) -> &[$crate::IterationStats] {
            &self.history
        }

        fn best_position(&self) -> &[f64] {
            &self.best_position
        }

        fn check(&self) -> Result<(), String> {
            use $crate::optimizer::SinglePoint;
            self.config.validate().map_err(|e| e.to_string())?;
            let shared = [("scale", &self.scale[..]), ("start", &self.start[..])];
            let best = [("best_position", &self.best_position[..])];
            let rows = shared.into_iter().chain(self.own_rows()).chain(best);
            $crate::optimizer::check_rows(self.space.dimension(), rows)?;
            self.check_own()?;
            $crate::optimizer::check_history(&self.history)
        }

        fn run_config(&self) -> $crate::PsoConfig {
            $crate::PsoConfig {
                particles: $crate::optimizer::SinglePoint::evaluations_per_iteration(self),
                seed: self.config.seed,
                direction: self.config.direction,
                ..$crate::PsoConfig::default()
            }
        }

        fn swarm(&self) -> $crate::SwarmState {
            $crate::optimizer::one_particle_swarm(
                self.recommendation(),
                &self.best_position,
                self.best_fitness,
                &self.history,
            )
        }
    };
}
pub(crate) use single_point_methods;
