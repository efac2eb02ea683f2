//! The types of the geometry, as rapier's `math` module names them for its scalar.
//!
//! Frames (the plant's and the camera's alike): world x forward (the robot starts at x = 0
//! heading +x), y left, z up; the trunk's body frame x forward, y left, z up. A rotation maps
//! body coordinates to world coordinates: `world = pose * body`.
//!
//! Two pose types, because the plant has two sources: ODE keeps a body's orientation both as
//! a rotation matrix and as a quaternion, and each consumer reads the one it needs without a
//! conversion (which would move the last bits of everything downstream):
//! - [`Pose`] holds a [`Rotation`] (a 3x3 matrix): the trunk pose the camera renders from and
//!   the plant's kinematics (ODE's `dBodyGetRotation`).
//! - [`Isometry`] holds an [`Orientation`] (a unit quaternion): every body's pose for drawing
//!   (ODE's `dBodyGetQuaternion`, compact to store per frame).

/// The scalar: ODE is built in double precision, and so is everything here.
pub type Real = f64;
/// A 3-vector: a direction, a velocity, an angular rate, an offset (m, m/s, rad/s, ...).
pub type Vector = nalgebra::Vector3<Real>;
/// A point in space (m).
pub type Point = nalgebra::Point3<Real>;
/// A rotation as a 3x3 orthonormal matrix (body to world).
pub type Rotation = nalgebra::Rotation3<Real>;
/// A rotation as a unit quaternion (body to world).
pub type Orientation = nalgebra::UnitQuaternion<Real>;
/// A rigid pose whose rotation is a matrix: `world = rotation * body + translation`.
pub type Pose = nalgebra::IsometryMatrix3<Real>;
/// A rigid pose whose rotation is a unit quaternion.
pub type Isometry = nalgebra::Isometry3<Real>;
