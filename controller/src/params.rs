//! The learned parameter vector of paper Section II-C:
//! `[W^D, gamma, w_ij, kappa_r, kappa_phi, kappa_o, lambda]`.
//!
//! Its layout is defined here once: [`crate::ControllerConfig::param_specs`] names and bounds every
//! entry, [`crate::ControllerConfig::param_vector`] and
//! [`crate::ControllerConfig::with_param_vector`] convert.

use serde::{Deserialize, Serialize};

/// The CPG gains and the neuron slope that the optimization tunes with the weights.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gains {
    /// `gamma`: convergence speed of the radii, in 1/s per rad^2 (Eq. 1, 4, 5, 11, 14, 15, 17).
    pub gamma: f64,
    /// `w_ij`: phase-coupling strength between hips, rad/s (Eq. 10, 12). One gain for all pairs.
    pub coupling: f64,
    /// `kappa_r`: scale of the radius feedback, in squared amplitude units (Eq. 11, 14, 15, 17).
    pub kappa_r: f64,
    /// `kappa_phi`: scale of the phase feedback, rad/s (Eq. 12).
    pub kappa_phi: f64,
    /// `kappa_o`: scale of the offset feedback, per second (Eq. 13, 16, 18).
    pub kappa_o: f64,
    /// `lambda`: slope of the neurons' sigmoid `2/(1+exp(-lambda x)) - 1`.
    pub lambda: f64,
}

impl Gains {
    /// Names of the six gains in vector order.
    pub const NAMES: [&'static str; 6] = [
        "gamma",
        "coupling",
        "kappa_r",
        "kappa_phi",
        "kappa_o",
        "lambda",
    ];

    /// Defaults used by the open-loop preset and as the FMU's start values.
    ///
    /// `gamma = 100` makes the hip radius settle with rate `2 gamma mu_h` = 14/s and the knee swing
    /// radius with 50/s, a few gait cycles; `coupling = 5` rad/s locks the trot within about a
    /// second from any start. The kappas let full-scale feedback (|F| = 1) change the hip amplitude
    /// by about 8 degrees, the phase speed by 10 %, and an offset by 0.5 rad per second.
    pub const DEFAULT: Gains = Gains {
        gamma: 100.0,
        coupling: 5.0,
        kappa_r: 0.05,
        kappa_phi: 1.5,
        kappa_o: 0.5,
        lambda: 1.0,
    };

    /// As an array in vector order.
    pub fn to_array(self) -> [f64; 6] {
        [
            self.gamma,
            self.coupling,
            self.kappa_r,
            self.kappa_phi,
            self.kappa_o,
            self.lambda,
        ]
    }

    /// From an array in vector order.
    pub fn from_array(a: [f64; 6]) -> Self {
        Gains {
            gamma: a[0],
            coupling: a[1],
            kappa_r: a[2],
            kappa_phi: a[3],
            kappa_o: a[4],
            lambda: a[5],
        }
    }

    /// Search bounds `(lower, upper)` of each gain, in vector order.
    ///
    /// The paper calls all gains positive. Upper bounds keep the explicit integration at 1 ms far
    /// from its stability limit (largest radius rate `2 gamma (mu + kappa_r)` ~ 300/s).
    pub const BOUNDS: [(f64, f64); 6] = [
        (1.0, 500.0),
        (0.0, 20.0),
        (0.0, 0.2),
        (0.0, 10.0),
        (0.0, 2.0),
        (0.1, 10.0),
    ];
}

impl Default for Gains {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Bounds of every network weight in the search space.
pub const WEIGHT_BOUNDS: (f64, f64) = (-5.0, 5.0);

/// Range from which an optimizer should draw initial weights: near zero, so that the first swarm
/// walks like the open loop (paper Section III-A).
pub const WEIGHT_INIT_RANGE: (f64, f64) = (-0.05, 0.05);

/// One entry of the parameter vector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamSpec {
    /// Structured name, e.g. `nn.W1[3,2]` or `gamma`.
    pub name: String,
    /// What it is, in words.
    pub description: String,
    /// Lower search bound.
    pub lower: f64,
    /// Upper search bound.
    pub upper: f64,
    /// Suggested range for a first population.
    pub init_range: (f64, f64),
}
