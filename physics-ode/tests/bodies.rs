//! The bodies' shapes and poses the plant reports for drawing (`Plant::body_shapes`,
//! `Plant::body_poses`) are the simulated robot's: they join at the joints, the feet are the
//! collision spheres, and reading them changes nothing.

mod common;

use common::*;

use physics_ode::geometry::{Point, Vector};
use physics_ode::{BodyPart, Joints, Plant, PlantConfig, Primitive, RobotSpec, TerrainSpec};

/// A plant trotting in place with a simple gait (hips and knees swinging), after `secs`.
fn trotting(secs: f64, yaw: f64) -> Plant {
    let cfg = PlantConfig {
        start_yaw: yaw,
        ..PlantConfig::default()
    };
    let mut p = plant(&TerrainSpec::Flat, &cfg);
    let steps = (secs / 0.006).round() as usize;
    for k in 0..steps {
        let phase = 2.0 * std::f64::consts::PI * 2.0 * k as f64 * 0.006;
        let mut t = [0.0; 12];
        for leg in 0..4 {
            let s = if leg == 0 || leg == 3 { 1.0 } else { -1.0 };
            t[3 * leg] = 0.25 * s * phase.sin();
            t[3 * leg + 1] = (0.4 * s * phase.cos()).max(0.0);
        }
        p.set_targets(Joints(t));
        p.advance(0.006);
    }
    p
}

/// The world points of the capsule ends of every body: (from, to) per body.
fn segment_ends(p: &Plant) -> Vec<(Point, Point)> {
    p.body_shapes()
        .iter()
        .zip(p.body_poses())
        .filter_map(|(shape, pose)| match shape.primitives[0] {
            Primitive::Capsule { from, to, .. } => Some((pose * from, pose * to)),
            _ => None,
        })
        .collect()
}

#[test]
fn thirteen_bodies_in_the_documented_order() {
    let p = trotting(0.0, 0.0);
    let shapes = p.body_shapes();
    assert_eq!(shapes.len(), 13);
    assert_eq!(p.body_poses().len(), 13);
    assert_eq!(shapes[0].part, BodyPart::Trunk);
    let names: Vec<&str> = shapes.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(&names[1..4], &["LF.femur", "LF.tibia", "LF.distal"]);
    assert_eq!(names[12], "RH.distal");
    let spec = RobotSpec::default();
    assert_eq!(
        shapes[0].primitives,
        vec![Primitive::Box {
            center: Point::origin(),
            size: Vector::from(spec.trunk_size)
        }]
    );
    // Each segment's capsule is as long as the model's segment.
    let lengths = [spec.femur_length, spec.tibia_length, spec.distal_length];
    for (i, (a, b)) in segment_ends(&p).iter().enumerate() {
        assert!(((b - a).norm() - lengths[i % 3]).abs() < 1e-12, "{i}");
    }
}

#[test]
fn poses_are_the_simulated_bodies_and_the_segments_join_at_the_joints() {
    for yaw in [0.0, 0.7] {
        let mut p = trotting(1.5, yaw);
        let poses = p.body_poses();
        let trunk = p.trunk_pose();
        assert_eq!(poses[0].translation, trunk.translation);
        // ODE's quaternion (the body poses) and its matrix (the trunk pose) agree.
        let q = poses[0].rotation.to_rotation_matrix();
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    (q[(i, j)] - trunk.rotation[(i, j)]).abs() < 1e-9,
                    "yaw {yaw}: R[{i}][{j}]"
                );
            }
        }
        assert!(poses.iter().all(|b| b
            .translation
            .vector
            .iter()
            .chain(b.rotation.coords.iter())
            .all(|x| x.is_finite())));
        let ends = segment_ends(&p);
        let feet = p.foot_positions();
        for leg in 0..4 {
            let [femur, tibia, distal] = [ends[3 * leg], ends[3 * leg + 1], ends[3 * leg + 2]];
            // Knee and ankle are hinges: the drawn segments meet there (ODE closes joints to
            // well under a millimetre).
            assert!(
                (femur.1 - tibia.0).norm() < 1e-3,
                "yaw {yaw} leg {leg}: knee"
            );
            assert!(
                (tibia.1 - distal.0).norm() < 1e-3,
                "yaw {yaw} leg {leg}: ankle"
            );
            // The foot sphere drawn is the collision sphere.
            let foot_shape = &p.body_shapes()[3 + 3 * leg].primitives[1];
            let Primitive::Sphere { center, radius } = *foot_shape else {
                panic!("the distal segment carries the foot sphere")
            };
            assert_eq!(radius, RobotSpec::default().foot_radius);
            let foot = poses[3 + 3 * leg] * center;
            assert!(
                (foot - feet[leg]).norm() < 1e-9,
                "yaw {yaw} leg {leg}: foot"
            );
        }
        // Hips: the femur starts at the trunk's hip point.
        let hip = poses[0] * Point::new(0.12, 0.11, -0.02);
        assert!((ends[0].0 - hip).norm() < 1e-3, "yaw {yaw}: LF hip");
        let obs = p.observe();
        assert_eq!(obs.position, Point::from(poses[0].translation.vector));
    }
}

#[test]
fn reading_the_poses_changes_nothing() {
    let mut a = trotting(0.5, 0.0);
    let mut b = trotting(0.5, 0.0);
    for _ in 0..100 {
        let _ = a.body_poses();
        let _ = a.body_shapes();
        a.advance(0.006);
        b.advance(0.006);
    }
    assert_eq!(a.body_poses(), b.body_poses());
    assert_eq!(a.observe(), b.observe());
}
