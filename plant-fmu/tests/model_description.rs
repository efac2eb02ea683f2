//! The plant's checked-in model description matches the generator, and the declared ranges are
//! what the plant can simulate: every input and parameter has one, every start value lies in
//! it, and each parameter's min and max alone build a plant.

use fmi_export::{Causality, Kind, Model, Value};
use oncilla_plant::package::plant_model_description;
use oncilla_plant::PlantModel;
use std::path::Path;

#[test]
fn checked_in_model_description_is_up_to_date() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/OncillaPlant.xml");
    let checked_in =
        std::fs::read_to_string(&path).expect("modelDescription/OncillaPlant.xml exists");
    assert!(
        checked_in == plant_model_description(),
        "modelDescription/OncillaPlant.xml is stale: regenerate it with \
         `cargo run -p plant-fmu --bin package-plant -- --model-description modelDescription/OncillaPlant.xml`"
    );
}

#[test]
fn every_input_and_parameter_declares_a_range_holding_its_start_value() {
    let xml = plant_model_description();
    let model = PlantModel::reference();
    let mut checked = 0;
    for v in model.variables().iter().filter(|v| v.is_settable()) {
        match (v.kind(), v.get(&model)) {
            (Kind::Real, Value::Real(start)) => {
                let (lo, hi) = v
                    .bounds
                    .unwrap_or_else(|| panic!("{} has no range", v.name));
                assert!(lo <= start && start <= hi, "{}: {start} outside", v.name);
            }
            (Kind::Integer, Value::Integer(start)) => {
                let (lo, hi) = v
                    .range()
                    .unwrap_or_else(|| panic!("{} has no range", v.name));
                assert!(lo <= start && start <= hi, "{}: {start} outside", v.name);
            }
            (Kind::Boolean, _) => continue,
            other => panic!("{}: {other:?}", v.name),
        }
        // ... and the model description says so.
        let row = xml
            .lines()
            .skip_while(|l| !l.contains(&format!(r#"name="{}""#, v.name)))
            .nth(1)
            .unwrap();
        assert!(row.contains(" min=\"") && row.contains(" max=\""), "{row}");
        checked += 1;
    }
    // 12 targets and every parameter but camera.on.
    assert_eq!(checked, 12 + 25);
}

/// The terrain kind under which a parameter matters (its value is ignored on the others).
fn terrain_for(name: &str) -> i32 {
    if name.starts_with("terrain.slope.") {
        1
    } else if name.starts_with("terrain.heightmap.") {
        2
    } else {
        0
    }
}

#[test]
fn each_parameter_at_its_min_and_max_builds_a_plant() {
    let table = PlantModel::reference().variables();
    let kind_row = table.iter().find(|v| v.name == "terrain.kind").unwrap();
    let camera_row = table.iter().find(|v| v.name == "camera.on").unwrap();
    for v in table.iter().filter(|v| v.causality == Causality::Parameter) {
        let ends = match v.kind() {
            Kind::Real => {
                let (lo, hi) = v.bounds.unwrap();
                [Value::Real(lo), Value::Real(hi)]
            }
            Kind::Integer => {
                let (lo, hi) = v.range().unwrap();
                [Value::Integer(lo), Value::Integer(hi)]
            }
            Kind::Boolean => [Value::Boolean(false), Value::Boolean(true)],
        };
        for end in ends {
            let mut model = PlantModel::reference();
            kind_row.set(&mut model, Value::Integer(terrain_for(&v.name)));
            if v.name.starts_with("camera.") {
                camera_row.set(&mut model, Value::Boolean(true));
            }
            assert!(v.set(&mut model, end));
            model.parameters_changed();
            if let Err(e) = model.initialize() {
                panic!("{} = {end:?} is declared but refused: {e}", v.name);
            }
        }
    }
}
