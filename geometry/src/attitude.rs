//! Roll, pitch and yaw: the attitude angles the paper's fitness (Eq. 20-21) and the plant's
//! observations speak of, Z-Y-X (yaw, then pitch, then roll): `R = Rz(yaw) Ry(pitch) Rx(roll)`.
//!
//! Right-hand rotations about the body axes: roll about +x (positive = left side up), pitch
//! about +y (y points left, so positive = nose DOWN), yaw about +z (positive = turning left).
//! Angles travel as a [`Vector`] `(roll, pitch, yaw)`.

use crate::math::{Point, Pose, Rotation, Vector};

/// Roll, pitch, yaw (rad) of a body-to-world rotation: the inverse of
/// [`rotation_from_roll_pitch_yaw`] for |pitch| < pi/2.
///
/// Not nalgebra's `Rotation3::euler_angles`, which divides both atan2 arguments by cos(pitch)
/// (the same angles, other last bits).
pub fn roll_pitch_yaw(r: &Rotation) -> Vector {
    let m = r.matrix();
    let pitch = (-m[(2, 0)]).clamp(-1.0, 1.0).asin();
    let roll = m[(2, 1)].atan2(m[(2, 2)]);
    let yaw = m[(1, 0)].atan2(m[(0, 0)]);
    Vector::new(roll, pitch, yaw)
}

/// The body-to-world rotation of roll, pitch, yaw (rad): `Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn rotation_from_roll_pitch_yaw(rpy: &Vector) -> Rotation {
    Rotation::from_euler_angles(rpy.x, rpy.y, rpy.z)
}

/// The pose at `position` with the attitude roll, pitch, yaw `rpy` (rad).
pub fn pose_from_roll_pitch_yaw(position: &Point, rpy: &Vector) -> Pose {
    Pose::from_parts(position.coords.into(), rotation_from_roll_pitch_yaw(rpy))
}

/// Body-frame angular velocity (rad/s) of a Z-Y-X attitude `rpy` changing at `rpy_rate`
/// (rad/s each): what a trunk-fixed gyro reads. A pure pitch rate reads on the y axis.
pub fn body_rate(rpy: &Vector, rpy_rate: &Vector) -> Vector {
    let (sr, cr) = rpy.x.sin_cos();
    let (sp, cp) = rpy.y.sin_cos();
    let (dr, dp, dy) = (rpy_rate.x, rpy_rate.y, rpy_rate.z);
    Vector::new(
        dr - dy * sp,
        dp * cr + dy * sr * cp,
        -dp * sr + dy * cr * cp,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_of_pure_rotations_follow_the_sign_conventions() {
        let r = Rotation::from_axis_angle(&Vector::y_axis(), 0.3);
        let e = roll_pitch_yaw(&r);
        assert!((e.y - 0.3).abs() < 1e-12 && e.x.abs() < 1e-12 && e.z.abs() < 1e-12);
        // positive pitch takes the nose (+x) down
        assert!((r * Vector::x()).z < 0.0);
        let e = roll_pitch_yaw(&Rotation::from_axis_angle(&Vector::x_axis(), -0.2));
        assert!((e.x + 0.2).abs() < 1e-12);
        let e = roll_pitch_yaw(&Rotation::from_axis_angle(&Vector::z_axis(), 1.0));
        assert!((e.z - 1.0).abs() < 1e-12);
        // positive yaw turns the nose left (+y)
        let r = rotation_from_roll_pitch_yaw(&Vector::new(0.0, 0.0, 0.3));
        assert!((r * Vector::x()).y > 0.29);
    }

    #[test]
    fn angles_invert_and_rates_match_finite_differences() {
        let e = Vector::new(0.2, -0.3, 1.1);
        let r = rotation_from_roll_pitch_yaw(&e);
        assert!((roll_pitch_yaw(&r) - e).norm() < 1e-12);
        let d = Vector::new(0.7, -1.3, 0.4);
        // R(t + h) ~ (I + h [w_world]x) R(t): the world rate from a central difference.
        let h = 1e-6;
        let at = |s: f64| rotation_from_roll_pitch_yaw(&(e + d * s));
        let dr = (at(h) * at(-h).inverse()).into_inner();
        let w_world = Vector::new(
            (dr[(2, 1)] - dr[(1, 2)]) / (4.0 * h),
            (dr[(0, 2)] - dr[(2, 0)]) / (4.0 * h),
            (dr[(1, 0)] - dr[(0, 1)]) / (4.0 * h),
        );
        let w_body = r.inverse() * w_world;
        assert!((w_body - body_rate(&e, &d)).norm() < 1e-8);
    }
}
