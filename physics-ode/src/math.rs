//! The few 3-D helpers we need from ODE's `odemath.h`, which are `static inline` in C and
//! therefore not exported by libode (bindgen cannot bind them).
//!
//! ODE stores a `dMatrix3` as 3 rows of 4 doubles (the 4th is padding): element (r, c) is at
//! `4 r + c`.

/// A 3-vector.
pub type Vec3 = [f64; 3];

/// Dot product (`dCalcVectorDot3`).
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Cross product (`dCalcVectorCross3`).
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Euclidean norm (`dCalcVectorLength3`).
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// `a + s b`.
pub fn add_scaled(a: Vec3, s: f64, b: Vec3) -> Vec3 {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

/// `a - b`.
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `R v` for an ODE row-major 3x4 rotation (`dMultiply0_331`).
pub fn mat_vec(r: &[f64; 12], v: Vec3) -> Vec3 {
    [
        r[0] * v[0] + r[1] * v[1] + r[2] * v[2],
        r[4] * v[0] + r[5] * v[1] + r[6] * v[2],
        r[8] * v[0] + r[9] * v[1] + r[10] * v[2],
    ]
}

/// `R^T v` for an ODE row-major 3x4 rotation (`dMultiply1_331`): world to body frame.
pub fn mat_t_vec(r: &[f64; 12], v: Vec3) -> Vec3 {
    [
        r[0] * v[0] + r[4] * v[1] + r[8] * v[2],
        r[1] * v[0] + r[5] * v[1] + r[9] * v[2],
        r[2] * v[0] + r[6] * v[1] + r[10] * v[2],
    ]
}

/// Roll, pitch, yaw (rad) of a body-to-world rotation, Z-Y-X (yaw, then pitch, then roll).
///
/// Right-hand rotations: roll about +x (positive = left side up), pitch about +y (positive =
/// nose DOWN), yaw about +z (positive = turning left).
pub fn rpy(r: &[f64; 12]) -> Vec3 {
    let pitch = (-r[8]).clamp(-1.0, 1.0).asin();
    let roll = r[9].atan2(r[10]);
    let yaw = r[4].atan2(r[0]);
    [roll, pitch, yaw]
}

/// Rotation matrix (ODE layout) of a right-hand rotation by `angle` about the unit `axis`.
pub fn axis_angle(axis: Vec3, angle: f64) -> [f64; 12] {
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    let [x, y, z] = axis;
    [
        t * x * x + c,
        t * x * y - s * z,
        t * x * z + s * y,
        0.0,
        t * x * y + s * z,
        t * y * y + c,
        t * y * z - s * x,
        0.0,
        t * x * z - s * y,
        t * y * z + s * x,
        t * z * z + c,
        0.0,
    ]
}

/// `A B` for two ODE row-major 3x4 rotations (`dMultiply0_333`).
pub fn mat_mul(a: &[f64; 12], b: &[f64; 12]) -> [f64; 12] {
    let mut c = [0.0; 12];
    for r in 0..3 {
        for k in 0..3 {
            c[4 * r + k] = (0..3).map(|j| a[4 * r + j] * b[4 * j + k]).sum();
        }
    }
    c
}

/// `A B^T` for two ODE row-major 3x4 rotations (`dMultiply2_333`); with rotations, the
/// rotation taking frame `b` to frame `a`.
pub fn mat_mul_t(a: &[f64; 12], b: &[f64; 12]) -> [f64; 12] {
    let mut c = [0.0; 12];
    for r in 0..3 {
        for k in 0..3 {
            c[4 * r + k] = (0..3).map(|j| a[4 * r + j] * b[4 * k + j]).sum();
        }
    }
    c
}

/// The body-to-world rotation of roll, pitch, yaw (rad), Z-Y-X: the inverse of [`rpy`] for
/// |pitch| < pi/2. `R = Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn rpy_matrix(rpy: Vec3) -> [f64; 12] {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    [
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        0.0,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        0.0,
        -sp,
        cp * sr,
        cp * cr,
        0.0,
    ]
}

/// Body-frame angular velocity (rad/s) of a Z-Y-X attitude `rpy` changing at `rpy_rate`
/// (rad/s each): what a trunk-fixed gyro reads. A pure pitch rate reads on the y axis.
pub fn body_rate_from_rpy(rpy: Vec3, rpy_rate: Vec3) -> Vec3 {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let [dr, dp, dy] = rpy_rate;
    [
        dr - dy * sp,
        dp * cr + dy * sr * cp,
        -dp * sr + dy * cr * cp,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_of_pure_rotations() {
        let r = axis_angle([0.0, 1.0, 0.0], 0.3);
        let e = rpy(&r);
        assert!((e[1] - 0.3).abs() < 1e-12 && e[0].abs() < 1e-12 && e[2].abs() < 1e-12);
        // positive pitch takes the nose (+x) down
        assert!(mat_vec(&r, [1.0, 0.0, 0.0])[2] < 0.0);
        let e = rpy(&axis_angle([1.0, 0.0, 0.0], -0.2));
        assert!((e[0] + 0.2).abs() < 1e-12);
        let e = rpy(&axis_angle([0.0, 0.0, 1.0], 1.0));
        assert!((e[2] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn transpose_inverts() {
        let r = axis_angle([0.6, 0.0, 0.8], 0.7);
        let v = [0.3, -1.0, 2.0];
        let back = mat_t_vec(&r, mat_vec(&r, v));
        assert!(norm(sub(back, v)) < 1e-12);
        assert!((dot(cross(v, [1.0, 2.0, 3.0]), v)).abs() < 1e-12);
    }

    #[test]
    fn rpy_matrix_inverts_rpy_and_rates_match_finite_differences() {
        let e = [0.2, -0.3, 1.1];
        let r = rpy_matrix(e);
        assert!(norm(sub(rpy(&r), e)) < 1e-12);
        let d = [0.7, -1.3, 0.4];
        // R(t + h) ~ (I + h [w_world]x) R(t): the world rate from a central difference.
        let h = 1e-6;
        let at = |s: f64| rpy_matrix(add_scaled(e, s, d));
        let dr = mat_mul_t(&at(h), &at(-h));
        let w_world = [
            (dr[9] - dr[6]) / (4.0 * h),
            (dr[2] - dr[8]) / (4.0 * h),
            (dr[4] - dr[1]) / (4.0 * h),
        ];
        let w_body = mat_t_vec(&r, w_world);
        assert!(norm(sub(w_body, body_rate_from_rpy(e, d))) < 1e-8);
        let i = mat_mul(&r, &axis_angle([0.0, 0.0, 1.0], 0.0));
        assert!(i.iter().zip(&r).all(|(a, b)| (a - b).abs() < 1e-15));
    }
}
