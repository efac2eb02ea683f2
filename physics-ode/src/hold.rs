//! A trunk held on a prescribed trajectory (e.g. the robot actuated in the air, paper Section
//! III-C, Fig. 8): see [`crate::Plant::hold_trunk`].
//!
//! A [`TrunkHold`] gives the trunk's pose and rates ([`HeldPose`]) as a function of simulated
//! time. While it holds, the trunk body is kinematic in ODE (`dBodySetKinematic`: infinite
//! mass, deaf to gravity, joints and contacts) and after every physics step its position,
//! orientation and velocities are set to the trajectory's values at the new time; the legs
//! stay dynamic, hang from the trunk and follow their joint targets as usual. The gyro
//! ([`crate::Observation::gyro`]) then reads the trajectory's body-frame rate.

use crate::math::{add_scaled, body_rate_from_rpy, mat_vec, rpy_matrix, Vec3};
use serde::{Deserialize, Serialize};

/// The trunk's prescribed state at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeldPose {
    /// Trunk centre (m, world).
    pub position: Vec3,
    /// Trunk centre velocity (m/s, world): the derivative of `position`.
    pub velocity: Vec3,
    /// Roll, pitch, yaw (rad), Z-Y-X, as [`crate::Observation::rpy`] (pitch positive = nose
    /// down, roll positive = left side up).
    pub rpy: Vec3,
    /// The derivative of `rpy` (rad/s each).
    pub rpy_rate: Vec3,
}

impl HeldPose {
    /// At rest at `position` with attitude `rpy`.
    pub fn at_rest(position: Vec3, rpy: Vec3) -> HeldPose {
        HeldPose {
            position,
            velocity: [0.0; 3],
            rpy,
            rpy_rate: [0.0; 3],
        }
    }

    /// Body-to-world rotation (ODE 3x4 row-major).
    pub fn rotation(&self) -> [f64; 12] {
        rpy_matrix(self.rpy)
    }

    /// Angular velocity in the trunk frame (rad/s): what a noise-free gyro reads.
    pub fn body_rate(&self) -> Vec3 {
        body_rate_from_rpy(self.rpy, self.rpy_rate)
    }

    /// Angular velocity in the world frame (rad/s).
    pub fn world_rate(&self) -> Vec3 {
        mat_vec(&self.rotation(), self.body_rate())
    }
}

/// A prescribed trunk trajectory: the [`HeldPose`] at every simulated time (s).
pub struct TrunkHold {
    path: Box<dyn Fn(f64) -> HeldPose>,
}

impl std::fmt::Debug for TrunkHold {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TrunkHold").finish_non_exhaustive()
    }
}

impl TrunkHold {
    /// Held still at `position` with attitude `rpy`.
    pub fn still(position: Vec3, rpy: Vec3) -> TrunkHold {
        let pose = HeldPose::at_rest(position, rpy);
        TrunkHold::path(move |_| pose)
    }

    /// Moving at the constant rates of `start` (linear velocity and `rpy_rate`), which is the
    /// pose at time `t0`: at time t the position is `position + velocity (t - t0)` and the
    /// attitude `rpy + rpy_rate (t - t0)`.
    pub fn constant_rate(start: HeldPose, t0: f64) -> TrunkHold {
        TrunkHold::path(move |t| {
            let s = t - t0;
            HeldPose {
                position: add_scaled(start.position, s, start.velocity),
                rpy: add_scaled(start.rpy, s, start.rpy_rate),
                ..start
            }
        })
    }

    /// Any trajectory: `path(t)` is the pose and rates at time t. The rates should be the
    /// derivatives of the pose (the gyro reads the rates; the pose is set as given).
    pub fn path(path: impl Fn(f64) -> HeldPose + 'static) -> TrunkHold {
        TrunkHold {
            path: Box::new(path),
        }
    }

    /// The pose and rates at time `t` (s).
    pub fn at(&self, t: f64) -> HeldPose {
        (self.path)(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_rate_advances_linearly() {
        let start = HeldPose {
            position: [0.0, 0.0, 1.0],
            velocity: [0.1, 0.0, 0.0],
            rpy: [0.0, 0.1, 0.0],
            rpy_rate: [0.0, 0.5, 0.0],
        };
        let p = TrunkHold::constant_rate(start, 1.0).at(3.0);
        assert!((p.position[0] - 0.2).abs() < 1e-15 && (p.rpy[1] - 1.1).abs() < 1e-15);
        assert_eq!(p.body_rate(), [0.0, 0.5, 0.0]);
        assert_eq!(
            TrunkHold::still([0.0; 3], [0.0; 3]).at(5.0).body_rate(),
            [0.0; 3]
        );
    }
}
