//! The network's input normalization, measured on the open loop before training
//! (`network.normalize_inputs`): ARS V2's state normalization (Mania, Guy and Recht 2018),
//! frozen rather than running.
//!
//! Frozen, because every optimizer here must see one objective: a running mean and spread
//! would change what a parameter vector means from one iteration to the next, so the PSO's
//! remembered bests and sep-CMA-ES's ranking would compare vectors under different
//! normalizations, and a resumed or distributed run would have to carry and merge the
//! statistics to stay bit-identical. Measured on the open loop, because every optimizer but
//! the PSO starts there (theta_0 = 0) and the learned feedback stays a correction of that
//! gait. The result is recorded in the run's `config.toml` and in every parameter file, and
//! packaged into the FMU as `nn.input_offset[i]` and `nn.input_scale[i]`.

use anyhow::Context;
use controller::InputNormalization;
use cosim::World;

use crate::backend::Backend;
use crate::config::RunConfig;

/// Purpose tag of the measuring episodes' seeds (ASCII "in.norm.").
const NORMALIZATION_TAG: u64 = u64::from_be_bytes(*b"in.norm.");

/// Training iterations whose worlds the measuring episodes walk (the first two: for a drawn
/// distribution, twice the worlds of one evaluation).
const MEASURED_ITERATIONS: usize = 2;

/// An input whose spread is below this keeps scale 1 (it is centred only): dividing by a
/// near-zero spread would turn its noise into the network's largest input.
pub const MIN_SPREAD: f64 = 1e-6;

/// Mean and spread of each network input over many samples (Welford's update, in the order
/// the samples arrive, so that one sequence of samples gives one result bit for bit).
#[derive(Debug, Clone, PartialEq)]
pub struct InputStatistics {
    count: u64,
    mean: Vec<f64>,
    /// Sums of squared deviations from the running mean.
    m2: Vec<f64>,
}

impl InputStatistics {
    /// No samples yet, of `inputs` inputs.
    pub fn new(inputs: usize) -> Self {
        InputStatistics {
            count: 0,
            mean: vec![0.0; inputs],
            m2: vec![0.0; inputs],
        }
    }

    /// Samples so far.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Adds one sample (its length must be the inputs').
    pub fn push(&mut self, sample: &[f64]) {
        debug_assert_eq!(sample.len(), self.mean.len());
        self.count += 1;
        let n = self.count as f64;
        for ((mean, m2), &x) in self.mean.iter_mut().zip(&mut self.m2).zip(sample) {
            let delta = x - *mean;
            *mean += delta / n;
            *m2 += delta * (x - *mean);
        }
    }

    /// The normalization these samples give: offset = mean, scale = standard deviation (1
    /// below [`MIN_SPREAD`]). `None` without samples.
    pub fn normalization(&self) -> Option<InputNormalization> {
        if self.count == 0 {
            return None;
        }
        let n = self.count as f64;
        let scale = self
            .m2
            .iter()
            .map(|&m2| (m2 / n).sqrt())
            .map(|sd| if sd >= MIN_SPREAD { sd } else { 1.0 })
            .collect();
        Some(InputNormalization {
            offset: self.mean.clone(),
            scale,
        })
    }
}

/// `config` with the input normalization measured on the open loop: the episodes of the
/// first [`MEASURED_ITERATIONS`] iterations' training worlds, each with its own seed, run
/// one after the other on this thread (so the result does not depend on workers or ranks).
pub fn with_measured_normalization<B: Backend>(
    backend: &B,
    config: &RunConfig,
) -> anyhow::Result<RunConfig> {
    let mut measuring = config.clone();
    measuring.network.input_normalization = InputNormalization::default();
    let open_loop = backend.open_loop_params(&measuring);
    let mut stats = InputStatistics::new(measuring.inputs());
    let worlds: Vec<World> = (0..MEASURED_ITERATIONS)
        .flat_map(|i| measuring.training_worlds(i))
        .collect();
    for (k, world) in worlds.iter().enumerate() {
        let seed = seeds::mix(&[config.pso.seed, NORMALIZATION_TAG, k as u64]);
        backend
            .run_showing_network_inputs(&measuring, &open_loop, world, seed, &mut |x| stats.push(x))
            .with_context(|| format!("measuring the input normalization in {world}"))?;
    }
    let normalization = stats
        .normalization()
        .context("measuring the input normalization: no episode took a control step")?;
    log::info!(
        "input normalization from {} open-loop episodes ({} samples): offsets {:.3?}, scales {:.3?}",
        worlds.len(),
        stats.count(),
        normalization.offset,
        normalization.scale
    );
    measuring.network.input_normalization = normalization;
    Ok(measuring)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn welford_gives_the_two_pass_mean_and_spread() {
        let samples = [
            [1.0, 5.0, 2.0],
            [3.0, 5.0, -2.0],
            [8.0, 5.0, 0.5],
            [0.0, 5.0, 1.5],
        ];
        let mut stats = InputStatistics::new(3);
        for s in &samples {
            stats.push(s);
        }
        let n = samples.len() as f64;
        let norm = stats.normalization().unwrap();
        for i in 0..3 {
            let mean = samples.iter().map(|s| s[i]).sum::<f64>() / n;
            let var = samples.iter().map(|s| (s[i] - mean).powi(2)).sum::<f64>() / n;
            assert!((norm.offset[i] - mean).abs() < 1e-12);
            let expected = if var.sqrt() >= MIN_SPREAD {
                var.sqrt()
            } else {
                1.0
            };
            assert!((norm.scale[i] - expected).abs() < 1e-12, "input {i}");
        }
        // the constant input is centred, not scaled
        assert_eq!(norm.scale[1], 1.0);
        assert_eq!(norm.offset[1], 5.0);
    }

    #[test]
    fn no_samples_no_normalization() {
        assert_eq!(InputStatistics::new(2).normalization(), None);
    }
}
