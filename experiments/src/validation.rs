//! Choosing the final controller after the swarm is done: the best-so-far vectors of the run
//! ([`BestArchive`], kept by [`ArchiveObserver`]) and the final swarm's personal bests, scored
//! again on validation worlds of their own; also `orchestrate validate` ([`validate_params`]).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::backend::Backend;
use crate::config::RunConfig;
use crate::fitness::{mean_fitness, EpisodeScore, EvaluationFigures};
use crate::jobs::{run_jobs, world_jobs, Job, Pool};

/// The global best after every iteration where it changed, in iteration order: the
/// candidates of the validation step and the points of the held-out learning curve.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BestArchive {
    /// (iteration, best-so-far fitness, position).
    pub entries: Vec<ArchivedBest>,
}

/// One entry of [`BestArchive`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArchivedBest {
    /// The iteration after which this was the global best.
    pub iteration: usize,
    /// Its (training) fitness.
    pub fitness: f64,
    /// The parameter vector.
    pub position: Vec<f64>,
}

impl BestArchive {
    /// The best after iteration `iteration` (the last entry at or before it).
    pub fn at(&self, iteration: usize) -> Option<&ArchivedBest> {
        self.entries.iter().rev().find(|e| e.iteration <= iteration)
    }

    /// Reads `path` (an empty archive if there is none).
    pub fn load(path: &Path) -> anyhow::Result<Self> {
        Ok(crate::rundir::load_json(path)?.unwrap_or_default())
    }
}

/// Keeps `best_history.json` (a [`BestArchive`]) in step with the run; on resume, entries of
/// iterations the checkpoint does not hold are dropped, so the file matches an uninterrupted run.
pub struct ArchiveObserver {
    path: PathBuf,
    archive: BestArchive,
}

impl ArchiveObserver {
    /// Writes to `path`.
    pub fn new(path: PathBuf) -> Self {
        ArchiveObserver {
            path,
            archive: BestArchive::default(),
        }
    }
}

impl pso::Observer for ArchiveObserver {
    fn on_start(&mut self, start: &pso::RunStart<'_>) -> Result<(), pso::BoxError> {
        self.archive = BestArchive::load(&self.path).map_err(|e| format!("{e:#}"))?;
        self.archive
            .entries
            .retain(|e| e.iteration < start.start_iteration);
        Ok(())
    }

    fn on_iteration(&mut self, p: &pso::Progress<'_>) -> Result<(), pso::BoxError> {
        let changed = self
            .archive
            .entries
            .last()
            .is_none_or(|e| e.position != p.best_position);
        if changed {
            self.archive.entries.push(ArchivedBest {
                iteration: p.stats.iteration,
                fitness: p.stats.best_so_far,
                position: p.best_position.to_vec(),
            });
            let text = serde_json::to_string(&self.archive)?;
            crate::rundir::write_atomic(&self.path, text.as_bytes())
                .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
        }
        Ok(())
    }
}

/// One candidate of the validation step and its scores.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidatedCandidate {
    /// Where it came from, e.g. "best after iteration 17" or "personal best of particle 3".
    pub source: String,
    /// Its training fitness (as the PSO saw it).
    pub training_fitness: f64,
    /// Mean Eq. (19) over the validation worlds.
    pub validation_fitness: f64,
    /// Share of validation worlds whose finish line it reached.
    pub validation_success: f64,
    /// The vector.
    pub position: Vec<f64>,
}

/// The validation candidates: the archive's latest global bests first, then the personal bests
/// of the final swarm by fitness, `n` in all. A personal best already in the list is skipped;
/// the archive's entries are taken as they are, and one position can be the global best at two
/// different iterations, so it may then be scored twice (a few wasted validation episodes, never
/// a different choice: its scores are the same both times).
pub fn validation_candidates(
    archive: &BestArchive,
    state: &pso::SwarmState,
    n: usize,
) -> Vec<(String, f64, Vec<f64>)> {
    let mut out: Vec<(String, f64, Vec<f64>)> = Vec::new();
    let from_archive = archive.entries.iter().rev().take(n.div_ceil(2));
    for e in from_archive {
        out.push((
            format!("best after iteration {}", e.iteration),
            e.fitness,
            e.position.clone(),
        ));
    }
    let mut order: Vec<usize> = (0..state.best_fitness.len()).collect();
    order.sort_by(|&a, &b| {
        state.best_fitness[b]
            .total_cmp(&state.best_fitness[a])
            .then(a.cmp(&b))
    });
    for i in order {
        if out.len() >= n {
            break;
        }
        if out.iter().all(|(_, _, p)| *p != state.best_positions[i]) {
            out.push((
                format!("personal best of particle {i}"),
                state.best_fitness[i],
                state.best_positions[i].clone(),
            ));
        }
    }
    out.truncate(n);
    out
}

/// Scores `candidates` on `config`'s validation worlds (the same episodes for every candidate)
/// and returns them with their scores, the chosen one (highest validation fitness; the earlier
/// in the list on a tie) first.
pub fn validate_candidates<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    candidates: Vec<(String, f64, Vec<f64>)>,
) -> anyhow::Result<Vec<ValidatedCandidate>> {
    let worlds = config.validation_worlds();
    let seed = seeds::mix(&[config.pso.seed, u64::from_be_bytes(*b"val.epis")]);
    let jobs: Vec<Job<'_>> = candidates
        .iter()
        .flat_map(|(_, _, p)| world_jobs(p, &worlds, seed))
        .collect();
    let results = run_jobs(backend, pool, config, &jobs)?;
    let mut scored: Vec<ValidatedCandidate> = candidates
        .into_iter()
        .zip(results.chunks(worlds.len().max(1)))
        .map(|((source, training_fitness, position), r)| {
            let scores: Vec<EpisodeScore> = r.iter().map(|w| w.score.clone()).collect();
            ValidatedCandidate {
                source,
                training_fitness,
                validation_fitness: mean_fitness(&scores),
                validation_success: EvaluationFigures::of(&scores).success,
                position,
            }
        })
        .collect();
    let best = (0..scored.len())
        .max_by(|&a, &b| {
            scored[a]
                .validation_fitness
                .total_cmp(&scored[b].validation_fitness)
                .then(b.cmp(&a))
        })
        .unwrap_or(0);
    if !scored.is_empty() {
        let chosen = scored.remove(best);
        scored.insert(0, chosen);
    }
    Ok(scored)
}

/// `validation.csv`: every candidate with its training and validation scores, the chosen first.
pub fn validation_csv(scored: &[ValidatedCandidate]) -> String {
    let mut out =
        String::from("rank,source,training_fitness,validation_fitness,validation_success\n");
    for (i, c) in scored.iter().enumerate() {
        out += &format!(
            "{i},{},{},{},{}\n",
            c.source, c.training_fitness, c.validation_fitness, c.validation_success
        );
    }
    out
}

/// A parameter vector's score on a configuration's validation worlds (what `orchestrate
/// validate` prints).
#[derive(Clone, Debug, PartialEq)]
pub struct ValidationScore {
    /// The vector and its scores.
    pub candidate: ValidatedCandidate,
    /// Validation worlds.
    pub worlds: usize,
    /// The run seed they are drawn from.
    pub seed: u64,
}

/// Scores `params` (from `source`, e.g. its file) on `config`'s validation worlds, as the run
/// of `config` scored its candidates: reproduces its `validation.csv`.
pub fn validate_params<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    source: String,
    params: Vec<f64>,
) -> anyhow::Result<ValidationScore> {
    anyhow::ensure!(
        config.validation.worlds > 0,
        "the configuration has validation.worlds = 0; give the run's --config RUN/config.toml"
    );
    let mut scored = validate_candidates(backend, pool, config, vec![(source, f64::NAN, params)])?;
    Ok(ValidationScore {
        candidate: scored.remove(0),
        worlds: config.validation.worlds,
        seed: config.pso.seed,
    })
}
