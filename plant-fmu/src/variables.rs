//! The plant FMU's variable table: inputs (the 12 joint targets under the controller's output
//! names), outputs (the controller's sensor inputs under its input names, then the trunk, the
//! feet, the distance and the episode status) and parameters (world, start, physics, sensors).
//! Each row reads and writes its value in the model ([`EngineModel`]), and every input and parameter
//! declares its range (`min`/`max`), which the setters enforce: the ranges are what the plant
//! can simulate, and the ones that depend on other parameters (the start on the chosen
//! terrain) are checked when the plant is built, at `fmi2ExitInitializationMode`.

use crate::model::{Engine, EngineModel, Ode};
use crate::plant_api::{FALL_REASONS, STATUS_CODES};
use controller::{joint_targets, InputSet, Leg};
use fmi_export::{field, Access, Causality};
use physics_ode::{plant::MAX_DT, plant::MIN_DT, plant::START_MARGIN, FLAT_HALF_EXTENT};
use std::f64::consts::TAU;

/// One row of the plant's table (of the plant in `E`'s engine).
pub type Variable<E = Ode> = fmi_export::Variable<EngineModel<E>>;

type A<E> = Access<EngineModel<E>>;

/// What a variable means to a master that looks variables up by role.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Joint target `i` (leg-major, hip/knee/abduction), an input.
    Target(usize),
    /// Sensor `i` of the controller's 11 gyro and flow inputs (gyro x/y/z, then flow), an output
    /// (the contacts and forces are [`Role::Contact`] and [`Role::Force`]).
    Sensor(usize),
    /// Trunk position axis `i` (x, y, z).
    Position(usize),
    /// Trunk roll, pitch, yaw (`i`).
    Rpy(usize),
    /// Trunk velocity axis `i`.
    Velocity(usize),
    /// Measured joint `i` (leg-major, hip/knee/abduction).
    Joint(usize),
    /// Foot contact of leg `i`.
    Contact(usize),
    /// Foot force of leg `i`.
    Force(usize),
    /// Distance travelled.
    Distance,
    /// The physics' own time.
    PhysicsTime,
    /// Episode status code.
    Status,
    /// Fall reason code.
    FallReason,
    /// A parameter.
    Parameter,
}

/// Units used by the variables, with their SI base-unit exponents (for `UnitDefinitions`).
pub const UNITS: [(&str, &[(&str, i32)]); 7] = [
    ("m", &[("m", 1)]),
    ("rad", &[("rad", 1)]),
    ("rad/s", &[("rad", 1), ("s", -1)]),
    ("m/s", &[("m", 1), ("s", -1)]),
    ("N", &[("kg", 1), ("m", 1), ("s", -2)]),
    ("s", &[("s", 1)]),
    ("Hz", &[("s", -1)]),
];

/// A Real output read by `get`.
fn output<E: Engine>(get: fn(&EngineModel<E>, usize) -> f64) -> A<E> {
    Access::Real { get, set: None }
}

/// The rows: inputs, outputs, parameters.
pub(crate) fn table<E: Engine>() -> Vec<Variable<E>> {
    let mut t = Vec::new();
    targets(&mut t);
    sensors(&mut t);
    observations(&mut t);
    world_parameters(&mut t);
    simulation_parameters(&mut t);
    t
}

/// The range a joint target may be set in: a full turn either way for the hip and abduction
/// angles (rad), +-10 for the knee's flexion command (1 is full flexion). Values inside it but
/// past the joint's own range are clamped to that range, as a servo stops at its limit (a
/// controller may command past a stop); values outside it are refused, as a master's bug.
pub const TARGET_RANGES: [(f64, f64); 3] = [(-TAU, TAU), (-10.0, 10.0), (-TAU, TAU)];

fn targets<E: Engine>(t: &mut Vec<Variable<E>>) {
    let access = Access::Real {
        get: |m: &EngineModel<E>, i| m.targets[i],
        set: Some(|m, i, v| m.targets[i] = v),
    };
    for (i, name, unit, what) in joint_targets() {
        let description = format!("{what} (held over each step; clamped to the joint's range)");
        let (lo, hi) = TARGET_RANGES[i % 3];
        let row = Variable::new(
            Causality::Input,
            (name, unit, description),
            (access, i, Role::Target(i)),
        );
        t.push(row.within(lo, hi));
    }
}

fn sensors<E: Engine>(t: &mut Vec<Variable<E>>) {
    let gyro = output(|m, i| m.outputs().gyro[i]);
    let flow = output(|m, i| m.outputs().flow[i]);
    for (i, name) in InputSet::BOTH4.names().into_iter().enumerate() {
        let (access, index, unit, description) = if i < 3 {
            let axis = ["x", "y", "z"][i];
            (gyro, i, Some("rad/s"), format!("gyro: trunk angular rate about its {axis} axis (x forward, y left, z up), with the configured noise"))
        } else {
            let part = (i - 3) / 2 + 1;
            let axis = if (i - 3) % 2 == 0 {
                "x (right)"
            } else {
                "y (down)"
            };
            (flow, i - 3, None, format!("optical flow of image part {part}, {axis}, pixels per frame, held between camera frames (0 without a camera)"))
        };
        out(t, name, unit, description, (access, index, Role::Sensor(i)));
    }
}

/// An output row.
fn out<E: Engine>(
    t: &mut Vec<Variable<E>>,
    name: String,
    unit: Option<&'static str>,
    description: String,
    reach: (A<E>, usize, Role),
) {
    t.push(Variable::new(
        Causality::Output,
        (name, unit, description),
        reach,
    ));
}

fn observations<E: Engine>(t: &mut Vec<Variable<E>>) {
    trunk_outputs(t);
    leg_outputs(t);
    episode_outputs(t);
}

fn trunk_outputs<E: Engine>(t: &mut Vec<Variable<E>>) {
    let position = output(|m, i| m.outputs().position[i]);
    let velocity = output(|m, i| m.outputs().velocity[i]);
    let rpy = output(|m, i| m.outputs().rpy[i]);
    for (i, axis) in ["x", "y", "z"].into_iter().enumerate() {
        out(
            t,
            format!("trunk.{axis}"),
            Some("m"),
            format!("trunk centre {axis} (world; the robot starts heading +x, z up)"),
            (position, i, Role::Position(i)),
        );
    }
    let angles = ["roll (left side up)", "pitch (nose down)", "yaw"];
    for (i, axis) in ["roll", "pitch", "yaw"].into_iter().enumerate() {
        out(
            t,
            format!("trunk.{axis}"),
            Some("rad"),
            format!("trunk {}, Z-Y-X Euler angles", angles[i]),
            (rpy, i, Role::Rpy(i)),
        );
    }
    for (i, axis) in ["vx", "vy", "vz"].into_iter().enumerate() {
        out(
            t,
            format!("trunk.{axis}"),
            Some("m/s"),
            format!("trunk velocity along world {}", &axis[1..]),
            (velocity, i, Role::Velocity(i)),
        );
    }
}

fn leg_outputs<E: Engine>(t: &mut Vec<Variable<E>>) {
    let joint = output(|m, i| m.outputs().joints[i]);
    for (i, name, unit, _) in joint_targets() {
        let description = format!("{name} joint as measured, in its target's convention");
        out(
            t,
            format!("measured.{name}"),
            unit,
            description,
            (joint, i, Role::Joint(i)),
        );
    }
    let contact = Access::Boolean {
        get: |m: &EngineModel<E>, i| m.outputs().contacts[i],
        set: None,
    };
    let force = output(|m, i| m.outputs().foot_forces[i]);
    for leg in Leg::ALL {
        let i = leg.index();
        out(
            t,
            format!("{}.contact", leg.name()),
            None,
            format!(
                "{} foot touched the ground during the last physics step",
                leg.name()
            ),
            (contact, i, Role::Contact(i)),
        );
        out(
            t,
            format!("{}.force", leg.name()),
            Some("N"),
            format!(
                "{} foot vertical ground reaction during the last physics step",
                leg.name()
            ),
            (force, i, Role::Force(i)),
        );
    }
}

fn episode_outputs<E: Engine>(t: &mut Vec<Variable<E>>) {
    out(
        t,
        "distance".into(),
        Some("m"),
        "forward distance travelled in x since the start".into(),
        (output(|m, _| m.outputs().distance), 0, Role::Distance),
    );
    out(
        t,
        "physics.time".into(),
        Some("s"),
        "simulated time of the physics: physics steps x physics.dt (each step rounded to whole physics steps); it stops when the episode ends".into(),
        (output(|m, _| m.outputs().physics_time), 0, Role::PhysicsTime),
    );
    let codes: [Code<E>; 2] = [
        (
            "status",
            "episode status",
            &STATUS_CODES,
            |m, _| m.outputs().status,
            Role::Status,
        ),
        (
            "fall_reason",
            "why the episode ended early",
            &FALL_REASONS,
            |m, _| m.outputs().fall_reason,
            Role::FallReason,
        ),
    ];
    for (name, what, list, get, role) in codes {
        let listed: Vec<String> = list
            .iter()
            .enumerate()
            .map(|(k, s)| format!("{k} {s}"))
            .collect();
        let access = Access::Integer {
            get,
            set: None,
            range: None,
        };
        out(
            t,
            name.into(),
            None,
            format!("{what}: {}", listed.join(", ")),
            (access, 0, role),
        );
    }
}

fn parameter<E: Engine>(
    t: &mut Vec<Variable<E>>,
    (name, unit, description, access, index, bounds): Row<E>,
) {
    let row = Variable::new(
        Causality::Parameter,
        (name, unit, description),
        (access, index, Role::Parameter),
    );
    t.push(match bounds {
        Some((lo, hi)) => row.within(lo, hi),
        None => row,
    });
}

/// A parameter row: name, unit, description, accessors, index, and for a Real its range
/// (Integers carry theirs in the accessors; Booleans have none).
type Row<E> = (
    &'static str,
    Option<&'static str>,
    &'static str,
    A<E>,
    usize,
    Option<(f64, f64)>,
);

/// An integer code output: name, what it is, the codes' names, accessor, role.
type Code<E> = (
    &'static str,
    &'static str,
    &'static [&'static str],
    fn(&EngineModel<E>, usize) -> i32,
    Role,
);

/// How far from the origin a start may be on any terrain: inside the flat world's ground
/// (slopes and height maps are smaller; the plant checks the chosen one's).
const START_XY: (f64, f64) = (
    -FLAT_HALF_EXTENT + START_MARGIN,
    FLAT_HALF_EXTENT - START_MARGIN,
);
/// The full range of a 32-bit seed half.
const SEED: (i32, i32) = (i32::MIN, i32::MAX);

fn world_parameters<E: Engine>(t: &mut Vec<Variable<E>>) {
    let rows: [Row<E>; 16] = [
        ("terrain.kind", None, "the world: 0 flat, 1 slope (flat run-up, descending slope, flat run-out, finish line), 2 height map (10 cm grid of random heights)", field!(Integer, params.terrain_kind, 0, 2), 0, None),
        ("terrain.slope.angle", Some("rad"), "slope angle, > 0 going down in +x", field!(Real, params.slope[]), 0, Some((-1.0, 1.0))),
        ("terrain.slope.run_up", Some("m"), "x where the slope starts (the robot starts at x = start.x)", field!(Real, params.slope[]), 1, Some((0.3, 50.0))),
        ("terrain.slope.length", Some("m"), "horizontal length of the slope", field!(Real, params.slope[]), 2, Some((0.1, 40.0))),
        ("terrain.slope.finish", Some("m"), "x of the finish line (status becomes finished there)", field!(Real, params.slope[]), 3, Some((0.01, 95.0))),
        ("terrain.heightmap.h_max", Some("m"), "largest height of the random grid (paper: 0.04-0.06)", field!(Real, params.heightmap[]), 0, Some((0.0, 0.3))),
        ("terrain.heightmap.length", Some("m"), "extent of the grid in x, from x_start", field!(Real, params.heightmap[]), 1, Some((0.5, 100.0))),
        ("terrain.heightmap.width", Some("m"), "extent of the grid in y, centred on y = 0", field!(Real, params.heightmap[]), 2, Some((0.5, 20.0))),
        ("terrain.heightmap.x_start", Some("m"), "x where the grid starts (<= 0, behind the robot)", field!(Real, params.heightmap[]), 3, Some((-45.0, 0.0))),
        ("terrain.heightmap.flat_until", Some("m"), "grid nodes with x below this stay at 0 (flat start zone)", field!(Real, params.heightmap[]), 4, Some((-100.0, 100.0))),
        ("terrain.heightmap.finish", Some("m"), "x of a finish line; 0 = none", field!(Real, params.heightmap[]), 5, Some((0.0, 100.0))),
        ("terrain.heightmap.seed", None, "seed of the random heights, low 32 bits (as a signed Integer)", field!(Integer, params.heightmap_seed[], SEED.0, SEED.1), 0, None),
        ("terrain.heightmap.seed_high", None, "seed of the random heights, high 32 bits (FMI 2.0 Integers are 32-bit)", field!(Integer, params.heightmap_seed[], SEED.0, SEED.1), 1, None),
        ("start.x", Some("m"), "start position of the trunk centre in x; at least 0.5 m inside the chosen terrain's ground (flat: +-1000 m; slope: from -3 m to 3 m past its end or finish; height map: the grid with its 50 m flat skirt), checked at fmi2ExitInitializationMode", field!(Real, params.start[]), 0, Some(START_XY)),
        ("start.y", Some("m"), "start position in y, inside the terrain's ground like start.x (slopes are 6 m wide)", field!(Real, params.start[]), 1, Some(START_XY)),
        ("start.yaw", Some("rad"), "start heading about +z", field!(Real, params.start[]), 2, Some((-TAU, TAU))),
    ];
    for row in rows {
        parameter(t, row);
    }
}

fn simulation_parameters<E: Engine>(t: &mut Vec<Variable<E>>) {
    let rows: [Row<E>; 10] = [
        ("start.height", Some("m"), "extra height above the standing pose at the start", field!(Real, params.start[]), 3, Some((0.0, 100.0))),
        ("physics.dt", Some("s"), "physics step; each communication step is rounded to whole physics steps", field!(Real, params.dt), 0, Some((MIN_DT, MAX_DT))),
        ("physics.iterations", None, "QuickStep (PGS) iterations per physics step", field!(Integer, params.iterations, 1, 1000), 0, None),
        ("physics.seed", None, "seed of the solver's row shuffle, the sensor noise and the camera texture, low 32 bits", field!(Integer, params.seed[], SEED.0, SEED.1), 0, None),
        ("physics.seed_high", None, "that seed's high 32 bits (FMI 2.0 Integers are 32-bit)", field!(Integer, params.seed[], SEED.0, SEED.1), 1, None),
        ("sensors.gyro_noise", Some("rad/s"), "gyro noise: standard deviation of white Gaussian noise per axis", field!(Real, params.gyro_noise), 0, Some((0.0, 10.0))),
        ("camera.on", None, "the trunk camera renders the textured terrain and gives the optical flow outputs", field!(Boolean, params.camera_on), 0, None),
        ("camera.rate_hz", Some("Hz"), "camera frame rate in simulated time", field!(Real, params.camera_rate_hz), 0, Some((1.0, 500.0))),
        ("camera.parts", None, "image parts the flow is averaged over (1 or 4; flow[p] of the others stays 0)", field!(Integer, params.camera_parts, 1, 4), 0, None),
        ("camera.flow_noise", None, "standard deviation of the noise on each flow value, pixels per frame", field!(Real, params.flow_noise), 0, Some((0.0, 100.0))),
    ];
    for row in rows {
        parameter(t, row);
    }
}
