//! The Oncilla model: its numbers ([`RobotSpec`], one table, also in the crate README) and
//! how they become ODE bodies and joints.
//!
//! Leg structure (all four legs alike, in the leg's sagittal plane): the hip is a universal
//! joint on the trunk (axis 1 = x: abduction, axis 2 = y: protraction/retraction); the femur
//! goes forward-down from the hip to the knee; the tibia goes back-down from the knee to the
//! ankle; the distal segment goes from the ankle to the foot and is kept parallel to the femur
//! by a massless rod (ODE DBall joint) that closes the pantograph's parallelogram
//! knee -> rod anchor on the femur -> rod anchor on the distal segment -> ankle. The knee
//! angle delta (between femur and tibia directions) sets the leg length; a linear rotational
//! spring at the knee stands for the diagonal spring and pushes the leg to extension, against
//! the mechanical stop at `knee_min`; the one-way cable is a joint stop that forbids extension
//! beyond the commanded flexion (so the leg can always be compressed further by load: the
//! series compliance), its end point moved by the knee servo at a limited speed.

use crate::bodies::{BodyPart, BodyShape, Primitive};
use crate::ode::{Body, Geom, Joint, World};
use geometry::{Point, Rotation, Vector};
use serde::{Deserialize, Serialize};

/// Every dimension, mass, spring and gain of the robot. `Default` is our Oncilla estimate;
/// the crate README's table gives each number's source or reasoning (no CAD of the robot is
/// public), and the `Default` impl below repeats the key ones beside the values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotSpec {
    /// Trunk mass (kg), including the 12 motors, electronics and battery.
    pub trunk_mass: f64,
    /// Trunk box (m): length x, width y, height z.
    pub trunk_size: [f64; 3],
    /// Distance (m) in x between fore and hind hips.
    pub hip_spacing_x: f64,
    /// Distance (m) in y between left and right hips.
    pub hip_spacing_y: f64,
    /// Hips lie this far (m) below the trunk's centre.
    pub hip_drop: f64,
    /// Femur length (m), hip to knee.
    pub femur_length: f64,
    /// Tibia length (m), knee to ankle.
    pub tibia_length: f64,
    /// Distal segment length (m), ankle to foot centre.
    pub distal_length: f64,
    /// Femur mass (kg).
    pub femur_mass: f64,
    /// Tibia mass (kg).
    pub tibia_mass: f64,
    /// Distal segment mass (kg), foot included.
    pub distal_mass: f64,
    /// Segment radius (m) for the segments' inertia (thin rods).
    pub segment_radius: f64,
    /// Foot sphere radius (m).
    pub foot_radius: f64,
    /// Length (m) of the pantograph's parallelogram side along the femur (rod anchor to knee).
    pub pantograph_offset: f64,
    /// +1: knees point forward (femur goes forward-down from the hip); -1: knees point back.
    pub knee_direction: f64,
    /// Knee angle (rad) between femur and tibia at full extension (mechanical stop; u = 0).
    pub knee_min: f64,
    /// Knee angle (rad) at full flexion (u = 1).
    pub knee_max: f64,
    /// Knee spring stiffness (N m/rad), the diagonal spring seen at the knee.
    pub knee_spring: f64,
    /// Spring torque (N m) still pushing at full extension (preload).
    pub knee_preload: f64,
    /// Knee viscous damping (N m s/rad).
    pub knee_damping: f64,
    /// Maximum winding speed (rad/s of knee angle) of the knee cable servo.
    pub knee_speed: f64,
    /// Softness of the cable (CFM of its joint stop): a little elasticity, as a real cable.
    pub knee_cable_cfm: f64,
    /// Hip protraction/retraction range (rad, symmetric).
    pub hip_range: f64,
    /// Hip servo torque limit (N m).
    pub hip_torque: f64,
    /// Hip servo speed limit (rad/s).
    pub hip_speed: f64,
    /// Hip servo proportional gain (1/s): commanded speed = gain * position error.
    pub hip_gain: f64,
    /// Abduction range (rad, symmetric).
    pub abd_range: f64,
    /// Abduction servo torque limit (N m).
    pub abd_torque: f64,
    /// Abduction servo speed limit (rad/s).
    pub abd_speed: f64,
    /// Abduction servo proportional gain (1/s).
    pub abd_gain: f64,
    /// Foot-ground Coulomb friction coefficient (rubber feet).
    pub foot_friction: f64,
    /// Contact ERP (softness of the ground contact).
    pub contact_erp: f64,
    /// Contact CFM.
    pub contact_cfm: f64,
}

impl Default for RobotSpec {
    fn default() -> Self {
        RobotSpec {
            trunk_mass: 3.9, // 5.1 kg total (sourced) - 4 legs x 0.30 kg; motors sit in the trunk
            trunk_size: [0.30, 0.16, 0.06], // estimate: hip spacing + 3 cm of frame each end
            hip_spacing_x: 0.24, // sourced: 0.40 m/s = 1.7 body lengths/s
            hip_spacing_y: 0.22, // tuned from 0.14: roll stability on slopes (README)
            hip_drop: 0.02,
            femur_length: 0.07, // segments: leg 0.184 m extended (sourced ~0.18 m)
            tibia_length: 0.075,
            distal_length: 0.06,
            femur_mass: 0.14,
            tibia_mass: 0.08,
            distal_mass: 0.08,
            segment_radius: 0.01,
            foot_radius: 0.012,
            pantograph_offset: 0.03,
            knee_direction: -1.0, // tuned: knees forward only trot stably backwards (README)
            knee_min: 55f64.to_radians(),
            knee_max: 125f64.to_radians(),
            knee_spring: 7.0, // ~3700 N/m along the extended leg, k L / (m g) ~ 13
            knee_preload: 0.3,
            knee_damping: 0.05,
            knee_speed: 12.0,
            knee_cable_cfm: 1e-4,
            hip_range: 0.9, // sourced (DESIGN.md)
            hip_torque: 3.0,
            hip_speed: 8.0,
            hip_gain: 100.0,
            abd_range: 0.25, // sourced (DESIGN.md)
            abd_torque: 3.0,
            abd_speed: 6.0,
            abd_gain: 100.0,
            foot_friction: 1.0,
            contact_erp: 0.2, // DESIGN.md section 8: stable on every terrain
            contact_cfm: 1e-4,
        }
    }
}

/// A bad robot specification.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum RobotError {
    /// A number out of range; the message names the field.
    #[error("invalid robot spec: {what} = {value}")]
    Invalid {
        /// The field and its allowed range.
        what: &'static str,
        /// The value given.
        value: f64,
    },
}

impl RobotSpec {
    /// Total mass (kg).
    pub fn total_mass(&self) -> f64 {
        self.trunk_mass + 4.0 * (self.femur_mass + self.tibia_mass + self.distal_mass)
    }

    /// Hip-to-foot-centre distance (m) at knee angle `delta` (rad).
    ///
    /// The distal segment is parallel to the femur, so the foot is at
    /// `(femur + distal) e1 + tibia e2` with `e1 . e2 = cos(delta)`.
    pub fn leg_length(&self, delta: f64) -> f64 {
        let a = self.femur_length + self.distal_length;
        let b = self.tibia_length;
        (a * a + b * b + 2.0 * a * b * delta.cos()).sqrt()
    }

    /// Knee angle (rad) for a flexion command u (clamped to [0, 1]).
    pub fn knee_angle(&self, u: f64) -> f64 {
        self.knee_min + u.clamp(0.0, 1.0) * (self.knee_max - self.knee_min)
    }

    /// The fields that must be positive, each named with its unit and range.
    fn positive_fields(&self) -> [(&'static str, f64); 23] {
        [
            ("trunk_mass (kg, > 0)", self.trunk_mass),
            ("trunk_size[0] (m, > 0)", self.trunk_size[0]),
            ("trunk_size[1] (m, > 0)", self.trunk_size[1]),
            ("trunk_size[2] (m, > 0)", self.trunk_size[2]),
            ("hip_spacing_x (m, > 0)", self.hip_spacing_x),
            ("hip_spacing_y (m, > 0)", self.hip_spacing_y),
            ("femur_length (m, > 0)", self.femur_length),
            ("tibia_length (m, > 0)", self.tibia_length),
            ("distal_length (m, > 0)", self.distal_length),
            ("femur_mass (kg, > 0)", self.femur_mass),
            ("tibia_mass (kg, > 0)", self.tibia_mass),
            ("distal_mass (kg, > 0)", self.distal_mass),
            ("segment_radius (m, > 0)", self.segment_radius),
            ("foot_radius (m, > 0)", self.foot_radius),
            ("pantograph_offset (m, > 0)", self.pantograph_offset),
            ("knee_speed (rad/s, > 0)", self.knee_speed),
            ("hip_range (rad, > 0)", self.hip_range),
            ("hip_torque (N m, > 0)", self.hip_torque),
            ("hip_speed (rad/s, > 0)", self.hip_speed),
            ("hip_gain (1/s, > 0)", self.hip_gain),
            ("abd_torque (N m, > 0)", self.abd_torque),
            ("abd_speed (rad/s, > 0)", self.abd_speed),
            ("abd_gain (1/s, > 0)", self.abd_gain),
        ]
    }

    /// The fields that must be non-negative, each named with its unit and range.
    fn non_negative_fields(&self) -> [(&'static str, f64); 7] {
        [
            ("hip_drop (m, >= 0)", self.hip_drop),
            ("knee_spring (N m/rad, >= 0)", self.knee_spring),
            ("knee_preload (N m, >= 0)", self.knee_preload),
            ("knee_damping (N m s/rad, >= 0)", self.knee_damping),
            ("knee_cable_cfm (>= 0)", self.knee_cable_cfm),
            ("abd_range (rad, >= 0)", self.abd_range),
            ("foot_friction (>= 0)", self.foot_friction),
        ]
    }

    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), RobotError> {
        for (what, value) in self.positive_fields() {
            if !(value.is_finite() && value > 0.0) {
                return Err(RobotError::Invalid { what, value });
            }
        }
        for (what, value) in self.non_negative_fields() {
            if !(value.is_finite() && value >= 0.0) {
                return Err(RobotError::Invalid { what, value });
            }
        }
        if self.knee_direction != 1.0 && self.knee_direction != -1.0 {
            return Err(RobotError::Invalid {
                what: "knee_direction (+1 forward or -1 back)",
                value: self.knee_direction,
            });
        }
        if !(self.knee_min > 0.2 && self.knee_max > self.knee_min && self.knee_max < 3.0) {
            return Err(RobotError::Invalid {
                what: "knee_max (rad, knee_min > 0.2 and knee_min < knee_max < 3)",
                value: self.knee_max,
            });
        }
        if !(self.contact_erp > 0.0 && self.contact_erp <= 1.0) {
            return Err(RobotError::Invalid {
                what: "contact_erp (in (0, 1])",
                value: self.contact_erp,
            });
        }
        if !(self.contact_cfm.is_finite() && self.contact_cfm >= 0.0) {
            return Err(RobotError::Invalid {
                what: "contact_cfm (>= 0)",
                value: self.contact_cfm,
            });
        }
        Ok(())
    }
}

/// Legs in the controller's order.
pub const LEG_NAMES: [&str; 4] = ["LF", "RF", "LH", "RH"];

/// Sign from joint-angle space (ODE's angle) to the controller's convention, for each joint.
///
/// ODE measures a hinge's angle as the rotation of body 1 (parent) relative to body 2 (child)
/// about the axis; these signs were checked by the `conventions` test.
pub(crate) const HIP_SIGN: f64 = 1.0; // axis2 = +y: parent +y relative to child = foot forward
/// Knee: with the knee forward, flexion turns the tibia about +y relative to the femur, i.e.
/// a negative ODE angle; with the knee back it is the other way round.
pub(crate) fn knee_sign(s: &RobotSpec) -> f64 {
    -s.knee_direction
}

/// One leg's bodies and joints.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LegParts {
    pub femur: Body,
    #[allow(dead_code)] // kept for probes; its state is checked through `bodies`
    pub tibia: Body,
    pub distal: Body,
    /// trunk-femur universal: axis 1 abduction (x), axis 2 protraction (y)
    pub hip: Joint,
    pub knee: Joint,
    /// Abduction sign for this side (left +1 ... see `abd_sign`).
    pub abd_sign: f64,
}

/// The robot's bodies and geoms in a world.
pub(crate) struct RobotParts {
    pub trunk: Body,
    /// The legs LF, RF, LH, RH.
    pub legs: Vec<LegParts>,
    /// Foot spheres (collide with the ground).
    pub feet: Vec<Geom>,
    /// Trunk box (its ground contact is a fall).
    pub trunk_geom: Geom,
    /// Every body, for the NaN/explosion checks: the trunk, then femur, tibia, distal of each
    /// leg.
    pub bodies: Vec<Body>,
    /// The shape of each body of `bodies`, in its frame (for drawing; see [`crate::bodies`]).
    pub shapes: Vec<BodyShape>,
}

pub(crate) fn rod_inertia(m: f64, len: f64, r: f64, e: Vector) -> [f64; 6] {
    let ia = 0.5 * m * r * r;
    let ip = m * (3.0 * r * r + len * len) / 12.0;
    // I = ip (1 - e e^T) + ia e e^T
    let f = |i: usize, j: usize| {
        let d = if i == j { 1.0 } else { 0.0 };
        ip * (d - e[i] * e[j]) + ia * e[i] * e[j]
    };
    [f(0, 0), f(1, 1), f(2, 2), f(0, 1), f(0, 2), f(1, 2)]
}

/// Where the hips are in the trunk frame, legs LF, RF, LH, RH.
pub(crate) fn hip_offsets(s: &RobotSpec) -> [Vector; 4] {
    let (hx, hy) = (0.5 * s.hip_spacing_x, 0.5 * s.hip_spacing_y);
    [
        Vector::new(hx, hy, -s.hip_drop),
        Vector::new(hx, -hy, -s.hip_drop),
        Vector::new(-hx, hy, -s.hip_drop),
        Vector::new(-hx, -hy, -s.hip_drop),
    ]
}

/// The leg's planar shape at knee angle `delta` with the hip at zero: unit directions of the
/// femur (e1) and tibia (e2), chosen so that the foot is straight below the hip.
pub(crate) fn leg_directions(s: &RobotSpec, delta: f64) -> (Vector, Vector) {
    let a = s.femur_length + s.distal_length;
    let b = s.tibia_length;
    let alpha = (b * delta.sin()).atan2(a + b * delta.cos());
    let d = s.knee_direction;
    let e1 = Vector::new(d * alpha.sin(), 0.0, -alpha.cos());
    let e2 = Vector::new(d * (alpha - delta).sin(), 0.0, -(alpha - delta).cos());
    (e1, e2)
}

/// The build pose: the trunk's position and heading, and the world directions of the legs'
/// segments and joint axes (the same for every leg).
struct BuildFrame {
    trunk_pos: Point,
    rot: Rotation,
    /// Femur (and distal segment) direction.
    e1: Vector,
    /// Tibia direction.
    e2: Vector,
    /// Trunk +x (abduction axis) and +y (protraction, knee and ankle axes).
    x_axis: Vector,
    y_axis: Vector,
}

/// Builds the robot with its trunk centre at `trunk_pos`, level and heading +x rotated by
/// `yaw`, legs at the hip zero and the knees at full extension.
pub(crate) fn build(world: &World, s: &RobotSpec, trunk_pos: Point, yaw: f64) -> RobotParts {
    let rot = Rotation::from_axis_angle(&Vector::z_axis(), yaw);
    let (e1, e2) = leg_directions(s, s.knee_min);
    let frame = BuildFrame {
        trunk_pos,
        rot,
        e1: rot * e1,
        e2: rot * e2,
        x_axis: rot * Vector::x(),
        y_axis: rot * Vector::y(),
    };
    let trunk = build_trunk(world, s, &frame);
    let trunk_geom = Geom::bx(Vector::from(s.trunk_size));
    trunk_geom.attach(trunk, Vector::zeros());
    let mut parts = RobotParts {
        trunk,
        legs: Vec::with_capacity(4),
        feet: Vec::with_capacity(4),
        trunk_geom,
        bodies: vec![trunk],
        shapes: vec![trunk_shape(s)],
    };
    for (i, hip) in hip_offsets(s).iter().enumerate() {
        build_leg(world, s, &frame, i, hip, &mut parts);
    }
    parts
}

/// The trunk body: a box's mass and inertia at the build pose.
fn build_trunk(world: &World, s: &RobotSpec, frame: &BuildFrame) -> Body {
    let trunk = world.body();
    trunk.set_position(frame.trunk_pos);
    trunk.set_rotation(&frame.rot);
    let [lx, ly, lz] = s.trunk_size;
    let m = s.trunk_mass;
    trunk.set_mass(
        m,
        [
            m * (ly * ly + lz * lz) / 12.0,
            m * (lx * lx + lz * lz) / 12.0,
            m * (lx * lx + ly * ly) / 12.0,
            0.0,
            0.0,
            0.0,
        ],
    );
    trunk
}

/// Leg `i` (hip at `hip` in the trunk frame): femur, tibia and distal segment as rods, the
/// hip, knee and ankle joints, the pantograph's rod and the foot sphere, appended to `parts`.
fn build_leg(
    world: &World,
    s: &RobotSpec,
    frame: &BuildFrame,
    i: usize,
    hip: &Vector,
    parts: &mut RobotParts,
) {
    let (e1, e2) = (frame.e1, frame.e2);
    let h = frame.trunk_pos + frame.rot * hip;
    let k = h + e1 * s.femur_length;
    let a = k + e2 * s.tibia_length;
    let f = a + e1 * s.distal_length;
    let segment = |p0: Point, p1: Point, mass: f64, len: f64, e: Vector| {
        let b = world.body();
        b.set_position(Point::from((p0.coords + p1.coords) / 2.0));
        b.set_mass(mass, rod_inertia(mass, len, s.segment_radius, e));
        b
    };
    let femur = segment(h, k, s.femur_mass, s.femur_length, e1);
    let tibia = segment(k, a, s.tibia_mass, s.tibia_length, e2);
    let distal = segment(a, f, s.distal_mass, s.distal_length, e1);
    let hip_joint = world.universal(parts.trunk, femur, h, frame.x_axis, frame.y_axis);
    let knee = world.hinge(femur, tibia, k, frame.y_axis);
    let _ankle = world.hinge(tibia, distal, a, frame.y_axis);
    let _rod = world.rod(
        femur,
        distal,
        k + e1 * -s.pantograph_offset,
        a + e1 * -s.pantograph_offset,
    );
    let foot = Geom::sphere(s.foot_radius);
    foot.attach(distal, f - distal.position());
    parts.feet.push(foot);
    parts.bodies.extend_from_slice(&[femur, tibia, distal]);
    parts.shapes.extend(leg_shapes(
        s,
        i,
        [(femur, h, k), (tibia, k, a), (distal, a, f)],
    ));
    // left legs (0, 2): outward = child +x relative to parent = angle1 negative
    let abd_sign = if i.is_multiple_of(2) { -1.0 } else { 1.0 };
    parts.legs.push(LegParts {
        femur,
        tibia,
        distal,
        hip: hip_joint,
        knee,
        abd_sign,
    });
}

/// The trunk's shape: its collision box.
fn trunk_shape(s: &RobotSpec) -> BodyShape {
    BodyShape {
        name: "trunk".into(),
        part: BodyPart::Trunk,
        leg: None,
        primitives: vec![Primitive::Box {
            center: Point::origin(),
            size: Vector::from(s.trunk_size),
        }],
    }
}

/// The shapes of leg `leg`'s femur, tibia and distal segment, each given as (body, start point,
/// end point) in world coordinates at build time. A new leg body has the identity rotation, so
/// its frame is the world's axes shifted to its centre: the world points less its position are
/// body-frame points. The distal segment carries the foot sphere at its end.
fn leg_shapes(s: &RobotSpec, leg: usize, segments: [(Body, Point, Point); 3]) -> Vec<BodyShape> {
    let parts = [
        (BodyPart::Femur, "femur"),
        (BodyPart::Tibia, "tibia"),
        (BodyPart::Distal, "distal"),
    ];
    segments
        .iter()
        .zip(parts)
        .map(|(&(body, p0, p1), (part, name))| {
            let c = body.position();
            let (from, to) = (Point::from(p0 - c), Point::from(p1 - c));
            let mut primitives = vec![Primitive::Capsule {
                from,
                to,
                radius: s.segment_radius,
            }];
            if part == BodyPart::Distal {
                primitives.push(Primitive::Sphere {
                    center: to,
                    radius: s.foot_radius,
                });
            }
            BodyShape {
                name: format!("{}.{name}", LEG_NAMES[leg]),
                part,
                leg: Some(leg),
                primitives,
            }
        })
        .collect()
}

/// Vertical distance (m) from the trunk centre down to the foot centres in the build pose.
pub(crate) fn trunk_height_above_feet(s: &RobotSpec) -> f64 {
    let (e1, e2) = leg_directions(s, s.knee_min);
    let foot_z = s.femur_length * e1.z + s.tibia_length * e2.z + s.distal_length * e1.z;
    s.hip_drop - foot_z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn oncilla_numbers() {
        let s = RobotSpec::default();
        assert!((s.total_mass() - 5.1).abs() < 1e-9);
        let l = s.leg_length(s.knee_min);
        assert!((l - 0.18).abs() < 0.01, "leg length {l}");
        // foot straight below the hip at the build pose
        let (e1, e2) = leg_directions(&s, s.knee_min);
        let fx = (s.femur_length + s.distal_length) * e1.x + s.tibia_length * e2.x;
        assert!(fx.abs() < 1e-12);
        assert!((trunk_height_above_feet(&s) - (l + s.hip_drop)).abs() < 1e-12);
        s.validate().unwrap();
    }
}
