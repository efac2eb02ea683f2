//! The trunk held on a prescribed trajectory (`Plant::hold_trunk`): the in-air probe's plant.

mod common;

use common::*;
use physics_ode::geometry::{Point, Vector};
use physics_ode::{FallReason, HeldPose, Plant, PlantConfig, Status, TerrainSpec, TrunkHold};

/// A plant whose feet hang 0.5 m above flat ground.
fn in_air() -> Plant {
    let cfg = PlantConfig {
        start_height: 0.5,
        ..PlantConfig::default()
    };
    plant(&TerrainSpec::Flat, &cfg)
}

/// Trotting-like joint targets at time t, so that the legs swing while the trunk is held.
fn swinging_targets(t: f64) -> [f64; 12] {
    std::array::from_fn(|i| {
        let leg = (i / 3) as f64;
        let s = (std::f64::consts::TAU * 2.5 * t + std::f64::consts::PI * leg).sin();
        match i % 3 {
            0 => 0.26 * s,
            1 => 0.25 * (1.0 + s),
            _ => 0.05 * s,
        }
    })
}

#[test]
fn held_trunk_pitching_at_a_constant_rate_reads_that_rate_on_the_gyro() {
    let mut p = in_air();
    let start = p.observe().position;
    let rate = 0.8;
    p.hold_trunk(TrunkHold::constant_rate(
        HeldPose {
            rpy_rate: Vector::new(0.0, rate, 0.0),
            ..HeldPose::at_rest(start, Vector::zeros())
        },
        0.0,
    ));
    assert!(p.is_trunk_held());
    let h = 0.006;
    let mut min_foot_z = f64::INFINITY;
    for k in 0..100 {
        p.set_targets(swinging_targets(k as f64 * h).into());
        p.advance(h);
        let o = p.observe();
        assert_eq!(o.status, Status::Running, "at t = {}", o.time);
        // The body rate is set through ODE's own rotation matrix, so R^T (R w) returns w to
        // rounding (a few ulp).
        assert!((o.gyro[1] - rate).abs() < 1e-12, "gyro {:?}", o.gyro);
        assert!(
            o.gyro[0].abs() < 1e-12 && o.gyro[2].abs() < 1e-12,
            "{:?}",
            o.gyro
        );
        assert!(
            (o.rpy[1] - rate * o.time).abs() < 1e-9,
            "pitch {}",
            o.rpy[1]
        );
        assert!(o.rpy[0].abs() < 1e-9 && o.rpy[2].abs() < 1e-9);
        for (a, b) in o.position.iter().zip(start.iter()) {
            assert!((a - b).abs() < 1e-12, "trunk moved: {:?}", o.position);
        }
        assert_eq!(o.contacts, [false; 4]);
        assert_eq!(o.foot_forces, [0.0; 4]);
        min_foot_z = p
            .foot_positions()
            .iter()
            .map(|f| f[2])
            .fold(min_foot_z, f64::min);
    }
    // 0.6 s at 0.8 rad/s: pitched 0.48 rad nose down; the fore feet dip, none comes near the
    // ground.
    assert!(min_foot_z > 0.3, "lowest foot at z = {min_foot_z} m");
    // The legs followed their targets: the joints moved, and the pantographs stayed closed.
    assert!(
        p.max_pantograph_error() < 0.02,
        "{}",
        p.max_pantograph_error()
    );
    let j = p.observe().joints;
    assert!(j.iter().step_by(3).any(|q| q.abs() > 0.05), "hips {j:?}");

    // Released, the robot falls.
    assert!(p.release_trunk().is_some());
    assert!(!p.is_trunk_held());
    let z0 = p.observe().position[2];
    p.advance(0.1);
    assert!(p.observe().position[2] < z0 - 0.03);
}

#[test]
fn holding_carries_the_legs_and_a_bad_pose_ends_the_episode() {
    let mut p = plant_on(&TerrainSpec::Flat);
    let o = p.observe();
    let feet = p.foot_positions();
    let up = o.position + Vector::new(0.0, 0.0, 0.4);
    // Lifted 0.4 m and pitched 0.3 rad at once: the legs are carried with the trunk.
    p.hold_trunk(TrunkHold::still(up, Vector::new(0.0, 0.3, 0.0)));
    let lifted = p.foot_positions();
    for (a, b) in lifted.iter().zip(&feet) {
        assert!(a[2] > b[2] + 0.3, "foot at {a:?}, was {b:?}");
    }
    p.advance(0.3);
    let o = p.observe();
    assert_eq!(o.status, Status::Running);
    assert!((o.rpy[1] - 0.3).abs() < 1e-12 && o.gyro.iter().all(|g| g.abs() < 1e-12));
    assert!(p.max_pantograph_error() < 0.02);

    p.hold_trunk(TrunkHold::path(|_| {
        HeldPose::at_rest(Point::new(f64::NAN, f64::NAN, f64::NAN), Vector::zeros())
    }));
    assert_eq!(*p.status(), Status::Fallen(FallReason::NonFiniteState));
}
