//! The controller side of the coupling: the FMU instance ([`super::fmu::FmuController`]) or the
//! controller crate in-process ([`NativeController`]), behind one trait.

use controller::{Controller, ControllerConfig, FeedbackSwitch, InputSet, JointTargets};
use cpg_feedback_controller::variables::FMU_INPUTS;

/// A controller in the co-simulation loop: the FMU instance or the in-process controller.
pub trait CosimController {
    /// Starts a new episode with controller configuration `cfg` (its time is 0). `Err`: the
    /// controller is broken.
    fn start(&mut self, cfg: &ControllerConfig) -> anyhow::Result<()>;
    /// The joint targets at the current communication point.
    fn targets(&mut self) -> anyhow::Result<JointTargets>;
    /// Advances from `t` by `h` with `inputs` (the FMU's 19 sensor values: gyro x, y, z, flow
    /// (x, y) of the 4 image quadrants, 4 contacts as 0/1, 4 foot forces in N) held over the
    /// step.
    fn step(&mut self, t: f64, h: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure>;
    /// The controller itself when it runs in-process (its CPG state and feedback can be read,
    /// e.g. by the in-air probe); none for an FMU.
    fn native(&self) -> Option<&Controller> {
        None
    }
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
    /// Which of the FMU's sensor values the controller reads, in its order.
    columns: Vec<usize>,
    inputs: Vec<f64>,
}

impl NativeController {
    /// A controller that is started by [`CosimController::start`].
    pub fn new() -> Self {
        Self::default()
    }
}

/// Which of the FMU's sensor values an input set reads, in its order: the FMU's groups at
/// their offsets ([`InputSet::EVERY4`]), the phases left out (the controller takes them).
fn input_columns(inputs: InputSet) -> Vec<usize> {
    let fmu = InputSet::EVERY4;
    inputs
        .groups()
        .filter(|g| g.is_sensor())
        .flat_map(|g| {
            let at = fmu.group_range(g).expect("the FMU has every group").start;
            at..at + g.len()
        })
        .collect()
}

impl CosimController for NativeController {
    fn start(&mut self, cfg: &ControllerConfig) -> anyhow::Result<()> {
        self.controller = Some(Controller::new(cfg)?);
        self.columns = input_columns(cfg.network.inputs);
        self.inputs = vec![0.0; self.columns.len()];
        Ok(())
    }

    fn targets(&mut self) -> anyhow::Result<JointTargets> {
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| anyhow::anyhow!("native controller stepped before start"))?;
        Ok(c.targets())
    }

    fn native(&self) -> Option<&Controller> {
        self.controller.as_ref()
    }

    fn step(&mut self, t: f64, h: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure> {
        let c = self.controller.as_mut().ok_or_else(|| {
            StepFailure::Broken(anyhow::anyhow!("native controller stepped before start"))
        })?;
        for (v, &i) in self.inputs.iter_mut().zip(&self.columns) {
            *v = inputs[i];
        }
        match c.step(h, &self.inputs, FeedbackSwitch::On) {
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
    fn input_columns_pick_the_fmu_sensors_by_name() {
        let fmu = cpg_feedback_controller::variables::input_names();
        for inputs in [
            InputSet::GYRO,
            InputSet::FLOW4,
            InputSet::BOTH4,
            InputSet::EVERY4,
            InputSet {
                contacts: true,
                phase: true,
                ..InputSet::GYRO
            },
        ] {
            let picked: Vec<String> = input_columns(inputs)
                .into_iter()
                .map(|i| fmu[i].clone())
                .collect();
            assert_eq!(picked, inputs.sensor_names());
        }
        assert_eq!(input_columns(InputSet::FLOW4), (3..11).collect::<Vec<_>>());
    }

    #[test]
    fn the_networks_body_weight_is_the_plants_robot() {
        let plant = physics_ode::RobotSpec::default().total_mass() * physics_ode::plant::GRAVITY;
        assert!((controller::NetworkConfig::ONCILLA_WEIGHT_N - plant).abs() < 1e-9);
    }
}
