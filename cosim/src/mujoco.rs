//! The MuJoCo plant (crate `physics-mujoco`, feature `mujoco`) as a co-simulation plant: the
//! episode's terrain and settings are [`crate::plant::episode_plant`]'s, as for the ODE plant
//! and the plant FMU, so the three simulate the same episode in their engines.

use controller::JointTargets;
use physics_mujoco::MujocoPlant;
use physics_ode::{Observation, PlantConfig, RobotSpec};

use crate::episode::CosimPlant;
use crate::error::CosimError;
use crate::plant::episode_plant;
use crate::spec::EpisodeSpec;
use crate::world::World;

impl CosimPlant for MujocoPlant {
    fn observe(&mut self) -> anyhow::Result<Observation> {
        Ok(MujocoPlant::observe(self))
    }

    /// No camera in MuJoCo (episodes that read the flow are refused when the plant is built).
    fn flow(&self) -> Option<&[f64]> {
        None
    }

    fn set_targets(&mut self, targets: &JointTargets) {
        MujocoPlant::set_targets(self, (*targets).into());
    }

    fn advance(&mut self, h: f64) -> anyhow::Result<()> {
        MujocoPlant::advance(self, h);
        Ok(())
    }
}

/// The MuJoCo plant of an episode of `spec` in `world`: `robot` on [`episode_plant`]'s terrain
/// and settings (the camera is refused, naming why).
pub fn mujoco_plant(
    robot: &RobotSpec,
    plant: &PlantConfig,
    world: &World,
    spec: &EpisodeSpec,
) -> Result<MujocoPlant, CosimError> {
    let (terrain, config) = episode_plant(plant, world, spec)?;
    MujocoPlant::new(robot, &terrain, &config).map_err(|cause| CosimError::MujocoPlant {
        world: world.to_string(),
        cause,
    })
}
