//! The rules every Oncilla plant follows, whatever its physics engine (ODE here, MuJoCo in
//! `physics-mujoco`): which plant settings are valid, where a start may lie, how the knee cable
//! follows its command, the gyro's noise, and when an episode ends. Kept in one place so that
//! the two engines cannot drift apart on anything but their physics.

use geometry::{Point, Rotation, Vector};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::model::RobotSpec;
use crate::plant::{FallReason, PlantConfig, Status};
use crate::terrain::Terrain;

/// Shortest physics step (s): 1/150 of the default; below it an episode's steps only cost time
/// (and a 1e-300 s step would never finish a single control step).
pub const MIN_DT: f64 = 1e-5;
/// Longest physics step (s): the explicit stability bound of the stiffest element (see
/// [`PlantConfig::dt`]) with margin.
pub const MAX_DT: f64 = 0.01;
/// How far (m) the start position must lie inside the terrain's box: the robot's footprint
/// (0.3 m long, 0.25 m wide) with room to take a step.
pub const START_MARGIN: f64 = 0.5;

/// The settings of `c` every engine reads (step, start pose, noise, episode ends); the error
/// names the setting and its range. An engine checks its own solver settings besides.
pub fn check_settings(c: &PlantConfig) -> Result<(), String> {
    if !(c.dt.is_finite() && (MIN_DT..=MAX_DT).contains(&c.dt)) {
        return Err(format!("dt = {} s must be in [{MIN_DT}, {MAX_DT}]", c.dt));
    }
    if !(c.gyro_noise.is_finite() && c.gyro_noise >= 0.0) {
        return Err(format!("gyro_noise = {} must be >= 0", c.gyro_noise));
    }
    if !(c.start_x.is_finite() && c.start_y.is_finite()) {
        return Err("start_x/start_y must be finite".into());
    }
    let turn = std::f64::consts::TAU;
    if !(-turn..=turn).contains(&c.start_yaw) {
        return Err(format!(
            "start_yaw = {} rad must be in [-2 pi, 2 pi]",
            c.start_yaw
        ));
    }
    if !(c.start_height.is_finite() && (0.0..=100.0).contains(&c.start_height)) {
        return Err(format!(
            "start_height = {} m must be in [0, 100]",
            c.start_height
        ));
    }
    if !(c.fall_tilt > 0.0 && c.fall_tilt <= std::f64::consts::PI) {
        return Err(format!(
            "fall_tilt = {} rad must be in (0, pi]",
            c.fall_tilt
        ));
    }
    if !(c.max_speed > 0.0 && c.max_angular_speed > 0.0) {
        return Err("max_speed and max_angular_speed must be > 0".into());
    }
    Ok(())
}

/// The start position of `c` must be on `terrain`, with room for the robot.
pub fn check_start(c: &PlantConfig, terrain: &Terrain) -> Result<(), String> {
    let extent = terrain.extent();
    if extent.contains(c.start_x, c.start_y, START_MARGIN) {
        return Ok(());
    }
    Err(format!(
        "the start (start_x = {} m, start_y = {} m) is off this terrain's ground, which spans {extent}; start at least {START_MARGIN} m inside it",
        c.start_x, c.start_y
    ))
}

/// The knee cable's end point after a physics step of `dt` s: wound from `cable` towards the
/// commanded flexion `command` (0 extended .. 1 full) at the servo's `knee_speed`.
pub fn cable_after_step(spec: &RobotSpec, cable: f64, command: f64, dt: f64) -> f64 {
    let goal = spec.knee_angle(command);
    let step = spec.knee_speed * dt;
    cable + (goal - cable).clamp(-step, step)
}

/// What the gyro reads of the trunk's body-frame rate `w_body`: the rate plus white noise of
/// standard deviation `noise` (rad/s) per axis, drawn from `rng` (no draw without noise).
pub fn gyro_reading(w_body: Vector, noise: f64, rng: &mut ChaCha8Rng) -> Vector {
    let mut gyro = w_body;
    if noise > 0.0 {
        for g in gyro.iter_mut() {
            *g += noise * gaussian(rng);
        }
    }
    gyro
}

/// One standard normal draw (Box-Muller).
fn gaussian(r: &mut ChaCha8Rng) -> f64 {
    // u1 in (0, 1] so the log is finite.
    let u1: f64 = 1.0 - r.gen::<f64>();
    let u2: f64 = r.gen();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// What a plant measured after a physics step, for [`episode_end`].
#[derive(Clone, Copy, Debug)]
pub struct AfterStep {
    /// Every body's position and velocity is finite (and the engine reported no numerical
    /// failure).
    pub finite: bool,
    /// The largest linear speed of any body (m/s).
    pub max_speed: f64,
    /// The largest angular speed of any body (rad/s).
    pub max_angular_speed: f64,
    /// The trunk's position.
    pub trunk_position: Point,
    /// The trunk's orientation.
    pub trunk_rotation: Rotation,
    /// The trunk touches the ground.
    pub trunk_touch: bool,
    /// The trunk is held on a prescribed trajectory (the in-air probe): it cannot tip over.
    pub held: bool,
}

/// How an episode stands after a step: fallen (the first rule broken, in this order: a
/// non-finite state, an explosion, leaving the terrain, falling through it, the trunk on the
/// ground, tilting past `fall_tilt` from the terrain's normal), finished (past the finish
/// line), or `None`: still running.
pub fn episode_end(s: &AfterStep, terrain: &Terrain, cfg: &PlantConfig) -> Option<Status> {
    let fallen = |reason| Some(Status::Fallen(reason));
    if !s.finite {
        return fallen(FallReason::NonFiniteState);
    }
    if s.max_speed > cfg.max_speed {
        return fallen(FallReason::Exploded(s.max_speed));
    }
    if s.max_angular_speed > cfg.max_angular_speed {
        return fallen(FallReason::Exploded(s.max_angular_speed));
    }
    let p = s.trunk_position;
    if !terrain.extent().contains(p.x, p.y, 0.0) {
        return fallen(FallReason::LeftTerrain { x: p.x, y: p.y });
    }
    if p.z < terrain.height_at(p.x, p.y) - 0.5 {
        return fallen(FallReason::FellThroughGround);
    }
    if s.trunk_touch {
        return fallen(FallReason::TrunkContact);
    }
    let up = s.trunk_rotation.matrix().column(2).into_owned();
    let tilt = up
        .dot(&terrain.reference_normal(p.x))
        .clamp(-1.0, 1.0)
        .acos();
    if tilt > cfg.fall_tilt && !s.held {
        return fallen(FallReason::Tilt(tilt));
    }
    match terrain.finish_line() {
        Some(f) if p.x >= f => Some(Status::Finished),
        _ => None,
    }
}
