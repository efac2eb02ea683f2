//! A trunk held on a prescribed trajectory (e.g. the robot actuated in the air, paper Section
//! III-C, Fig. 8): see [`crate::Plant::hold_trunk`].
//!
//! A [`TrunkHold`] gives the trunk's pose and rates ([`HeldPose`]) as a function of simulated
//! time. While it holds, the trunk body is kinematic in ODE (`dBodySetKinematic`: infinite
//! mass, deaf to gravity, joints and contacts) and after every physics step its position,
//! orientation and velocities are set to the trajectory's values at the new time; the legs
//! stay dynamic, hang from the trunk and follow their joint targets as usual. The gyro
//! ([`crate::Observation::gyro`]) then reads the trajectory's body-frame rate.

use geometry::{body_rate, rotation_from_roll_pitch_yaw, Point, Rotation, Vector};
use serde::{Deserialize, Serialize};

/// The trunk's prescribed state at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeldPose {
    /// Trunk centre (m, world).
    pub position: Point,
    /// Trunk centre velocity (m/s, world): the derivative of `position`.
    pub velocity: Vector,
    /// Roll, pitch, yaw (rad), Z-Y-X, as [`crate::Observation::rpy`] (pitch positive = nose
    /// down, roll positive = left side up).
    pub rpy: Vector,
    /// The derivative of `rpy` (rad/s each).
    pub rpy_rate: Vector,
}

impl HeldPose {
    /// At rest at `position` with attitude `rpy`.
    pub fn at_rest(position: Point, rpy: Vector) -> HeldPose {
        HeldPose {
            position,
            velocity: Vector::zeros(),
            rpy,
            rpy_rate: Vector::zeros(),
        }
    }

    /// Body-to-world rotation.
    pub fn rotation(&self) -> Rotation {
        rotation_from_roll_pitch_yaw(&self.rpy)
    }

    /// Angular velocity in the trunk frame (rad/s): what a noise-free gyro reads.
    pub fn body_rate(&self) -> Vector {
        body_rate(&self.rpy, &self.rpy_rate)
    }

    /// Angular velocity in the world frame (rad/s).
    pub fn world_rate(&self) -> Vector {
        self.rotation() * self.body_rate()
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        self.position
            .iter()
            .chain(self.velocity.iter())
            .chain(self.rpy.iter())
            .chain(self.rpy_rate.iter())
            .all(|x| x.is_finite())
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
    pub fn still(position: Point, rpy: Vector) -> TrunkHold {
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
                position: start.position + start.velocity * s,
                rpy: start.rpy + start.rpy_rate * s,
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
            position: Point::new(0.0, 0.0, 1.0),
            velocity: Vector::new(0.1, 0.0, 0.0),
            rpy: Vector::new(0.0, 0.1, 0.0),
            rpy_rate: Vector::new(0.0, 0.5, 0.0),
        };
        let p = TrunkHold::constant_rate(start, 1.0).at(3.0);
        assert!((p.position.x - 0.2).abs() < 1e-15 && (p.rpy.y - 1.1).abs() < 1e-15);
        assert_eq!(p.body_rate(), Vector::new(0.0, 0.5, 0.0));
        assert_eq!(
            TrunkHold::still(Point::origin(), Vector::zeros())
                .at(5.0)
                .body_rate(),
            Vector::zeros()
        );
    }
}
