//! The feedback network of paper Section II-C: sensors `S` -> one hidden layer -> 28 feedback
//! values, every neuron with the odd sigmoid `2/(1+exp(-lambda x)) - 1`.
//!
//! The odd sigmoid (the paper's `1/(1+exp(-lambda x))` rescaled to `[-1, 1]`) maps 0 to 0, so
//! all-zero weights give zero feedback and the open-loop gait. There are no biases: with them the
//! zero-input output would not be zero, and without them the parameter count is the paper's 378
//! for 3 gyro inputs and 12 hidden neurons (3x12 + 12x28 + 6 gains).

use crate::cpg::FEEDBACK_LEN;
use crate::gait::Leg;
use serde::{Deserialize, Serialize};

/// Which sensors feed the network.
///
/// The network's inputs come in groups, always in this order ([`InputSet::groups`]): the gyro
/// (x, y, z), the optical flow (x, y) of each image part, the foot contacts then the foot
/// forces of the four legs, and the CPG's own hip phases as (sin, cos) per leg. All but the
/// phases are sensor values a master feeds in ([`InputSet::sensor_names`]); the phases are
/// taken inside the controller (paper Section IV: "phase-dependent feedback").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputSet {
    /// Use the gyroscope's three body-frame rates (rad/s).
    pub gyro: bool,
    /// Number K of image parts whose mean flow (x, y) is used; 0 = no camera.
    pub flow_parts: usize,
    /// Use the four foot contacts (0 or 1) and foot normal forces (N, divided by
    /// [`crate::NetworkConfig::body_weight_n`] before they reach the network).
    #[serde(default)]
    pub contacts: bool,
    /// Use the CPG's four hip phases, as `sin` and `cos` so that the input is continuous.
    #[serde(default)]
    pub phase: bool,
}

/// One group of network inputs (see [`InputSet`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputGroup {
    /// Gyro x, y, z (rad/s).
    Gyro,
    /// Flow (x, y) of this many image parts (pixels per frame).
    Flow(usize),
    /// Contacts of LF, RF, LH, RH (0/1), then their normal forces (in body weights).
    Contacts,
    /// `sin`, `cos` of the hip phase of LF, RF, LH, RH.
    Phase,
}

impl InputGroup {
    /// Number of inputs in the group.
    pub fn len(self) -> usize {
        match self {
            InputGroup::Gyro => 3,
            InputGroup::Flow(parts) => 2 * parts,
            InputGroup::Contacts => 8,
            InputGroup::Phase => 8,
        }
    }

    /// Whether the group is empty (a flow of 0 parts).
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }

    /// Whether a master feeds these values in (all but the CPG's phases).
    pub fn is_sensor(self) -> bool {
        self != InputGroup::Phase
    }

    /// Names of the group's inputs, in order. Contacts and forces are named like the plant FMU's
    /// outputs (`LF.contact`, `LF.force`), so a master wires them by name.
    pub fn names(self) -> Vec<String> {
        match self {
            InputGroup::Gyro => ["gyro_x", "gyro_y", "gyro_z"].map(String::from).to_vec(),
            InputGroup::Flow(parts) => (1..=parts)
                .flat_map(|p| [format!("flow[{p}].x"), format!("flow[{p}].y")])
                .collect(),
            InputGroup::Contacts => {
                let legs = Leg::ALL.map(|l| l.name());
                let contacts = legs.iter().map(|l| format!("{l}.contact"));
                contacts
                    .chain(legs.iter().map(|l| format!("{l}.force")))
                    .collect()
            }
            InputGroup::Phase => Leg::ALL
                .iter()
                .flat_map(|l| {
                    [
                        format!("{}.phase.sin", l.name()),
                        format!("{}.phase.cos", l.name()),
                    ]
                })
                .collect(),
        }
    }
}

impl InputSet {
    /// Gyro only (3 inputs), the paper's first sensor.
    pub const GYRO: InputSet = InputSet {
        gyro: true,
        flow_parts: 0,
        contacts: false,
        phase: false,
    };
    /// Camera flow over 4 quadrants only (8 inputs), the paper's second sensor.
    pub const FLOW4: InputSet = InputSet {
        gyro: false,
        flow_parts: 4,
        contacts: false,
        phase: false,
    };
    /// Gyro and 4-quadrant flow (11 inputs), the fusion the paper proposes.
    pub const BOTH4: InputSet = InputSet {
        gyro: true,
        flow_parts: 4,
        contacts: false,
        phase: false,
    };
    /// Every input: gyro, 4-quadrant flow, contacts and forces, phases (27 inputs; the FMU's
    /// network shape).
    pub const EVERY4: InputSet = InputSet {
        gyro: true,
        flow_parts: 4,
        contacts: true,
        phase: true,
    };

    /// The selected groups, in input order (a flow of 0 parts is left out).
    pub fn groups(&self) -> impl Iterator<Item = InputGroup> {
        [
            self.gyro.then_some(InputGroup::Gyro),
            (self.flow_parts > 0).then_some(InputGroup::Flow(self.flow_parts)),
            self.contacts.then_some(InputGroup::Contacts),
            self.phase.then_some(InputGroup::Phase),
        ]
        .into_iter()
        .flatten()
    }

    /// Number of network inputs.
    pub fn len(&self) -> usize {
        self.groups().map(InputGroup::len).sum()
    }

    /// Whether no input is selected.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of sensor values a master feeds in (the inputs without the CPG's phases).
    pub fn sensor_len(&self) -> usize {
        self.groups()
            .filter(|g| g.is_sensor())
            .map(InputGroup::len)
            .sum()
    }

    /// Name of each network input, in order (`gyro_x`, ..., `flow[1].x`, `flow[1].y`, ...,
    /// `LF.contact`, ..., `LF.force`, ..., `LF.phase.sin`, `LF.phase.cos`, ...; parts 1-based).
    pub fn names(&self) -> Vec<String> {
        self.groups().flat_map(InputGroup::names).collect()
    }

    /// Names of the sensor values a master feeds in, in order (the first
    /// [`Self::sensor_len`] of [`Self::names`]: the phases come last).
    pub fn sensor_names(&self) -> Vec<String> {
        self.groups()
            .filter(|g| g.is_sensor())
            .flat_map(InputGroup::names)
            .collect()
    }

    /// Where the group of `group`'s kind sits among the network inputs (`None` if the set does
    /// not select it). Groups match by kind: `Flow(k)` finds this set's flow whatever `k`.
    pub fn group_range(&self, group: InputGroup) -> Option<std::ops::Range<usize>> {
        let mut offset = 0;
        for g in self.groups() {
            if std::mem::discriminant(&g) == std::mem::discriminant(&group) {
                return Some(offset..offset + g.len());
            }
            offset += g.len();
        }
        None
    }
}

/// The affine map from the network's inputs to what its first layer reads: input `i` enters
/// as `(x_i - offset_i) / scale_i` (ARS V2's state normalization, Mania, Guy and Recht 2018).
///
/// Training measures it on the open loop's inputs and freezes it in the controller, so the
/// learned weights `W1` are in units of each input's spread: one perturbation size explores a
/// gyro rate in rad/s and a foot force in body weights alike. Empty lists are the identity
/// (the paper's network, and every configuration written before normalization existed).
/// The map never changes the open loop: with zero weights the feedback stays exactly zero.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputNormalization {
    /// Subtracted from each input, in the input's units (the open loop's mean).
    pub offset: Vec<f64>,
    /// Each centred input is divided by it (the open loop's standard deviation; > 0).
    pub scale: Vec<f64>,
}

impl InputNormalization {
    /// The identity (empty lists).
    pub fn is_identity(&self) -> bool {
        self.offset.is_empty() && self.scale.is_empty()
    }

    /// Offsets and scales for `inputs` inputs, the identity expanded to `0` and `1`.
    pub fn expanded(&self, inputs: usize) -> (Vec<f64>, Vec<f64>) {
        if self.is_identity() {
            (vec![0.0; inputs], vec![1.0; inputs])
        } else {
            (self.offset.clone(), self.scale.clone())
        }
    }

    /// Replaces `inputs` by what the first layer reads. The identity leaves them untouched
    /// (and `(x - 0) / 1 == x` bit for bit, so an expanded identity does too).
    pub fn apply(&self, inputs: &mut [f64]) {
        for ((x, o), s) in inputs.iter_mut().zip(&self.offset).zip(&self.scale) {
            *x = (*x - o) / s;
        }
    }
}

/// The neuron activation: `2/(1+exp(-lambda x)) - 1`, odd, in `(-1, 1)`, slope `lambda/2` at 0.
pub fn activation(x: f64, lambda: f64) -> f64 {
    2.0 / (1.0 + (-lambda * x).exp()) - 1.0
}

/// A fully connected network with one hidden layer and 28 outputs.
///
/// Weights are stored as one flat vector: first the `hidden x inputs` input-to-hidden matrix
/// `W1` (row `h` = hidden neuron `h`), then the `28 x hidden` hidden-to-output matrix `W2`.
#[derive(Debug, Clone, PartialEq)]
pub struct FeedbackNetwork {
    inputs: usize,
    hidden: usize,
    weights: Vec<f64>,
    scratch: Vec<f64>,
}

impl FeedbackNetwork {
    /// Number of weights of a network of this shape.
    pub fn weight_count(inputs: usize, hidden: usize) -> usize {
        inputs * hidden + FEEDBACK_LEN * hidden
    }

    /// A network with the given weights; the caller has checked the length.
    pub(crate) fn new(inputs: usize, hidden: usize, weights: Vec<f64>) -> Self {
        debug_assert_eq!(weights.len(), Self::weight_count(inputs, hidden));
        FeedbackNetwork {
            inputs,
            hidden,
            weights,
            scratch: vec![0.0; hidden],
        }
    }

    /// Number of inputs.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// Number of hidden neurons.
    pub fn hidden(&self) -> usize {
        self.hidden
    }

    /// The flat weight vector (`W1` then `W2`).
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Evaluate the 28 feedback values for sensor values `s` (length [`Self::inputs`]).
    pub fn evaluate(&mut self, s: &[f64], lambda: f64, out: &mut [f64; FEEDBACK_LEN]) {
        let (w1, w2) = self.weights.split_at(self.inputs * self.hidden);
        for (h, row) in w1.chunks_exact(self.inputs).enumerate() {
            let x: f64 = row.iter().zip(s).map(|(w, v)| w * v).sum();
            self.scratch[h] = activation(x, lambda);
        }
        for (o, row) in w2.chunks_exact(self.hidden).enumerate() {
            let x: f64 = row.iter().zip(&self.scratch).map(|(w, v)| w * v).sum();
            out[o] = activation(x, lambda);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn activation_is_odd_and_bounded() {
        assert_eq!(activation(0.0, 3.0), 0.0);
        for &x in &[0.1, 1.0, 7.0] {
            assert!((activation(x, 2.0) + activation(-x, 2.0)).abs() < 1e-15);
            assert!(activation(x, 2.0) < 1.0);
        }
        // slope at the origin is lambda / 2
        let eps = 1e-6;
        assert!((activation(eps, 4.0) / eps - 2.0).abs() < 1e-6);
    }

    #[test]
    fn paper_parameter_count() {
        // Section III-C: 378 parameters with the gyro (3 inputs) and this network.
        assert_eq!(FeedbackNetwork::weight_count(3, 12) + 6, 378);
    }

    #[test]
    fn zero_weights_zero_feedback_and_hand_computed_value() {
        let mut net = FeedbackNetwork::new(2, 1, vec![0.0; FeedbackNetwork::weight_count(2, 1)]);
        let mut out = [1.0; FEEDBACK_LEN];
        net.evaluate(&[3.0, -2.0], 1.5, &mut out);
        assert!(out.iter().all(|&v| v == 0.0));

        let mut w = vec![0.0; FeedbackNetwork::weight_count(2, 1)];
        w[0] = 0.5; // s0 -> h0
        w[1] = 0.25; // s1 -> h0
        w[2 + 5] = 2.0; // h0 -> output 5
        let mut net = FeedbackNetwork::new(2, 1, w);
        net.evaluate(&[1.0, 2.0], 1.0, &mut out);
        let h = activation(1.0, 1.0);
        assert!((out[5] - activation(2.0 * h, 1.0)).abs() < 1e-15);
        assert_eq!(out[4], 0.0);
    }

    #[test]
    fn the_feedback_is_even_in_the_weights() {
        // The odd sigmoid makes (W1, W2) and (-W1, -W2) the same controller: at W = 0 an
        // antithetic pair +-delta plays one controller twice (why `[start]` exists in the
        // orchestrator's configuration).
        let n = FeedbackNetwork::weight_count(3, 4);
        let w: Vec<f64> = (0..n)
            .map(|k| ((k * 7919) % 13) as f64 / 6.0 - 1.0)
            .collect();
        let minus: Vec<f64> = w.iter().map(|x| -x).collect();
        let (mut plus_out, mut minus_out) = ([0.0; FEEDBACK_LEN], [0.0; FEEDBACK_LEN]);
        FeedbackNetwork::new(3, 4, w).evaluate(&[0.3, -1.2, 0.7], 1.3, &mut plus_out);
        FeedbackNetwork::new(3, 4, minus).evaluate(&[0.3, -1.2, 0.7], 1.3, &mut minus_out);
        assert!(plus_out.iter().any(|v| v.abs() > 0.1), "{plus_out:?}");
        for (a, b) in plus_out.iter().zip(&minus_out) {
            assert!((a - b).abs() < 1e-14, "{a} against {b}");
        }
    }
}
