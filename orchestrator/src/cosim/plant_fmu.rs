//! The plant FMU (`OncillaPlant.fmu`) as this master sees it: the parameter values that make it
//! simulate exactly the episode the in-process plant would ([`plant_fmu_parameters`]), by
//! variable name, from the plant FMU crate's own table.

use fmi_export::Value;
use oncilla_plant::model::parameter_values;
use oncilla_plant::plant_api::PlantParams;
use physics_ode::PlantConfig;

use super::episode_plant;
use crate::episode::EpisodeSpec;
use crate::world::World;

/// The plant FMU's parameters for the episode `spec` in `world` with plant settings `base`
/// (the master's [`super::CosimBackend::plant`]): the same world, start, seeds and sensors as
/// the in-process plant of [`super::CosimRunner`].
pub fn plant_fmu_parameters(
    base: &PlantConfig,
    world: &World,
    spec: &EpisodeSpec,
) -> anyhow::Result<Vec<(String, Value)>> {
    let (terrain, pc) = episode_plant(base, world, spec)?;
    Ok(parameter_values(&PlantParams::from_plant(&terrain, &pc)?))
}
