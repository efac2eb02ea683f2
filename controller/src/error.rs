//! Errors of configuration and stepping.

use thiserror::Error;

/// A controller configuration that cannot be used, naming the offending field.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ConfigError {
    /// A numeric field is NaN or infinite.
    #[error("`{field}` is {value}, which is not a finite number; give a finite value")]
    NotFinite {
        /// Dotted path of the field, e.g. `gait.frequency_hz`.
        field: String,
        /// The value found.
        value: f64,
    },
    /// A numeric field lies outside the range the equations allow.
    #[error("`{field}` = {value} is out of range: {expected}")]
    OutOfRange {
        /// Dotted path of the field.
        field: String,
        /// The value found.
        value: f64,
        /// What is allowed, in words.
        expected: &'static str,
    },
    /// The weight list does not match the network shape.
    #[error(
        "the network has {inputs} inputs and {hidden} hidden neurons, so it needs {expected} weights \
         ({inputs}x{hidden} input-to-hidden then 28x{hidden} hidden-to-output), but {found} were given; \
         give exactly {expected} values (or an empty list for all-zero weights)"
    )]
    WeightCount {
        /// Number of network inputs.
        inputs: usize,
        /// Number of hidden neurons.
        hidden: usize,
        /// Weights expected.
        expected: usize,
        /// Weights given.
        found: usize,
    },
    /// The network has no input or no hidden neuron.
    #[error("the network needs at least one input and one hidden neuron ({what} is 0); enable an input (gyro, flow, contacts or phase) and set `network.hidden` >= 1")]
    EmptyNetwork {
        /// Which dimension is empty.
        what: &'static str,
    },
    /// Reflexes configured without the sensors they read.
    #[error("the reflexes read the gyro and the foot contacts; set `network.inputs.gyro` and `network.inputs.contacts` to true")]
    ReflexInputs,
    /// Reflexes configured together with network weights.
    #[error("the configuration has both reflexes and {0} network weights; the reflexes replace the network, so give an empty `weights` list (or remove `reflex`)")]
    ReflexWeights(usize),
    /// An input normalization whose lists do not match the network's inputs.
    #[error("`input_normalization` has {offsets} offset(s) and {scales} scale(s) but the network has {inputs} input(s); give one offset and one scale per input (or neither, for none)")]
    NormalizationLength {
        /// The network's inputs.
        inputs: usize,
        /// Offsets given.
        offsets: usize,
        /// Scales given.
        scales: usize,
    },
    /// Reflexes configured with an input normalization.
    #[error("the reflexes read the sensors in their own units; remove `input_normalization` (it is for the network)")]
    ReflexNormalization,
    /// A parameter vector of the wrong length.
    #[error("parameter vector has {found} values but this controller needs {expected} (weights or reflex gains, then gamma, w, kappa_r, kappa_phi, kappa_o, lambda)")]
    ParamVectorLength {
        /// Values expected.
        expected: usize,
        /// Values given.
        found: usize,
    },
}

/// A step request that cannot be carried out. The controller state is left unchanged.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StepError {
    /// The step size is zero, negative or not finite.
    #[error("step size {0} s is not a positive finite number")]
    BadStepSize(f64),
    /// The sensor vector has the wrong length.
    #[error("the network expects {expected} sensor inputs ({names}) but {found} were given")]
    InputLength {
        /// Inputs expected.
        expected: usize,
        /// Inputs given.
        found: usize,
        /// Their names, comma-separated.
        names: String,
    },
    /// A sensor value is NaN or infinite.
    #[error(
        "sensor input {index} (`{name}`) is {value}; the controller needs finite sensor values"
    )]
    NonFiniteInput {
        /// Index into the input vector.
        index: usize,
        /// The input's name.
        name: String,
        /// The value found.
        value: f64,
    },
    /// The integration produced a non-finite state (feedback gains far too large).
    #[error("the CPG state became non-finite during the step (state index {0}); lower the feedback gains")]
    Diverged(usize),
}
