//! Rigid poses and the few 3-vector helpers the ray caster needs.
//!
//! Frames (shared with the plant): world x forward (the robot starts at
//! x = 0 heading +x), y left, z up; body frame of the trunk x forward, y left,
//! z up. A rotation matrix maps body coordinates to world coordinates:
//! `world = rotation * body + position`.

use crate::VisionError;

/// A 3-vector in metres (or a direction).
pub type Vec3 = [f64; 3];

/// A 3x3 matrix, `m[row][col]`.
pub type Mat3 = [[f64; 3]; 3];

/// Dot product.
#[inline]
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Cross product `a x b`.
#[inline]
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `a - b`.
#[inline]
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a + s * b`.
#[inline]
pub fn add_scaled(a: Vec3, s: f64, b: Vec3) -> Vec3 {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

/// `v / |v|` (returns `v` unchanged when it is zero).
#[inline]
pub fn normalize(v: Vec3) -> Vec3 {
    let n = dot(v, v).sqrt();
    if n > 0.0 {
        [v[0] / n, v[1] / n, v[2] / n]
    } else {
        v
    }
}

/// `m * v`.
#[inline]
pub fn mat_vec(m: &Mat3, v: Vec3) -> Vec3 {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

/// `m^T * v`.
#[inline]
pub fn mat_t_vec(m: &Mat3, v: Vec3) -> Vec3 {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// `a * b`.
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// Rotation about the x axis by `a` radians (right-handed).
pub fn rot_x(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// Rotation about the y axis by `a` radians (right-handed; with y to the
/// left, a positive angle turns +x towards -z, i.e. pitches the nose down).
pub fn rot_y(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// Rotation about the z axis by `a` radians (right-handed; positive turns
/// left).
pub fn rot_z(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

/// The trunk pose handed over by the plant: position of the trunk frame's
/// origin in the world and the body-to-world rotation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TrunkPose {
    /// Trunk origin in world coordinates, metres.
    pub position: Vec3,
    /// Body-to-world rotation, `rotation[row][col]`.
    pub rotation: Mat3,
}

impl TrunkPose {
    /// The identity orientation at `position`.
    pub fn at(position: Vec3) -> Self {
        Self {
            position,
            rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        }
    }

    /// Pose from roll, pitch, yaw (radians) in the z-y-x convention:
    /// `R = Rz(yaw) * Ry(pitch) * Rx(roll)`. Positive pitch is nose down
    /// (rotation about +y, which points left), positive yaw turns left,
    /// positive roll lowers the right side.
    pub fn from_rpy(position: Vec3, roll: f64, pitch: f64, yaw: f64) -> Self {
        Self {
            position,
            rotation: mat_mul(&mat_mul(&rot_z(yaw), &rot_y(pitch)), &rot_x(roll)),
        }
    }

    /// Pose from ODE's layout: `dBodyGetPosition` (3 values) and
    /// `dBodyGetRotation`, a row-major 3x4 `dMatrix3` whose fourth column is
    /// padding.
    pub fn from_ode(position: &[f64; 3], rotation_3x4: &[f64; 12]) -> Self {
        let r = rotation_3x4;
        Self {
            position: *position,
            rotation: [[r[0], r[1], r[2]], [r[4], r[5], r[6]], [r[8], r[9], r[10]]],
        }
    }

    /// Checks that the pose is finite and its rotation orthonormal (to 1e-6),
    /// so that a broken simulation state is reported rather than rendered.
    pub fn validate(&self) -> Result<(), VisionError> {
        let all = self
            .position
            .iter()
            .chain(self.rotation.iter().flatten())
            .all(|v| v.is_finite());
        if !all {
            return Err(VisionError::InvalidPose {
                reason: format!("non-finite entry in {self:?}"),
            });
        }
        let r = &self.rotation;
        for i in 0..3 {
            for j in 0..3 {
                let col_dot: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                if (col_dot - want).abs() > 1e-6 {
                    return Err(VisionError::InvalidPose {
                        reason: format!(
                            "rotation is not orthonormal (R^T R [{i}][{j}] = {col_dot:.3e}); \
                             pass the body-to-world rotation matrix"
                        ),
                    });
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positive_pitch_is_nose_down_and_yaw_turns_left() {
        let p = TrunkPose::from_rpy([0.0; 3], 0.0, 0.3, 0.0);
        let fwd = mat_vec(&p.rotation, [1.0, 0.0, 0.0]);
        assert!(fwd[2] < -0.29);
        let y = TrunkPose::from_rpy([0.0; 3], 0.0, 0.0, 0.3);
        let fwd = mat_vec(&y.rotation, [1.0, 0.0, 0.0]);
        assert!(fwd[1] > 0.29);
    }

    #[test]
    fn ode_layout_skips_padding_and_validate_rejects_garbage() {
        let p = TrunkPose::from_ode(
            &[1.0, 2.0, 3.0],
            &[1.0, 0.0, 0.0, 9.0, 0.0, 1.0, 0.0, 9.0, 0.0, 0.0, 1.0, 9.0],
        );
        assert_eq!(p, TrunkPose::at([1.0, 2.0, 3.0]));
        assert!(p.validate().is_ok());
        let mut bad = p;
        bad.rotation[0][0] = 2.0;
        assert!(matches!(
            bad.validate(),
            Err(VisionError::InvalidPose { .. })
        ));
        bad = p;
        bad.position[2] = f64::NAN;
        assert!(bad.validate().is_err());
    }
}
