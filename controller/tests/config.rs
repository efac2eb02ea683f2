//! The configuration: validation errors, JSON round trip, the parameter vector's layout.

use controller::network::activation;
use controller::{
    ConfigError, Controller, ControllerConfig, FeedbackNetwork, InputNormalization, InputSet,
    NetworkConfig, ReflexGains, StepError,
};

#[test]
fn json_round_trip_and_unknown_fields_rejected() {
    let cfg = ControllerConfig::paper_open_loop();
    let json = serde_json::to_string_pretty(&cfg).unwrap();
    let back: ControllerConfig = serde_json::from_str(&json).unwrap();
    assert_eq!(cfg, back);
    let bad = json.replace("\"duty\"", "\"dutty\"");
    let err = serde_json::from_str::<ControllerConfig>(&bad).unwrap_err();
    assert!(err.to_string().contains("dutty"), "{err}");
}

#[test]
fn validation_names_the_field() {
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.gait.duty = 1.2;
    let e = Controller::new(&cfg).unwrap_err();
    assert!(
        matches!(&e, ConfigError::OutOfRange { field, .. } if field == "gait.duty"),
        "{e}"
    );
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.gains.kappa_o = f64::NAN;
    let e = cfg.validate().unwrap_err();
    assert!(e.to_string().contains("gains.kappa_o"), "{e}");
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.weights = vec![0.0; 5];
    let e = cfg.validate().unwrap_err();
    assert!(e.to_string().contains("needs 372 weights"), "{e}");
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.network.inputs = InputSet {
        gyro: false,
        flow_parts: 0,
        contacts: false,
        phase: false,
    };
    assert!(matches!(
        cfg.validate(),
        Err(ConfigError::EmptyNetwork { .. })
    ));
}

#[test]
fn parameter_vector_layout() {
    for inputs in [
        InputSet::GYRO,
        InputSet::FLOW4,
        InputSet::BOTH4,
        InputSet::EVERY4,
    ] {
        let mut cfg = ControllerConfig::paper_open_loop();
        cfg.network.inputs = inputs;
        let specs = cfg.param_specs();
        assert_eq!(specs.len(), cfg.param_count());
        assert_eq!(cfg.param_count(), inputs.len() * 12 + 28 * 12 + 6);
        let mut names: Vec<_> = specs.iter().map(|s| s.name.clone()).collect();
        assert_eq!(
            &names[names.len() - 6..],
            [
                "gamma",
                "coupling",
                "kappa_r",
                "kappa_phi",
                "kappa_o",
                "lambda"
            ]
        );
        names.sort();
        names.dedup();
        assert_eq!(names.len(), specs.len(), "names are unique");
        for s in &specs {
            assert!(s.lower < s.upper && s.init_range.0 >= s.lower && s.init_range.1 <= s.upper);
        }
        let v: Vec<f64> = (0..cfg.param_count()).map(|k| k as f64 * 1e-3).collect();
        let round = cfg.with_param_vector(&v).unwrap().param_vector();
        assert_eq!(round, v);
    }
    let cfg = ControllerConfig::paper_open_loop();
    assert!(matches!(
        cfg.with_param_vector(&[1.0]),
        Err(ConfigError::ParamVectorLength { .. })
    ));
}

#[test]
fn bad_steps_are_refused_and_leave_state_unchanged() {
    let mut c = Controller::new(&ControllerConfig::paper_open_loop()).unwrap();
    let before = c.targets();
    assert!(matches!(
        c.step(0.0, &[], false),
        Err(StepError::BadStepSize(_))
    ));
    assert!(matches!(
        c.step(f64::NAN, &[], false),
        Err(StepError::BadStepSize(_))
    ));
    assert!(matches!(
        c.step(0.006, &[1.0], true),
        Err(StepError::InputLength { expected: 3, .. })
    ));
    let e = c.step(0.006, &[0.0, f64::INFINITY, 0.0], true).unwrap_err();
    assert!(e.to_string().contains("gyro_y"), "{e}");
    assert_eq!(c.targets(), before);
    assert_eq!(c.time(), 0.0);
}

#[test]
fn configurations_from_before_the_contact_and_phase_inputs_still_read() {
    // a parameter file written before `contacts`, `phase` and `body_weight_n` existed
    let mut json: serde_json::Value =
        serde_json::to_value(ControllerConfig::paper_open_loop()).unwrap();
    let network = json["network"].as_object_mut().unwrap();
    network.remove("body_weight_n");
    let inputs = network["inputs"].as_object_mut().unwrap();
    inputs.remove("contacts");
    inputs.remove("phase");
    let back: ControllerConfig = serde_json::from_value(json).unwrap();
    assert_eq!(back, ControllerConfig::paper_open_loop());
    assert!(back.reflex.is_none());
}

#[test]
fn input_groups_name_the_sensors_and_the_phases_come_from_the_cpg() {
    let every = InputSet::EVERY4;
    assert_eq!((every.len(), every.sensor_len()), (27, 19));
    let names = every.names();
    assert_eq!(&names[11..13], ["LF.contact", "RF.contact"]);
    assert_eq!(names[15], "LF.force");
    assert_eq!(&names[19..21], ["LF.phase.sin", "LF.phase.cos"]);
    assert_eq!(every.sensor_names(), names[..19]);
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.network.inputs = InputSet {
        phase: true,
        ..InputSet::GYRO
    };
    let c = Controller::new(&cfg).unwrap();
    assert_eq!(c.input_names(), ["gyro_x", "gyro_y", "gyro_z"]);
    assert_eq!(cfg.param_count(), 11 * 12 + 28 * 12 + 6);
}

/// A network of one hidden neuron with one input weight `w1` on input `column` and one output
/// weight `w2` to the first feedback value (LF hip radius).
fn single_path(inputs: InputSet, column: usize, w1: f64, w2: f64) -> ControllerConfig {
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.network = NetworkConfig {
        inputs,
        hidden: 1,
        ..cfg.network
    };
    let n = inputs.len();
    let mut w = vec![0.0; FeedbackNetwork::weight_count(n, 1)];
    w[column] = w1;
    w[n] = w2;
    cfg.weights = w;
    cfg
}

#[test]
fn phase_inputs_are_sin_and_cos_of_the_hip_phase_at_the_start_of_the_step() {
    let inputs = InputSet {
        phase: true,
        ..InputSet::GYRO
    };
    // input 3 + 2 * leg + 1: cos of the RF hip phase
    let cfg = single_path(inputs, 3 + 2 + 1, 2.0, 3.0);
    let mut c = Controller::new(&cfg).unwrap();
    let lambda = cfg.gains.lambda;
    for _ in 0..100 {
        let phi = c.phases()[1];
        c.step(0.006, &[0.4, -0.3, 0.2], true).unwrap();
        let expected = activation(3.0 * activation(2.0 * phi.cos(), lambda), lambda);
        assert!((c.feedback()[0] - expected).abs() < 1e-15);
        assert!(c.feedback()[1..].iter().all(|&f| f == 0.0));
    }
}

#[test]
fn normalized_inputs_reach_the_network_as_offset_and_scaled_values() {
    let inputs = InputSet {
        contacts: true,
        phase: true,
        ..InputSet::GYRO
    };
    let n = inputs.len();
    let normalization = InputNormalization {
        offset: (0..n).map(|i| 0.1 * i as f64 - 0.5).collect(),
        scale: (0..n).map(|i| 0.25 + 0.05 * i as f64).collect(),
    };
    let lambda = ControllerConfig::paper_open_loop().gains.lambda;
    // one path per kind of input: a gyro rate, a force (after the body weight), a phase
    for column in [1, 3 + 4 + 2, 3 + 8 + 3] {
        let mut cfg = single_path(inputs, column, 1.5, -2.0);
        cfg.input_normalization = normalization.clone();
        let mut plain = Controller::new(&single_path(inputs, column, 1.5, -2.0)).unwrap();
        let mut c = Controller::new(&cfg).unwrap();
        let mut sensors = [0.0; 11];
        sensors[1] = 0.4;
        sensors[3 + 4 + 2] = 0.3 * cfg.network.body_weight_n;
        c.step(0.006, &sensors, true).unwrap();
        plain.step(0.006, &sensors, true).unwrap();
        let raw = plain.network_inputs().unwrap()[column];
        let seen = c.network_inputs().unwrap()[column];
        let expected = (raw - normalization.offset[column]) / normalization.scale[column];
        assert_eq!(seen, expected, "input {column}");
        let feedback = activation(-2.0 * activation(1.5 * expected, lambda), lambda);
        assert!((c.feedback()[0] - feedback).abs() < 1e-15);
    }
    // zero weights: still exactly the open loop, whatever the offsets
    let mut open = ControllerConfig::paper_open_loop();
    open.network.inputs = inputs;
    open.input_normalization = normalization.clone();
    let mut c = Controller::new(&open).unwrap();
    c.step(0.006, &[0.3; 11], true).unwrap();
    assert!(c.feedback().iter().all(|&f| f == 0.0));
}

#[test]
fn a_bad_normalization_is_refused_naming_what_to_give() {
    let mut cfg = ControllerConfig::paper_open_loop();
    cfg.input_normalization = InputNormalization {
        offset: vec![0.0; 3],
        scale: vec![1.0; 2],
    };
    let e = cfg.validate().unwrap_err();
    assert!(
        matches!(
            e,
            ConfigError::NormalizationLength {
                inputs: 3,
                offsets: 3,
                scales: 2
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string().contains("one offset and one scale per input"),
        "{e}"
    );
    cfg.input_normalization.scale = vec![1.0, 0.0, 1.0];
    let e = cfg.validate().unwrap_err();
    assert!(
        e.to_string().contains("input_normalization.scale[1]"),
        "{e}"
    );
    cfg.input_normalization.scale = vec![1.0; 3];
    cfg.input_normalization.offset[2] = f64::NAN;
    let e = cfg.validate().unwrap_err();
    assert!(
        e.to_string().contains("input_normalization.offset[2]"),
        "{e}"
    );
    let mut reflex = ControllerConfig::reflex_open_loop();
    reflex.input_normalization = InputNormalization {
        offset: vec![0.0; 11],
        scale: vec![1.0; 11],
    };
    assert_eq!(reflex.validate(), Err(ConfigError::ReflexNormalization));
    // a configuration without the field reads as the identity and writes without it
    let json = serde_json::to_string(&ControllerConfig::paper_open_loop()).unwrap();
    assert!(!json.contains("input_normalization"));
}

#[test]
fn foot_forces_reach_the_network_in_body_weights() {
    let inputs = InputSet {
        contacts: true,
        ..InputSet::GYRO
    };
    // input 3 + 4 + leg: the force of LH
    let cfg = single_path(inputs, 3 + 4 + 2, 1.5, -2.0);
    let mut c = Controller::new(&cfg).unwrap();
    let mut sensors = [0.0; 11];
    sensors[3 + 4 + 2] = 0.25 * cfg.network.body_weight_n;
    c.step(0.006, &sensors, true).unwrap();
    let lambda = cfg.gains.lambda;
    let expected = activation(-2.0 * activation(1.5 * 0.25, lambda), lambda);
    assert!((c.feedback()[0] - expected).abs() < 1e-15);
    let mut bad = cfg.clone();
    bad.network.body_weight_n = 0.0;
    let e = bad.validate().unwrap_err();
    assert!(e.to_string().contains("network.body_weight_n"), "{e}");
}

#[test]
fn the_reflex_baseline_has_its_own_parameter_vector_and_checks() {
    let cfg = ControllerConfig::reflex_open_loop();
    cfg.validate().unwrap();
    assert_eq!(cfg.param_count(), 12);
    let specs = cfg.param_specs();
    assert_eq!(specs[0].name, "reflex.pitch_hip");
    assert_eq!(specs[5].name, "reflex.stumble");
    let v: Vec<f64> = (0..12).map(|k| 0.01 * k as f64 + 1.0).collect();
    let tuned = cfg.with_param_vector(&v).unwrap();
    assert_eq!(tuned.param_vector(), v);
    assert_eq!(tuned.reflex.unwrap().to_array()[5], 1.05);
    // zero reflex gains on the open-loop gait: the reflexes hold the open loop
    let mut reflex = Controller::new(&cfg).unwrap();
    let mut open = Controller::new(&ControllerConfig::paper_open_loop()).unwrap();
    for k in 0..500 {
        let contacts = [f64::from(u8::from(k % 30 < 15)); 4];
        let sensors = [
            0.3,
            -0.2,
            0.1,
            contacts[0],
            1.0,
            0.0,
            1.0,
            20.0,
            5.0,
            0.0,
            12.0,
        ];
        assert_eq!(
            reflex.step(0.006, &sensors, true).unwrap(),
            open.step(0.006, &[], false).unwrap()
        );
    }
    let mut no_contacts = cfg.clone();
    no_contacts.network.inputs.contacts = false;
    assert_eq!(no_contacts.validate(), Err(ConfigError::ReflexInputs));
    let mut with_weights = cfg.clone();
    with_weights.weights = vec![0.0; 3];
    assert_eq!(with_weights.validate(), Err(ConfigError::ReflexWeights(3)));
    let mut nan = cfg;
    nan.reflex = Some(ReflexGains {
        stumble: f64::NAN,
        ..ReflexGains::ZERO
    });
    let e = nan.validate().unwrap_err();
    assert!(e.to_string().contains("reflex.stumble"), "{e}");
}
