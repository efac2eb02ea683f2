//! The controller a master steps: sensor values -> network -> feedback -> CPG -> joint targets.

use crate::config::ControllerConfig;
use crate::cpg::{Cpg, CpgState, Feedback, FEEDBACK_LEN};
use crate::error::{ConfigError, StepError};
use crate::gait::Leg;
use crate::network::{FeedbackNetwork, InputGroup, InputNormalization, InputSet};
use crate::reflex::{Reflex, ReflexSensors};
use crate::JointTargets;

/// Whether the network's feedback acts in a step (paper: closed loop) or the CPG runs its
/// open-loop gait.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FeedbackSwitch {
    /// The network (or the reflexes) reads the sensors and its 28 outputs feed the CPG
    /// (Eq. 11-18).
    On,
    /// No feedback: the open-loop gait (Eq. 1-10).
    Off,
}

impl From<bool> for FeedbackSwitch {
    fn from(on: bool) -> Self {
        if on {
            FeedbackSwitch::On
        } else {
            FeedbackSwitch::Off
        }
    }
}

/// Where the feedback comes from.
#[derive(Debug, Clone)]
enum FeedbackSource {
    /// The learned network, with its input vector (sensors, then the phases).
    Network {
        network: FeedbackNetwork,
        normalization: InputNormalization,
        inputs: Vec<f64>,
    },
    /// The hand-designed reflexes.
    Reflex(Reflex),
}

/// Where the sensor groups sit in the sensor vector a master passes to [`Controller::step`].
#[derive(Debug, Clone, Copy)]
struct SensorLayout {
    gyro: Option<usize>,
    contacts: Option<usize>,
    /// Where the phases go in the network's inputs.
    phase: Option<usize>,
}

impl SensorLayout {
    fn of(inputs: InputSet) -> Self {
        SensorLayout {
            gyro: inputs.group_range(InputGroup::Gyro).map(|r| r.start),
            contacts: inputs.group_range(InputGroup::Contacts).map(|r| r.start),
            phase: inputs.group_range(InputGroup::Phase).map(|r| r.start),
        }
    }
}

/// The CPG with its feedback network (or reflexes).
#[derive(Debug, Clone)]
pub struct Controller {
    config: ControllerConfig,
    cpg: Cpg,
    source: FeedbackSource,
    layout: SensorLayout,
    input_names: Vec<String>,
    time: f64,
    feedback: Feedback,
    /// Targets of the current state, kept so that reading them costs nothing.
    targets: JointTargets,
}

impl Controller {
    /// Build a controller from a validated configuration, at time 0 on the open-loop cycle.
    pub fn new(config: &ControllerConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        let inputs = config.network.inputs;
        let source = match config.reflex {
            Some(gains) => FeedbackSource::Reflex(Reflex::new(gains)),
            None => FeedbackSource::Network {
                network: FeedbackNetwork::new(
                    inputs.len(),
                    config.network.hidden,
                    config.effective_weights(),
                ),
                normalization: config.input_normalization.clone(),
                inputs: vec![0.0; inputs.len()],
            },
        };
        let cpg = Cpg::new(&config.gait, config.gains);
        Ok(Controller {
            targets: cpg.outputs(),
            cpg,
            source,
            layout: SensorLayout::of(inputs),
            input_names: inputs.sensor_names(),
            time: 0.0,
            feedback: [0.0; FEEDBACK_LEN],
            config: config.clone(),
        })
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// Back to time 0 and the initial state.
    pub fn reset(&mut self) {
        self.cpg = Cpg::new(&self.config.gait, self.config.gains);
        self.targets = self.cpg.outputs();
        self.time = 0.0;
        self.feedback = [0.0; FEEDBACK_LEN];
        if let FeedbackSource::Reflex(r) = &mut self.source {
            r.set_attitude([0.0; 2]);
        }
    }

    /// Number of sensor inputs [`Self::step`] expects when the feedback is on (the network's
    /// inputs without the phases, which the controller takes from its CPG).
    pub fn input_len(&self) -> usize {
        self.input_names.len()
    }

    /// Names of the sensor inputs, in order ([`InputSet::sensor_names`]).
    pub fn input_names(&self) -> &[String] {
        &self.input_names
    }

    /// Simulated time in seconds.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The joint targets at the current time.
    pub fn targets(&self) -> JointTargets {
        self.targets
    }

    /// Hip phases in `[0, 2 pi)`.
    pub fn phases(&self) -> [f64; 4] {
        self.cpg.phases()
    }

    /// The feedback used in the last step (zeros with the feedback off).
    pub fn feedback(&self) -> &Feedback {
        &self.feedback
    }

    /// The oscillators.
    pub fn cpg(&self) -> &Cpg {
        &self.cpg
    }

    /// What the network read in the last step with the feedback on: the sensors (foot forces
    /// in body weights), then the phases, after the input normalization. `None` for the
    /// reflexes; zeros before the first such step.
    pub fn network_inputs(&self) -> Option<&[f64]> {
        match &self.source {
            FeedbackSource::Network { inputs, .. } => Some(inputs),
            FeedbackSource::Reflex(_) => None,
        }
    }

    /// The reflexes' attitude estimate `[roll, pitch]` (rad); zeros without reflexes.
    pub fn reflex_attitude(&self) -> [f64; 2] {
        match &self.source {
            FeedbackSource::Reflex(r) => r.attitude(),
            FeedbackSource::Network { .. } => [0.0; 2],
        }
    }

    /// Restore a saved dynamic state: CPG state, time, the feedback of the last step and the
    /// reflexes' attitude estimate (ignored without reflexes).
    pub fn restore(
        &mut self,
        state: CpgState,
        time: f64,
        feedback: Feedback,
        reflex_attitude: [f64; 2],
    ) {
        if let FeedbackSource::Reflex(r) = &mut self.source {
            r.set_attitude(reflex_attitude);
        }
        self.cpg.set_state(state);
        self.targets = self.cpg.outputs();
        self.time = time;
        self.feedback = feedback;
    }

    /// Advance by `dt` seconds with the sensor values `inputs` held over the step, and return the
    /// joint targets at the end of the step. `inputs` are in physical units, in the order of
    /// [`Self::input_names`]: foot forces in N (the network sees them in body weights), contacts
    /// 0 or 1 (above 0.5 is a contact).
    ///
    /// With [`FeedbackSwitch::Off`] the network is not evaluated, the CPG runs open loop and
    /// `inputs` is ignored (it may be empty). The switch also converts from a `bool` (the FMU's
    /// `feedback_on` variable): `true` is [`FeedbackSwitch::On`]. On error nothing changes.
    pub fn step(
        &mut self,
        dt: f64,
        inputs: &[f64],
        feedback: impl Into<FeedbackSwitch>,
    ) -> Result<JointTargets, StepError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(StepError::BadStepSize(dt));
        }
        let mut feedback_terms = [0.0; FEEDBACK_LEN];
        if feedback.into() == FeedbackSwitch::On {
            if inputs.len() != self.input_len() {
                return Err(StepError::InputLength {
                    expected: self.input_len(),
                    found: inputs.len(),
                    names: self.input_names.join(", "),
                });
            }
            if let Some(index) = inputs.iter().position(|v| !v.is_finite()) {
                return Err(StepError::NonFiniteInput {
                    index,
                    name: self.input_names[index].clone(),
                    value: inputs[index],
                });
            }
            self.feedback_terms(dt, inputs, &mut feedback_terms);
        }
        self.step_with_feedback(dt, &feedback_terms)
    }

    /// The feedback of the network or the reflexes for the sensor values `sensors` (checked).
    fn feedback_terms(&mut self, dt: f64, sensors: &[f64], out: &mut Feedback) {
        let layout = self.layout;
        let lambda = self.config.gains.lambda;
        match &mut self.source {
            FeedbackSource::Network {
                network,
                normalization,
                inputs,
            } => {
                inputs[..sensors.len()].copy_from_slice(sensors);
                if let Some(c) = layout.contacts {
                    // the group: the legs' contacts, then their forces
                    let legs = Leg::ALL.len();
                    for force in &mut inputs[c + legs..c + 2 * legs] {
                        *force /= self.config.network.body_weight_n;
                    }
                }
                if let Some(p) = layout.phase {
                    for (leg, phi) in self.cpg.phases().into_iter().enumerate() {
                        let (sin, cos) = phi.sin_cos();
                        inputs[p + 2 * leg] = sin;
                        inputs[p + 2 * leg + 1] = cos;
                    }
                }
                normalization.apply(inputs);
                network.evaluate(inputs, lambda, out);
            }
            FeedbackSource::Reflex(reflex) => {
                let (g, c) = (
                    layout.gyro.expect("validated: reflexes read the gyro"),
                    layout
                        .contacts
                        .expect("validated: reflexes read the contacts"),
                );
                let sensors = ReflexSensors {
                    roll_rate: sensors[g],
                    pitch_rate: sensors[g + 1],
                    contacts: std::array::from_fn(|leg| sensors[c + leg] > 0.5),
                };
                reflex.feedback(dt, &sensors, &self.cpg, &self.config.gait, lambda, out);
            }
        }
    }

    /// Advance by `dt` seconds with explicitly given feedback values (bypassing the network), as
    /// in the paper's Fig. 3.
    pub fn step_with_feedback(
        &mut self,
        dt: f64,
        feedback: &Feedback,
    ) -> Result<JointTargets, StepError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(StepError::BadStepSize(dt));
        }
        self.cpg.step(dt, feedback).map_err(StepError::Diverged)?;
        self.feedback = *feedback;
        self.time += dt;
        self.targets = self.cpg.outputs();
        Ok(self.targets)
    }
}
