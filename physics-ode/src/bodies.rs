//! The robot's rigid bodies as something to draw: each body's shape in its own frame
//! ([`BodyShape`], fixed for a plant's life) and its pose at any instant ([`BodyPose`]), read
//! back from ODE by [`Plant::body_shapes`] and [`Plant::body_poses`].
//!
//! Bodies come in one fixed order: the trunk, then femur, tibia and distal segment of each
//! leg LF, RF, LH, RH (13 bodies). A body's frame has its origin at the body's centre of mass
//! (where ODE puts it); a point `p` of a shape is at `position + R(quaternion) p` in the world.
//! Only the trunk box and the foot spheres collide with the ground; the segments are drawn as
//! capsules of the radius their inertia was computed with.
//!
//! [`Plant::body_shapes`]: crate::Plant::body_shapes
//! [`Plant::body_poses`]: crate::Plant::body_poses

use crate::math::Vec3;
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
        center: Vec3,
        /// Edge lengths along x, y, z (m).
        size: Vec3,
    },
    /// A capsule: the points within `radius` of the segment `from`-`to`.
    Capsule {
        /// One end of the axis (m, body frame).
        from: Vec3,
        /// The other end (m, body frame).
        to: Vec3,
        /// Radius (m).
        radius: f64,
    },
    /// A sphere (the feet).
    Sphere {
        /// Centre (m, body frame).
        center: Vec3,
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

/// A body's pose at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BodyPose {
    /// World position of the body's origin (its centre of mass), m.
    pub position: Vec3,
    /// Body-to-world rotation as a unit quaternion `[w, x, y, z]` (ODE's own).
    pub quaternion: [f64; 4],
}

impl BodyPose {
    /// The world position of the body-frame point `p`.
    pub fn transform(&self, p: Vec3) -> Vec3 {
        let r = rotation_of(self.quaternion);
        std::array::from_fn(|i| self.position[i] + r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2])
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        self.position
            .iter()
            .chain(&self.quaternion)
            .all(|x| x.is_finite())
    }
}

/// The rotation matrix (`r[row][col]`) of a unit quaternion `[w, x, y, z]`.
pub fn rotation_of(q: [f64; 4]) -> [[f64; 3]; 3] {
    let [w, x, y, z] = q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}
