//! The controller configuration: gait, gains, network shape and weights. Serialized as JSON it
//! is the FMU's parameter file and the orchestrator's `best_params.json`.

use crate::cpg::{FEEDBACK_NAMES, FEEDBACK_PER_LEG};
use crate::error::ConfigError;
use crate::gait::{GaitParams, Leg};
use crate::network::{FeedbackNetwork, InputNormalization, InputSet};
use crate::params::{Gains, ParamSpec, WEIGHT_BOUNDS, WEIGHT_INIT_RANGE};
use crate::reflex::ReflexGains;
use serde::{Deserialize, Serialize};

/// Shape of the feedback network.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkConfig {
    /// Sensors feeding the network (or the reflexes, with [`ControllerConfig::reflex`]).
    pub inputs: InputSet,
    /// Hidden neurons. Default 12: with the 3 gyro inputs this gives the paper's 378 parameters.
    pub hidden: usize,
    /// The robot's weight in N: foot forces reach the network divided by it, so that a foot
    /// carrying a quarter of the robot reads 0.25.
    #[serde(default = "NetworkConfig::oncilla_weight_n")]
    pub body_weight_n: f64,
}

impl NetworkConfig {
    /// The Oncilla's weight, 5.1 kg x 9.81 m/s^2 (the plant's robot; a test checks they agree).
    pub const ONCILLA_WEIGHT_N: f64 = 5.1 * 9.81;

    fn oncilla_weight_n() -> f64 {
        Self::ONCILLA_WEIGHT_N
    }
}

impl Default for NetworkConfig {
    fn default() -> Self {
        NetworkConfig {
            inputs: InputSet::GYRO,
            hidden: 12,
            body_weight_n: Self::ONCILLA_WEIGHT_N,
        }
    }
}

/// Everything that defines a controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerConfig {
    /// The open-loop gait.
    pub gait: GaitParams,
    /// CPG gains and neuron slope (learned with the weights).
    pub gains: Gains,
    /// Network shape.
    pub network: NetworkConfig,
    /// Network weights, `W1` (hidden x inputs) then `W2` (28 x hidden), row-major. An empty list
    /// means all zeros (the open loop).
    #[serde(default)]
    pub weights: Vec<f64>,
    /// What the network's first layer reads of its inputs ([`InputNormalization`]); absent is
    /// the identity.
    #[serde(default, skip_serializing_if = "InputNormalization::is_identity")]
    pub input_normalization: InputNormalization,
    /// The hand-designed reflexes ([`crate::reflex`]) in place of the network: the feedback then
    /// comes from these gains and `weights` must be empty. Needs the gyro and contact inputs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reflex: Option<ReflexGains>,
    /// How the controller was made, when it was trained (`best_params.json`): read by the
    /// orchestrator's commands to test it as it was trained; the controller itself ignores it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trained: Option<TrainingRecord>,
}

/// What a trained controller's parameter file says of its training. Strings rather than the
/// orchestrator's types, so that this crate (and the FMU) need not know them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainingRecord {
    /// The experiment preset (`flat`, `slope`, `heightmap`).
    pub experiment: String,
    /// The sensor set (`gyro`, `gyro+phase`, ...).
    pub sensor: String,
    /// The optimizer (`pso`, `ars`, `sep-cma-es`).
    pub optimizer: String,
    /// The run seed.
    pub seed: u64,
    /// Evaluations of the training.
    pub evaluations: u64,
    /// Episodes of the training (evaluations x episodes per evaluation).
    pub training_episodes: u64,
    /// Episodes spent choosing among candidates on validation worlds.
    pub validation_episodes: u64,
    /// Its training fitness (Eq. 19, mean over an evaluation's episodes).
    pub fitness: f64,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        Self::paper_open_loop()
    }
}

fn check_finite(field: &str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ConfigError::NotFinite {
            field: field.to_string(),
            value,
        })
    }
}

fn check_range(
    field: &str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), ConfigError> {
    check_finite(field, value)?;
    if ok {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            field: field.to_string(),
            value,
            expected,
        })
    }
}

impl ControllerConfig {
    /// The paper's open-loop gait with a gyro-input network of 12 hidden neurons and all-zero
    /// weights (so the feedback is zero).
    pub fn paper_open_loop() -> Self {
        ControllerConfig {
            gait: GaitParams::paper(),
            gains: Gains::DEFAULT,
            network: NetworkConfig::default(),
            weights: Vec::new(),
            input_normalization: InputNormalization::default(),
            reflex: None,
            trained: None,
        }
    }

    /// The hand-designed reflex baseline with all reflex gains zero (the open loop until
    /// tuned): gyro and contact inputs, no network.
    pub fn reflex_open_loop() -> Self {
        ControllerConfig {
            network: NetworkConfig {
                inputs: InputSet {
                    contacts: true,
                    ..InputSet::GYRO
                },
                ..NetworkConfig::default()
            },
            reflex: Some(ReflexGains::ZERO),
            ..Self::paper_open_loop()
        }
    }

    /// Number of network weights for this shape (0 for the reflexes).
    pub fn weight_count(&self) -> usize {
        if self.reflex.is_some() {
            0
        } else {
            FeedbackNetwork::weight_count(self.network.inputs.len(), self.network.hidden)
        }
    }

    /// Number of input-to-hidden weights `W1`, the first entries of [`Self::param_vector`] (0
    /// for the reflexes).
    pub fn input_weight_count(&self) -> usize {
        if self.reflex.is_some() {
            0
        } else {
            self.network.inputs.len() * self.network.hidden
        }
    }

    /// Number of feedback parameters before the gains: the weights, or the reflex gains.
    fn feedback_param_count(&self) -> usize {
        match self.reflex {
            Some(_) => ReflexGains::NAMES.len(),
            None => self.weight_count(),
        }
    }

    /// Length of the learned parameter vector: weights (or reflex gains) + 6 gains.
    pub fn param_count(&self) -> usize {
        self.feedback_param_count() + Gains::NAMES.len()
    }

    /// The weights, with an empty list expanded to zeros.
    pub fn effective_weights(&self) -> Vec<f64> {
        if self.weights.is_empty() {
            vec![0.0; self.weight_count()]
        } else {
            self.weights.clone()
        }
    }

    /// Check every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let g = &self.gait;
        check_range(
            "gait.frequency_hz",
            g.frequency_hz,
            g.frequency_hz > 0.0 && g.frequency_hz <= 50.0,
            "a frequency in (0, 50] Hz",
        )?;
        check_range(
            "gait.duty",
            g.duty,
            g.duty > 0.0 && g.duty < 1.0,
            "a duty factor strictly between 0 and 1",
        )?;
        for (name, v) in [
            ("gait.hip_amplitude", g.hip_amplitude),
            ("gait.knee_stance_amplitude", g.knee_stance_amplitude),
            ("gait.knee_swing_amplitude", g.knee_swing_amplitude),
        ] {
            check_range(name, v, v >= 0.0, "an amplitude >= 0")?;
        }
        for leg in Leg::ALL {
            check_finite(
                &format!("gait.hip_offset[{}]", leg.index()),
                g.hip_offset[leg.index()],
            )?;
            check_finite(
                &format!("gait.knee_offset[{}]", leg.index()),
                g.knee_offset[leg.index()],
            )?;
        }
        check_finite("gait.psi_hk", g.psi_hk)?;
        for (name, v) in Gains::NAMES.iter().zip(self.gains.to_array()) {
            check_range(
                &format!("gains.{name}"),
                v,
                v >= 0.0,
                "a gain >= 0 (the paper's gains are positive)",
            )?;
        }
        check_range(
            "network.body_weight_n",
            self.network.body_weight_n,
            self.network.body_weight_n > 0.0,
            "a weight > 0 N",
        )?;
        if let Some(reflex) = &self.reflex {
            if !self.input_normalization.is_identity() {
                return Err(ConfigError::ReflexNormalization);
            }
            let inputs = self.network.inputs;
            if !(inputs.gyro && inputs.contacts) {
                return Err(ConfigError::ReflexInputs);
            }
            if !self.weights.is_empty() {
                return Err(ConfigError::ReflexWeights(self.weights.len()));
            }
            for (name, v) in ReflexGains::NAMES.iter().zip(reflex.to_array()) {
                check_finite(&format!("reflex.{name}"), v)?;
            }
        }
        if self.network.inputs.is_empty() {
            return Err(ConfigError::EmptyNetwork { what: "inputs" });
        }
        if self.network.hidden == 0 {
            return Err(ConfigError::EmptyNetwork { what: "hidden" });
        }
        if !self.weights.is_empty() && self.weights.len() != self.weight_count() {
            return Err(ConfigError::WeightCount {
                inputs: self.network.inputs.len(),
                hidden: self.network.hidden,
                expected: self.weight_count(),
                found: self.weights.len(),
            });
        }
        for (k, &w) in self.weights.iter().enumerate() {
            check_finite(&format!("weights[{k}]"), w)?;
        }
        self.validate_normalization()
    }

    /// The normalization has one offset and one scale per input, finite, the scales > 0.
    fn validate_normalization(&self) -> Result<(), ConfigError> {
        let n = &self.input_normalization;
        if n.is_identity() {
            return Ok(());
        }
        let inputs = self.network.inputs.len();
        if n.offset.len() != inputs || n.scale.len() != inputs {
            return Err(ConfigError::NormalizationLength {
                inputs,
                offsets: n.offset.len(),
                scales: n.scale.len(),
            });
        }
        for (k, &o) in n.offset.iter().enumerate() {
            check_finite(&format!("input_normalization.offset[{k}]"), o)?;
        }
        for (k, &s) in n.scale.iter().enumerate() {
            check_range(
                &format!("input_normalization.scale[{k}]"),
                s,
                s > 0.0,
                "a scale > 0 (an input's spread)",
            )?;
        }
        Ok(())
    }

    /// The learned parameter vector `[W, gamma, w, kappa_r, kappa_phi, kappa_o, lambda]`, with
    /// the reflex gains in place of `W` for the reflexes.
    pub fn param_vector(&self) -> Vec<f64> {
        let mut v = match self.reflex {
            Some(r) => r.to_array().to_vec(),
            None => self.effective_weights(),
        };
        v.extend(self.gains.to_array());
        v
    }

    /// A copy with the learned parameters replaced by `v` (see [`Self::param_vector`]).
    pub fn with_param_vector(&self, v: &[f64]) -> Result<Self, ConfigError> {
        if v.len() != self.param_count() {
            return Err(ConfigError::ParamVectorLength {
                expected: self.param_count(),
                found: v.len(),
            });
        }
        let (w, g) = v.split_at(self.feedback_param_count());
        let mut out = self.clone();
        match &mut out.reflex {
            Some(r) => *r = ReflexGains::from_array(w.try_into().expect("six reflex gains")),
            None => out.weights = w.to_vec(),
        }
        out.gains = Gains::from_array(g.try_into().expect("six gains"));
        out.validate()?;
        Ok(out)
    }

    /// Name, description and bounds of every entry of the parameter vector, in order.
    pub fn param_specs(&self) -> Vec<ParamSpec> {
        let mut specs = Vec::with_capacity(self.param_count());
        if self.reflex.is_some() {
            specs.extend(ReflexGains::specs());
        } else {
            specs.extend(self.weight_specs());
        }
        let descriptions = [
            "convergence gain of the oscillator radii (Eq. 1)",
            "phase coupling strength between hips (Eq. 10)",
            "scale of the radius feedback (Eq. 11)",
            "scale of the phase feedback (Eq. 12)",
            "scale of the offset feedback (Eq. 13)",
            if self.reflex.is_some() {
                "stiffness of the reflexes' offset tracking (the sigmoid's slope)"
            } else {
                "slope of the neuron sigmoid"
            },
        ];
        for ((name, desc), (lo, hi)) in Gains::NAMES.iter().zip(descriptions).zip(Gains::BOUNDS) {
            specs.push(ParamSpec {
                name: name.to_string(),
                description: desc.to_string(),
                lower: lo,
                upper: hi,
                init_range: (lo, hi),
            });
        }
        specs
    }

    /// The network weights' entries of [`Self::param_specs`].
    fn weight_specs(&self) -> Vec<ParamSpec> {
        let inputs = self.network.inputs.names();
        let hidden = self.network.hidden;
        let weight = |name: String, description: String| ParamSpec {
            name,
            description,
            lower: WEIGHT_BOUNDS.0,
            upper: WEIGHT_BOUNDS.1,
            init_range: WEIGHT_INIT_RANGE,
        };
        let mut specs = Vec::with_capacity(self.weight_count());
        for h in 1..=hidden {
            for (i, input) in inputs.iter().enumerate() {
                specs.push(weight(
                    format!("nn.W1[{h},{}]", i + 1),
                    format!("weight from input {input} to hidden neuron {h}"),
                ));
            }
        }
        for o in 0..crate::cpg::FEEDBACK_LEN {
            let leg = Leg::ALL[o / FEEDBACK_PER_LEG].name();
            let what = FEEDBACK_NAMES[o % FEEDBACK_PER_LEG];
            for h in 1..=hidden {
                specs.push(weight(
                    format!("nn.W2[{},{h}]", o + 1),
                    format!("weight from hidden neuron {h} to feedback {leg}.{what}"),
                ));
            }
        }
        specs
    }
}
