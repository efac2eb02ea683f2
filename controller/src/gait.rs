//! Open-loop gait parameters (paper Section II-A and III) and inter-limb patterns (Eq. 10).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A leg of the quadruped, in the order used for every per-leg array.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Leg {
    /// Left fore.
    LF,
    /// Right fore.
    RF,
    /// Left hind.
    LH,
    /// Right hind.
    RH,
}

impl Leg {
    /// All legs in array order.
    pub const ALL: [Leg; 4] = [Leg::LF, Leg::RF, Leg::LH, Leg::RH];

    /// Index of the leg in per-leg arrays.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Whether it is a fore leg (LF, RF).
    pub fn is_fore(self) -> bool {
        matches!(self, Leg::LF | Leg::RF)
    }

    /// Whether it is a left leg (LF, LH).
    pub fn is_left(self) -> bool {
        matches!(self, Leg::LF | Leg::LH)
    }

    /// Short name (`"LF"`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Leg::LF => "LF",
            Leg::RF => "RF",
            Leg::LH => "LH",
            Leg::RH => "RH",
        }
    }
}

/// The phase relation between the four hips that Eq. (10) locks onto.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum GaitPattern {
    /// Diagonal pairs in phase (LF with RH, RF with LH), the pairs in antiphase. The paper's gait.
    #[default]
    Trot,
    /// Lateral pairs in phase (LF with LH, RF with RH).
    Pace,
    /// Fore pair and hind pair in phase, in antiphase with each other.
    Bound,
    /// Lateral-sequence walk: LF, RH, RF, LH a quarter cycle apart.
    Walk,
    /// All four legs in phase.
    Pronk,
}

impl GaitPattern {
    /// Phase of each leg in the pattern, in rad, leg order [`Leg::ALL`]. The desired phase
    /// difference of Eq. (10) is `psi_ij = offset[j] - offset[i]`.
    pub fn phase_offsets(self) -> [f64; 4] {
        match self {
            GaitPattern::Trot => [0.0, PI, PI, 0.0],
            GaitPattern::Pace => [0.0, PI, 0.0, PI],
            GaitPattern::Bound => [0.0, 0.0, PI, PI],
            GaitPattern::Walk => [0.0, PI, 1.5 * PI, 0.5 * PI],
            GaitPattern::Pronk => [0.0; 4],
        }
    }
}

/// The open-loop gait: what the CPG produces when the feedback is zero.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitParams {
    /// Oscillation frequency in Hz (`omega = 2 pi f`, Eq. 2).
    pub frequency_hz: f64,
    /// Virtual duty factor `d` of the phase filter (Eq. 3): the fraction of the cycle spent in
    /// hip retraction (stance).
    pub duty: f64,
    /// Hip amplitude in rad; `mu_h` is its square (Eq. 1).
    pub hip_amplitude: f64,
    /// Knee amplitude of the stance peak (unitless flexion); `mu_k1` is its square (Eq. 4).
    pub knee_stance_amplitude: f64,
    /// Knee amplitude of the swing peak (unitless flexion); `mu_k2` is its square (Eq. 5).
    pub knee_swing_amplitude: f64,
    /// Hip offsets `o_h` in rad per leg (positive = protraction).
    pub hip_offset: [f64; 4],
    /// Knee offsets `o_k` per leg (unitless flexion).
    pub knee_offset: [f64; 4],
    /// Phase shift between hip and knee, `phi_k = phi_L + psi_hk`, in rad.
    pub psi_hk: f64,
    /// Inter-limb coordination.
    pub pattern: GaitPattern,
}

impl GaitParams {
    /// The paper's open-loop gait (Section III): 2.5 Hz, hip 15 deg, knee 0.5 swing and 0.05
    /// stance, duty factor 0.6, trot.
    ///
    /// Offsets and `psi_hk` are not given in the paper (its gait was tuned by PSO on the robot's
    /// model); the values here were tuned on this project's ODE model of the Oncilla (see
    /// `physics-ode/README.md`) for forward speed and a level, straight trunk.
    pub fn paper() -> Self {
        GaitParams {
            frequency_hz: 2.5,
            duty: 0.6,
            hip_amplitude: 15f64.to_radians(),
            knee_stance_amplitude: 0.05,
            knee_swing_amplitude: 0.5,
            // Tuned on physics-ode's Oncilla model (physics-ode/README.md, "Gait tuning"):
            // a scan of psi_hk over [-1.5, 3] rad with zero offsets, then random searches over
            // per-pair hip offsets (+-0.2 rad), knee offsets (0-0.15) and psi_hk in
            // [-1.6, -0.4], scored by flat-ground speed and straightness and by open-loop
            // success on 0.25-0.35 rad slopes. No offset beat zero; psi_hk = -1.0 (the knee
            // starts flexing late in stance) gives 0.52 m/s, |pitch| 1.5 deg, |roll| 1.1 deg.
            hip_offset: [0.0, 0.0, 0.0, 0.0],
            knee_offset: [0.0, 0.0, 0.0, 0.0],
            psi_hk: -1.0,
            pattern: GaitPattern::Trot,
        }
    }

    /// Angular frequency `omega` in rad/s.
    pub fn omega(&self) -> f64 {
        2.0 * PI * self.frequency_hz
    }

    /// Target squared amplitudes `(mu_h, mu_k1, mu_k2)`.
    pub fn mu(&self) -> (f64, f64, f64) {
        (
            self.hip_amplitude.powi(2),
            self.knee_stance_amplitude.powi(2),
            self.knee_swing_amplitude.powi(2),
        )
    }
}

impl Default for GaitParams {
    fn default() -> Self {
        Self::paper()
    }
}
