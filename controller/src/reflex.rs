//! The hand-designed baseline: posture, leg-extension and stumbling reflexes in the network's
//! 28 feedback slots (paper Section IV names a model-based controller of reflexes and posture
//! control inside a CPG, its reference [3], as the comparison to make).
//!
//! The structure is designed, not learned; a PSO tunes only the six gains of [`ReflexGains`]
//! (with the CPG gains, as for the network), so the learned and the designed controllers compete
//! on the same training worlds with the same sensors: the gyro, the foot contacts and the CPG's
//! phases.
//!
//! With leg `i`'s fore/hind sign `f_i` (+1 fore, -1 hind), side sign `l_i` (+1 left, -1 right),
//! stance flag `s_i` (1 while its hip retracts, raw hip phase `< 2 pi d`: Eq. 3's first half)
//! and contact `c_i` (0 or 1):
//!
//! ```text
//! attitude estimate   r' = w_x - r / tau,  p' = w_y - p / tau     (leaky gyro integral)
//! posture + extension o_h,i* = o_h,i(0) + k_ph p
//!                     o_k,i* = o_k,i(0) + k_pk f_i p + k_rk l_i r - k_ext s_i (1 - c_i)
//!                     o_a,i* = k_ra l_i r
//!                     F^o = act(o* - o, lambda)         for the hip, knee and abduction offsets
//! stumbling           F^r_knee,i = clamp(k_st (1 - s_i) c_i, -1, 1)
//! every other slot    0
//! ```
//!
//! The offsets of Eq. (13), (16) and (18) integrate their feedback (`o' = kappa_o F^o`), so the
//! reflexes set the *target* of each offset and the feedback drives the offset to it; `lambda`
//! (the neurons' slope for the network) is here the stiffness of that tracking. `p` is positive
//! nose down and `r` positive left side up, like the plant's pitch and roll. A missing contact
//! in stance extends the knee (a lower offset is less flexion); a contact in swing is a stumble
//! and raises the swing radius, lifting the foot over the obstacle. The leak `tau` forgets a
//! constant attitude (a slope) and keeps the estimate bounded under gyro bias and noise.

use crate::cpg::{Cpg, Feedback, FEEDBACK_PER_LEG};
use crate::gait::{GaitParams, Leg};
use crate::network::activation;
use crate::params::ParamSpec;
use serde::{Deserialize, Serialize};

/// Time constant of the leaky attitude integral, in seconds: about two gait cycles, long
/// enough to see a tilt build up over a stride, short enough to forget a slope's constant tilt.
pub const ATTITUDE_TIME_CONSTANT_S: f64 = 1.0;

// Feedback slots per leg (see `cpg::FEEDBACK_NAMES`).
const F_HO: usize = 2;
const F_KR: usize = 3;
const F_KO: usize = 4;
const F_AO: usize = 6;

/// The six reflex gains (see the module documentation for the equations).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReflexGains {
    /// `k_ph`: hip offset shift per rad of pitch (rad/rad), all legs alike.
    pub pitch_hip: f64,
    /// `k_pk`: knee offset shift per rad of pitch, fore legs one way and hind legs the other.
    pub pitch_knee: f64,
    /// `k_rk`: knee offset shift per rad of roll, left legs one way and right legs the other.
    pub roll_knee: f64,
    /// `k_ra`: abduction offset per rad of roll (rad/rad), left and right opposite.
    pub roll_abduction: f64,
    /// `k_ext`: knee extension of a stance leg that misses its ground contact (flexion units).
    pub extension: f64,
    /// `k_st`: swing-radius feedback of a swinging leg that touches the ground (stumble).
    pub stumble: f64,
}

impl ReflexGains {
    /// Names in vector order (the parameter names are `reflex.<name>`).
    pub const NAMES: [&'static str; 6] = [
        "pitch_hip",
        "pitch_knee",
        "roll_knee",
        "roll_abduction",
        "extension",
        "stumble",
    ];

    /// What each gain does, in vector order.
    pub const DESCRIPTIONS: [&'static str; 6] = [
        "hip offset shift per rad of estimated pitch, all legs (posture reflex)",
        "knee offset shift per rad of estimated pitch, fore legs +, hind legs - (posture reflex)",
        "knee offset shift per rad of estimated roll, left legs +, right legs - (posture reflex)",
        "abduction offset per rad of estimated roll, left legs +, right legs - (posture reflex)",
        "knee extension of a stance leg without ground contact (leg-extension reflex)",
        "swing-radius feedback of a swinging leg that touches the ground (stumbling reflex)",
    ];

    /// Search bounds, in vector order. Symmetric: the design fixes which signal drives which
    /// slot, the tuning also finds the sign. A tilt of 0.2 rad can move an offset by 0.4 rad; the
    /// extension reaches a third of the knee's flexion range; the stumble saturates |F| = 1.
    pub const BOUNDS: [(f64, f64); 6] = [
        (-2.0, 2.0),
        (-2.0, 2.0),
        (-2.0, 2.0),
        (-2.0, 2.0),
        (-0.3, 0.3),
        (-3.0, 3.0),
    ];

    /// All gains zero: no reflex acts, the open-loop gait.
    pub const ZERO: ReflexGains = ReflexGains {
        pitch_hip: 0.0,
        pitch_knee: 0.0,
        roll_knee: 0.0,
        roll_abduction: 0.0,
        extension: 0.0,
        stumble: 0.0,
    };

    /// As an array in vector order.
    pub fn to_array(self) -> [f64; 6] {
        [
            self.pitch_hip,
            self.pitch_knee,
            self.roll_knee,
            self.roll_abduction,
            self.extension,
            self.stumble,
        ]
    }

    /// From an array in vector order.
    pub fn from_array(a: [f64; 6]) -> Self {
        ReflexGains {
            pitch_hip: a[0],
            pitch_knee: a[1],
            roll_knee: a[2],
            roll_abduction: a[3],
            extension: a[4],
            stumble: a[5],
        }
    }

    /// Name, description and bounds of each gain, in vector order. The first swarm starts
    /// within a tenth of the bounds, near the open loop, as the network's weights do.
    pub fn specs() -> Vec<ParamSpec> {
        Self::NAMES
            .iter()
            .zip(Self::DESCRIPTIONS)
            .zip(Self::BOUNDS)
            .map(|((name, description), (lo, hi))| ParamSpec {
                name: format!("reflex.{name}"),
                description: description.to_string(),
                lower: lo,
                upper: hi,
                init_range: (lo / 10.0, hi / 10.0),
            })
            .collect()
    }
}

impl Default for ReflexGains {
    fn default() -> Self {
        Self::ZERO
    }
}

/// The sensor values the reflexes read in one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReflexSensors {
    /// Gyro x (roll rate) and y (pitch rate), rad/s, trunk frame.
    pub roll_rate: f64,
    /// Pitch rate, rad/s, positive nose down.
    pub pitch_rate: f64,
    /// Foot contacts LF, RF, LH, RH.
    pub contacts: [bool; 4],
}

/// The reflex controller: its gains and its one state, the attitude estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct Reflex {
    gains: ReflexGains,
    /// Estimated roll and pitch (rad).
    attitude: [f64; 2],
}

impl Reflex {
    /// Reflexes with these gains and a level attitude estimate.
    pub fn new(gains: ReflexGains) -> Self {
        Reflex {
            gains,
            attitude: [0.0; 2],
        }
    }

    /// The attitude estimate `[roll, pitch]` (rad).
    pub fn attitude(&self) -> [f64; 2] {
        self.attitude
    }

    /// Restores a saved attitude estimate.
    pub fn set_attitude(&mut self, attitude: [f64; 2]) {
        self.attitude = attitude;
    }

    /// Updates the attitude estimate over `dt` with the rates held, then writes the 28 feedback
    /// values for the CPG's current state into `out`.
    pub fn feedback(
        &mut self,
        dt: f64,
        sensors: &ReflexSensors,
        cpg: &Cpg,
        gait: &GaitParams,
        lambda: f64,
        out: &mut Feedback,
    ) {
        // Exact solution of the leaky integral over the step with the rate held.
        let decay = (-dt / ATTITUDE_TIME_CONSTANT_S).exp();
        let gain = ATTITUDE_TIME_CONSTANT_S * (1.0 - decay);
        for (a, rate) in self
            .attitude
            .iter_mut()
            .zip([sensors.roll_rate, sensors.pitch_rate])
        {
            *a = *a * decay + gain * rate;
        }
        let [roll, pitch] = self.attitude;
        let k = &self.gains;
        let offsets = cpg.offsets();
        let stance = cpg.stance();
        out.fill(0.0);
        for leg in Leg::ALL {
            let i = leg.index();
            let fore = if leg.is_fore() { 1.0 } else { -1.0 };
            let left = if leg.is_left() { 1.0 } else { -1.0 };
            let s = f64::from(u8::from(stance[i]));
            let c = f64::from(u8::from(sensors.contacts[i]));
            let hip_target = gait.hip_offset[i] + k.pitch_hip * pitch;
            let knee_target =
                gait.knee_offset[i] + k.pitch_knee * fore * pitch + k.roll_knee * left * roll
                    - k.extension * s * (1.0 - c);
            let abduction_target = k.roll_abduction * left * roll;
            let f = &mut out[i * FEEDBACK_PER_LEG..(i + 1) * FEEDBACK_PER_LEG];
            f[F_HO] = activation(hip_target - offsets[i].hip, lambda);
            f[F_KO] = activation(knee_target - offsets[i].knee, lambda);
            f[F_AO] = activation(abduction_target - offsets[i].abduction, lambda);
            f[F_KR] = (k.stumble * (1.0 - s) * c).clamp(-1.0, 1.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpg::FEEDBACK_LEN;
    use crate::params::Gains;

    /// The paper's gait and a CPG at its start: what every test feeds the reflexes.
    struct PaperGait {
        gait: GaitParams,
        cpg: Cpg,
    }

    impl PaperGait {
        fn new() -> Self {
            let gait = GaitParams::paper();
            let cpg = Cpg::new(&gait, Gains::DEFAULT);
            Self { gait, cpg }
        }

        /// `r.feedback` over `dt` at lambda = 2 with the given rates and contacts.
        fn feedback(
            &self,
            r: &mut Reflex,
            dt: f64,
            [roll_rate, pitch_rate]: [f64; 2],
            contacts: [bool; 4],
            out: &mut Feedback,
        ) {
            let sensors = ReflexSensors {
                roll_rate,
                pitch_rate,
                contacts,
            };
            r.feedback(dt, &sensors, &self.cpg, &self.gait, 2.0, out);
        }
    }

    #[test]
    fn zero_gains_on_the_gait_give_zero_feedback() {
        let paper = PaperGait::new();
        let mut r = Reflex::new(ReflexGains::ZERO);
        let mut out = [1.0; FEEDBACK_LEN];
        paper.feedback(&mut r, 0.006, [0.3, -0.2], [false; 4], &mut out);
        assert!(out.iter().all(|&v| v == 0.0), "{out:?}");
    }

    #[test]
    fn attitude_estimate_is_the_leaky_integral() {
        // A constant rate w settles at w tau; after one time constant it reaches 1 - 1/e of it.
        let paper = PaperGait::new();
        let mut r = Reflex::new(ReflexGains::ZERO);
        let mut out = [0.0; FEEDBACK_LEN];
        let dt = 0.006;
        let steps = (ATTITUDE_TIME_CONSTANT_S / dt).round() as usize;
        for _ in 0..steps {
            paper.feedback(&mut r, dt, [0.0, 0.5], [true; 4], &mut out);
        }
        let t = steps as f64 * dt;
        let expected =
            0.5 * ATTITUDE_TIME_CONSTANT_S * (1.0 - (-t / ATTITUDE_TIME_CONSTANT_S).exp());
        assert!((r.attitude()[1] - expected).abs() < 1e-12);
        assert_eq!(r.attitude()[0], 0.0);
    }

    #[test]
    fn reflexes_drive_the_designed_slots_with_the_designed_signs() {
        let paper = PaperGait::new();
        let stance = paper.cpg.stance();
        let gains = ReflexGains {
            pitch_hip: 1.0,
            pitch_knee: 1.0,
            roll_knee: 0.0,
            roll_abduction: 1.0,
            extension: 0.2,
            stumble: 2.0,
        };
        let mut r = Reflex::new(gains);
        // nose down and left side up, no foot on the ground
        r.set_attitude([0.1, 0.1]);
        let mut out = [0.0; FEEDBACK_LEN];
        paper.feedback(&mut r, 1e-9, [0.0, 0.0], [false; 4], &mut out);
        for leg in Leg::ALL {
            let f = &out[leg.index() * FEEDBACK_PER_LEG..][..FEEDBACK_PER_LEG];
            assert!(f[F_HO] > 0.0, "nose down protracts every hip");
            assert_eq!(
                f[F_AO] > 0.0,
                leg.is_left(),
                "left up abducts the left legs"
            );
            if stance[leg.index()] {
                // the missing contact (-0.2) outweighs the fore legs' pitch term (+0.1)
                assert!(f[F_KO] < 0.0, "{leg:?} extends: {f:?}");
            } else {
                assert_eq!(f[F_KO] > 0.0, leg.is_fore(), "{leg:?}: {f:?}");
            }
            assert_eq!(f[F_KR], 0.0, "no contact, no stumble");
            assert_eq!([f[0], f[1], f[5]], [0.0; 3], "unused slots stay zero");
        }
        // every foot touches the ground: the swinging legs stumble, |F| clamped to 1
        paper.feedback(&mut r, 1e-9, [0.0, 0.0], [true; 4], &mut out);
        for leg in Leg::ALL {
            let kr = out[leg.index() * FEEDBACK_PER_LEG + F_KR];
            assert_eq!(kr, if stance[leg.index()] { 0.0 } else { 1.0 });
        }
    }
}
