//! The flow estimator against known answers: synthetic sub-pixel shifts,
//! forward motion over flat ground, pure yaw, and geometric ground truth
//! along a walk over a height map.

mod common;

use common::*;
use vision::demo::{demo_height_grid, plant_like_height_grid, WalkingPath};
use vision::geometry::{HeightGrid, Plane, Pose, Rotation, Vector};
use vision::sensor::Parts;
use vision::{Camera, CameraSpec, DenseFlow, FlowParams, Image, Texture, TextureSpec};

/// A 64x48 view of the texture at 1 cm per pixel, content shifted by
/// (dx, dy) pixels (so the true flow is exactly (dx, dy) everywhere).
fn shifted(tex: &Texture, dx: f64, dy: f64) -> Image {
    let s = 0.01;
    Image::from_fn(64, 48, |x, y| {
        tex.albedo(
            (x as f64 + 0.5 - dx) * s + 3.0,
            (y as f64 + 0.5 - dy) * s - 1.0,
            s,
        )
    })
}

/// Worst interior-mean error (px) and worst part-mean error (relative to
/// its tolerance) over a set of known shifts.
fn shift_errors(params: FlowParams) -> (f64, f64) {
    let tex = Texture::new(TextureSpec {
        seed: 11,
        ..TextureSpec::default()
    })
    .unwrap();
    let parts = Parts::new(4, 64, 48).unwrap();
    let mut flow = DenseFlow::new(64, 48, params).unwrap();
    let a = shifted(&tex, 0.0, 0.0);
    let mut worst_interior = 0.0f64;
    let mut worst_part = 0.0f64;
    for &(dx, dy) in &[
        (0.25, 0.0),
        (0.0, -0.6),
        (1.3, 0.7),
        (-2.4, 1.9),
        (3.5, -2.75),
        (-0.1, -0.05),
    ] {
        let b = shifted(&tex, dx, dy);
        let f = flow.compute(&a, &b).unwrap();
        // Interior mean (5-pixel margin: content entering at the border has
        // no match in the first frame).
        let (mut su, mut sv, mut n) = (0.0, 0.0, 0.0);
        for y in 5..43 {
            for x in 5..59 {
                su += f64::from(f.u[y * 64 + x]);
                sv += f64::from(f.v[y * 64 + x]);
                n += 1.0;
            }
        }
        let err = ((su / n - dx).powi(2) + (sv / n - dy).powi(2)).sqrt();
        worst_interior = worst_interior.max(err);
        // Whole-part means include the border band, where part of the
        // content is new: allow 5% of the shift on top of 0.02 px.
        let m = part_means(&parts, f);
        let mag = (dx * dx + dy * dy).sqrt();
        for k in 0..4 {
            let e = ((m[2 * k] - dx).powi(2) + (m[2 * k + 1] - dy).powi(2)).sqrt();
            worst_part = worst_part.max(e / (0.02 + 0.05 * mag));
        }
        println!("shift ({dx:+.2}, {dy:+.2}): interior mean error {err:.4} px; part means {m:.3?}");
    }
    println!("worst interior error {worst_interior:.4} px, worst part-mean error {worst_part:.3} of its tolerance");
    (worst_interior, worst_part)
}

/// [`shift_errors`] of `params` below `interior` px and `part` of the part-mean tolerance.
fn assert_shift_errors_below(params: FlowParams, interior: f64, part: f64) {
    let (worst_interior, worst_part) = shift_errors(params);
    assert!(
        worst_interior < interior,
        "interior mean error {worst_interior} px"
    );
    assert!(
        worst_part < part,
        "part-mean error {worst_part} of tolerance (0.02 px + 5% of the shift)"
    );
}

#[test]
fn full_resolution_solve_recovers_shifts_to_sub_pixel_accuracy() {
    // The full-resolution configuration: level 0 needs the pre-smoothing.
    assert_shift_errors_below(
        FlowParams {
            finest_level: 0,
            presmooth_sigma: 1.0,
            ..FlowParams::default()
        },
        0.03,
        1.0,
    );
}

#[test]
fn half_resolution_solve_stays_sub_pixel() {
    assert_shift_errors_below(
        FlowParams {
            finest_level: 1,
            ..FlowParams::default()
        },
        0.06,
        1.6,
    );
}

fn setup() -> (Camera, Texture, Parts) {
    let cam = Camera::new(CameraSpec::default()).unwrap();
    let tex = Texture::new(TextureSpec {
        seed: 5,
        ..TextureSpec::default()
    })
    .unwrap();
    let parts = Parts::new(4, cam.width(), cam.height()).unwrap();
    (cam, tex, parts)
}

/// The part means of the flow measured between renders at poses `a` and `b`, and of the
/// geometric truth between them (both printed, for a failing run's log).
fn measured_and_true(
    cam: &Camera,
    tex: &Texture,
    parts: &Parts,
    surface: &dyn vision::Surface,
    a: &Pose,
    b: &Pose,
) -> (Vec<f64>, Vec<f64>) {
    let mut flow = DenseFlow::new(cam.width(), cam.height(), cam.spec().flow.clone()).unwrap();
    let ia = cam.render(surface, tex, a).unwrap();
    let ib = cam.render(surface, tex, b).unwrap();
    let m = part_means(parts, flow.compute(&ia, &ib).unwrap());
    let t = part_means(parts, &true_flow(cam, surface, a, b));
    println!("measured {m:.4?}\ntruth    {t:.4?}");
    (m, t)
}

/// [`measured_and_true`] for one frame over flat ground, from the trunk standing at the
/// origin (pose `a`) to the pose `motion` makes of the camera and `a`; with the camera.
fn one_frame_over_flat_ground(
    motion: impl FnOnce(&Camera, &Pose) -> Pose,
) -> (Camera, Vec<f64>, Vec<f64>) {
    let (cam, tex, parts) = setup();
    let a = Pose::translation(0.0, 0.0, 0.17);
    let b = motion(&cam, &a);
    let (m, t) = measured_and_true(&cam, &tex, &parts, &Plane::default(), &a, &b);
    (cam, m, t)
}

/// Every measured value within 0.03 px plus `relative` of the true one.
fn assert_near_truth(m: &[f64], t: &[f64], relative: f64) {
    for (i, (mi, ti)) in m.iter().zip(t).enumerate() {
        assert!(
            (mi - ti).abs() < 0.03 + relative * ti.abs(),
            "value {i}: measured {mi} vs true {ti}"
        );
    }
}

#[test]
fn forward_motion_over_flat_ground_expands_downward_and_outward() {
    // One frame at 0.35 m/s and 50 Hz.
    let (_, m, t) = one_frame_over_flat_ground(|_, _| Pose::translation(0.007, 0.0, 0.17));
    // Parts: 0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right.
    for k in 0..4 {
        assert!(m[2 * k + 1] > 0.0, "part {k} flows down");
    }
    assert!(m[0] < 0.0 && m[4] < 0.0, "left parts flow left");
    assert!(m[2] > 0.0 && m[6] > 0.0, "right parts flow right");
    assert!(
        m[5] > 2.0 * m[1] && m[7] > 2.0 * m[3],
        "lower parts (nearer ground) flow faster"
    );
    assert_near_truth(&m, &t, 0.1);
}

#[test]
fn yaw_about_the_camera_gives_uniform_horizontal_flow() {
    let angle = 0.012; // rad per frame: 0.6 rad/s at 50 Hz
    let (cam, m, t) = one_frame_over_flat_ground(|cam, a| {
        let up = cam.orientation(a) * Vector::z_axis();
        rotate_about_camera(cam, a, &Rotation::from_axis_angle(&up, angle))
    });
    let us: Vec<f64> = (0..4).map(|k| m[2 * k]).collect();
    let mean_u = us.iter().sum::<f64>() / 4.0;
    // Turning left moves the scene to the right in the image, by ~f * angle.
    assert!(mean_u > 0.6 * cam.focal_px() * angle, "mean u {mean_u}");
    for k in 0..4 {
        assert!(
            (us[k] - mean_u).abs() < 0.05 * mean_u,
            "part {k}: u {} vs mean {mean_u}",
            us[k]
        );
        assert!(
            m[2 * k + 1].abs() < 0.1 * mean_u,
            "part {k}: v {} should be ~0",
            m[2 * k + 1]
        );
    }
    assert_near_truth(&m, &t, 0.05);
}

#[test]
fn trunk_yaw_gives_same_signed_horizontal_flow_everywhere() {
    let (_, m, t) = one_frame_over_flat_ground(|cam, a| {
        rotate_about_camera(
            cam,
            a,
            &Rotation::from_axis_angle(&Vector::z_axis(), -0.012),
        )
    });
    for k in 0..4 {
        assert!(
            m[2 * k] < -0.3,
            "turning right moves the scene left (part {k})"
        );
        // The camera is pitched, so a trunk yaw also rolls the image a little.
        assert!(m[2 * k + 1].abs() < 0.4 * m[2 * k].abs());
    }
    assert_near_truth(&m, &t, 0.05);
}

#[test]
fn walking_over_a_height_map_tracks_geometric_truth() {
    walk_tracks_truth(&demo_height_grid(0.06, 2).unwrap());
}

/// The plant's kind of grid (border at 0): rendered by rasterizing its triangles.
#[test]
fn walking_over_a_rasterized_height_map_tracks_geometric_truth() {
    let grid = plant_like_height_grid(0.06, 2).unwrap();
    assert!(grid.has_flat_border());
    walk_tracks_truth(&grid);
}

fn walk_tracks_truth(grid: &HeightGrid) {
    let (cam, tex, parts) = setup();
    let path = WalkingPath::default();
    let dt = cam.spec().period();
    let mut flow = DenseFlow::new(cam.width(), cam.height(), cam.spec().flow.clone()).unwrap();
    let (mut ms, mut ts) = (vec![Vec::new(); 8], vec![Vec::new(); 8]);
    let mut prev = cam.render(grid, &tex, &path.pose(0.0)).unwrap();
    for i in 1..=50 {
        let (a, b) = (path.pose((i - 1) as f64 * dt), path.pose(i as f64 * dt));
        let img = cam.render(grid, &tex, &b).unwrap();
        let m = part_means(&parts, flow.compute(&prev, &img).unwrap());
        let t = part_means(&parts, &true_flow(&cam, grid, &a, &b));
        for c in 0..8 {
            ms[c].push(m[c]);
            ts[c].push(t[c]);
        }
        prev = img;
    }
    for c in 0..8 {
        let r = correlation(&ms[c], &ts[c]);
        let rms = (ms[c]
            .iter()
            .zip(&ts[c])
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            / 50.0)
            .sqrt();
        let sd = (ts[c].iter().map(|b| b * b).sum::<f64>() / 50.0).sqrt();
        println!(
            "part {} {}: correlation with truth {r:.4}, rms error {rms:.4} px (rms value {sd:.3})",
            c / 2,
            ["x", "y"][c % 2]
        );
        assert!(r > 0.97, "component {c}: correlation {r}");
        assert!(rms < 0.1, "component {c}: rms error {rms}");
    }
}
