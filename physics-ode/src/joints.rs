//! The twelve actuated joints' values as one named type, [`Joints`]: what the plant takes as
//! targets ([`crate::Plant::set_targets`]) and reports as measured positions
//! ([`crate::Observation::joints`]).
//!
//! Layout: leg-major (LF, RF, LH, RH, [`crate::model::LEG_NAMES`]), each
//! `[hip, knee, abduction]`: hip in rad (positive = protraction, foot forward), knee a flexion
//! command u in [0, 1] (0 = extended), abduction in rad (positive = outward on both sides).

use serde::{Deserialize, Serialize};

/// Joints per leg: hip, knee, abduction.
pub const JOINTS_PER_LEG: usize = 3;
/// Actuated joints of the robot.
pub const JOINT_COUNT: usize = 4 * JOINTS_PER_LEG;

/// Twelve joint values in the controller's convention (see the module doc). Serializes as the
/// plain array.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Joints(pub [f64; JOINT_COUNT]);

impl Joints {
    /// Leg `leg`'s `[hip, knee, abduction]`.
    pub fn leg(&self, leg: usize) -> [f64; JOINTS_PER_LEG] {
        let i = JOINTS_PER_LEG * leg;
        [self.0[i], self.0[i + 1], self.0[i + 2]]
    }

    /// The twelve values, leg-major.
    pub fn as_array(&self) -> &[f64; JOINT_COUNT] {
        &self.0
    }

    /// The twelve values, leg-major.
    pub fn iter(&self) -> std::slice::Iter<'_, f64> {
        self.0.iter()
    }

    /// The first joint whose value is NaN or infinite, if any.
    pub fn first_non_finite(&self) -> Option<usize> {
        self.0.iter().position(|t| !t.is_finite())
    }
}

impl std::ops::Index<usize> for Joints {
    type Output = f64;
    fn index(&self, joint: usize) -> &f64 {
        &self.0[joint]
    }
}

impl std::ops::IndexMut<usize> for Joints {
    fn index_mut(&mut self, joint: usize) -> &mut f64 {
        &mut self.0[joint]
    }
}

impl<'a> IntoIterator for &'a Joints {
    type Item = &'a f64;
    type IntoIter = std::slice::Iter<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

impl From<[f64; JOINT_COUNT]> for Joints {
    fn from(values: [f64; JOINT_COUNT]) -> Self {
        Joints(values)
    }
}

impl From<Joints> for [f64; JOINT_COUNT] {
    fn from(joints: Joints) -> Self {
        joints.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legs_are_consecutive_triples_and_serde_is_the_plain_array() {
        let j = Joints(std::array::from_fn(|i| i as f64));
        assert_eq!(j.leg(2), [6.0, 7.0, 8.0]);
        assert_eq!(
            serde_json::to_string(&j).unwrap(),
            serde_json::to_string(&j.0).unwrap()
        );
        let mut bad = j;
        bad.0[4] = f64::NAN;
        assert_eq!(bad.first_non_finite(), Some(4));
        assert_eq!(j.first_non_finite(), None);
    }
}
