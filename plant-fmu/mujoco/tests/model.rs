//! OncillaMujoco's model: OncillaPlant's table over MuJoCo, building and stepping the MuJoCo plant.

use fmi_export::Model;
use oncilla_mujoco::{MujocoModel, MODEL_IDENTIFIER};
use oncilla_plant::plant_api::PlantParams;
use oncilla_plant::PlantModel;

#[test]
fn it_has_the_ode_plant_fmus_table_under_its_own_identifier() {
    let (mj, ode) = (MujocoModel::reference(), PlantModel::reference());
    let mine: Vec<_> = mj
        .variables()
        .into_iter()
        .map(|r| (r.name, r.causality))
        .collect();
    let ode: Vec<_> = ode
        .variables()
        .into_iter()
        .map(|r| (r.name, r.causality))
        .collect();
    assert!(mine.len() > 50);
    assert_eq!(mine, ode);
    assert_eq!(MujocoModel::info().identifier, MODEL_IDENTIFIER);
    assert_ne!(
        MujocoModel::info().identifier,
        PlantModel::info().identifier
    );
    // the GUID a master built with plant-fmu alone expects of it
    assert_eq!(
        oncilla_plant::model::table_guids(),
        [
            fmi_export::guid::<PlantModel>(),
            fmi_export::guid::<MujocoModel>()
        ]
    );
    let md = oncilla_mujoco::package::mujoco_model_description();
    assert!(md.contains("modelIdentifier=\"OncillaMujoco\""), "{md}");
}

#[test]
fn it_builds_and_steps_the_mujoco_plant_and_refuses_the_camera() {
    let mut m = MujocoModel::with_params(PlantParams::default());
    m.initialize().unwrap();
    for _ in 0..100 {
        m.do_step(0.006).unwrap();
    }
    assert!(!m.terminated());
    let p = PlantParams {
        terrain_kind: 2,
        ..PlantParams::default()
    };
    MujocoModel::with_params(p).initialize().unwrap();
    let p = PlantParams {
        camera_on: true,
        ..PlantParams::default()
    };
    let e = MujocoModel::with_params(p).initialize().unwrap_err();
    assert!(e.to_string().contains("camera"), "{e}");
}
