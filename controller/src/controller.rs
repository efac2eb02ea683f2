//! The controller a master steps: sensor values -> network -> feedback -> CPG -> joint targets.

use crate::config::ControllerConfig;
use crate::cpg::{Cpg, CpgState, Feedback, FEEDBACK_LEN};
use crate::error::{ConfigError, StepError};
use crate::network::FeedbackNetwork;
use crate::JointTargets;

/// Whether the network's feedback acts in a step (paper: closed loop) or the CPG runs its
/// open-loop gait.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FeedbackSwitch {
    /// The network reads the sensors and its 28 outputs feed the CPG (Eq. 11-18).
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

/// The CPG with its feedback network.
#[derive(Debug, Clone)]
pub struct Controller {
    config: ControllerConfig,
    cpg: Cpg,
    network: FeedbackNetwork,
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
        let network = FeedbackNetwork::new(
            config.network.inputs.len(),
            config.network.hidden,
            config.effective_weights(),
        );
        let cpg = Cpg::new(&config.gait, config.gains);
        Ok(Controller {
            targets: cpg.outputs(),
            cpg,
            network,
            input_names: config.network.inputs.names(),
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
    }

    /// Number of sensor inputs [`Self::step`] expects when the feedback is on.
    pub fn input_len(&self) -> usize {
        self.input_names.len()
    }

    /// Names of the sensor inputs, in order.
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

    /// Restore a saved dynamic state: CPG state, time and the feedback of the last step.
    pub fn restore(&mut self, state: CpgState, time: f64, feedback: Feedback) {
        self.cpg.set_state(state);
        self.targets = self.cpg.outputs();
        self.time = time;
        self.feedback = feedback;
    }

    /// Advance by `dt` seconds with the sensor values `inputs` held over the step, and return the
    /// joint targets at the end of the step.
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
            self.network
                .evaluate(inputs, self.config.gains.lambda, &mut feedback_terms);
        }
        self.step_with_feedback(dt, &feedback_terms)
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
