//! The checked-in model description matches the generator, and the variable table is coherent.

use controller::{Controller, ControllerConfig, InputSet};
use cpg_feedback_controller::package::model_description_for;
use cpg_feedback_controller::variables::{embed, variables, Causality, ParamValues, FMU_INPUTS};
use cpg_feedback_controller::ControllerModel;
use fmi_export::{Model, Value};
use std::path::Path;

#[test]
fn checked_in_model_description_is_up_to_date() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/modelDescription.xml");
    let checked_in =
        std::fs::read_to_string(&path).expect("modelDescription/modelDescription.xml exists");
    let generated = model_description_for(&ControllerConfig::paper_open_loop()).unwrap();
    assert!(
        checked_in == generated,
        "modelDescription/modelDescription.xml is stale: regenerate it with \
         `cargo run -p fmu --bin package -- --model-description modelDescription/modelDescription.xml`"
    );
}

#[test]
fn value_references_are_unique_and_names_structured() {
    let vars = variables(&ControllerConfig::paper_open_loop()).unwrap();
    let mut names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), vars.len());
    // every input and parameter row writes what it reads, and no two rows share a value
    let mut model = ControllerModel::reference();
    for (k, v) in vars.iter().enumerate() {
        assert_eq!(v.causality == Causality::Output, !v.is_settable());
        let probe = match v.get(&model) {
            Value::Real(_) => Value::Real(1000.0 + k as f64),
            Value::Integer(_) => Value::Integer(v.range().map_or(7, |r| r.1)),
            Value::Boolean(b) => Value::Boolean(!b),
        };
        if v.is_settable() {
            assert!(v.set(&mut model, probe), "{}", v.name);
            assert_eq!(v.get(&model), probe, "{}", v.name);
        }
    }
    for (k, v) in vars.iter().enumerate().filter(|(_, v)| v.is_settable()) {
        if let Value::Real(x) = v.get(&model) {
            assert_eq!(
                x,
                1000.0 + k as f64,
                "{} was overwritten by another row",
                v.name
            );
        }
    }
    // 12 targets + 4 phases out; 11 sensors + switch in; gait 16 + gains 6 + weights + 3 discrete
    let outputs = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    let inputs = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .count();
    assert_eq!((outputs, inputs), (16, FMU_INPUTS + 1));
    assert_eq!(vars.len(), 16 + 12 + 3 + 14 + 6 + 11 * 12 + 28 * 12);
}

#[test]
fn parameter_values_round_trip_through_the_table() {
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.network.inputs = InputSet::BOTH4;
    cfg.weights = (0..cfg.weight_count())
        .map(|k| (k as f64 * 0.37).sin())
        .collect();
    cfg.gait.hip_offset = [0.1, -0.2, 0.3, -0.4];
    // the values a master sets, written into a fresh model through the table, give back the
    // configuration
    let values = ParamValues::from_config(&cfg).unwrap();
    let mut model = ControllerModel::reference();
    let table = model.variables();
    let mut reals = values.reals.iter();
    for v in &table {
        if let cpg_feedback_controller::variables::Slot::RealParam(_) = v.role {
            v.set(&mut model, Value::Real(*reals.next().unwrap()));
        }
    }
    assert!(reals.next().is_none());
    assert_eq!(model.configuration(), &cfg);
}

/// A gyro-only network with 8 hidden neurons, embedded into the FMU's 11 x 12 network with the
/// flow inputs gated to zero, gives bit-identical targets.
#[test]
fn embedding_a_smaller_network_is_bit_identical() {
    let mut small = ControllerConfig::paper_open_loop();
    small.network.hidden = 8;
    small.weights = (0..small.weight_count())
        .map(|k| 1.5 * (k as f64 * 0.91).cos())
        .collect();
    let (big, use_gyro, use_flow) = embed(&small).unwrap();
    assert!(use_gyro && !use_flow);
    let mut a = Controller::new(&small).unwrap();
    let mut b = Controller::new(&big).unwrap();
    for k in 0..3000 {
        let t = k as f64 * 0.006;
        let gyro = [(3.0 * t).sin(), 0.5 * (7.0 * t).cos(), -0.2];
        let mut full = [0.0; FMU_INPUTS];
        full[..3].copy_from_slice(&gyro);
        assert_eq!(
            a.step(0.006, &gyro, true).unwrap(),
            b.step(0.006, &full, true).unwrap()
        );
    }
}
