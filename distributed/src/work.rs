//! What a process evaluates for another: a [`Work`] item (one particle of a swarm, or one
//! episode of a job list) under a configuration known by its [`ConfigId`], and its
//! [`Outcome`]. The same code runs a work item on rank 0's threads and on every other rank, so
//! the answer does not depend on where it ran.

use std::collections::HashMap;
use std::sync::Arc;

use optim::EvalContext;
use serde::{Deserialize, Serialize};

use cosim::World;
use cosim::{CosimBackend, CosimRunner};
use experiments::config::RunConfig;
use experiments::fitness::EpisodeScore;
use experiments::jobs::{run_one, Job};
use experiments::training::particle_fitness;
use experiments::{Backend, WorldResult};

/// A configuration registered with the dispatcher; work items name theirs by this id, and a
/// rank is sent each configuration once, before the first item that needs it.
pub type ConfigId = u32;

/// One unit of work.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Work {
    /// One particle of a training run: its fitness in the iteration's worlds
    /// ([`particle_fitness`]).
    Particle {
        /// The position.
        x: Vec<f64>,
        /// Run seed, iteration and particle index.
        seed: u64,
        /// The iteration.
        iteration: usize,
        /// The particle index.
        particle: usize,
    },
    /// One episode of a job list ([`experiments::jobs::run_jobs`]).
    Episode {
        /// The parameter vector.
        params: Vec<f64>,
        /// The world (as JSON on the wire: its serde form is self-describing).
        #[serde(with = "json_text")]
        world: World,
        /// The episode's seed.
        seed: u64,
    },
}

/// What a work item gave.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Outcome {
    /// A particle's fitness and auxiliary figures.
    Particle {
        /// Fitness.
        fitness: f64,
        /// [`experiments::training::EvaluationFigures`] as a vector.
        aux: Vec<f64>,
    },
    /// An episode's result (the world and seed are the job's, known to the sender).
    Episode {
        /// The robot fell.
        fallen: bool,
        /// Eq. (19) and its factors.
        score: EpisodeScore,
    },
}

impl Work {
    /// The work item of particle `k` of `batch`.
    pub fn particle(batch: &optim::Batch<'_>, k: usize) -> Self {
        let ctx = batch.context(k);
        Work::Particle {
            x: batch.positions[k].clone(),
            seed: ctx.seed,
            iteration: ctx.iteration,
            particle: ctx.particle,
        }
    }

    /// The work item of an episode job.
    pub fn episode(job: &Job<'_>) -> Self {
        Work::Episode {
            params: job.params.to_vec(),
            world: job.world.clone(),
            seed: job.seed,
        }
    }
}

impl Outcome {
    /// The [`WorldResult`] of episode job `job` from this outcome.
    pub fn into_world_result(self, job: &Job<'_>) -> anyhow::Result<WorldResult> {
        match self {
            Outcome::Episode { fallen, score } => Ok(WorldResult {
                world: job.world.clone(),
                seed: job.seed,
                fallen,
                score,
            }),
            Outcome::Particle { .. } => anyhow::bail!("an episode job got a particle's outcome"),
        }
    }
}

/// One thread's runners, one per configuration it has seen (a runner is created with its
/// configuration; see [`experiments::Backend::make_runner`]).
pub struct WorkRunner<'b> {
    backend: &'b CosimBackend,
    thread: usize,
    runners: HashMap<ConfigId, CosimRunner<'b>>,
}

impl<'b> WorkRunner<'b> {
    /// The runners of worker thread `thread` (the index names its FMU instances).
    pub fn new(backend: &'b CosimBackend, thread: usize) -> Self {
        WorkRunner {
            backend,
            thread,
            runners: HashMap::new(),
        }
    }

    /// Runs `work` under configuration `config` (registered as `id`).
    pub fn execute(
        &mut self,
        id: ConfigId,
        config: &Arc<RunConfig>,
        work: &Work,
    ) -> anyhow::Result<Outcome> {
        let runner = match self.runners.entry(id) {
            std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
            std::collections::hash_map::Entry::Vacant(e) => {
                e.insert(self.backend.make_runner(self.thread, config)?)
            }
        };
        match work {
            Work::Particle {
                x,
                seed,
                iteration,
                particle,
            } => {
                let ctx = EvalContext {
                    seed: *seed,
                    iteration: *iteration,
                    particle: *particle,
                };
                let (fitness, aux) = particle_fitness(runner, config, x, ctx)?;
                Ok(Outcome::Particle { fitness, aux })
            }
            Work::Episode {
                params,
                world,
                seed,
            } => {
                let job = Job {
                    params,
                    world: world.clone(),
                    seed: *seed,
                };
                let r = run_one(runner, config, &job)?;
                Ok(Outcome::Episode {
                    fallen: r.fallen,
                    score: r.score,
                })
            }
        }
    }
}

/// Serde of a value as its JSON text, for types whose serde form needs a self-describing
/// format (internally tagged enums) inside a compact binary message.
mod json_text {
    use serde::de::DeserializeOwned;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<T: Serialize, S: Serializer>(value: &T, s: S) -> Result<S::Ok, S::Error> {
        let text = serde_json::to_string(value).map_err(serde::ser::Error::custom)?;
        s.serialize_str(&text)
    }

    pub fn deserialize<'de, T: DeserializeOwned, D: Deserializer<'de>>(
        d: D,
    ) -> Result<T, D::Error> {
        let text = String::deserialize(d)?;
        serde_json::from_str(&text).map_err(serde::de::Error::custom)
    }
}
