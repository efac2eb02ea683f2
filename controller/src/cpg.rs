//! The CPG of the four legs with sensory feedback inside its dynamics (paper Eq. 1-18).
//!
//! Each leg has a hip oscillator (radius, phase, offset), a knee oscillator sharing the hip's
//! phase (stance and swing radii, offset) and an abduction integrator (radius, offset). The hips
//! are phase-coupled (Eq. 10/12). Feedback terms `F` are held constant over a step, as a sampled
//! sensor would; the state is integrated with classic RK4 at a fixed internal step of at most
//! [`Cpg::MAX_INTERNAL_STEP`].

use crate::gait::GaitParams;
use crate::oscillator::{
    knee_half_phase, knee_in_first_half, knee_shape, phase_filter, wrap_phase,
};
use crate::params::Gains;
use crate::JointTargets;

/// Number of feedback values: per leg `[hip F^r, hip F^phi, hip F^o, knee F^r, knee F^o,
/// abduction F^r, abduction F^o]`, leg-major.
pub const FEEDBACK_LEN: usize = 28;

/// Feedback values per leg.
pub const FEEDBACK_PER_LEG: usize = 7;

/// Names of the per-leg feedback values, in order.
pub const FEEDBACK_NAMES: [&str; FEEDBACK_PER_LEG] = [
    "hip.Fr", "hip.Fphi", "hip.Fo", "knee.Fr", "knee.Fo", "abd.Fr", "abd.Fo",
];

/// The 28 feedback values.
pub type Feedback = [f64; FEEDBACK_LEN];

/// State values per leg: `[r_h, phi_h, o_h, r_k1, r_k2, o_k, r_a, o_a]`.
pub const STATE_PER_LEG: usize = 8;

/// Number of state values of the CPG.
pub const STATE_LEN: usize = 4 * STATE_PER_LEG;

/// Names of the per-leg state values, in order.
pub const STATE_NAMES: [&str; STATE_PER_LEG] = [
    "hip.r", "hip.phi", "hip.o", "knee.r1", "knee.r2", "knee.o", "abd.r", "abd.o",
];

/// The CPG state, leg-major (see [`STATE_NAMES`]).
pub type CpgState = [f64; STATE_LEN];

// Per-leg indices into the state and the feedback.
const R_H: usize = 0;
const PHI: usize = 1;
const O_H: usize = 2;
const R_K1: usize = 3;
const R_K2: usize = 4;
const O_K: usize = 5;
const R_A: usize = 6;
const O_A: usize = 7;
const F_HR: usize = 0;
const F_HPHI: usize = 1;
const F_HO: usize = 2;
const F_KR: usize = 3;
const F_KO: usize = 4;
const F_AR: usize = 5;
const F_AO: usize = 6;

/// The offsets of one leg's oscillators.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegOffsets {
    /// Hip offset `o_h` (rad).
    pub hip: f64,
    /// Knee offset `o_k` (flexion units).
    pub knee: f64,
    /// Abduction offset `o_a` (rad).
    pub abduction: f64,
}

/// Starting abduction radius. `r = 0` is an equilibrium of Eq. (17) whatever the feedback, so
/// the radius starts slightly positive (0.06 degrees) to let feedback grow it.
pub const ABDUCTION_START_RADIUS: f64 = 1e-3;

/// The coupled oscillators of the four legs.
#[derive(Debug, Clone, PartialEq)]
pub struct Cpg {
    omega: f64,
    duty: f64,
    mu_h: f64,
    mu_k1: f64,
    mu_k2: f64,
    psi_hk: f64,
    /// Phase of each leg in the gait pattern; the desired `psi_ij` of Eq. (10) is
    /// `pattern[j] - pattern[i]`.
    pattern: [f64; 4],
    gains: Gains,
    state: CpgState,
}

impl Cpg {
    /// Largest internal integration step, in seconds. At 2 ms the fastest linearized rate of the
    /// radius dynamics within the gain bounds (`2 gamma (mu + kappa_r)` ~ 300/s) times the step is
    /// 0.6, well inside RK4's stability region (2.78); the open-loop phase is integrated exactly
    /// (constant rate) and the trajectories of 6 ms and 5 ms communication steps agree to 1e-6
    /// (test `communication_step_size_...`). 2 ms rather than 1 ms halves the cost of a step
    /// (see `fmu/examples/bench_step.rs`); a 6 ms control step is 3 internal steps.
    pub const MAX_INTERNAL_STEP: f64 = 2e-3;

    /// A CPG on its open-loop limit cycle: radii at `sqrt(mu)`, phases at the pattern's offsets,
    /// offsets at the gait's values. The caller validates the parameters
    /// ([`crate::ControllerConfig::validate`]).
    pub fn new(gait: &GaitParams, gains: Gains) -> Self {
        let (mu_h, mu_k1, mu_k2) = gait.mu();
        let offsets = gait.pattern.phase_offsets();
        let mut state = [0.0; STATE_LEN];
        for leg in 0..4 {
            let s = &mut state[leg * STATE_PER_LEG..(leg + 1) * STATE_PER_LEG];
            // Starting on the limit cycle: the knee's stance radius converges at only
            // 2 gamma mu_k1 = 0.5/s, so a start from a small radius would take seconds.
            s[R_H] = mu_h.sqrt();
            s[PHI] = wrap_phase(offsets[leg]);
            s[O_H] = gait.hip_offset[leg];
            s[R_K1] = mu_k1.sqrt();
            s[R_K2] = mu_k2.sqrt();
            s[O_K] = gait.knee_offset[leg];
            s[R_A] = ABDUCTION_START_RADIUS;
            s[O_A] = 0.0;
        }
        Cpg {
            omega: gait.omega(),
            duty: gait.duty,
            mu_h,
            mu_k1,
            mu_k2,
            psi_hk: gait.psi_hk,
            pattern: offsets,
            gains,
            state,
        }
    }

    /// The current state.
    pub fn state(&self) -> &CpgState {
        &self.state
    }

    /// Replace the state (e.g. to restore a saved FMU state or to start from random phases).
    pub fn set_state(&mut self, state: CpgState) {
        self.state = state;
    }

    /// The gains in use.
    pub fn gains(&self) -> Gains {
        self.gains
    }

    /// Hip phases `phi_h` of the four legs, in `[0, 2 pi)`.
    pub fn phases(&self) -> [f64; 4] {
        std::array::from_fn(|leg| self.state[leg * STATE_PER_LEG + PHI])
    }

    /// The offsets of each leg's oscillators, `o_h`, `o_k`, `o_a` (Eq. 13, 16, 18).
    pub fn offsets(&self) -> [LegOffsets; 4] {
        std::array::from_fn(|leg| {
            let s = &self.state[leg * STATE_PER_LEG..(leg + 1) * STATE_PER_LEG];
            LegOffsets {
                hip: s[O_H],
                knee: s[O_K],
                abduction: s[O_A],
            }
        })
    }

    /// Whether each leg is in stance: its hip retracts, the first half of the filtered cycle
    /// (Eq. 3: raw phase below `2 pi d`).
    pub fn stance(&self) -> [bool; 4] {
        self.phases()
            .map(|phi| phase_filter(phi, self.duty) < std::f64::consts::PI)
    }

    /// The knee phase `phi_k = phi_L + psi_hk` for a hip phase. The knee's double peak follows the
    /// filtered phase so that each peak lasts as long as stance or swing (paper Fig. 1).
    fn knee_phase(&self, phi: f64) -> f64 {
        phase_filter(phi, self.duty) + self.psi_hk
    }

    /// Joint targets of the current state (Eq. 3, 6, and abduction `theta_a = r_a + o_a`).
    pub fn outputs(&self) -> JointTargets {
        let mut out = [0.0; 12];
        for leg in 0..4 {
            let s = &self.state[leg * STATE_PER_LEG..(leg + 1) * STATE_PER_LEG];
            // Eq. (3)
            let hip = s[R_H] * phase_filter(s[PHI], self.duty).cos() + s[O_H];
            // Eq. (6)-(9)
            let phi_k = self.knee_phase(s[PHI]);
            let r_k = if knee_in_first_half(phi_k) {
                s[R_K1]
            } else {
                s[R_K2]
            };
            let knee = r_k * knee_shape(knee_half_phase(phi_k)) + s[O_K];
            // Eq. (17)-(18): the abduction only moves under feedback.
            let abduction = s[R_A] + s[O_A];
            out[3 * leg] = hip;
            out[3 * leg + 1] = knee;
            out[3 * leg + 2] = abduction;
        }
        out
    }

    /// Time derivative of the state under feedback `fb` (Eq. 11-18).
    fn derivative(&self, s: &CpgState, fb: &Feedback, ds: &mut CpgState) {
        let g = &self.gains;
        let mut sin_theta = [0.0; 4];
        let mut cos_theta = [0.0; 4];
        for j in 0..4 {
            (sin_theta[j], cos_theta[j]) = (s[j * STATE_PER_LEG + PHI] - self.pattern[j]).sin_cos();
        }
        for i in 0..4 {
            let x = &s[i * STATE_PER_LEG..(i + 1) * STATE_PER_LEG];
            let f = &fb[i * FEEDBACK_PER_LEG..(i + 1) * FEEDBACK_PER_LEG];
            let d = &mut ds[i * STATE_PER_LEG..(i + 1) * STATE_PER_LEG];

            // Eq. (11)
            d[R_H] = g.gamma * (self.mu_h + g.kappa_r * f[F_HR] - x[R_H] * x[R_H]) * x[R_H];
            // Eq. (12): coupling to every other hip with one gain w. With
            // psi_ij = pattern_j - pattern_i and theta = phi - pattern, the term
            // sin(phi_j - phi_i - psi_ij) = sin(theta_j - theta_i)
            //                             = sin(theta_j) cos(theta_i) - cos(theta_j) sin(theta_i),
            // so four sin/cos pairs serve all twelve pairs.
            let mut coupling = 0.0;
            for j in 0..4 {
                if j != i {
                    coupling += sin_theta[j] * cos_theta[i] - cos_theta[j] * sin_theta[i];
                }
            }
            d[PHI] = self.omega + g.coupling * coupling + g.kappa_phi * f[F_HPHI];
            // Eq. (13)
            d[O_H] = g.kappa_o * f[F_HO];
            // Eq. (14)-(15): the knee radius feedback acts on the stance radius in the first half
            // of the knee cycle and on the swing radius in the second. Eq. (15) as printed uses
            // mu_k1; the swing radius must converge to its own amplitude mu_k2 (Eq. 5).
            let stance = knee_in_first_half(self.knee_phase(x[PHI]));
            let (f_r1, f_r2) = if stance {
                (f[F_KR], 0.0)
            } else {
                (0.0, f[F_KR])
            };
            d[R_K1] = g.gamma * (self.mu_k1 + g.kappa_r * f_r1 - x[R_K1] * x[R_K1]) * x[R_K1];
            d[R_K2] = g.gamma * (self.mu_k2 + g.kappa_r * f_r2 - x[R_K2] * x[R_K2]) * x[R_K2];
            // Eq. (16)
            d[O_K] = g.kappa_o * f[F_KO];
            // Eq. (17)-(18)
            d[R_A] = g.gamma * (g.kappa_r * f[F_AR] - x[R_A] * x[R_A]) * x[R_A];
            d[O_A] = g.kappa_o * f[F_AO];
        }
    }

    /// Advance the state by `dt` seconds under constant feedback `fb`, in `ceil(dt / 2 ms)` equal
    /// RK4 steps. Returns the index of the first non-finite state value if the integration
    /// diverged (the state is then left unchanged).
    pub fn step(&mut self, dt: f64, fb: &Feedback) -> Result<(), usize> {
        let n = (dt / Self::MAX_INTERNAL_STEP - 1e-9).ceil().max(1.0) as usize;
        let h = dt / n as f64;
        let mut s = self.state;
        let (mut k1, mut k2, mut k3, mut k4) = (
            [0.0; STATE_LEN],
            [0.0; STATE_LEN],
            [0.0; STATE_LEN],
            [0.0; STATE_LEN],
        );
        let mut tmp = [0.0; STATE_LEN];
        for _ in 0..n {
            self.derivative(&s, fb, &mut k1);
            axpy(&s, 0.5 * h, &k1, &mut tmp);
            self.derivative(&tmp, fb, &mut k2);
            axpy(&s, 0.5 * h, &k2, &mut tmp);
            self.derivative(&tmp, fb, &mut k3);
            axpy(&s, h, &k3, &mut tmp);
            self.derivative(&tmp, fb, &mut k4);
            for k in 0..STATE_LEN {
                s[k] += h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
            }
            for leg in 0..4 {
                let p = &mut s[leg * STATE_PER_LEG + PHI];
                *p = wrap_phase(*p);
            }
        }
        if let Some(bad) = s.iter().position(|v| !v.is_finite()) {
            return Err(bad);
        }
        self.state = s;
        Ok(())
    }
}

/// `out = x + a * y`.
fn axpy(x: &CpgState, a: f64, y: &CpgState, out: &mut CpgState) {
    for k in 0..STATE_LEN {
        out[k] = x[k] + a * y[k];
    }
}
