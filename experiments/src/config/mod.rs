//! The run configuration: experiment presets, a TOML file over them, command-line flags over
//! that ([`ConfigLayers`]), checked key by key ([`RunConfig::validate`]). The resolved configuration is
//! written to the run directory as `config.toml`, and a resumed run reads it back from there.

mod layers;
mod validate;

use std::path::{Path, PathBuf};

use controller::ControllerConfig;
use serde::{Deserialize, Serialize};

pub use layers::{ConfigLayers, DEFAULT_EXPERIMENT, DEFAULT_SENSOR};

use crate::fitness::{AngleUnit, FitnessWeights};
use cosim::World;
pub use cosim::{EpisodeSettings, NetworkSettings, Sensor};

use crate::worlds::WorldDistribution;

/// The paper's experiments (Section III).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum Experiment {
    /// Flat ground, fitness with the angle terms (III-B).
    Flat,
    /// Three descending slopes, 0.3/0.4/0.5 rad, distance only (III-C).
    Slope,
    /// Three random height maps of 4/5/6 cm (III-D).
    #[cfg_attr(feature = "clap", value(name = "heightmap"))]
    #[serde(rename = "heightmap")]
    HeightMap,
}

/// The slopes on which this plant's open loop crosses about as often as the paper's did on its
/// test (26 %): measured with `orchestrate generalize` of the open loop (README, calibration).
pub const CALIBRATED_SLOPE_RAD: [f64; 2] = [0.25, 0.45];
/// The height maps on which this plant's open loop reaches 2 m about as often as the paper's
/// did (25 %), measured likewise.
pub const CALIBRATED_MAP_M: [f64; 2] = [0.045, 0.065];
/// The course of the held-out height maps (success is also counted at 2 and 2.6 m) and of the
/// training ones: trained on the paper's 2 m, the controllers had no reason to walk on and fell
/// back to the open loop's level by 2.9 m (docs/results/sample-efficiency, "Height map: the training course").
pub const TEST_MAP_COURSE_M: f64 = 2.9;

/// Hidden neurons of the slope preset's network: 2 (68 parameters with the gyro) rather than
/// the paper's 12 (378) or 4 (130): ARS learned more from the same episodes with fewer
/// (docs/results/sample-efficiency, "Slope: a smaller network" and "Slope: two hidden neurons").
pub const SLOPE_HIDDEN: usize = 2;

/// PSO settings (the anchor's defaults; see the `optim` crate).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PsoSettings {
    /// Swarm size (paper: 100).
    pub particles: usize,
    /// Iterations, the initial swarm included (paper: 300).
    pub iterations: usize,
    /// Worker threads (never changes the result).
    pub workers: usize,
    /// Run seed.
    pub seed: u64,
    /// Constriction factor.
    pub chi: f64,
    /// Cognitive coefficient.
    pub c1: f64,
    /// Social coefficient.
    pub c2: f64,
    /// `global` or `ring`.
    pub topology: TopologyName,
    /// Neighbours on each side for `ring`.
    pub ring_radius: usize,
    /// `reflect` or `periodic`.
    pub boundary: optim::Boundary,
    /// Re-evaluate every personal best each iteration and score it by the mean of its
    /// evaluations (noise-resistant PSO, Pugh et al. 2005; see the `optim` crate). Doubles the
    /// cost of an iteration.
    #[serde(default)]
    pub reevaluate_bests: bool,
}

/// The optimizer that learns the feedback (`optimizer = "pso" | "ars" | "sep-cma-es"`). Every
/// one reads its run seed, iteration count and worker threads from `[pso]`
/// (`pso.seed`, `pso.iterations`, `pso.workers`), and its own settings from its section.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum OptimizerName {
    /// The noise-resistant PSO (`[pso]`), the paper's optimizer.
    #[default]
    Pso,
    /// Augmented Random Search V2-t (`[ars]`): antithetic pairs on common worlds, from the
    /// open loop.
    Ars,
    /// sep-CMA-ES with uncertainty handling (`[sep_cma]`), from the open loop.
    SepCmaEs,
}

impl std::fmt::Display for OptimizerName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            OptimizerName::Pso => "pso",
            OptimizerName::Ars => "ars",
            OptimizerName::SepCmaEs => "sep-cma-es",
        })
    }
}

/// ARS's settings (`[ars]`; see `optim::ars`). An iteration costs `2 directions` evaluations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ArsSettings {
    /// Directions per iteration, N.
    pub directions: usize,
    /// Directions used in a step, b (1..=N).
    pub top: usize,
    /// Step size alpha.
    pub step: f64,
    /// Exploration noise nu, in units of each parameter's bound width.
    pub noise: f64,
}

impl Default for ArsSettings {
    /// What worked best on slope / gyro here: 16 directions, the best 8, step and noise 0.05.
    fn default() -> Self {
        let c = optim::ArsConfig::default();
        ArsSettings {
            directions: c.directions,
            top: c.top,
            step: c.step,
            noise: c.noise,
        }
    }
}

/// sep-CMA-ES's settings (`[sep_cma]`; see `optim::sep_cma`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SepCmaSettings {
    /// Candidates per iteration, lambda (0: 4 + floor(3 ln n)).
    pub population: usize,
    /// Initial step size sigma_0, in units of each parameter's bound width.
    pub sigma: f64,
    /// Uncertainty handling: a few candidates re-evaluated each iteration, sigma raised when
    /// the noise reorders them.
    pub noise_handling: bool,
}

impl Default for SepCmaSettings {
    /// sigma_0 = ARS's noise (a weight bounded in [-5, 5] starts with a spread of 0.5), the
    /// default population, uncertainty handling on (episodes are noisy).
    fn default() -> Self {
        SepCmaSettings {
            population: 0,
            sigma: optim::ArsConfig::default().noise,
            noise_handling: true,
        }
    }
}

/// Where the ask-tell optimizers (ARS, sep-CMA-ES) start (`[start]`); the PSO draws its swarm
/// from the weights' initial range instead.
///
/// Both start at the open loop: zero feedback, the CPG gains at their defaults. With every
/// weight 0 that point is a saddle of the network: the odd sigmoid makes the feedback of
/// `(W1, W2)` equal to that of `(-W1, -W2)`, so ARS's antithetic pair `0 +- nu delta` plays
/// one controller twice and no weight gets a first-order signal. Input-to-hidden weights
/// `W1` drawn at random with `W2 = 0` keep the open loop's gait (the feedback is still 0) and
/// give every `W2` weight a first-order signal from the first iteration.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StartSettings {
    /// Standard deviation of the start's input-to-hidden weights `W1`, drawn from the run's
    /// seed (0: all weights 0).
    pub input_weights_sd: f64,
}

impl StartSettings {
    /// The start of runs made before `[start]` existed: every weight 0.
    pub fn is_all_zero(&self) -> bool {
        self.input_weights_sd == 0.0
    }
}

/// The topology's name in the config file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TopologyName {
    /// Global best.
    Global,
    /// Ring of `ring_radius` neighbours on each side.
    Ring,
}

/// Worlds drawn anew for every iteration from a distribution (the same worlds for every
/// particle of an iteration, so particles are compared on equal terms, and different ones at
/// every iteration, so no vector can learn a fixed set by heart).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldDraw {
    /// What the worlds are drawn from.
    pub distribution: WorldDistribution,
    /// Worlds per evaluation (0: none drawn, only the fixed `worlds`).
    pub per_evaluation: usize,
}

/// How the final controller is chosen once the search is done.
///
/// The PSO's best-so-far is the best of thousands of noisy scores, so partly a lucky draw;
/// with `worlds > 0` the `candidates` (the last distinct best-so-far vectors and the best
/// personal bests; for ARS and sep-CMA-ES the recommendations of the run's second half) are
/// scored again on validation worlds (a stream of their own, disjoint from training and test)
/// and the best of them there becomes `best_params.json`. With `racing`, the candidates race
/// by successive halving: all on the first worlds, the better half on the next ones, ..., the
/// last two on all `worlds`, so that episodes go where the choice is still open (8 candidates
/// on 40 worlds cost what 8 on 20 cost without racing).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ValidationSettings {
    /// Validation worlds (0: keep the PSO's best-so-far, the paper's way).
    pub worlds: usize,
    /// Candidates scored on them.
    pub candidates: usize,
    /// Successive halving instead of every candidate on every world (off in files that do
    /// not say, so older runs keep their meaning).
    #[serde(default)]
    pub racing: bool,
    /// Where the validation worlds are drawn from [default: the training distribution, else
    /// the test's]; e.g. the test's distribution when training draws harder worlds than the
    /// controller will meet. The worlds stay on the validation seed stream, so they are never
    /// the test's own worlds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distribution: Option<WorldDistribution>,
}

/// The held-out test of a trained controller (`generalize`, the report): worlds from the test
/// stream, never seen in training or validation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TestSettings {
    /// The paper's test distribution (slopes 0.3-0.5 rad, 5 m; height maps 4-6 cm).
    pub distribution: WorldDistribution,
    /// A distribution on which this plant's open loop succeeds about as often as the paper's
    /// did on its own test (26 % on slopes, 25 % on height maps): the like-for-like comparison.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub calibrated: Option<WorldDistribution>,
    /// Worlds per test (paper: 100).
    pub worlds: usize,
    /// Start position within +- this many m (paper: 0.1).
    pub start_offset_m: f64,
    /// Success distances, m (height maps: the paper's 2, 2.6 and 2.9; else the finish line).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub success_m: Vec<f64>,
}

/// The held-out test distributions of a configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum TestSet {
    /// `test.distribution`: the paper's test worlds.
    Paper,
    /// `test.calibrated`: worlds where this plant's open loop succeeds as often as the paper's.
    Calibrated,
}

impl TestSet {
    /// Both, in report order.
    pub const ALL: [TestSet; 2] = [TestSet::Paper, TestSet::Calibrated];

    /// The configuration with this set as its test distribution (none if it has no such set).
    pub fn apply(self, cfg: &RunConfig) -> Option<RunConfig> {
        let mut c = cfg.clone();
        if self == TestSet::Calibrated {
            c.test.distribution = cfg.test.calibrated.clone()?;
        }
        Some(c)
    }
}

/// What distinguishes the presets of the experiments (see [`RunConfig::preset`]).
struct Protocol {
    /// The optimizer that learned the most per episode in this experiment
    /// (docs/results/sample-efficiency).
    optimizer: OptimizerName,
    /// Hidden neurons of the feedback network.
    hidden: usize,
    fitness: FitnessWeights,
    duration_s: f64,
    draw: WorldDraw,
    validation_worlds: usize,
    test: TestSettings,
}

/// Eq. (20)-(21) with `beta_P = beta_R = beta`, as in every experiment of the paper.
fn same_betas(beta: f64, angle_unit: AngleUnit) -> FitnessWeights {
    FitnessWeights {
        beta_pitch: beta,
        beta_roll: beta,
        angle_unit,
        finish_bonus_m: 0.0,
    }
}

impl Protocol {
    fn of(experiment: Experiment) -> Self {
        match experiment {
            Experiment::Flat => Self::flat(),
            Experiment::Slope => Self::slope(),
            Experiment::HeightMap => Self::height_map(),
        }
    }

    fn flat() -> Self {
        let flat = WorldDistribution::Flat { course_m: None };
        Protocol {
            optimizer: OptimizerName::SepCmaEs,
            hidden: NetworkSettings::default().hidden,
            fitness: same_betas(1.0, AngleUnit::Deg),
            duration_s: 10.0,
            draw: WorldDraw {
                distribution: flat.clone(),
                per_evaluation: 2,
            },
            validation_worlds: 8,
            test: TestSettings {
                distribution: flat,
                calibrated: None,
                worlds: 20,
                start_offset_m: 0.1,
                success_m: Vec::new(),
            },
        }
    }

    fn slope() -> Self {
        let slope = |angle_rad, course_m| WorldDistribution::Slope {
            angle_rad,
            course_m,
        };
        Protocol {
            optimizer: OptimizerName::Ars,
            hidden: SLOPE_HIDDEN,
            fitness: same_betas(0.0, AngleUnit::Rad),
            duration_s: 25.0,
            draw: WorldDraw {
                distribution: slope([0.3, 0.5], [3.9, 5.4]),
                per_evaluation: 4,
            },
            validation_worlds: 40,
            test: TestSettings {
                distribution: slope([0.3, 0.5], [5.0, 5.0]),
                calibrated: Some(slope(CALIBRATED_SLOPE_RAD, [5.0, 5.0])),
                worlds: 100,
                start_offset_m: 0.1,
                success_m: Vec::new(),
            },
        }
    }

    fn height_map() -> Self {
        let maps = |h_max_m, course_m| WorldDistribution::HeightMap { h_max_m, course_m };
        Protocol {
            optimizer: OptimizerName::SepCmaEs,
            hidden: NetworkSettings::default().hidden,
            fitness: same_betas(1.0, AngleUnit::Rad),
            duration_s: 12.0,
            draw: WorldDraw {
                distribution: maps([0.04, 0.07], TEST_MAP_COURSE_M),
                per_evaluation: 6,
            },
            validation_worlds: 40,
            test: TestSettings {
                distribution: maps([0.04, 0.06], TEST_MAP_COURSE_M),
                calibrated: Some(maps(CALIBRATED_MAP_M, TEST_MAP_COURSE_M)),
                worlds: 100,
                start_offset_m: 0.1,
                success_m: vec![2.0, 2.6, TEST_MAP_COURSE_M],
            },
        }
    }
}

/// The whole configuration of a training run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// The experiment preset the rest started from.
    pub experiment: Experiment,
    /// The network's input.
    pub sensor: Sensor,
    /// The optimizer (the preset's is the one that learned the most per episode in the
    /// experiment, see [`RunConfig::preset`]; a whole configuration without the key, the
    /// `config.toml` of a run from before the presets chose it, means the PSO).
    #[serde(default)]
    pub optimizer: OptimizerName,
    /// PSO settings; `seed`, `iterations` and `workers` serve every optimizer.
    pub pso: PsoSettings,
    /// ARS settings (used with `optimizer = "ars"`).
    #[serde(default)]
    pub ars: ArsSettings,
    /// sep-CMA-ES settings (used with `optimizer = "sep-cma-es"`).
    #[serde(default)]
    pub sep_cma: SepCmaSettings,
    /// Where ARS and sep-CMA-ES start (left out of a written configuration when it is the
    /// all-zero open loop, as in runs made before the key existed).
    #[serde(default, skip_serializing_if = "StartSettings::is_all_zero")]
    pub start: StartSettings,
    /// Network shape.
    pub network: NetworkSettings,
    /// Episode timing.
    pub episode: EpisodeSettings,
    /// Eq. (20)-(21) exponents.
    pub fitness: FitnessWeights,
    /// Fixed worlds every evaluation runs in (the paper's three); a particle's fitness is the
    /// mean over these and the drawn ones.
    #[serde(default)]
    pub worlds: Vec<World>,
    /// Worlds drawn anew every iteration, on top of `worlds`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub draw: Option<WorldDraw>,
    /// How the final controller is chosen.
    pub validation: ValidationSettings,
    /// The held-out test.
    pub test: TestSettings,
}

impl RunConfig {
    /// The preset of an experiment with a sensor: the paper's protocol, posed so that the
    /// feedback has something to learn that carries over to worlds it has not seen (README,
    /// "How the experiments are posed").
    ///
    /// Choices the paper leaves open, stated here:
    /// - slope: slopes of 0.3-0.5 rad and 1.5-3 m (courses 3.9-5.4 m) drawn anew for every
    ///   iteration, 4 per evaluation, start within +-0.1 m, the solver's randomness drawn per
    ///   episode; distance only (beta = 0, as in the paper); 25 s episodes; a network of
    ///   [`SLOPE_HIDDEN`] hidden neurons (the paper's 12 elsewhere);
    /// - height map: maps of 4-7 cm on the test's 2.9 m course ([`TEST_MAP_COURSE_M`]; the
    ///   paper's 2 m rewarded nothing past 2 m) drawn anew for every iteration, 6 per evaluation (the
    ///   paper's 4-6 cm maps are crossed by this plant's open loop more often than by the
    ///   paper's, so harder maps are mixed in; a map's outcome is much more a matter of chance
    ///   than a slope's, so more of them), Eq. 19 with beta = 1 in radians; 12 s;
    /// - flat: Eq. 19 with the angles in degrees (in radians, angles near 0.025 move the fitness
    ///   by 2.5 %, so distance alone decides; in degrees a 1.5 deg mean pitch halves Theta_P)
    ///   and beta = 1; 2 episodes per evaluation with random start offsets; 10 s;
    /// - the optimizer that learned the most per episode in docs/results/sample-efficiency (3
    ///   repetitions each at the same budget in episodes, tested on held-out worlds): ARS on
    ///   slopes, sep-CMA-ES on flat ground and, by a nose, on height maps; the PSO's settings
    ///   stay the paper's noise-resistant swarm (every personal best re-evaluated each
    ///   iteration, scored by the mean of its evaluations) for `optimizer = "pso"` or a swarm
    ///   size given without an optimizer;
    /// - every experiment: the final controller is the best of 8 candidates raced on up to 40
    ///   validation worlds (flat: 8).
    pub fn preset(experiment: Experiment, sensor: Sensor) -> Self {
        let workers = std::thread::available_parallelism().map_or(1, |n| n.get());
        let protocol = Protocol::of(experiment);
        RunConfig {
            experiment,
            sensor,
            optimizer: protocol.optimizer,
            ars: ArsSettings::default(),
            sep_cma: SepCmaSettings::default(),
            start: StartSettings::default(),
            pso: PsoSettings {
                particles: 100,
                iterations: 300,
                workers,
                seed: 0,
                chi: 0.729,
                c1: 2.05,
                c2: 2.05,
                topology: TopologyName::Global,
                ring_radius: 1,
                boundary: optim::Boundary::Reflect,
                reevaluate_bests: true,
            },
            network: NetworkSettings {
                hidden: protocol.hidden,
                ..NetworkSettings::default()
            },
            episode: EpisodeSettings {
                duration_s: protocol.duration_s,
                start_offset_m: 0.1,
                resample_solver: true,
                ..EpisodeSettings::default()
            },
            fitness: protocol.fitness,
            worlds: Vec::new(),
            draw: Some(protocol.draw),
            validation: ValidationSettings {
                worlds: protocol.validation_worlds,
                candidates: 8,
                racing: true,
                distribution: None,
            },
            test: protocol.test,
        }
    }

    /// The paper's own training worlds for `experiment` (slopes of 0.3, 0.4 and 0.5 rad with a
    /// 3.9 m course; height maps of 4, 5 and 6 cm, seeds 1-3; flat ground), for configurations
    /// that reproduce its protocol to the letter (`worlds = [...]`, `draw.per_evaluation = 0`).
    pub fn paper_worlds(experiment: Experiment) -> Vec<World> {
        match experiment {
            Experiment::Flat => vec![World::Flat { course_m: None }],
            Experiment::Slope => [0.3, 0.4, 0.5]
                .map(|angle_rad| World::Slope {
                    angle_rad,
                    course_m: 3.9,
                })
                .to_vec(),
            Experiment::HeightMap => [(0.04, 1), (0.05, 2), (0.06, 3)]
                .map(|(h_max_m, seed)| World::HeightMap {
                    h_max_m,
                    seed,
                    course_m: 2.0,
                })
                .to_vec(),
        }
    }

    /// The worlds of iteration `iteration`'s evaluations: the fixed ones, then the drawn ones.
    pub fn training_worlds(&self, iteration: usize) -> Vec<World> {
        let mut worlds = self.worlds.clone();
        if let Some(d) = &self.draw {
            worlds.extend(d.distribution.draw(
                crate::worlds::WorldStream::Training,
                self.pso.seed,
                iteration as u64,
                d.per_evaluation,
            ));
        }
        worlds
    }

    /// The validation worlds: drawn on the validation stream from `validation.distribution`,
    /// else the training distribution, else the test's.
    pub fn validation_worlds(&self) -> Vec<World> {
        let training = || {
            self.draw
                .as_ref()
                .filter(|d| d.per_evaluation > 0)
                .map(|d| &d.distribution)
        };
        let distribution = self
            .validation
            .distribution
            .as_ref()
            .or_else(training)
            .unwrap_or(&self.test.distribution);
        distribution.draw(
            crate::worlds::WorldStream::Validation,
            self.pso.seed,
            0,
            self.validation.worlds,
        )
    }

    /// This configuration with the held-out test's episodes (its start offset), for the
    /// episodes of `generalize` and of a campaign's tests.
    pub fn for_test_episodes(&self) -> RunConfig {
        let mut c = self.clone();
        c.episode.start_offset_m = self.test.start_offset_m;
        c
    }

    /// The optimizer, and `+ normalized inputs` when the network's inputs are normalized: what
    /// tells runs apart in a sample-efficiency figure.
    pub fn learner_name(&self) -> String {
        let normalized = if self.network.normalize_inputs {
            " + normalized inputs"
        } else {
            ""
        };
        format!("{}{normalized}", self.optimizer)
    }

    /// Number of network inputs.
    pub fn inputs(&self) -> usize {
        self.sensor.inputs(self.network.flow_regions)
    }

    /// The controller configuration whose learned vector the PSO searches for this
    /// configuration (see [`Sensor::base_controller`]).
    pub fn base_controller(&self) -> ControllerConfig {
        self.sensor.base_controller(&self.network)
    }

    /// The controller configuration of parameter vector `params` (the base controller with
    /// `params` as its weights and gains).
    pub fn controller_for(
        &self,
        params: &[f64],
    ) -> Result<ControllerConfig, controller::ConfigError> {
        self.base_controller().with_param_vector(params)
    }

    /// Length of the parameter vector (the controller's count for this network).
    pub fn parameter_count(&self) -> usize {
        self.base_controller().param_count()
    }

    /// The `optim` crate's configuration.
    pub fn pso_config(&self) -> optim::PsoConfig {
        let p = &self.pso;
        optim::PsoConfig {
            particles: p.particles,
            iterations: p.iterations,
            chi: p.chi,
            c1: p.c1,
            c2: p.c2,
            topology: match p.topology {
                TopologyName::Global => optim::Topology::Global,
                TopologyName::Ring => optim::Topology::Ring {
                    radius: p.ring_radius,
                },
            },
            boundary: p.boundary,
            direction: optim::Direction::Maximize,
            seed: p.seed,
            workers: p.workers,
            reevaluate_bests: p.reevaluate_bests,
        }
    }

    /// The search in a few words, e.g. "ars: 16 directions (best 8) x 37 iterations".
    pub fn search_description(&self) -> String {
        let iterations = self.pso.iterations;
        match self.optimizer {
            OptimizerName::Pso => format!(
                "pso: {} particles x {iterations} iterations",
                self.pso.particles
            ),
            OptimizerName::Ars => format!(
                "ars: {} directions (best {}) x {iterations} iterations",
                self.ars.directions, self.ars.top
            ),
            OptimizerName::SepCmaEs => format!(
                "sep-cma-es: {} candidates x {iterations} iterations",
                self.sep_cma_config().lambda(self.parameter_count())
            ),
        }
    }

    /// The `optim` crate's ARS configuration of `[ars]`, with the run's seed, maximizing.
    pub fn ars_config(&self) -> optim::ArsConfig {
        let a = &self.ars;
        optim::ArsConfig {
            directions: a.directions,
            top: a.top,
            step: a.step,
            noise: a.noise,
            seed: self.pso.seed,
            direction: optim::Direction::Maximize,
        }
    }

    /// The `optim` crate's sep-CMA-ES configuration of `[sep_cma]`, with the run's seed,
    /// maximizing.
    pub fn sep_cma_config(&self) -> optim::SepCmaConfig {
        let c = &self.sep_cma;
        optim::SepCmaConfig {
            population: c.population,
            sigma: c.sigma,
            seed: self.pso.seed,
            direction: optim::Direction::Maximize,
            noise_handling: c.noise_handling,
        }
    }

    /// What makes two runs evaluate the same problem (experiment, sensor, network, episode,
    /// fitness, worlds), as a string for the checkpoint fingerprint.
    pub fn problem_tag(&self) -> String {
        #[derive(Serialize)]
        struct Tag<'a> {
            experiment: Experiment,
            sensor: Sensor,
            network: &'a NetworkSettings,
            episode: &'a EpisodeSettings,
            fitness: &'a FitnessWeights,
            worlds: &'a [World],
            draw: &'a Option<WorldDraw>,
        }
        serde_json::to_string(&Tag {
            experiment: self.experiment,
            sensor: self.sensor,
            network: &self.network,
            episode: &self.episode,
            fitness: &self.fitness,
            worlds: &self.worlds,
            draw: &self.draw,
        })
        .expect("plain data serializes")
    }

    /// The dotted keys (e.g. `validation.worlds`) whose values differ between `self` and
    /// `other`, sorted: a table is compared key by key, anything else (a list included) whole.
    /// What a layer laid over a run's configuration changed.
    pub fn changed_keys(&self, other: &RunConfig) -> Vec<String> {
        let as_value = |c: &RunConfig| toml::Value::try_from(c).expect("a config serializes");
        let mut keys = Vec::new();
        collect_changed_keys(&as_value(self), &as_value(other), "", &mut keys);
        keys
    }

    /// The configuration as TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string_pretty(self).expect("a validated config serializes")
    }

    /// Reads a complete configuration (a run directory's resolved `config.toml`).
    pub fn from_resolved_file(path: &Path) -> Result<Self, ConfigError> {
        let text = read(path)?;
        let cfg: RunConfig = toml::from_str(&text).map_err(|e| ConfigError::Parse {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// The preset of `experiment`/`sensor` (or the file's own `experiment`/`sensor` keys when
    /// the caller gives none; else slope and gyro), with the file's values over it, validated
    /// (see [`ConfigLayers`]: keys the file leaves out keep the preset's value; a `worlds` list
    /// replaces the preset's list whole).
    pub fn from_file_over_preset(
        path: &Path,
        experiment: Option<Experiment>,
        sensor: Option<Sensor>,
    ) -> Result<Self, ConfigError> {
        ConfigLayers::preset(experiment, sensor)
            .file(Some(path))
            .resolve()
    }
}

fn collect_changed_keys(a: &toml::Value, b: &toml::Value, at: &str, keys: &mut Vec<String>) {
    match (a, b) {
        (toml::Value::Table(x), toml::Value::Table(y)) => {
            let names: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            for name in names {
                let key = if at.is_empty() {
                    name.clone()
                } else {
                    format!("{at}.{name}")
                };
                match (x.get(name), y.get(name)) {
                    (Some(p), Some(q)) => collect_changed_keys(p, q, &key, keys),
                    _ => keys.push(key),
                }
            }
        }
        _ if a != b => keys.push(at.to_string()),
        _ => {}
    }
}

fn read(path: &Path) -> Result<String, ConfigError> {
    std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
        path: path.to_path_buf(),
        source,
    })
}

/// Why a configuration was refused.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read config file {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML for a run configuration (the message has the line, the key
    /// and what was expected).
    #[error("config file {} is invalid: {message}\n(see `orchestrate config` for a complete example)", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// TOML's message.
        message: String,
    },
    /// The merged layers do not make a configuration and no file alone is to blame: a
    /// command-line setting the configuration does not have, or files that clash only together.
    #[error("the configuration is invalid: {message}")]
    Merged {
        /// The deserializer's message, with the key.
        message: String,
    },
    /// A value is out of its domain.
    #[error("config key `{key}` {message}")]
    Invalid {
        /// Dotted key, e.g. `pso.particles`.
        key: String,
        /// The value and the fix.
        message: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("orchestrator-config-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    /// The error of the file `name` holding `text` over the default preset.
    fn file_error(name: &str, text: &str) -> String {
        RunConfig::from_file_over_preset(&write(name, text), None, None)
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn changed_keys_name_what_a_layer_changed() {
        let run = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        assert!(run.changed_keys(&run.clone()).is_empty());
        let mut other = run.clone();
        other.validation.worlds += 40;
        other.fitness.beta_roll = 1.0;
        other.test.distribution = WorldDistribution::Slope {
            angle_rad: [0.3, 0.4],
            course_m: [5.0, 5.0],
        };
        other.validation.distribution = Some(other.test.distribution.clone());
        let keys = run.changed_keys(&other);
        assert!(keys.contains(&"fitness.beta_roll".to_string()), "{keys:?}");
        assert!(keys.contains(&"validation.worlds".to_string()), "{keys:?}");
        // A key only one side has is named as a whole; so is a list.
        assert!(
            keys.contains(&"validation.distribution".to_string()),
            "{keys:?}"
        );
        assert!(
            keys.contains(&"test.distribution.angle_rad".to_string()),
            "{keys:?}"
        );
        assert!(
            !keys.contains(&"test.distribution.course_m".to_string()),
            "{keys:?}"
        );
        assert!(!keys
            .iter()
            .any(|k| k.starts_with("pso") || k.starts_with("episode")));
        assert_eq!(keys, other.changed_keys(&run), "symmetric");
    }

    #[test]
    fn the_gyro_presets_have_the_papers_378_parameters_but_on_slopes() {
        for experiment in [Experiment::Flat, Experiment::HeightMap] {
            assert_eq!(
                RunConfig::preset(experiment, Sensor::Gyro).parameter_count(),
                378
            );
        }
        let c = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        // 3 x 2 + 28 x 2 + 6 (SLOPE_HIDDEN = 2).
        assert_eq!(c.parameter_count(), 68);
        assert_eq!((c.pso.particles, c.pso.iterations), (100, 300));
        assert_eq!(c.fitness.beta_pitch, 0.0);
        // Four slopes of the paper's range per evaluation, different at every iteration.
        let (w0, w1) = (c.training_worlds(0), c.training_worlds(1));
        assert_eq!((w0.len(), w1.len()), (4, 4));
        assert_ne!(w0, w1);
        for w in w0.iter().chain(&w1) {
            let World::Slope {
                angle_rad,
                course_m,
            } = *w
            else {
                panic!("{w}")
            };
            assert!((0.3..=0.5).contains(&angle_rad) && (3.9..=5.4).contains(&course_m));
        }
        assert_eq!(c.validation_worlds().len(), 40);
        // The paper's own worlds stay available for its protocol to the letter.
        assert_eq!(
            RunConfig::paper_worlds(Experiment::Slope)[2],
            World::Slope {
                angle_rad: 0.5,
                course_m: 3.9
            }
        );
        // Camera: 8 flow values.
        assert_eq!(
            RunConfig::preset(Experiment::Slope, Sensor::Camera).inputs(),
            8
        );
        assert_eq!(
            RunConfig::preset(Experiment::Flat, Sensor::Both).inputs(),
            11
        );
        for e in [Experiment::Flat, Experiment::Slope, Experiment::HeightMap] {
            RunConfig::preset(e, Sensor::Both).validate().unwrap();
        }
    }

    #[test]
    fn every_sensor_names_itself_alike_on_the_command_line_and_in_toml() {
        use clap::ValueEnum;
        for sensor in Sensor::ALL {
            let cli = sensor.to_possible_value().unwrap().get_name().to_string();
            assert_eq!(crate::rundir::serde_name(&sensor), cli);
            assert_eq!(Sensor::from_str(&cli, false), Ok(sensor));
            let c = RunConfig::preset(Experiment::HeightMap, sensor);
            c.validate().unwrap();
            let back = RunConfig::from_resolved_file(&write("sensor.toml", &c.to_toml())).unwrap();
            assert_eq!(back.sensor, sensor);
            assert_eq!(
                c.base_controller().param_count(),
                c.base_controller().param_specs().len()
            );
        }
        let inputs = |s| RunConfig::preset(Experiment::Slope, s).inputs();
        assert_eq!(
            [Sensor::GyroContacts, Sensor::GyroPhase, Sensor::All].map(inputs),
            [11, 11, 19]
        );
        // the reflexes: 6 reflex gains and the 6 CPG gains
        let reflex = RunConfig::preset(Experiment::Slope, Sensor::Reflex).base_controller();
        assert_eq!(reflex.param_count(), 12);
        assert!(!Sensor::All.uses_camera() && Sensor::Both.uses_camera());
    }

    #[test]
    fn resolved_config_round_trips_through_toml() {
        let c = RunConfig::preset(Experiment::HeightMap, Sensor::Camera);
        let path = write("resolved.toml", &c.to_toml());
        assert_eq!(RunConfig::from_resolved_file(&path).unwrap(), c);
    }

    #[test]
    fn a_file_overrides_the_preset_key_by_key() {
        let path = write(
            "partial.toml",
            r#"
experiment = "heightmap"
[pso]
particles = 20
boundary = "periodic"
[fitness]
beta = 0.5
[[worlds]]
kind = "heightmap"
h_max_m = 0.05
seed = 9
course_m = 2.0
"#,
        );
        let c = RunConfig::from_file_over_preset(&path, None, Some(Sensor::Camera)).unwrap();
        assert_eq!(c.experiment, Experiment::HeightMap);
        assert_eq!(c.sensor, Sensor::Camera);
        assert_eq!(c.pso.particles, 20);
        assert_eq!(c.pso.iterations, 300, "untouched keys keep the preset");
        assert_eq!(c.pso.boundary, optim::Boundary::Periodic);
        assert_eq!((c.fitness.beta_pitch, c.fitness.beta_roll), (0.5, 0.5));
        assert_eq!(
            c.worlds,
            vec![World::HeightMap {
                h_max_m: 0.05,
                seed: 9,
                course_m: 2.0
            }]
        );
    }

    #[test]
    fn malformed_files_name_the_key_and_the_line() {
        let e = file_error("typo.toml", "[pso]\npartcles = 20\n");
        assert!(
            e.contains("partcles") && e.contains("particles") && e.contains("typo.toml"),
            "{e}"
        );
        let e = file_error("type.toml", "[pso]\nparticles = \"many\"\n");
        assert!(e.contains("line 2") && e.contains("particles"), "{e}");
        let e = file_error("world.toml", "[[worlds]]\nkind = \"hill\"\n");
        assert!(e.contains("hill") && e.contains("slope"), "{e}");
        let e = RunConfig::from_file_over_preset(Path::new("/nonexistent/x.toml"), None, None)
            .unwrap_err();
        assert!(e.to_string().contains("cannot read config file"));
    }

    #[test]
    fn an_unknown_nested_key_is_named_with_its_table_and_line() {
        let e = file_error("nested.toml", "[pso]\nparticles = 8\n\n[test.distribution]\nkind = \"slope\"\nangle_rad = [0.3, 0.5]\ncourse_mm = [5.0, 5.0]\n");
        assert!(
            e.contains("nested.toml")
                && e.contains("unknown field `course_mm`")
                && e.contains("`course_m`")
                && e.contains("test.distribution")
                && e.contains("line 4"),
            "{e}"
        );
    }

    #[test]
    fn a_wrong_type_is_named_with_its_key_and_line() {
        let e = file_error(
            "wrong-type.toml",
            "experiment = \"flat\"\n[episode]\nduration_s = 4.0\nresample_solver = \"yes\"\n",
        );
        assert!(
            e.contains("wrong-type.toml")
                && e.contains("line 4")
                && e.contains("expected a boolean")
                && e.contains("episode.resample_solver"),
            "{e}"
        );
        let e = file_error("experiment-type.toml", "experiment = 3\n");
        assert!(e.contains("line 1") && e.contains("experiment"), "{e}");
    }

    #[test]
    fn layers_merge_table_by_table_and_the_command_line_goes_last() {
        let path = write(
            "layers.toml",
            r#"
sensor = "camera"
[pso]
particles = 20
iterations = 7
[fitness]
beta = 0.5
beta_roll = 2.0
[draw.distribution]
kind = "heightmap"
h_max_m = [0.01, 0.02]
course_m = 1.5
"#,
        );
        let c = ConfigLayers::preset(Some(Experiment::Slope), None)
            .file(Some(&path))
            .set("pso.particles", Some(6))
            .set("pso.seed", None::<u64>)
            .set("test.worlds", Some(3))
            .resolve()
            .unwrap();
        let preset = RunConfig::preset(Experiment::Slope, Sensor::Camera);
        assert_eq!(
            (c.experiment, c.sensor),
            (Experiment::Slope, Sensor::Camera)
        );
        assert_eq!((c.pso.particles, c.pso.iterations), (6, 7));
        assert_eq!(c.pso.seed, preset.pso.seed);
        assert_eq!(c.test.worlds, 3);
        assert_eq!(c.test.distribution, preset.test.distribution);
        assert_eq!((c.fitness.beta_pitch, c.fitness.beta_roll), (0.5, 2.0));
        // A table naming its `kind` is a variant of its own: nothing of the preset's slope
        // distribution is kept, while `draw.per_evaluation` is.
        let d = c.draw.unwrap();
        assert_eq!(
            d.distribution,
            WorldDistribution::HeightMap {
                h_max_m: [0.01, 0.02],
                course_m: 1.5
            }
        );
        assert_eq!(
            Some(d.per_evaluation),
            preset.draw.as_ref().map(|d| d.per_evaluation)
        );
    }

    #[test]
    fn validation_worlds_come_from_their_own_distribution_when_one_is_given() {
        let heights = |c: &RunConfig| -> Vec<f64> {
            c.validation_worlds()
                .iter()
                .map(|w| match *w {
                    World::HeightMap { h_max_m, .. } => h_max_m,
                    _ => panic!("{w}"),
                })
                .collect()
        };
        let preset = RunConfig::preset(Experiment::HeightMap, Sensor::Gyro);
        // The preset validates on its training maps, taller than the test's.
        assert!(heights(&preset).iter().any(|&h| h > 0.06));
        let file = write(
            "validation-distribution.toml",
            "[validation.distribution]\nkind = \"heightmap\"\nh_max_m = [0.04, 0.06]\ncourse_m = 2.9\n",
        );
        let c = RunConfig::from_file_over_preset(&file, Some(Experiment::HeightMap), None).unwrap();
        assert_eq!(
            c.validation.distribution.as_ref(),
            Some(&c.test.distribution)
        );
        let h = heights(&c);
        assert_eq!(h.len(), 40);
        assert!(h.iter().all(|h| (0.04..=0.06).contains(h)), "{h:?}");
        // The test's distribution, not its worlds: the streams differ.
        let test = crate::generalization::test_worlds(&c, 100, 0);
        assert!(c.validation_worlds().iter().all(|w| !test.contains(w)));
        // A broken one is refused with its key.
        let e = file_error(
            "validation-bad.toml",
            "experiment = \"heightmap\"\n[validation.distribution]\nkind = \"heightmap\"\nh_max_m = [0.06, 0.04]\ncourse_m = 2.9\n",
        );
        assert!(e.contains("validation.distribution"), "{e}");
    }

    #[test]
    fn files_lay_over_each_other_in_their_order() {
        let network = write(
            "layer-network.toml",
            "experiment = \"heightmap\"\n[network]\nhidden = 2\n[ars]\nstep = 0.02\nnoise = 0.04\n",
        );
        let step = write(
            "layer-step.toml",
            "experiment = \"slope\"\n[ars]\nstep = 0.1\n",
        );
        let c = ConfigLayers::preset(None, None)
            .files(&[&network, &step])
            .set("ars.noise", Some(0.03))
            .resolve()
            .unwrap();
        let preset = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        // The last file names the experiment; a key the later file leaves out keeps the
        // earlier file's value, one it gives wins, and a flag wins over both.
        assert_eq!(c.experiment, Experiment::Slope);
        assert_eq!(c.network.hidden, 2);
        assert_eq!((c.ars.step, c.ars.noise), (0.1, 0.03));
        assert_eq!(c.ars.directions, preset.ars.directions);
        // One file laid twice is that file.
        assert_eq!(
            ConfigLayers::preset(None, None)
                .files(&[&step, &step])
                .resolve()
                .unwrap(),
            ConfigLayers::preset(None, None)
                .file(Some(&step))
                .resolve()
                .unwrap()
        );
        // A wrong value is named with its own file and line, not another layer's, wherever
        // that file lies.
        let typo = write("layer-typo.toml", "# a comment\n\n[ars]\ntop = \"many\"\n");
        let e = ConfigLayers::preset(None, None)
            .files(&[&typo, &network])
            .resolve()
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("layer-typo.toml") && e.contains("line 4") && !e.contains("layer-network"),
            "{e}"
        );
    }

    #[test]
    fn a_swarm_size_without_an_optimizer_chooses_the_pso() {
        let slope = |layers: ConfigLayers| layers.resolve().unwrap().optimizer;
        let preset = || ConfigLayers::preset(Some(Experiment::Slope), None);
        assert_eq!(
            slope(preset()),
            OptimizerName::Ars,
            "the slope preset's own"
        );
        assert_eq!(
            slope(preset().set("pso.particles", Some(20))),
            OptimizerName::Pso
        );
        let sized = write("sized.toml", "[pso]\nparticles = 20\n");
        assert_eq!(slope(preset().file(Some(&sized))), OptimizerName::Pso);
        // An optimizer named anywhere wins over the swarm size.
        assert_eq!(
            slope(
                preset()
                    .file(Some(&sized))
                    .set("optimizer", Some(OptimizerName::SepCmaEs))
            ),
            OptimizerName::SepCmaEs
        );
        let named = write("named.toml", "optimizer = \"ars\"\n[pso]\nparticles = 20\n");
        assert_eq!(slope(preset().file(Some(&named))), OptimizerName::Ars);
        // A resolved configuration keeps its optimizer, whatever is set over it.
        let ars = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        assert_eq!(
            slope(ConfigLayers::over(&ars).set("pso.particles", Some(20))),
            OptimizerName::Ars
        );
        // A whole configuration from before the presets chose an optimizer is a PSO run.
        let mut old = toml::Value::try_from(&ars).unwrap();
        old.as_table_mut().unwrap().remove("optimizer");
        let old: RunConfig = old.try_into().unwrap();
        assert_eq!(old.optimizer, OptimizerName::Pso);
    }

    #[test]
    fn a_resolved_configuration_is_a_start_like_a_preset() {
        let preset = RunConfig::preset(Experiment::Slope, Sensor::Camera);
        let resumed = ConfigLayers::over(&preset)
            .set("pso.iterations", Some(9))
            .resolve()
            .unwrap();
        assert_eq!(
            resumed,
            RunConfig {
                pso: PsoSettings {
                    iterations: 9,
                    ..preset.pso.clone()
                },
                ..preset
            }
        );
        let e = ConfigLayers::preset(None, None)
            .set("pso.seed", Some(u64::MAX))
            .resolve()
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("config key `pso.seed` is 18446744073709551615"),
            "{e}"
        );
    }

    #[test]
    fn bad_values_name_the_key() {
        let mut c = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        c.pso.particles = 0;
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("config key `pso.particles` is 0"));
        let mut c = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        c.worlds = RunConfig::paper_worlds(Experiment::Slope);
        c.worlds[1] = World::Slope {
            angle_rad: 23.0,
            course_m: 3.9,
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("`worlds[1]`") && e.contains("radians"), "{e}");
        let mut c = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        c.start.input_weights_sd = -0.5;
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("`start.input_weights_sd`") && e.contains(">= 0"),
            "{e}"
        );
        let mut c = RunConfig::preset(Experiment::Flat, Sensor::Gyro);
        c.episode.duration_s = -1.0;
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .contains("episode.duration_s"));
        let mut c = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        c.draw = None;
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("`worlds`") && e.contains("draw.per_evaluation"),
            "{e}"
        );
        let mut c = RunConfig::preset(Experiment::HeightMap, Sensor::Gyro);
        c.test.distribution = WorldDistribution::HeightMap {
            h_max_m: [0.06, 0.04],
            course_m: 2.0,
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("test.distribution") && e.contains("low <= high"),
            "{e}"
        );
        let mut c = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
        c.fitness.finish_bonus_m = f64::NAN;
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("fitness.finish_bonus_m"), "{e}");
    }
}
