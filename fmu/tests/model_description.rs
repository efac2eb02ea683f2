//! The checked-in model description matches the generator, and the variable table is coherent.

use controller::{Controller, ControllerConfig, InputNormalization, InputSet, ReflexGains};
use cpg_feedback_controller::package::model_description_for;
use cpg_feedback_controller::variables::{
    embed, variables, Causality, ParamValues, Slot, FMU_INPUTS, FMU_NETWORK_INPUTS,
};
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
    // 12 targets + 4 phases out; 19 sensors + switch in; 6 discrete; gait 14 + gains 6 + body
    // weight 1 + reflex 6 + weights + an offset and a scale per network input
    let outputs = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    let inputs = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .count();
    assert_eq!((outputs, inputs), (16, FMU_INPUTS + 1));
    assert_eq!(FMU_INPUTS, InputSet::EVERY4.sensor_len());
    assert_eq!(FMU_NETWORK_INPUTS, InputSet::EVERY4.len());
    assert_eq!(
        vars.len(),
        16 + 20 + 6 + 14 + 6 + 1 + 6 + FMU_NETWORK_INPUTS * 12 + 28 * 12 + 2 * FMU_NETWORK_INPUTS
    );
}

/// Sets `values` (what a master sets before initialization) into `model` through the table.
fn set_parameters(model: &mut ControllerModel, values: &ParamValues) {
    let table = model.variables();
    let mut reals = values.reals.iter();
    let g = values.gates;
    for v in &table {
        let value = match v.role {
            Slot::RealParam(_) => Value::Real(*reals.next().unwrap()),
            Slot::Pattern => Value::Integer(values.pattern),
            Slot::UseGyro => Value::Boolean(g.gyro),
            Slot::UseFlow => Value::Boolean(g.flow),
            Slot::UseContacts => Value::Boolean(g.contacts),
            Slot::UsePhase => Value::Boolean(g.phase),
            Slot::UseReflex => Value::Boolean(g.reflex),
            _ => continue,
        };
        assert!(v.set(model, value), "{}", v.name);
    }
    assert!(reals.next().is_none());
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
    // configuration (embedded into the FMU's shape)
    let values = ParamValues::from_config(&cfg).unwrap();
    let mut model = ControllerModel::reference();
    set_parameters(&mut model, &values);
    assert_eq!(model.configuration(), embed(&cfg).unwrap().cfg);
    // and the reflexes likewise
    let mut reflex = ControllerConfig::reflex_open_loop();
    reflex.reflex = Some(ReflexGains::from_array([0.1, -0.2, 0.3, -0.4, 0.05, 1.5]));
    let mut model = ControllerModel::reference();
    set_parameters(&mut model, &ParamValues::from_config(&reflex).unwrap());
    let run = model.configuration();
    assert_eq!(run.reflex, reflex.reflex);
    assert!(run.weights.is_empty());
}

/// Configurations smaller than the FMU's 27 x 12 network (or the reflexes), set into the FMU's
/// model as a master would and stepped through it with all 19 sensor inputs driven (the unused
/// ones too, which their gates must shut out), give bit-identical targets to the controller run
/// natively with only its own inputs.
#[test]
fn embedding_a_smaller_configuration_is_bit_identical() {
    let groups = |gyro, flow_parts, contacts, phase| InputSet {
        gyro,
        flow_parts,
        contacts,
        phase,
    };
    let mut configs = Vec::new();
    for (inputs, hidden) in [
        (InputSet::GYRO, 8),
        (groups(true, 0, true, false), 12),
        (groups(true, 0, false, true), 5),
        (groups(true, 0, true, true), 12),
        (groups(false, 4, false, true), 3),
    ] {
        let mut cfg = ControllerConfig::paper_open_loop();
        cfg.network.inputs = inputs;
        cfg.network.hidden = hidden;
        cfg.weights = (0..cfg.weight_count())
            .map(|k| 1.5 * (k as f64 * 0.91).cos())
            .collect();
        configs.push(cfg);
    }
    // the same networks reading their inputs through a normalization: the FMU's
    // nn.input_offset / nn.input_scale slots carry it, bit for bit
    for k in 0..configs.len() {
        let mut cfg = configs[k].clone();
        let n = cfg.network.inputs.len();
        cfg.input_normalization = InputNormalization {
            offset: (0..n).map(|i| 0.3 * (i as f64 * 1.7).sin()).collect(),
            scale: (0..n).map(|i| 0.4 + 0.1 * i as f64).collect(),
        };
        configs.push(cfg);
    }
    let mut reflex = ControllerConfig::reflex_open_loop();
    reflex.reflex = Some(ReflexGains::from_array([0.8, -0.5, 0.4, 0.3, 0.1, 2.0]));
    reflex.gains.lambda = 4.0;
    configs.push(reflex);

    for cfg in &configs {
        let mut native = Controller::new(cfg).unwrap();
        let mut model = ControllerModel::reference();
        set_parameters(&mut model, &ParamValues::from_config(cfg).unwrap());
        let table = model.variables();
        model.initialize().unwrap();
        let names = native.input_names().to_vec();
        let sensor_names = cpg_feedback_controller::variables::input_names();
        for k in 0..2000 {
            let t = k as f64 * 0.006;
            // every sensor of the FMU gets a value; the native controller reads its own
            let all: Vec<f64> = (0..FMU_INPUTS)
                .map(|i| match sensor_names[i].as_str() {
                    n if n.ends_with(".contact") => {
                        f64::from(u8::from(((k + 7 * i) / 40) % 2 == 0))
                    }
                    n if n.ends_with(".force") => 20.0 + 15.0 * (t * (i as f64)).sin(),
                    _ => 0.7 * ((1.0 + i as f64) * t).sin(),
                })
                .collect();
            let own: Vec<f64> = names
                .iter()
                .map(|n| all[sensor_names.iter().position(|s| s == n).unwrap()])
                .collect();
            for v in &table {
                if let Slot::Input(i) = v.role {
                    let value = match v.get(&model) {
                        Value::Boolean(_) => Value::Boolean(all[i] > 0.5),
                        _ => Value::Real(all[i]),
                    };
                    assert!(v.set(&mut model, value));
                }
            }
            let expected = native.step(0.006, &own, true).unwrap();
            model.do_step(0.006).unwrap();
            model.update_outputs().unwrap();
            for v in &table {
                if let (Slot::Target(i), Value::Real(x)) = (v.role, v.get(&model)) {
                    assert_eq!(
                        x.to_bits(),
                        expected[i].to_bits(),
                        "{:?}: target {i} at step {k}",
                        cfg.network.inputs
                    );
                }
            }
        }
    }
}

/// A saved state holds the reflexes' attitude estimate: stepping on after a restore repeats
/// the same outputs bit for bit.
#[test]
fn a_saved_state_restores_the_reflexes() {
    let mut cfg = ControllerConfig::reflex_open_loop();
    cfg.reflex = Some(ReflexGains::from_array([1.5, -1.0, 0.8, 0.6, 0.2, 2.0]));
    cfg.gains.lambda = 6.0;
    let mut model = ControllerModel::reference();
    set_parameters(&mut model, &ParamValues::from_config(&cfg).unwrap());
    let table = model.variables();
    model.initialize().unwrap();
    let run = |model: &mut ControllerModel, from: usize, steps: usize| {
        let mut outputs = Vec::new();
        for k in from..from + steps {
            let t = k as f64 * 0.006;
            for v in &table {
                match (v.role, v.get(model)) {
                    (Slot::Input(i), Value::Real(_)) => {
                        v.set(model, Value::Real(0.5 * ((1.0 + i as f64) * t).sin()));
                    }
                    (Slot::Input(i), Value::Boolean(_)) => {
                        v.set(model, Value::Boolean((k / 25 + i) % 2 == 0));
                    }
                    _ => {}
                }
            }
            model.do_step(0.006).unwrap();
            model.update_outputs().unwrap();
            outputs.extend(table.iter().filter_map(|v| match (v.role, v.get(model)) {
                (Slot::Target(_), Value::Real(x)) => Some(x.to_bits()),
                _ => None,
            }));
        }
        outputs
    };
    run(&mut model, 0, 300);
    let saved = model.save_dynamics().expect("initialized");
    let first = run(&mut model, 300, 200);
    model.restore_dynamics(Some(&saved)).unwrap();
    let again = run(&mut model, 300, 200);
    assert_eq!(first, again);
    // without the attitude estimate the continuation differs: the state matters
    let mut fresh = ControllerModel::reference();
    set_parameters(&mut fresh, &ParamValues::from_config(&cfg).unwrap());
    fresh.initialize().unwrap();
    let mut level = saved.clone();
    let n = level.len();
    level[n - 16..].fill(0);
    fresh.restore_dynamics(Some(&level)).unwrap();
    assert_ne!(run(&mut fresh, 300, 200), first);
}
