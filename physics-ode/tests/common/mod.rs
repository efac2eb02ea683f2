//! Shared by the integration tests: the control step, the default plant, the open-loop CPG.
#![allow(dead_code)]

use physics_ode::{Joints, Observation, Plant, PlantConfig, RobotSpec, TerrainSpec};

/// Control step of the orchestrator (s): 167 Hz as in the paper.
pub const CONTROL_DT: f64 = 0.006;

/// The default robot on `terrain` with the plant configuration `cfg`.
pub fn plant(terrain: &TerrainSpec, cfg: &PlantConfig) -> Plant {
    Plant::new(&RobotSpec::default(), terrain, cfg).unwrap()
}

/// The default robot with the default plant configuration on `terrain`.
pub fn plant_on(terrain: &TerrainSpec) -> Plant {
    plant(terrain, &PlantConfig::default())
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
