//! The feedback network of paper Section II-C: sensors `S` -> one hidden layer -> 28 feedback
//! values, every neuron with the odd sigmoid `2/(1+exp(-lambda x)) - 1`.
//!
//! The odd sigmoid (the paper's `1/(1+exp(-lambda x))` rescaled to `[-1, 1]`) maps 0 to 0, so
//! all-zero weights give zero feedback and the open-loop gait. There are no biases: with them the
//! zero-input output would not be zero, and without them the parameter count is the paper's 378
//! for 3 gyro inputs and 12 hidden neurons (3x12 + 12x28 + 6 gains).

use crate::cpg::FEEDBACK_LEN;
use serde::{Deserialize, Serialize};

/// Which sensors feed the network, in input order: gyro (x, y, z) first, then the optical flow
/// (x, y) of each image part.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputSet {
    /// Use the gyroscope's three body-frame rates (rad/s).
    pub gyro: bool,
    /// Number K of image parts whose mean flow (x, y) is used; 0 = no camera.
    pub flow_parts: usize,
}

impl InputSet {
    /// Gyro only (3 inputs), the paper's first sensor.
    pub const GYRO: InputSet = InputSet {
        gyro: true,
        flow_parts: 0,
    };
    /// Camera flow over 4 quadrants only (8 inputs), the paper's second sensor.
    pub const FLOW4: InputSet = InputSet {
        gyro: false,
        flow_parts: 4,
    };
    /// Gyro and 4-quadrant flow (11 inputs), the fusion the paper proposes.
    pub const BOTH4: InputSet = InputSet {
        gyro: true,
        flow_parts: 4,
    };

    /// Number of network inputs.
    pub fn len(&self) -> usize {
        3 * usize::from(self.gyro) + 2 * self.flow_parts
    }

    /// Whether no sensor is selected.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Name of each input, in order (`gyro_x`, ..., `flow[1].x`, `flow[1].y`, ...; parts 1-based).
    pub fn names(&self) -> Vec<String> {
        let mut names = Vec::with_capacity(self.len());
        if self.gyro {
            names.extend(["gyro_x", "gyro_y", "gyro_z"].map(String::from));
        }
        for p in 1..=self.flow_parts {
            names.push(format!("flow[{p}].x"));
            names.push(format!("flow[{p}].y"));
        }
        names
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
}
