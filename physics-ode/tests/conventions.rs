//! The plant maps the controller's joint conventions exactly.
use physics_ode::geometry::Vector;
use physics_ode::{Plant, PlantConfig, RobotSpec, TerrainSpec};

fn feet_in_trunk(p: &Plant) -> [Vector; 4] {
    let trunk = p.trunk_pose();
    p.foot_positions()
        .map(|f| trunk.inverse_transform_point(&f).coords)
}

fn run_with(targets: [f64; 12], secs: f64) -> (Plant, [Vector; 4]) {
    let mut p = Plant::new(
        &RobotSpec::default(),
        &TerrainSpec::Flat,
        &PlantConfig::default(),
    )
    .unwrap();
    p.advance(0.3);
    let before = feet_in_trunk(&p);
    p.set_targets(targets.into());
    p.advance(secs);
    (p, before)
}

#[test]
fn positive_hip_moves_the_foot_forward() {
    let mut t = [0.0; 12];
    t[0] = 0.3; // LF hip
    t[9] = -0.3; // RH hip
    let (mut p, before) = run_with(t, 0.4);
    let after = feet_in_trunk(&p);
    assert!(
        after[0][0] > before[0][0] + 0.03,
        "LF foot x {} -> {}",
        before[0][0],
        after[0][0]
    );
    assert!(
        after[3][0] < before[3][0] - 0.03,
        "RH foot x {} -> {}",
        before[3][0],
        after[3][0]
    );
    let q = p.observe().joints;
    assert!(
        (q[0] - 0.3).abs() < 0.05 && (q[9] + 0.3).abs() < 0.05,
        "measured {q:?}"
    );
}

#[test]
fn knee_command_flexes_and_lifts_the_foot() {
    let mut t = [0.0; 12];
    t[1] = 0.8; // LF knee
    let (mut p, before) = run_with(t, 0.4);
    let after = feet_in_trunk(&p);
    assert!(
        after[0][2] > before[0][2] + 0.03,
        "LF foot z {} -> {}",
        before[0][2],
        after[0][2]
    );
    let q = p.observe().joints;
    assert!((q[1] - 0.8).abs() < 0.05, "measured knee u {}", q[1]);
}

#[test]
fn positive_abduction_is_outward_on_both_sides() {
    let mut t = [0.0; 12];
    t[2] = 0.2; // LF abduction
    t[5] = 0.2; // RF abduction
    let (mut p, before) = run_with(t, 0.4);
    let after = feet_in_trunk(&p);
    assert!(
        after[0][1] > before[0][1] + 0.02,
        "LF foot y {} -> {}",
        before[0][1],
        after[0][1]
    );
    assert!(
        after[1][1] < before[1][1] - 0.02,
        "RF foot y {} -> {}",
        before[1][1],
        after[1][1]
    );
    let q = p.observe().joints;
    assert!(
        (q[2] - 0.2).abs() < 0.05 && (q[5] - 0.2).abs() < 0.05,
        "measured {q:?}"
    );
}
