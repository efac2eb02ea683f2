//! Choosing the final controller after the swarm is done: the best-so-far vectors of the run
//! ([`BestArchive`], kept by [`ArchiveObserver`]) and the final swarm's personal bests, scored
//! again on validation worlds of their own; also `orchestrate validate` ([`validate_params`]).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::backend::Backend;
use crate::config::RunConfig;
use crate::fitness::{mean_objective, EpisodeScore, EvaluationFigures, FitnessWeights};
use crate::jobs::{run_jobs, world_jobs_from, Job, Pool};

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

/// What [`ArchiveObserver`] keeps of every iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Archived {
    /// The best-so-far position and its fitness (the PSO, whose global best is a mean of
    /// re-evaluations).
    BestSoFar,
    /// The optimizer's recommendation (ARS's theta, sep-CMA-ES's mean) with the iteration's
    /// mean fitness: for these the best single evaluation is mostly a lucky draw, and the
    /// recommendation is what the search has learned.
    Recommendation,
}

/// Keeps `best_history.json` (a [`BestArchive`]) in step with the run; on resume, entries of
/// iterations the checkpoint does not hold are dropped, so the file matches an uninterrupted run.
pub struct ArchiveObserver {
    path: PathBuf,
    archived: Archived,
    archive: BestArchive,
}

impl ArchiveObserver {
    /// Writes to `path`, keeping what `archived` says.
    pub fn new(path: PathBuf, archived: Archived) -> Self {
        ArchiveObserver {
            path,
            archived,
            archive: BestArchive::default(),
        }
    }
}

impl optim::Observer for ArchiveObserver {
    fn on_start(&mut self, start: &optim::RunStart<'_>) -> Result<(), optim::BoxError> {
        self.archive = BestArchive::load(&self.path).map_err(|e| format!("{e:#}"))?;
        self.archive
            .entries
            .retain(|e| e.iteration < start.start_iteration);
        Ok(())
    }

    fn on_iteration(&mut self, p: &optim::Progress<'_>) -> Result<(), optim::BoxError> {
        let (position, fitness) = match self.archived {
            Archived::BestSoFar => (p.best_position, p.stats.best_so_far),
            Archived::Recommendation => (p.recommendation, p.stats.mean),
        };
        let changed = self
            .archive
            .entries
            .last()
            .is_none_or(|e| e.position != position);
        if changed {
            self.archive.entries.push(ArchivedBest {
                iteration: p.stats.iteration,
                fitness,
                position: position.to_vec(),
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
    /// Validation worlds it played (fewer than configured: knocked out of the race).
    #[serde(default)]
    pub validation_worlds: usize,
    /// The vector.
    pub position: Vec<f64>,
}

/// The validation candidates, `n` in all.
///
/// For a [`Archived::BestSoFar`] archive (the PSO): the archive's latest global bests first,
/// then the personal bests of the final swarm by fitness. A personal best already in the list
/// is skipped; the archive's entries are taken as they are, and one position can be the global
/// best at two different iterations, so it may then be scored twice (a few wasted validation
/// episodes, never a different choice: its scores are the same both times).
///
/// For a [`Archived::Recommendation`] archive (ARS, sep-CMA-ES): `n - 1` recommendations spread
/// evenly over the second half of the run, the last one included (neighbouring iterations'
/// recommendations differ by one small step, so spreading them asks more of validation than
/// taking the latest ones), then the best single evaluation.
pub fn validation_candidates(
    archive: &BestArchive,
    state: &optim::SwarmState,
    n: usize,
    archived: Archived,
) -> Vec<(String, f64, Vec<f64>)> {
    let mut out: Vec<(String, f64, Vec<f64>)> = Vec::new();
    let from_archive: Vec<&ArchivedBest> = match archived {
        Archived::BestSoFar => archive.entries.iter().rev().take(n.div_ceil(2)).collect(),
        Archived::Recommendation => spread_over_second_half(&archive.entries, n.saturating_sub(1)),
    };
    let label = match archived {
        Archived::BestSoFar => "best after iteration",
        Archived::Recommendation => "recommendation after iteration",
    };
    for e in from_archive {
        out.push((
            format!("{label} {}", e.iteration),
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

/// Up to `k` of `entries` (iteration order) evenly spaced over the second half, the last one
/// included, latest first.
fn spread_over_second_half(entries: &[ArchivedBest], k: usize) -> Vec<&ArchivedBest> {
    let half = &entries[entries.len() / 2..];
    if k == 0 || half.is_empty() {
        return Vec::new();
    }
    let k = k.min(half.len());
    let last = half.len() - 1;
    // Steps of last / (k - 1) from the last entry back to the half's first (k = 1: the last).
    let back = |i: usize| if k == 1 { 0 } else { i * last / (k - 1) };
    (0..k).map(|i| &half[last - back(i)]).collect()
}

/// Scores `candidates` on `config`'s validation worlds (the same episodes for every candidate)
/// and returns them with their scores, the chosen one (highest validation fitness; the earlier
/// in the list on a tie) first. With `validation.racing` they race ([`race`]); without, every
/// candidate plays every world.
pub fn validate_candidates<B: Backend>(
    backend: &B,
    pool: &Pool,
    config: &RunConfig,
    candidates: Vec<(String, f64, Vec<f64>)>,
) -> anyhow::Result<Vec<ValidatedCandidate>> {
    let worlds = config.validation_worlds();
    let play = |alive: &[usize], from: usize, to: usize| {
        let seed = validation_seed(config);
        let jobs: Vec<Job<'_>> = alive
            .iter()
            .flat_map(|&c| world_jobs_from(&candidates[c].2, &worlds[from..to], from, seed))
            .collect();
        let results = run_jobs(backend, pool, config, &jobs)?;
        Ok(results
            .chunks((to - from).max(1))
            .map(|r| r.iter().map(|w| w.score.clone()).collect())
            .collect())
    };
    let weights = &config.fitness;
    let order = if config.validation.racing {
        race(candidates.len(), worlds.len(), weights, play)?
    } else {
        race_of_one_round(candidates.len(), worlds.len(), weights, play)?
    };
    Ok(order
        .into_iter()
        .map(|(c, scores)| {
            let (source, training_fitness, position) = candidates[c].clone();
            ValidatedCandidate {
                source,
                training_fitness,
                validation_fitness: mean_objective(&scores, weights),
                validation_success: EvaluationFigures::of(&scores).success,
                validation_worlds: scores.len(),
                position,
            }
        })
        .collect())
}

/// The seed of the validation episodes of `config`'s run.
fn validation_seed(config: &RunConfig) -> u64 {
    seeds::mix(&[config.pso.seed, u64::from_be_bytes(*b"val.epis")])
}

/// Every one of `n` candidates on all `worlds` worlds; ranked as [`race`] ranks.
fn race_of_one_round(
    n: usize,
    worlds: usize,
    weights: &FitnessWeights,
    mut play: impl FnMut(&[usize], usize, usize) -> anyhow::Result<Vec<Vec<EpisodeScore>>>,
) -> anyhow::Result<Vec<(usize, Vec<EpisodeScore>)>> {
    let alive: Vec<usize> = (0..n).collect();
    let scores = play(&alive, 0, worlds)?;
    Ok(ranked(alive.into_iter().zip(scores).collect(), weights))
}

/// Successive halving of `n` candidates on up to `worlds` validation worlds (`play(alive,
/// from, to)` plays candidates `alive` on worlds `from..to` and returns each one's episode
/// scores, in the order of `alive`): while more than one is left, the `s` left play on worlds
/// up to `worlds / 2^(ceil(log2 s) - 1)` and the better half (by mean objective under
/// `weights`, [`EpisodeScore::objective`], over every world played, the same worlds for all)
/// goes on; the last two play all worlds. Returns every candidate with its scores, the winner first,
/// then the others by how far they got and their objective there.
pub fn race(
    n: usize,
    worlds: usize,
    weights: &FitnessWeights,
    mut play: impl FnMut(&[usize], usize, usize) -> anyhow::Result<Vec<Vec<EpisodeScore>>>,
) -> anyhow::Result<Vec<(usize, Vec<EpisodeScore>)>> {
    let mut scores: Vec<Vec<EpisodeScore>> = vec![Vec::new(); n];
    let mut alive: Vec<usize> = (0..n).collect();
    // Groups knocked out, the first round's first.
    let mut out: Vec<Vec<(usize, Vec<EpisodeScore>)>> = Vec::new();
    while !alive.is_empty() {
        let depth = race_depth(worlds, alive.len());
        let from = scores[alive[0]].len();
        if depth > from {
            for (&c, s) in alive.iter().zip(play(&alive, from, depth)?) {
                scores[c].extend(s);
            }
        }
        let standing = ranked(
            alive.iter().map(|&c| (c, scores[c].clone())).collect(),
            weights,
        );
        if alive.len() == 1 || depth == worlds {
            out.push(standing);
            break;
        }
        let keep = alive.len().div_ceil(2);
        alive = standing[..keep].iter().map(|(c, _)| *c).collect();
        alive.sort_unstable();
        out.push(standing[keep..].to_vec());
    }
    Ok(out.into_iter().rev().flatten().collect())
}

/// How far `alive` candidates of a race play: `ceil(worlds / 2^(ceil(log2 alive) - 1))`, all
/// worlds for the last two (at least 1 world).
fn race_depth(worlds: usize, alive: usize) -> usize {
    let halvings_left = alive.next_power_of_two().trailing_zeros();
    let share = 1usize << halvings_left.saturating_sub(1);
    worlds.div_ceil(share).max(1).min(worlds)
}

/// `entries` by mean objective, best first (the earlier candidate on a tie).
fn ranked(
    mut entries: Vec<(usize, Vec<EpisodeScore>)>,
    weights: &FitnessWeights,
) -> Vec<(usize, Vec<EpisodeScore>)> {
    let mean = |s: &[EpisodeScore]| mean_objective(s, weights);
    entries.sort_by(|(a, sa), (b, sb)| mean(sb).total_cmp(&mean(sa)).then(a.cmp(b)));
    entries
}

/// `validation.csv`: every candidate with its training and validation scores, the chosen first.
pub fn validation_csv(scored: &[ValidatedCandidate]) -> String {
    let mut out = String::from(
        "rank,source,training_fitness,validation_fitness,validation_success,validation_worlds\n",
    );
    for (i, c) in scored.iter().enumerate() {
        out += &format!(
            "{i},{},{},{},{},{}\n",
            c.source,
            c.training_fitness,
            c.validation_fitness,
            c.validation_success,
            c.validation_worlds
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's objective: `F` alone.
    const PLAIN: FitnessWeights = FitnessWeights {
        beta_pitch: 0.0,
        beta_roll: 0.0,
        angle_unit: crate::fitness::AngleUnit::Rad,
        finish_bonus_m: 0.0,
    };

    #[test]
    fn a_finish_bonus_makes_the_race_prefer_the_candidate_that_crosses_more_often() {
        // Candidate 0 always stops at 4.8 m of 5; candidate 1 crosses every other world and
        // falls at 4.4 m on the others: a lower mean F (4.7), a higher success (50 %).
        let episode = |c: usize, w: usize| {
            let crossed = c == 1 && w.is_multiple_of(2);
            EpisodeScore {
                finished: crossed,
                ..score(match (c, crossed) {
                    (0, _) => 4.8,
                    (_, true) => 5.0,
                    _ => 4.4,
                })
            }
        };
        let winner = |weights: &FitnessWeights| {
            let order = race(2, 8, weights, |alive, from, to| {
                Ok(alive
                    .iter()
                    .map(|&c| (from..to).map(|w| episode(c, w)).collect())
                    .collect())
            })
            .unwrap();
            order[0].0
        };
        assert_eq!(winner(&PLAIN), 0);
        let bonus = FitnessWeights {
            finish_bonus_m: 1.0,
            ..PLAIN
        };
        assert_eq!(winner(&bonus), 1);
    }

    /// An episode of fitness `f`.
    fn score(f: f64) -> EpisodeScore {
        EpisodeScore {
            rho: f,
            theta_pitch: 1.0,
            theta_roll: 1.0,
            fitness: f,
            mean_abs_pitch: 0.0,
            mean_abs_roll: 0.0,
            duration_s: 1.0,
            finished: false,
        }
    }

    /// A race of candidates whose fitness in world `w` is `quality[c] + noise(c, w)`, counting
    /// the episodes played.
    fn run_race(quality: &[f64], worlds: usize, noise: f64) -> (Vec<(usize, usize)>, usize) {
        let mut played = 0;
        let order = race(quality.len(), worlds, &PLAIN, |alive, from, to| {
            played += alive.len() * (to - from);
            Ok(alive
                .iter()
                .map(|&c| {
                    (from..to)
                        .map(|w| {
                            let u = seeds::unit(&mut seeds::rng(&[c as u64, w as u64]));
                            score(quality[c] + noise * (u - 0.5))
                        })
                        .collect()
                })
                .collect())
        })
        .unwrap();
        (order.iter().map(|(c, s)| (*c, s.len())).collect(), played)
    }

    #[test]
    fn the_race_halves_the_field_and_plays_the_last_two_on_every_world() {
        let quality = [0.1, 0.5, 0.3, 0.9, 0.2, 0.8, 0.4, 0.7];
        let (order, played) = run_race(&quality, 40, 0.0);
        // 8 on 10 worlds, 4 on 10 more, 2 on 20 more: what 8 on 20 would cost.
        assert_eq!(played, 8 * 10 + 4 * 10 + 2 * 20);
        assert_eq!(
            order,
            vec![
                (3, 40),
                (5, 40),
                (7, 20),
                (1, 20),
                (6, 10),
                (2, 10),
                (4, 10),
                (0, 10)
            ]
        );
    }

    #[test]
    fn a_race_finds_the_best_of_candidates_closer_than_the_noise_of_one_episode() {
        // Qualities 0.02 apart under noise of +-0.25 per episode: a single world cannot tell
        // them apart; 40 worlds for the finalists can.
        let quality: Vec<f64> = (0..8).map(|c| 1.0 + 0.02 * c as f64).collect();
        let (order, _) = run_race(&quality, 40, 0.5);
        assert!(order[0].0 >= 6, "{order:?}");
        assert_eq!(order[0].1, 40);
    }

    #[test]
    fn race_depths_and_small_fields() {
        assert_eq!(
            [1, 2, 3, 4, 5, 8, 9].map(|alive| race_depth(40, alive)),
            [40, 40, 20, 20, 10, 10, 5]
        );
        assert_eq!(race_depth(3, 8), 1);
        let (order, played) = run_race(&[0.5], 7, 0.0);
        assert_eq!((order, played), (vec![(0, 7)], 7));
        let (order, played) = run_race(&[0.5, 0.6, 0.4], 8, 0.0);
        // 3 play 4 worlds, the better 2 play all 8.
        assert_eq!(played, 3 * 4 + 2 * 4);
        assert_eq!(order, vec![(1, 8), (0, 8), (2, 4)]);
    }
}
