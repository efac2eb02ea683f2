//! One co-simulated episode: set up once ([`Episode::start`]), then stepped one control step at a
//! time ([`Episode::step`], the loop body of the module documentation of [`super`]) until it is
//! over, then scored ([`Episode::finish`]).
//!
//! The step sees the plant only through [`CosimPlant`], so another plant (a plant FMU) couples
//! to the controller through the same step: it is set up its own way and handed to
//! [`Episode::start`].

use controller::{ControllerConfig, InputGroup, InputSet, JointTargets};
use cpg_feedback_controller::variables::{FMU_FLOW_PARTS, FMU_INPUTS};
use physics_ode::{Observation, Status};

use crate::controller::{CosimController, StepFailure};
use crate::recorder::EpisodeRecorder;
use crate::spec::{EpisodeOutcome, EpisodeSpec};
use crate::world::World;

/// What the co-simulation's step needs from a plant.
pub trait CosimPlant {
    /// The plant's sensors and state now (`Err`: the plant cannot be read, e.g. a failed FMI
    /// call of a plant FMU).
    fn observe(&mut self) -> anyhow::Result<Observation>;
    /// The optical flow of the latest camera frame, held between frames (none without a
    /// camera).
    fn flow(&self) -> Option<&[f64]>;
    /// Holds `targets` over the next step.
    fn set_targets(&mut self, targets: &JointTargets);
    /// Advances the plant by `h` s of simulated time (less if the episode ends within).
    fn advance(&mut self, h: f64) -> anyhow::Result<()>;
}

/// A plant reused across episodes (one plant FMU instance per worker) couples by reference.
impl<P: CosimPlant + ?Sized> CosimPlant for &mut P {
    fn observe(&mut self) -> anyhow::Result<Observation> {
        (**self).observe()
    }

    fn flow(&self) -> Option<&[f64]> {
        (**self).flow()
    }

    fn set_targets(&mut self, targets: &JointTargets) {
        (**self).set_targets(targets);
    }

    fn advance(&mut self, h: f64) -> anyhow::Result<()> {
        (**self).advance(h)
    }
}

impl CosimPlant for physics_ode::Plant {
    fn observe(&mut self) -> anyhow::Result<Observation> {
        Ok(physics_ode::Plant::observe(self))
    }

    fn flow(&self) -> Option<&[f64]> {
        physics_ode::Plant::flow(self)
    }

    fn set_targets(&mut self, targets: &JointTargets) {
        physics_ode::Plant::set_targets(self, (*targets).into());
    }

    fn advance(&mut self, h: f64) -> anyhow::Result<()> {
        physics_ode::Plant::advance(self, h);
        Ok(())
    }
}

/// The FMU's sensor inputs from an observation, in its layout ([`InputSet::EVERY4`]): gyro,
/// the flow of the plant's latest frame (held between frames; zeros without a camera), the
/// contacts as 0/1, the foot forces in N.
pub fn sensor_inputs(obs: &Observation, flow: Option<&[f64]>, out: &mut [f64; FMU_INPUTS]) {
    let layout = InputSet::EVERY4;
    let at = |g| layout.group_range(g).expect("the FMU has every group");
    out[at(InputGroup::Gyro)].copy_from_slice(obs.gyro.as_slice());
    if let Some(flow) = flow {
        let f = at(InputGroup::Flow(FMU_FLOW_PARTS)).start;
        out[f..f + flow.len()].copy_from_slice(flow);
    }
    // the group: the legs' contacts, then their forces
    let (contacts, forces) = out[at(InputGroup::Contacts)].split_at_mut(obs.contacts.len());
    for (c, &touch) in contacts.iter_mut().zip(&obs.contacts) {
        *c = f64::from(u8::from(touch));
    }
    forces.copy_from_slice(&obs.foot_forces);
}

/// What one control step did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepResult {
    /// The plant moved to a new observation (the episode may have ended with it).
    Moved,
    /// The controller diverged before the plant moved: the episode is over, scored as fallen.
    ControllerDiverged,
}

/// One episode in progress: a plant and a controller coupled at the control step `h`, and the
/// samples Eq. (19)-(21) are computed from.
pub struct Episode<'c, P> {
    plant: P,
    controller: &'c mut dyn CosimController,
    /// The world, for the log.
    world: String,
    h: f64,
    steps: usize,
    /// Steps done.
    k: usize,
    finish: Option<f64>,
    obs: Observation,
    x0: f64,
    inputs: [f64; FMU_INPUTS],
    recording: EpisodeRecorder,
    /// Why the episode ended early (a fall, a divergence).
    note: Option<String>,
    over: bool,
}

impl<'c, P: CosimPlant> Episode<'c, P> {
    /// Starts `controller` with `config` (its time 0) next to `plant`, set up for `world`, and
    /// observes the plant at t_0 = 0.
    pub fn start(
        mut plant: P,
        controller: &'c mut dyn CosimController,
        config: &ControllerConfig,
        world: &World,
        spec: &EpisodeSpec,
    ) -> anyhow::Result<Self> {
        controller.start(config)?;
        let h = spec.episode.control_step_s;
        let obs = plant.observe()?;
        Ok(Episode {
            plant,
            controller,
            world: world.to_string(),
            h,
            steps: (spec.episode.duration_s / h).round().max(1.0) as usize,
            k: 0,
            finish: world.finish_m(),
            x0: obs.position[0],
            obs,
            inputs: [0.0; FMU_INPUTS],
            recording: EpisodeRecorder::new(),
            note: None,
            over: false,
        })
    }

    /// The plant (read only), e.g. to record every body's pose for a 3-D replay.
    pub fn plant(&self) -> &P {
        &self.plant
    }

    /// The controller (read only), e.g. to record an in-process controller's state.
    pub fn controller(&self) -> &dyn CosimController {
        &*self.controller
    }

    /// The latest observation.
    pub fn observation(&self) -> &Observation {
        &self.obs
    }

    /// Whether the episode is over: the time limit, a fall, the finish line, a divergence.
    pub fn is_over(&self) -> bool {
        self.over
    }

    /// One control step, t_k -> t_k + h: the controller's inputs from the last observation,
    /// both sides stepped with the other's values at t_k (Jacobi coupling), the plant observed
    /// and the sample recorded. `Err`: the controller is broken or the plant failed.
    pub fn step(&mut self) -> anyhow::Result<StepResult> {
        let t = self.k as f64 * self.h;
        self.k += 1;
        sensor_inputs(&self.obs, self.plant.flow(), &mut self.inputs);
        let targets = self.controller.targets()?;
        match self.controller.step(t, self.h, &self.inputs) {
            Ok(()) => {}
            Err(StepFailure::Diverged(msg)) => {
                log::warn!(
                    "{msg}; episode in {} scored as fallen at t = {t:.3} s",
                    self.world
                );
                self.end(Some(msg));
                return Ok(StepResult::ControllerDiverged);
            }
            Err(StepFailure::Broken(e)) => return Err(e),
        }
        self.plant.set_targets(&targets);
        let before = self.obs.time;
        self.plant.advance(self.h)?;
        self.obs = self.plant.observe()?;
        self.recording.record(
            self.obs.time - before,
            self.obs.position[0] - self.x0,
            self.obs.rpy[1],
            self.obs.rpy[0],
        );
        self.check_end();
        Ok(StepResult::Moved)
    }

    /// Ends the episode after the plant moved, if it is over.
    fn check_end(&mut self) {
        let time = self.obs.time;
        if self.recording.diverged {
            return self.end(Some(format!("non-finite plant state at t = {time:.3} s")));
        }
        match &self.obs.status {
            Status::Running => {}
            Status::Fallen(reason) => {
                let note = format!("{reason} at t = {time:.3} s");
                return self.end(Some(note));
            }
            Status::Finished => return self.end(None),
        }
        let crossed = self.finish.is_some_and(|f| self.recording.distance_m >= f);
        if crossed || self.k >= self.steps {
            self.end(None);
        }
    }

    fn end(&mut self, note: Option<String>) {
        self.note = note;
        self.over = true;
    }

    /// The episode's outcome (fallen when it ended early with a note).
    pub fn finish(self) -> EpisodeOutcome {
        EpisodeOutcome {
            fallen: self.note.is_some(),
            recording: self.recording,
            note: self.note,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use physics_ode::geometry::{Point, Vector};
    use physics_ode::Joints;

    /// A plant that stands still with two feet down and their forces.
    struct StandingPlant;

    impl CosimPlant for StandingPlant {
        fn observe(&mut self) -> anyhow::Result<Observation> {
            Ok(Observation {
                time: 0.0,
                position: Point::origin(),
                velocity: Vector::zeros(),
                rpy: Vector::zeros(),
                gyro: Vector::new(0.1, -0.2, 0.3),
                angular_velocity: Vector::zeros(),
                joints: Joints::default(),
                targets: Joints::default(),
                contacts: [true, false, false, true],
                foot_forces: [20.0, 0.0, 0.0, 30.0],
                status: Status::Running,
            })
        }
        fn flow(&self) -> Option<&[f64]> {
            None
        }
        fn set_targets(&mut self, _: &JointTargets) {}
        fn advance(&mut self, _: f64) -> anyhow::Result<()> {
            Ok(())
        }
    }

    /// A controller that keeps the inputs of its last step.
    #[derive(Default)]
    struct Listener(Vec<f64>);

    impl CosimController for Listener {
        fn start(&mut self, _: &ControllerConfig) -> anyhow::Result<()> {
            Ok(())
        }
        fn targets(&mut self) -> anyhow::Result<JointTargets> {
            Ok([0.0; 12])
        }
        fn step(&mut self, _: f64, _: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure> {
            self.0 = inputs.to_vec();
            Ok(())
        }
    }

    #[test]
    fn a_step_feeds_the_controller_every_sensor_of_the_last_observation() {
        let mut listener = Listener::default();
        let spec = EpisodeSpec {
            seed: 0,
            plant_seed: 0,
            episode: crate::EpisodeSettings::default(),
            sensor: crate::Sensor::All,
            network: crate::NetworkSettings::default(),
        };
        let world = World::Flat { course_m: None };
        let config = spec.base_controller();
        let mut episode =
            Episode::start(StandingPlant, &mut listener, &config, &world, &spec).unwrap();
        episode.step().unwrap();
        let layout = InputSet::EVERY4;
        let at = |g| layout.group_range(g).unwrap();
        let inputs = &listener.0;
        assert_eq!(inputs[at(InputGroup::Gyro)], [0.1, -0.2, 0.3]);
        assert_eq!(
            inputs[at(InputGroup::Contacts)],
            [1.0, 0.0, 0.0, 1.0, 20.0, 0.0, 0.0, 30.0],
            "the contacts as 0/1, then the foot forces in N"
        );
        assert!(inputs[at(InputGroup::Flow(FMU_FLOW_PARTS))]
            .iter()
            .all(|&f| f == 0.0));
    }
}
