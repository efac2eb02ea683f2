//! The constriction PSO (noise-resistant or not) as an [`Optimizer`]: [`Pso`]. The
//! [`crate::Solver`] drives this optimizer too, so both paths give the same run bit for bit.

use serde::{Deserialize, Serialize};

use crate::checkpoint::RunFingerprint;
use crate::config::{Direction, PsoConfig, SearchSpace};
use crate::error::OptimError;
use crate::executor::Evaluated;
use crate::observer::IterationStats;
use crate::optimizer::{Ask, Optimizer};
use crate::swarm::SwarmState;

/// The PSO's whole state: its settings, its search space and its swarm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pso {
    config: PsoConfig,
    space: SearchSpace,
    state: SwarmState,
}

impl Pso {
    /// A fresh swarm for `config` on `space` (validated here). `config.iterations` and
    /// `config.workers` are the [`crate::Driver`]'s business, not the optimizer's.
    pub fn new(config: PsoConfig, space: SearchSpace) -> Result<Self, OptimError> {
        config.validate()?;
        let state = SwarmState::initial(&config, &space);
        Ok(Pso {
            config,
            space,
            state,
        })
    }

    /// Continues `state` (e.g. a [`crate::Checkpoint`]'s swarm written by the [`crate::Solver`]).
    pub fn from_state(
        config: PsoConfig,
        space: SearchSpace,
        state: SwarmState,
    ) -> Result<Self, OptimError> {
        config.validate()?;
        state
            .check_shape(config.particles, &space)
            .map_err(|reason| OptimError::InvalidConfig {
                field: "state",
                reason,
            })?;
        Ok(Pso {
            config,
            space,
            state,
        })
    }

    /// The settings.
    pub fn config(&self) -> &PsoConfig {
        &self.config
    }

    /// The swarm.
    pub fn state(&self) -> &SwarmState {
        &self.state
    }
}

impl Optimizer for Pso {
    fn kind(&self) -> &'static str {
        "pso"
    }

    fn settings(&self) -> serde_json::Value {
        serde_json::to_value(RunFingerprint::new(&self.config, &self.space, ""))
            .expect("a fingerprint serializes")
    }

    fn space(&self) -> &SearchSpace {
        &self.space
    }

    fn direction(&self) -> Direction {
        self.config.direction
    }

    fn ask(&self) -> Ask {
        ask(&self.config, &self.state)
    }

    fn tell(&mut self, evaluated: Vec<Evaluated>) -> Result<&IterationStats, OptimError> {
        tell(&self.config, &self.space, &mut self.state, evaluated)
    }

    fn history(&self) -> &[IterationStats] {
        &self.state.history
    }

    fn best_position(&self) -> &[f64] {
        self.state.best_position()
    }

    fn recommendation(&self) -> &[f64] {
        self.state.best_position()
    }

    fn check(&self) -> Result<(), String> {
        self.config.validate().map_err(|e| e.to_string())?;
        self.state.check_shape(self.config.particles, &self.space)
    }

    fn run_config(&self) -> PsoConfig {
        self.config.clone()
    }

    fn swarm(&self) -> SwarmState {
        self.state.clone()
    }

    fn evaluations(&self) -> u64 {
        self.state.evaluations
    }

    fn best_fitness(&self) -> f64 {
        self.state.best_fitness()
    }
}

/// Iteration `state.next_iteration`'s positions, and with noise-resistant PSO the personal
/// bests in the same block (particle indices n..2n, so their episodes have seeds of their own).
fn ask(config: &PsoConfig, state: &SwarmState) -> Ask {
    let mut positions = state.positions.clone();
    if config.reevaluate_bests && state.next_iteration > 0 {
        positions.extend(state.best_positions.iter().cloned());
    }
    Ask {
        seed: config.seed,
        iteration: state.next_iteration,
        blocks: vec![positions],
    }
}

/// Folds the results of [`ask`] into the bests (re-evaluations first), records the iteration
/// and moves the swarm.
fn tell<'s>(
    config: &PsoConfig,
    space: &SearchSpace,
    state: &'s mut SwarmState,
    evaluated: Vec<Evaluated>,
) -> Result<&'s IterationStats, OptimError> {
    let n = state.positions.len();
    let reevaluate = config.reevaluate_bests && state.next_iteration > 0;
    let asked = if reevaluate { 2 * n } else { n };
    crate::optimizer::check_blocks(state.next_iteration, &evaluated, &[asked])?;
    let Evaluated {
        mut fitness,
        mut aux,
    } = evaluated.into_iter().next().expect("one block, checked");
    if reevaluate {
        let again = fitness.split_off(n);
        aux.truncate(n);
        state.absorb_reevaluations(&again)?;
    }
    state.absorb_with_aux(&fitness, &aux, config.direction)?;
    // Moving right away (also after the last iteration) makes the checkpoint a state that
    // starts with an evaluation, and lets a run be extended.
    state.advance(config, space);
    Ok(state.history.last().expect("absorb records the iteration"))
}
