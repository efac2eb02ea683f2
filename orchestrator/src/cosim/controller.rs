//! The controller side of the coupling: the FMU instance ([`super::fmu::FmuController`]) or the
//! controller crate in-process ([`NativeController`]), behind one trait.

use std::ops::Range;

use controller::{Controller, ControllerConfig, FeedbackSwitch, InputSet, JointTargets};
use cpg_feedback_controller::variables::FMU_INPUTS;

/// A controller in the co-simulation loop: the FMU instance or the in-process controller.
pub trait CosimController {
    /// Starts a new episode with controller configuration `cfg` (its time is 0). `Err`: the
    /// controller is broken.
    fn start(&mut self, cfg: &ControllerConfig) -> anyhow::Result<()>;
    /// The joint targets at the current communication point.
    fn targets(&mut self) -> anyhow::Result<JointTargets>;
    /// Advances from `t` by `h` with `inputs` (the FMU's 11: gyro x, y, z, then flow (x, y) of
    /// the 4 image quadrants) held over the step.
    fn step(&mut self, t: f64, h: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure>;
}

/// A failed controller step.
#[derive(Debug)]
pub enum StepFailure {
    /// The controller diverged (its state turned non-finite): the episode ends as fallen.
    Diverged(String),
    /// The controller is broken: the run stops.
    Broken(anyhow::Error),
}

/// The controller crate in-process, fed with the inputs of its own input set.
#[derive(Default)]
pub struct NativeController {
    controller: Option<Controller>,
    inputs: Range<usize>,
}

impl NativeController {
    /// A controller that is started by [`CosimController::start`].
    pub fn new() -> Self {
        Self::default()
    }
}

/// Which of the FMU's 11 inputs an input set reads: gyro 0..3, flow 3..3+2K.
fn input_range(inputs: InputSet) -> Range<usize> {
    let gyro = InputSet::GYRO.len();
    let start = if inputs.gyro { 0 } else { gyro };
    start..gyro + 2 * inputs.flow_parts
}

impl CosimController for NativeController {
    fn start(&mut self, cfg: &ControllerConfig) -> anyhow::Result<()> {
        self.controller = Some(Controller::new(cfg)?);
        self.inputs = input_range(cfg.network.inputs);
        Ok(())
    }

    fn targets(&mut self) -> anyhow::Result<JointTargets> {
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| anyhow::anyhow!("native controller stepped before start"))?;
        Ok(c.targets())
    }

    fn step(&mut self, t: f64, h: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure> {
        let c = self.controller.as_mut().ok_or_else(|| {
            StepFailure::Broken(anyhow::anyhow!("native controller stepped before start"))
        })?;
        match c.step(h, &inputs[self.inputs.clone()], FeedbackSwitch::On) {
            Ok(_) => Ok(()),
            Err(e @ controller::StepError::Diverged(_)) => Err(StepFailure::Diverged(format!(
                "native controller at t = {t:.3} s: {e}"
            ))),
            Err(e) => Err(StepFailure::Broken(e.into())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn input_ranges_pick_the_fmu_columns() {
        assert_eq!(input_range(InputSet::GYRO), 0..3);
        assert_eq!(input_range(InputSet::FLOW4), 3..11);
        assert_eq!(input_range(InputSet::BOTH4), 0..11);
    }
}
