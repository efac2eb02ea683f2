//! What an episode records for its fitness: one sample per control step, the attitude
//! integrals of paper Eq. (20)-(21) and the distance, up to a fall or a non-finite sample.

use physics_ode::AttitudeIntegral;
use serde::{Deserialize, Serialize};

/// Accumulates an episode's samples: the master calls [`EpisodeRecorder::record`] once per
/// control step.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecorder {
    /// Simulated time recorded (tau) and the integrals of |pitch| and |roll| over it: the
    /// attitude measure of Eq. (20)-(21), physics-ode's one definition.
    #[serde(flatten)]
    pub attitude: AttitudeIntegral,
    /// Forward distance from the start at the last sample, m.
    pub distance_m: f64,
    /// Samples taken in.
    pub samples: u64,
    /// A non-finite sample arrived (an exploding simulation): it and everything after it were
    /// ignored, and the episode is to be scored as fallen at that point.
    pub diverged: bool,
}

impl EpisodeRecorder {
    /// An empty recorder.
    pub fn new() -> Self {
        Self::default()
    }

    /// Takes in one control step of length `dt` s, ending with the trunk `forward_m` m ahead of
    /// its start (along the course) at `pitch_rad`, `roll_rad` ([`AttitudeIntegral::add`]).
    pub fn record(&mut self, dt: f64, forward_m: f64, pitch_rad: f64, roll_rad: f64) {
        if self.diverged {
            return;
        }
        if ![dt, forward_m, pitch_rad, roll_rad]
            .iter()
            .all(|v| v.is_finite())
            || dt < 0.0
        {
            log::warn!(
                "non-finite episode sample (dt {dt}, forward {forward_m}, pitch {pitch_rad}, roll {roll_rad}); scoring the episode as fallen here"
            );
            self.diverged = true;
            return;
        }
        self.attitude.add(dt, pitch_rad, roll_rad);
        self.distance_m = forward_m;
        self.samples += 1;
    }

    /// Simulated time recorded, s (tau).
    pub fn duration_s(&self) -> f64 {
        self.attitude.duration_s
    }

    /// Mean |pitch| over the episode, rad (0 for an empty episode).
    pub fn mean_abs_pitch(&self) -> f64 {
        self.attitude.mean_abs_pitch()
    }

    /// Mean |roll| over the episode, rad (0 for an empty episode).
    pub fn mean_abs_roll(&self) -> f64 {
        self.attitude.mean_abs_roll()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_non_finite_sample_freezes_the_episode() {
        let mut r = EpisodeRecorder::new();
        r.record(0.006, 0.5, 0.1, 0.1);
        r.record(0.006, f64::NAN, 0.1, 0.1);
        r.record(0.006, 9.0, 0.1, 0.1);
        assert!(r.diverged);
        assert_eq!(r.samples, 1);
        assert_eq!(r.distance_m, 0.5);
        assert!(r.mean_abs_pitch().is_finite() && r.duration_s() > 0.0);
    }
}
