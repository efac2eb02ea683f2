//! The robot's rigid bodies as something to draw: each body's shape in its own frame
//! ([`BodyShape`], fixed for a plant's life) and its pose at any instant ([`BodyPose`]), read
//! back from ODE by [`Plant::body_shapes`] and [`Plant::body_poses`].
//!
//! Bodies come in one fixed order: the trunk, then femur, tibia and distal segment of each
//! leg LF, RF, LH, RH (13 bodies). A body's frame has its origin at the body's centre of mass
//! (where ODE puts it); a point `p` of a shape is at `pose * p` in the world.
//! Only the trunk box and the foot spheres collide with the ground; the segments are drawn as
//! capsules of the radius their inertia was computed with.
//!
//! [`Plant::body_shapes`]: crate::Plant::body_shapes
//! [`Plant::body_poses`]: crate::Plant::body_poses

use geometry::{Isometry, Point, Vector};
use serde::{Deserialize, Serialize};

/// Which part of the robot a body is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyPart {
    /// The trunk (motors, electronics, battery); its box collides with the ground.
    Trunk,
    /// A femur: hip to knee.
    Femur,
    /// A tibia: knee to ankle.
    Tibia,
    /// A distal segment: ankle to foot, with the foot sphere (which collides).
    Distal,
}

/// One solid in a body's frame (m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Primitive {
    /// A box centred at `center`, aligned with the body's axes, with edge lengths `size`.
    Box {
        /// Centre (m, body frame).
        center: Point,
        /// Edge lengths along x, y, z (m).
        size: Vector,
    },
    /// A capsule: the points within `radius` of the segment `from`-`to`.
    Capsule {
        /// One end of the axis (m, body frame).
        from: Point,
        /// The other end (m, body frame).
        to: Point,
        /// Radius (m).
        radius: f64,
    },
    /// A sphere (the feet).
    Sphere {
        /// Centre (m, body frame).
        center: Point,
        /// Radius (m).
        radius: f64,
    },
}

/// A body's shape: what it is and the solids that draw it, in its own frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BodyShape {
    /// A name such as `trunk` or `LF.femur`.
    pub name: String,
    /// Which part it is.
    pub part: BodyPart,
    /// The leg (0..4: LF, RF, LH, RH), none for the trunk.
    pub leg: Option<usize>,
    /// The solids.
    pub primitives: Vec<Primitive>,
}

/// A body's pose at one instant: the world position of its origin (its centre of mass) and
/// its body-to-world rotation as ODE's own unit quaternion.
pub type BodyPose = Isometry;
