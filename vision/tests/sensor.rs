//! The sensor as the plant uses it: output layout, first frame, noise,
//! determinism, K = 1 / 4 / 9, spec parsing, bad input.

use vision::demo::{demo_height_grid, WalkingPath};
use vision::geometry::nalgebra::Matrix3;
use vision::geometry::{Plane, Pose, Rotation};
use vision::{CameraSpec, FlowSensor, Image, Texture, TextureSpec, VisionError};

fn run(spec: CameraSpec, seed: u64, frames: usize) -> Vec<Vec<f64>> {
    let grid = demo_height_grid(0.05, 1).unwrap();
    let tex = Texture::new(TextureSpec::default()).unwrap();
    let path = WalkingPath::default();
    let mut s = FlowSensor::new(spec, seed).unwrap();
    (0..frames)
        .map(|i| {
            s.sample(&grid, &tex, &path.pose(i as f64 * s.period()))
                .unwrap()
                .to_vec()
        })
        .collect()
}

#[test]
fn first_frame_is_zero_and_length_is_2k() {
    for k in [1u32, 4, 9] {
        let out = run(
            CameraSpec {
                parts: k,
                ..CameraSpec::default()
            },
            0,
            3,
        );
        assert!(out.iter().all(|v| v.len() == 2 * k as usize));
        assert!(out[0].iter().all(|&v| v == 0.0));
        assert!(out[1].iter().any(|&v| v != 0.0));
    }
}

#[test]
fn noise_has_the_stated_std_and_is_seeded() {
    let clean = run(CameraSpec::default(), 0, 41);
    let spec = CameraSpec {
        flow_noise_std: 0.2,
        ..CameraSpec::default()
    };
    let noisy = run(spec.clone(), 7, 41);
    assert_eq!(noisy, run(spec.clone(), 7, 41), "same seed, same values");
    assert_ne!(noisy, run(spec, 8, 41), "another seed, other noise");
    assert!(
        noisy[0].iter().all(|&v| v == 0.0),
        "no noise on the first frame"
    );
    let d: Vec<f64> = noisy[1..]
        .iter()
        .flatten()
        .zip(clean[1..].iter().flatten())
        .map(|(a, b)| a - b)
        .collect();
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    let sd = (d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    println!("noise over {n} values: mean {mean:.4}, sd {sd:.4} (spec 0.2)");
    assert!(
        mean.abs() < 0.04 && (sd - 0.2).abs() < 0.03,
        "mean {mean}, sd {sd}"
    );
}

#[test]
fn nine_parts_are_row_major_from_the_top_left() {
    let tex = Texture::new(TextureSpec::default()).unwrap();
    let g = Plane::default();
    let mut s = FlowSensor::new(
        CameraSpec {
            parts: 9,
            ..CameraSpec::default()
        },
        0,
    )
    .unwrap();
    s.sample(&g, &tex, &Pose::translation(0.0, 0.0, 0.17))
        .unwrap();
    let v = s
        .sample(&g, &tex, &Pose::translation(0.007, 0.0, 0.17))
        .unwrap()
        .to_vec();
    let (x, y) = (
        |r: usize, c: usize| v[2 * (3 * r + c)],
        |r: usize, c: usize| v[2 * (3 * r + c) + 1],
    );
    for r in 0..3 {
        assert!(
            x(r, 0) < -0.02 && x(r, 2) > 0.02,
            "row {r}: left flows left, right flows right"
        );
        assert!(
            x(r, 1).abs() < 0.3 * x(r, 2),
            "row {r}: the middle column barely moves sideways"
        );
    }
    for c in 0..3 {
        assert!(
            0.0 < y(0, c) && y(0, c) < y(1, c) && y(1, c) < y(2, c),
            "column {c}: faster towards the bottom"
        );
    }
}

#[test]
fn reset_forgets_the_previous_frame() {
    let tex = Texture::new(TextureSpec::default()).unwrap();
    let g = Plane::default();
    let mut s = FlowSensor::new(CameraSpec::default(), 0).unwrap();
    s.sample(&g, &tex, &Pose::translation(0.0, 0.0, 0.17))
        .unwrap();
    s.reset(0);
    assert!(s.last_image().is_none() && s.last_flow().is_none());
    let v = s
        .sample(&g, &tex, &Pose::translation(0.5, 0.0, 0.17))
        .unwrap();
    assert!(v.iter().all(|&x| x == 0.0));
}

#[test]
fn bad_input_is_reported() {
    let mut s = FlowSensor::new(CameraSpec::default(), 0).unwrap();
    let e = s.push_image(&Image::new(32, 24)).unwrap_err();
    assert!(matches!(e, VisionError::SizeMismatch { .. }), "{e}");
    let tex = Texture::new(TextureSpec::default()).unwrap();
    let grid = demo_height_grid(0.06, 1).unwrap();
    // Trunk sunk into the height map: camera centre below the local ground.
    let e = s
        .sample(&grid, &tex, &Pose::translation(1.0, 0.0, -0.05))
        .unwrap_err();
    assert!(matches!(e, VisionError::CameraBelowTerrain { .. }), "{e}");
    let mut bad = Pose::translation(0.0, 0.0, 0.2);
    bad.rotation = Rotation::from_matrix_unchecked(Matrix3::new(
        1.0,
        0.0,
        0.0,
        0.0,
        f64::NAN,
        0.0,
        0.0,
        0.0,
        1.0,
    ));
    assert!(matches!(
        s.sample(&grid, &tex, &bad),
        Err(VisionError::InvalidPose { .. })
    ));
    for (w, h) in [(0, 48), (64, 0), (5000, 48), (64, 100_000)] {
        let e = FlowSensor::new(
            CameraSpec {
                width: w,
                height: h,
                ..CameraSpec::default()
            },
            0,
        )
        .unwrap_err();
        assert!(matches!(e, VisionError::InvalidResolution { .. }), "{e}");
        assert!(
            e.to_string().contains("64x48"),
            "the message gives the default: {e}"
        );
    }
}

#[test]
fn spec_parses_partial_json_and_rejects_unknown_fields() {
    let s: CameraSpec = serde_json::from_str(r#"{"parts": 9, "flow": {"iterations": 5}}"#).unwrap();
    assert_eq!(s.parts, 9);
    assert_eq!(s.width, 64);
    assert_eq!(s.flow.iterations, 5);
    assert_eq!(s.flow.levels, 3);
    assert!(serde_json::from_str::<CameraSpec>(r#"{"part": 9}"#).is_err());
    let back: CameraSpec =
        serde_json::from_str(&serde_json::to_string(&CameraSpec::default()).unwrap()).unwrap();
    assert_eq!(back, CameraSpec::default());
}
