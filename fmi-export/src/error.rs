//! Why an FMI call was refused. Every message names the problem and the fix; the C ABI logs it
//! under `logStatusError` and answers `fmi2Error`.

use crate::instance::Mode;
use crate::resources::UriError;
use crate::snapshot::StateError;
use crate::variable::Kind;
use thiserror::Error;

/// A model's own error, boxed.
pub type ModelError = Box<dyn std::error::Error + Send + Sync>;

/// A refused FMI call.
#[derive(Debug, Error)]
pub enum FmiError {
    /// The call is not allowed in the current state of the FMI state machine.
    #[error("{func} is not allowed in state {mode:?} (allowed in: {allowed:?}); {}", mode.hint())]
    IllegalCall {
        /// The FMI function.
        func: &'static str,
        /// The current mode.
        mode: Mode,
        /// Where it is allowed.
        allowed: &'static [Mode],
    },
    /// A value reference outside the table.
    #[error("{func}: unknown value reference {vr}; this FMU's references are 0..={last} (see modelDescription.xml)")]
    UnknownReference {
        /// The FMI function.
        func: &'static str,
        /// The reference.
        vr: u32,
        /// The last valid reference.
        last: usize,
    },
    /// A value reference of another base type.
    #[error(
        "{func}: value reference {vr} (`{name}`) is a {kind:?} variable; use fmi2Get/Set{kind:?}"
    )]
    WrongKind {
        /// The FMI function.
        func: &'static str,
        /// The reference.
        vr: u32,
        /// Its name.
        name: String,
        /// Its type.
        kind: Kind,
    },
    /// A String function: no model here has String variables.
    #[error("{func}: unknown value reference {vr}; this FMU has no String variables")]
    NoStrings {
        /// The FMI function.
        func: &'static str,
        /// The first reference.
        vr: u32,
    },
    /// An output was set.
    #[error("{func}: `{name}` is an output; outputs cannot be set")]
    SetOutput {
        /// The FMI function.
        func: &'static str,
        /// The variable.
        name: String,
    },
    /// A parameter was set after initialization.
    #[error("{func}: `{name}` is a fixed parameter; set it before fmi2ExitInitializationMode (or call fmi2Reset first)")]
    FixedParameter {
        /// The FMI function.
        func: &'static str,
        /// The variable.
        name: String,
    },
    /// A NaN or infinite Real.
    #[error("{func}: value {value} for `{name}` is not finite; give a finite number")]
    NotFinite {
        /// The FMI function.
        func: &'static str,
        /// The variable.
        name: String,
        /// The value.
        value: f64,
    },
    /// An Integer outside its declared range.
    #[error("{func}: `{name}` = {value} is outside {lo}..={hi}")]
    OutOfRange {
        /// The FMI function.
        func: &'static str,
        /// The variable.
        name: String,
        /// The value.
        value: i32,
        /// Lowest allowed.
        lo: i32,
        /// Highest allowed.
        hi: i32,
    },
    /// A Real outside its declared range.
    #[error("{func}: `{name}` = {value:?} is outside its range [{lo:?}, {hi:?}] (the min and max of modelDescription.xml)")]
    RealOutOfRange {
        /// The FMI function.
        func: &'static str,
        /// The variable.
        name: String,
        /// The value.
        value: f64,
        /// Lowest allowed.
        lo: f64,
        /// Highest allowed.
        hi: f64,
    },
    /// A NULL array with a non-zero length.
    #[error("{what} is NULL but {n} elements were announced")]
    NullArray {
        /// The argument.
        what: &'static str,
        /// Its announced length.
        n: usize,
    },
    /// A NULL pointer where a value is required.
    #[error("{0} is NULL")]
    NullPointer(&'static str),
    /// An unknown category in `fmi2SetDebugLogging`.
    #[error("unknown log category `{name}`; the categories are {known}")]
    UnknownCategory {
        /// The name given.
        name: String,
        /// The declared ones.
        known: String,
    },
    /// A bad `fmi2SetupExperiment`.
    #[error("fmi2SetupExperiment: {0}")]
    Experiment(String),
    /// A bad step size.
    #[error("fmi2DoStep: communicationStepSize {0} must be a positive finite number")]
    StepSize(f64),
    /// A step that does not start at the FMU's time.
    #[error("fmi2DoStep: currentCommunicationPoint {given} does not match the FMU's time {time}; pass the end of the previous step (or restore an FMU state first)")]
    CommunicationPoint {
        /// The time given.
        given: f64,
        /// The FMU's time.
        time: f64,
    },
    /// A step past the stop time.
    #[error("fmi2DoStep: the step to {end} goes past stopTime {stop} set in fmi2SetupExperiment")]
    PastStopTime {
        /// End of the step.
        end: f64,
        /// The stop time.
        stop: f64,
    },
    /// The model failed a step; the instance is in the error state.
    #[error("fmi2DoStep at t = {t}: {source}")]
    StepFailed {
        /// Start of the step.
        t: f64,
        /// The model's error.
        source: ModelError,
    },
    /// The model refused (parameters, resources, ...).
    #[error("{func}: {source}")]
    Model {
        /// The FMI function.
        func: &'static str,
        /// The model's error.
        source: ModelError,
    },
    /// A function or variant this FMU does not provide.
    #[error("{func} is not supported by this FMU ({why})")]
    Unsupported {
        /// The FMI function.
        func: &'static str,
        /// Why (usually the capability flag that says so).
        why: &'static str,
    },
    /// Instantiation: empty name.
    #[error("fmi2Instantiate: the instance name is empty; give each instance a non-empty name")]
    EmptyName,
    /// Instantiation: the GUID of another build.
    #[error("fmi2Instantiate: GUID `{given}` does not match this binary's `{expected}`; the modelDescription.xml belongs to another build of the FMU — repackage it")]
    Guid {
        /// The GUID given.
        given: String,
        /// This binary's.
        expected: String,
    },
    /// Instantiation: an unreadable resource location.
    #[error("fmi2Instantiate: {0}")]
    Resources(#[from] UriError),
    /// A saved or serialized state that cannot be used.
    #[error(transparent)]
    State(#[from] StateError),
    /// A buffer too small for the serialized state.
    #[error("buffer of {given} bytes is too small; fmi2SerializedFMUstateSize says {needed}")]
    Buffer {
        /// The size given.
        given: usize,
        /// The size needed.
        needed: usize,
    },
    /// A Rust panic inside the FMU, caught at the C boundary.
    #[error("{func}: internal error ({what}); please report it. The instance can be reset.")]
    Panic {
        /// The FMI function.
        func: &'static str,
        /// The panic message.
        what: String,
    },
}

impl FmiError {
    /// A model error in `func`.
    pub fn model(
        func: &'static str,
        source: impl std::error::Error + Send + Sync + 'static,
    ) -> Self {
        FmiError::Model {
            func,
            source: Box::new(source),
        }
    }
}
