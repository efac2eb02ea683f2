//! The ODE plant of an episode: its terrain from the world, its camera from the sensor, its
//! start from the episode's seed.

use physics_ode::{CameraSpec, Plant, PlantConfig, RobotSpec, TerrainSpec};

use crate::error::CosimError;
use crate::settings::Sensor;
use crate::spec::EpisodeSpec;
use crate::world::World;

/// Purpose tag of an episode's start-offset stream (ASCII "ep.start").
const START_TAG: u64 = u64::from_be_bytes(*b"ep.start");

/// The plant's camera for `sensor`: none for the gyro, else the default trunk camera (64x48,
/// see `vision::CameraSpec`) at `camera_period_s`, its flow averaged over `flow_regions` parts.
///
/// The plant renders a frame every camera period of simulated time and holds the flow in
/// between; the loop reads the held values every control step (zero-order hold).
pub fn camera_for(
    sensor: Sensor,
    camera_period_s: f64,
    flow_regions: usize,
) -> Result<Option<CameraSpec>, CosimError> {
    if !sensor.uses_camera() {
        return Ok(None);
    }
    let spec = CameraSpec {
        rate_hz: 1.0 / camera_period_s,
        parts: u32::try_from(flow_regions).unwrap_or(u32::MAX),
        ..CameraSpec::default()
    };
    spec.validate().map_err(CosimError::Camera)?;
    Ok(Some(spec))
}

/// The plant's terrain for `world`, with the robot starting at `start_x`.
///
/// Slopes are laid out as the world describes them ([`World::slope_layout`]). The finish line
/// itself is the master's business (it is `course_m` beyond the start, see
/// [`super::Episode`]), so the plant's is put out of reach.
pub fn terrain_for(world: &World, start_x: f64) -> TerrainSpec {
    match *world {
        World::Flat { .. } => TerrainSpec::Flat,
        World::Slope {
            angle_rad,
            course_m,
        } => {
            let layout = world.slope_layout().expect("a slope world has a layout");
            TerrainSpec::Slope {
                angle: angle_rad,
                run_up: layout.run_up_m,
                length: layout.slope_m,
                finish: start_x + course_m + 10.0,
            }
        }
        World::HeightMap {
            h_max_m,
            seed,
            course_m,
        } => {
            let mut spec = TerrainSpec::heightmap(h_max_m, seed);
            if let TerrainSpec::Heightmap { length, .. } = &mut spec {
                // The grid starts 0.5 m behind the start; keep 1.5 m of it beyond the finish
                // (up to physics-ode's largest grid, 100 m; flat ground continues after it).
                *length = length.max(course_m + start_x.max(0.0) + 2.0).min(100.0);
            }
            spec
        }
    }
}

/// The start position along the course: uniform within +- `spec.episode.start_offset_m`, drawn from
/// the episode's seed.
fn start_x(spec: &EpisodeSpec) -> f64 {
    let offset = spec.episode.start_offset_m;
    if offset > 0.0 {
        let mut rng = seeds::rng(&[spec.seed, START_TAG]);
        offset * (2.0 * seeds::unit(&mut rng) - 1.0)
    } else {
        0.0
    }
}

/// The terrain and the plant settings of an episode of `spec` in `world`: `plant`'s settings
/// with the episode's camera, seed, gyro noise and start. The in-process plant
/// ([`ode_plant`]) and the plant FMU (`super::plant_fmu::plant_fmu_parameters`) both start from
/// here, so they simulate the same episode.
pub fn episode_plant(
    plant: &PlantConfig,
    world: &World,
    spec: &EpisodeSpec,
) -> Result<(TerrainSpec, PlantConfig), CosimError> {
    let start_x = start_x(spec);
    let config = PlantConfig {
        camera: camera_for(
            spec.sensor,
            spec.episode.camera_period_s,
            spec.network.flow_regions,
        )?,
        seed: spec.plant_seed,
        gyro_noise: spec.episode.gyro_noise_rad_s,
        start_x,
        ..plant.clone()
    };
    Ok((terrain_for(world, start_x), config))
}

/// The ODE plant of an episode of `spec` in `world`: `robot` on [`episode_plant`]'s terrain
/// and settings.
pub fn ode_plant(
    robot: &RobotSpec,
    plant: &PlantConfig,
    world: &World,
    spec: &EpisodeSpec,
) -> Result<Plant, CosimError> {
    let (terrain, config) = episode_plant(plant, world, spec)?;
    Plant::new(robot, &terrain, &config).map_err(|cause| CosimError::Plant {
        world: world.to_string(),
        cause,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terrains_keep_the_papers_courses() {
        assert_eq!(
            terrain_for(
                &World::Slope {
                    angle_rad: 0.4,
                    course_m: 3.9
                },
                0.0
            ),
            TerrainSpec::Slope {
                angle: 0.4,
                run_up: 1.0,
                length: 1.5,
                finish: 13.9
            }
        );
        // The paper's test slope is physics-ode's, moved to the start; any other course ends
        // its slope 1.4 m before the finish.
        let TerrainSpec::Slope { run_up, length, .. } = TerrainSpec::slope_test(0.3) else {
            panic!()
        };
        let slope = |course_m| World::Slope {
            angle_rad: 0.3,
            course_m,
        };
        assert_eq!(
            terrain_for(&slope(5.0), 0.0),
            TerrainSpec::Slope {
                angle: 0.3,
                run_up,
                length,
                finish: 15.0
            }
        );
        let TerrainSpec::Slope { length, .. } = terrain_for(&slope(4.4), 0.0) else {
            panic!()
        };
        assert!((length - 2.0).abs() < 1e-12, "{length}");
        let TerrainSpec::Heightmap { length, .. } = terrain_for(
            &World::HeightMap {
                h_max_m: 0.05,
                seed: 3,
                course_m: 6.0,
            },
            0.1,
        ) else {
            panic!()
        };
        assert!(length - 0.5 >= 6.1 + 1.5, "{length}");
    }

    #[test]
    fn the_camera_follows_the_sensor_and_bad_settings_are_named() {
        assert!(camera_for(Sensor::Gyro, 0.02, 4).unwrap().is_none());
        let spec = camera_for(Sensor::Both, 0.02, 4).unwrap().unwrap();
        assert_eq!((spec.parts, spec.rate_hz), (4, 50.0));
        let e = camera_for(Sensor::Camera, 0.02, 3).unwrap_err();
        assert!(e.to_string().contains("camera"), "{e}");
    }
}
