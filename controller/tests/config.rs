//! The configuration: validation errors, JSON round trip, the parameter vector's layout.

use controller::{ConfigError, Controller, ControllerConfig, InputSet, StepError};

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
    };
    assert!(matches!(
        cfg.validate(),
        Err(ConfigError::EmptyNetwork { .. })
    ));
}

#[test]
fn parameter_vector_layout() {
    for inputs in [InputSet::GYRO, InputSet::FLOW4, InputSet::BOTH4] {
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
