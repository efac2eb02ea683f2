//! The plant maps the controller's joint conventions exactly.

mod common;

use common::*;
use physics_ode::geometry::Vector;
use physics_ode::{Plant, TerrainSpec};

fn feet_in_trunk(p: &Plant) -> [Vector; 4] {
    let trunk = p.trunk_pose();
    p.foot_positions()
        .map(|f| trunk.inverse_transform_point(&f).coords)
}

// Feet in the order of `Plant::foot_positions`, and the trunk frame's axes.
const LF: usize = 0;
const RF: usize = 1;
const RH: usize = 3;
const X: usize = 0;
const Y: usize = 1;
const Z: usize = 2;

/// Asserts that foot `foot` moved along trunk axis `axis` by more than `shift` (m) in the
/// direction of its sign.
fn assert_moved(before: &[Vector; 4], after: &[Vector; 4], foot: usize, axis: usize, shift: f64) {
    let (b, a) = (before[foot][axis], after[foot][axis]);
    let moved = if shift > 0.0 {
        a > b + shift
    } else {
        a < b + shift
    };
    let name = ["LF", "RF", "LH", "RH"][foot];
    assert!(moved, "{name} foot {} {b} -> {a}", ["x", "y", "z"][axis]);
}

/// Asserts that every joint given a non-zero target has reached it within 0.05 rad.
fn assert_commands_reached(p: &mut Plant, targets: &[f64; 12]) {
    let q = p.observe().joints;
    for (i, &target) in targets.iter().enumerate().filter(|(_, &t)| t != 0.0) {
        assert!(
            (q[i] - target).abs() < 0.05,
            "joint {i}: target {target}, measured {q:?}"
        );
    }
}

fn run_with(targets: [f64; 12], secs: f64) -> (Plant, [Vector; 4]) {
    let mut p = plant_on(&TerrainSpec::Flat);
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
    assert_moved(&before, &after, LF, X, 0.03);
    assert_moved(&before, &after, RH, X, -0.03);
    assert_commands_reached(&mut p, &t);
}

#[test]
fn knee_command_flexes_and_lifts_the_foot() {
    let mut t = [0.0; 12];
    t[1] = 0.8; // LF knee
    let (mut p, before) = run_with(t, 0.4);
    let after = feet_in_trunk(&p);
    assert_moved(&before, &after, LF, Z, 0.03);
    assert_commands_reached(&mut p, &t);
}

#[test]
fn positive_abduction_is_outward_on_both_sides() {
    let mut t = [0.0; 12];
    t[2] = 0.2; // LF abduction
    t[5] = 0.2; // RF abduction
    let (mut p, before) = run_with(t, 0.4);
    let after = feet_in_trunk(&p);
    assert_moved(&before, &after, LF, Y, 0.02);
    assert_moved(&before, &after, RF, Y, -0.02);
    assert_commands_reached(&mut p, &t);
}
