//! Shared by the integration tests: the control step, the default plant, the open-loop CPG.
#![allow(dead_code)]

use physics_ode::{Joints, Observation, Plant, PlantConfig, RobotSpec, TerrainSpec};

/// Control step of the orchestrator (s): 167 Hz as in the paper.
pub const CONTROL_DT: f64 = 0.006;

/// The default robot with the default plant configuration on `terrain`.
pub fn plant_on(terrain: &TerrainSpec) -> Plant {
    Plant::new(&RobotSpec::default(), terrain, &PlantConfig::default()).unwrap()
}

/// The paper's open-loop CPG (controller crate, feedback off) as an episode policy at the
/// control step.
pub fn open_loop() -> impl FnMut(&Observation) -> Joints {
    let mut ctl =
        controller::Controller::new(&controller::ControllerConfig::paper_open_loop()).unwrap();
    move |_| {
        let t = ctl.targets();
        ctl.step(CONTROL_DT, &[], false).unwrap();
        t.into()
    }
}
