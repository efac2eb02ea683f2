//! Watching a run: per-iteration statistics and the [`Observer`] trait (progress bars, CSV
//! writers, loggers plug in here).

use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::config::{PsoConfig, SearchSpace};
use crate::error::BoxError;
use crate::solver::RunResult;

/// The statistics of one iteration. Deterministic (no wall-clock time), so it is part of the
/// checkpointed history and of the bit-identity guarantees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IterationStats {
    /// Iteration (0 = the initial swarm).
    pub iteration: usize,
    /// Smallest fitness of this iteration's particles.
    #[serde(with = "crate::json_f64")]
    pub min: f64,
    /// Mean fitness of this iteration's particles (summed in particle order).
    #[serde(with = "crate::json_f64")]
    pub mean: f64,
    /// Largest fitness of this iteration's particles.
    #[serde(with = "crate::json_f64")]
    pub max: f64,
    /// Best fitness found up to and including this iteration (in the run's direction).
    #[serde(with = "crate::json_f64")]
    pub best_so_far: f64,
    /// Evaluations done up to and including this iteration.
    pub evaluations: u64,
    /// The particles' mean of each auxiliary figure of [`crate::Problem::evaluate_aux`]
    /// (summed in particle order; empty when the problem gives none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub aux_mean: Vec<f64>,
}

impl IterationStats {
    /// The statistics of an iteration whose evaluations gave `fitness` and `aux` (in batch
    /// order), after which the best is `best_so_far` and `evaluations` were done in all.
    pub(crate) fn of(
        iteration: usize,
        fitness: &[f64],
        aux: &[Vec<f64>],
        best_so_far: f64,
        evaluations: u64,
    ) -> Self {
        let (mut min, mut max, mut sum) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
        for &f in fitness {
            min = min.min(f);
            max = max.max(f);
            sum += f;
        }
        IterationStats {
            iteration,
            min,
            mean: sum / fitness.len() as f64,
            max,
            best_so_far,
            evaluations,
            aux_mean: aux_mean(aux),
        }
    }
}

/// Element-wise mean of the particles' auxiliary figures, in particle order (empty when there
/// are none or their lengths differ).
fn aux_mean(aux: &[Vec<f64>]) -> Vec<f64> {
    let Some(first) = aux.first() else {
        return Vec::new();
    };
    if first.is_empty() || aux.iter().any(|a| a.len() != first.len()) {
        return Vec::new();
    }
    let mut sum = vec![0.0; first.len()];
    for a in aux {
        for (s, v) in sum.iter_mut().zip(a) {
            *s += v;
        }
    }
    sum.iter().map(|s| s / aux.len() as f64).collect()
}

/// What an observer learns when a run (or a resumed run) starts.
#[derive(Debug)]
pub struct RunStart<'a> {
    /// The run's settings.
    pub config: &'a PsoConfig,
    /// The search space.
    pub space: &'a SearchSpace,
    /// The first iteration this session evaluates (0, or the checkpoint's next iteration).
    pub start_iteration: usize,
    /// The history restored from the checkpoint (empty for a fresh run), so that a CSV writer
    /// can rewrite its file whole and never miss a row.
    pub history: &'a [IterationStats],
}

/// What an observer learns after each iteration (after its checkpoint was written).
#[derive(Debug)]
pub struct Progress<'a> {
    /// This iteration's statistics.
    pub stats: &'a IterationStats,
    /// The run's total number of iterations.
    pub total_iterations: usize,
    /// The first iteration evaluated by this session (for rates and ETAs after a resume).
    pub start_iteration: usize,
    /// Wall-clock time since this session started.
    pub elapsed: Duration,
    /// The best position found so far.
    pub best_position: &'a [f64],
    /// The point the optimizer would return now ([`crate::Optimizer::recommendation`]): the
    /// PSO's best position, ARS's theta, sep-CMA-ES's mean (what a validation archive of ARS
    /// or sep-CMA-ES should keep, rather than their luckiest single evaluation).
    pub recommendation: &'a [f64],
}

impl Progress<'_> {
    /// Evaluations per second in this session.
    pub fn evaluations_per_second(&self, particles: usize) -> f64 {
        let done = (self.stats.iteration + 1 - self.start_iteration) * particles;
        done as f64 / self.elapsed.as_secs_f64().max(1e-9)
    }
}

/// Called by the solver around a run. Every method may fail; the error stops the run with
/// [`crate::OptimError::Observer`] (the checkpoint of the iteration is already on disk).
pub trait Observer {
    /// Before the first iteration of this session.
    fn on_start(&mut self, _start: &RunStart<'_>) -> Result<(), BoxError> {
        Ok(())
    }
    /// After each iteration and its checkpoint.
    fn on_iteration(&mut self, progress: &Progress<'_>) -> Result<(), BoxError>;
    /// After the last iteration of this session (finished or stopped).
    fn on_finish(&mut self, _result: &RunResult) -> Result<(), BoxError> {
        Ok(())
    }
}

impl<T: Observer + ?Sized> Observer for &mut T {
    fn on_start(&mut self, start: &RunStart<'_>) -> Result<(), BoxError> {
        (**self).on_start(start)
    }
    fn on_iteration(&mut self, progress: &Progress<'_>) -> Result<(), BoxError> {
        (**self).on_iteration(progress)
    }
    fn on_finish(&mut self, result: &RunResult) -> Result<(), BoxError> {
        (**self).on_finish(result)
    }
}

/// Logs one `info` line every `every` iterations (and at the last one) through the `log` crate.
#[derive(Debug, Clone)]
pub struct LogObserver {
    every: usize,
}

impl LogObserver {
    /// Logs every `every` iterations (at least 1).
    pub fn every(every: usize) -> Self {
        LogObserver {
            every: every.max(1),
        }
    }
}

impl Observer for LogObserver {
    fn on_iteration(&mut self, p: &Progress<'_>) -> Result<(), BoxError> {
        let s = p.stats;
        if s.iteration.is_multiple_of(self.every) || s.iteration + 1 == p.total_iterations {
            log::info!(
                "iteration {}/{}: min {:.6e} mean {:.6e} max {:.6e} best {:.6e} ({} evaluations, {:.1?})",
                s.iteration + 1,
                p.total_iterations,
                s.min,
                s.mean,
                s.max,
                s.best_so_far,
                s.evaluations,
                p.elapsed
            );
        }
        Ok(())
    }
}
