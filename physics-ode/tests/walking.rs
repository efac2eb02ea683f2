//! The paper's open-loop gait (controller crate, feedback off) walks this model.

mod common;

use common::*;
use physics_ode::{run_episode, Status, TerrainSpec};

#[test]
fn open_loop_cpg_walks_30_s_on_flat_ground() {
    let mut p = plant_on(&TerrainSpec::Flat);
    let s = run_episode(&mut p, 30.0, CONTROL_DT, open_loop(), |_| {});
    assert_eq!(s.status, Status::Running, "{s:?}");
    assert!(s.duration > 29.9);
    assert!(s.speed >= 0.30, "speed {} m/s", s.speed);
    assert!(
        s.travel_heading.abs() < 10f64.to_radians(),
        "travel heading {} deg",
        s.travel_heading.to_degrees()
    );
    assert!(
        s.final_yaw.abs() < 10f64.to_radians(),
        "final yaw {} deg",
        s.final_yaw.to_degrees()
    );
    assert!(
        s.mean_abs_pitch < 5f64.to_radians() && s.mean_abs_roll < 5f64.to_radians(),
        "{s:?}"
    );
}

#[test]
fn open_loop_cpg_crosses_a_gentle_slope_to_the_finish_line() {
    let mut p = plant_on(&TerrainSpec::slope_training(0.2));
    let s = run_episode(&mut p, 30.0, CONTROL_DT, open_loop(), |_| {});
    assert_eq!(s.status, Status::Finished, "{s:?}");
    assert!(s.distance >= 3.9);
}

#[test]
fn trajectory_csv_has_a_row_per_control_step() {
    let mut p = plant_on(&TerrainSpec::heightmap(0.04, 2));
    let mut w = physics_ode::TrajectoryWriter::new(Vec::new()).unwrap();
    run_episode(&mut p, 0.6, CONTROL_DT, open_loop(), |o| {
        w.write(o).unwrap()
    });
    let text = String::from_utf8(w.finish().unwrap()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let cols = lines[0].split(',').count();
    assert_eq!(cols, 13 + 24 + 8);
    assert!(lines[0].starts_with("time,x,y,z,roll,pitch,yaw"));
    assert!(lines.len() >= 101, "{} rows", lines.len() - 1);
    assert!(lines[1..].iter().all(|l| l.split(',').count() == cols));
}
