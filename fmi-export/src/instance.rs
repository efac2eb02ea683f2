//! One FMU instance: the FMI 2.0 Co-Simulation state machine (FMI 2.0 section 4.2.4, as in the
//! Reference FMUs' `fmi2Functions.c`) over a [`Model`].
//!
//! Every method checks that the call is legal in the current [`Mode`] and that every value
//! reference and value is valid, then calls the model, and returns an [`FmiError`] naming the
//! problem and the fix when it is not. A refused call changes nothing.

use crate::error::FmiError;
use crate::logger::Logger;
use crate::model::{Model, StateSupport};
use crate::resources::uri_to_path;
use crate::snapshot::{Snapshot, StateError};
use crate::variable::{guid_of, structure_fingerprint, Causality, Kind, Value, Variable};

/// The states of FMI 2.0 CS that a synchronous FMU can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
    /// A computation failed; only getters, state restore, reset and free are allowed.
    Error,
}

const MODES: [Mode; 5] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::Terminated,
    Mode::Error,
];

impl Mode {
    pub(crate) fn code(self) -> u8 {
        self as u8
    }

    pub(crate) fn from_code(c: u8) -> Option<Mode> {
        MODES.get(usize::from(c)).copied()
    }

    /// What to do in this mode, for the message of an illegal call.
    pub fn hint(self) -> &'static str {
        match self {
            Mode::Instantiated => "call fmi2EnterInitializationMode and fmi2ExitInitializationMode first",
            Mode::InitializationMode => "call fmi2ExitInitializationMode first",
            Mode::StepComplete => "the instance is already initialized (use fmi2Reset to start over)",
            Mode::Terminated => "the instance is terminated (use fmi2Reset to start over)",
            Mode::Error => "an earlier call failed; only getters, fmi2SetFMUstate, fmi2Reset and fmi2FreeInstance are allowed",
        }
    }
}

/// Modes in which values may be read.
pub const GETTABLE: &[Mode] = &[
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::Terminated,
    Mode::Error,
];
/// Modes in which values may be set.
pub const SETTABLE: &[Mode] = &[
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
];
/// Modes in which FMU states may be taken, restored and serialized, and the instance reset.
pub const STATE_ACCESS_MODES: &[Mode] = &MODES;
/// Modes in which the status functions answer.
pub const STATUS_MODES: &[Mode] = &[Mode::StepComplete, Mode::Terminated, Mode::Error];

/// The GUID of model `M`: that of its reference table.
pub fn guid<M: Model>() -> String {
    let reference = M::reference();
    guid_of(structure_fingerprint(
        M::info().identifier,
        &reference.variables(),
    ))
}

/// An instance of model `M`.
pub struct Instance<M: Model> {
    /// The master's logger.
    pub logger: Logger,
    vars: Vec<Variable<M>>,
    fingerprint: u128,
    mode: Mode,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    model: M,
}

fn model_err<E: std::error::Error + Send + Sync + 'static>(
    func: &'static str,
) -> impl Fn(E) -> FmiError {
    move |e| FmiError::model(func, e)
}

impl<M: Model> Instance<M> {
    /// Checks the instantiation arguments and builds an instance whose start values are those
    /// of the resource folder at `resource_location` (a URI; `None`: the model's defaults).
    pub fn new(
        instance_name: &str,
        fmu_guid: &str,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> Result<Self, FmiError> {
        if instance_name.is_empty() {
            return Err(FmiError::EmptyName);
        }
        let expected = guid::<M>();
        if fmu_guid != expected {
            return Err(FmiError::Guid {
                given: fmu_guid.to_string(),
                expected,
            });
        }
        let dir = resource_location.map(uri_to_path).transpose()?;
        let model =
            M::instantiate(dir.as_deref(), &logger).map_err(model_err("fmi2Instantiate"))?;
        let vars = model.variables();
        Ok(Instance {
            fingerprint: structure_fingerprint(M::info().identifier, &vars),
            logger,
            vars,
            mode: Mode::Instantiated,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            model,
        })
    }

    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The simulated time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The model.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Require one of `allowed` modes.
    pub fn require_mode(
        &self,
        func: &'static str,
        allowed: &'static [Mode],
    ) -> Result<(), FmiError> {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            Err(FmiError::IllegalCall {
                func,
                mode: self.mode,
                allowed,
            })
        }
    }

    fn variable(&self, vr: u32, kind: Kind, func: &'static str) -> Result<&Variable<M>, FmiError> {
        let v = self
            .vars
            .get(vr as usize)
            .ok_or(FmiError::UnknownReference {
                func,
                vr,
                last: self.vars.len() - 1,
            })?;
        if v.kind() != kind {
            return Err(FmiError::WrongKind {
                func,
                vr,
                name: v.name.clone(),
                kind: v.kind(),
            });
        }
        Ok(v)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        self.require_mode("fmi2SetupExperiment", &[Mode::Instantiated])?;
        if !start.is_finite() {
            return Err(FmiError::Experiment(format!(
                "startTime {start} is not finite"
            )));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(FmiError::Experiment(format!(
                    "stopTime {stop} must be finite and >= startTime {start}"
                )));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.require_mode("fmi2EnterInitializationMode", &[Mode::Instantiated])?;
        self.mode = Mode::InitializationMode;
        self.time = self.start_time;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: the model checks and fixes its parameters here.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.require_mode("fmi2ExitInitializationMode", &[Mode::InitializationMode])?;
        self.model
            .initialize()
            .map_err(model_err("fmi2ExitInitializationMode"))?;
        self.mode = Mode::StepComplete;
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        self.require_mode("fmi2Terminate", &[Mode::StepComplete])?;
        self.mode = Mode::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state after instantiation, values at their start values.
    pub fn reset(&mut self) -> Result<(), FmiError> {
        self.require_mode("fmi2Reset", STATE_ACCESS_MODES)?;
        self.mode = Mode::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.model.reset();
        Ok(())
    }

    /// `fmi2GetReal`/`Integer`/`Boolean`: reads `vrs` of type `kind` into `out` through `put`.
    /// The model updates its outputs once per call, and only if one is asked for (reading a
    /// parameter must work while the parameters are invalid).
    pub fn get<T>(
        &mut self,
        func: &'static str,
        kind: Kind,
        vrs: &[u32],
        out: &mut [T],
        put: impl Fn(Value) -> T,
    ) -> Result<(), FmiError> {
        self.require_mode(func, GETTABLE)?;
        let mut updated = false;
        for (k, &vr) in vrs.iter().enumerate() {
            let is_output = self.variable(vr, kind, func)?.causality == Causality::Output;
            if is_output && !updated {
                self.model.update_outputs().map_err(model_err(func))?;
                updated = true;
            }
            out[k] = put(self.vars[vr as usize].get(&self.model));
        }
        Ok(())
    }

    /// Checks that `value` may be written into `v` now.
    fn check_set(&self, v: &Variable<M>, value: Value, func: &'static str) -> Result<(), FmiError> {
        match v.causality {
            Causality::Output => {
                return Err(FmiError::SetOutput {
                    func,
                    name: v.name.clone(),
                })
            }
            Causality::Parameter if self.mode == Mode::StepComplete => {
                return Err(FmiError::FixedParameter {
                    func,
                    name: v.name.clone(),
                })
            }
            _ => {}
        }
        check_value(v, value, func)
    }

    /// `fmi2SetReal`/`Integer`/`Boolean`. All values are checked before any is stored.
    pub fn set(
        &mut self,
        func: &'static str,
        kind: Kind,
        vrs: &[u32],
        values: impl Iterator<Item = Value> + Clone,
    ) -> Result<(), FmiError> {
        self.require_mode(func, SETTABLE)?;
        for (&vr, value) in vrs.iter().zip(values.clone()) {
            let v = self.variable(vr, kind, func)?;
            self.check_set(v, value, func)?;
        }
        let mut parameters = false;
        for (&vr, value) in vrs.iter().zip(values) {
            let v = &self.vars[vr as usize];
            parameters |= v.causality == Causality::Parameter;
            v.set(&mut self.model, value);
        }
        if parameters {
            self.model.parameters_changed();
        }
        Ok(())
    }

    /// `fmi2GetString`/`fmi2SetString`: no model here has String variables, so any reference
    /// is unknown.
    pub fn check_strings(
        &self,
        func: &'static str,
        vrs: &[u32],
        allowed: &'static [Mode],
    ) -> Result<(), FmiError> {
        self.require_mode(func, allowed)?;
        match vrs.first() {
            None => Ok(()),
            Some(&vr) => Err(FmiError::NoStrings { func, vr }),
        }
    }

    /// `fmi2DoStep`: advance from `t` by `h` seconds with the inputs held.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        self.require_mode("fmi2DoStep", &[Mode::StepComplete])?;
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::StepSize(h));
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return Err(FmiError::CommunicationPoint {
                given: t,
                time: self.time,
            });
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(FmiError::PastStopTime { end: t + h, stop });
            }
        }
        self.model.check_step(h).map_err(model_err("fmi2DoStep"))?;
        match self.model.do_step(h) {
            Ok(()) => {
                // Follow the master's clock, so rounding in its time arithmetic never accumulates.
                self.time = t + h;
                Ok(())
            }
            Err(e) => {
                self.mode = Mode::Error;
                Err(FmiError::StepFailed {
                    t,
                    source: Box::new(e),
                })
            }
        }
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated(&self) -> bool {
        self.model.terminated()
    }

    fn state_magic(func: &'static str) -> Result<&'static [u8; 8], FmiError> {
        match &M::info().state {
            StateSupport::Serializable { magic } => Ok(magic),
            StateSupport::Unsupported { reason } => {
                Err(FmiError::Unsupported { func, why: reason })
            }
        }
    }

    /// `fmi2GetFMUstate`.
    pub fn snapshot(&mut self) -> Result<Snapshot, FmiError> {
        self.require_mode("fmi2GetFMUstate", STATE_ACCESS_MODES)?;
        Self::state_magic("fmi2GetFMUstate")?;
        Ok(Snapshot {
            fingerprint: self.fingerprint,
            mode: self.mode,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self
                .vars
                .iter()
                .filter(|v| v.is_settable())
                .map(|v| v.get(&self.model))
                .collect(),
            dynamics: self.model.save_dynamics(),
        })
    }

    /// `fmi2SetFMUstate`. The state is checked against the table before anything changes.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), FmiError> {
        const FUNC: &str = "fmi2SetFMUstate";
        self.require_mode(FUNC, STATE_ACCESS_MODES)?;
        Self::state_magic(FUNC)?;
        if s.fingerprint != self.fingerprint {
            return Err(StateError::OtherFmu.into());
        }
        let settable: Vec<&Variable<M>> = self.vars.iter().filter(|v| v.is_settable()).collect();
        if settable.len() != s.values.len() {
            return Err(StateError::OtherFmu.into());
        }
        for (v, &value) in settable.iter().zip(&s.values) {
            if value.kind() != v.kind() {
                return Err(StateError::OtherFmu.into());
            }
            check_value(v, value, FUNC)?;
        }
        for (v, &value) in settable.iter().zip(&s.values) {
            v.set(&mut self.model, value);
        }
        self.model.parameters_changed();
        if let Err(e) = self.model.restore_dynamics(s.dynamics.as_deref()) {
            self.mode = Mode::Error;
            return Err(FmiError::model(FUNC, e));
        }
        self.mode = s.mode;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        Ok(())
    }

    /// The serialized form of `s`.
    pub fn serialize(&self, func: &'static str, s: &Snapshot) -> Result<Vec<u8>, FmiError> {
        self.require_mode(func, STATE_ACCESS_MODES)?;
        Ok(s.to_bytes(Self::state_magic(func)?))
    }

    /// A state from its serialized form.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, FmiError> {
        const FUNC: &str = "fmi2DeSerializeFMUstate";
        self.require_mode(FUNC, STATE_ACCESS_MODES)?;
        Ok(Snapshot::from_bytes(bytes, Self::state_magic(FUNC)?)?)
    }
}

/// The value rules every setter obeys: Reals finite and within their declared range, Integers
/// within theirs.
fn check_value<M: Model>(
    v: &Variable<M>,
    value: Value,
    func: &'static str,
) -> Result<(), FmiError> {
    match value {
        Value::Real(x) if !x.is_finite() => Err(FmiError::NotFinite {
            func,
            name: v.name.clone(),
            value: x,
        }),
        Value::Real(x) => match v.bounds {
            Some((lo, hi)) if !(lo..=hi).contains(&x) => Err(FmiError::RealOutOfRange {
                func,
                name: v.name.clone(),
                value: x,
                lo,
                hi,
            }),
            _ => Ok(()),
        },
        Value::Integer(i) => match v.range() {
            Some((lo, hi)) if !(lo..=hi).contains(&i) => Err(FmiError::OutOfRange {
                func,
                name: v.name.clone(),
                value: i,
                lo,
                hi,
            }),
            _ => Ok(()),
        },
        _ => Ok(()),
    }
}
