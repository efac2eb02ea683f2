//! One FMU instance: the FMI 2.0 Co-Simulation state machine over the controller model.
//!
//! Every method checks that the call is legal in the current [`Mode`] (FMI 2.0 section 4.2.4) and
//! returns a message naming the problem and the fix when it is not. The C ABI in
//! [`crate::exports`] logs that message and answers `fmi2Error`. A refused call changes nothing.

use crate::fmi2::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use crate::model_description::LOG_CATEGORIES;
use crate::resources::{uri_to_path, PARAMETER_FILE};
use crate::snapshot::{Dynamics, Snapshot};
use crate::variables::{guid, variables, Causality, Kind, ParamValues, Slot, Variable, FMU_INPUTS};
use controller::{Controller, ControllerConfig};
use std::ffi::{c_char, CString};

/// The states of FMI 2.0 CS that this synchronous FMU can be in.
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

impl Mode {
    pub(crate) fn code(self) -> u8 {
        self as u8
    }

    pub(crate) fn from_code(c: u8) -> Option<Mode> {
        [
            Mode::Instantiated,
            Mode::InitializationMode,
            Mode::StepComplete,
            Mode::Terminated,
            Mode::Error,
        ]
        .get(usize::from(c))
        .copied()
    }
}

const GETTABLE: &[Mode] = &[
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::Terminated,
    Mode::Error,
];
const SETTABLE: &[Mode] = &[
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
];
/// Modes in which FMU states may be taken, restored and serialized.
pub const STATE_ACCESS_MODES: &[Mode] = STATE_ACCESS;
const STATE_ACCESS: &[Mode] = &[
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::Terminated,
    Mode::Error,
];

/// The master's logger, bound to this instance's name.
pub struct Logger {
    callback: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    /// Enabled flag per entry of [`LOG_CATEGORIES`].
    enabled: [bool; LOG_CATEGORIES.len()],
}

/// Index of a category in [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy)]
pub enum Category {
    /// `logStatusError`.
    Error = 0,
    /// `logStatusWarning`.
    Warning = 1,
    /// `logCalls`.
    Calls = 2,
}

impl Logger {
    /// A logger; errors are logged whatever `logging_on` says, until the master turns the
    /// `logStatusError` category off with `fmi2SetDebugLogging`.
    pub fn new(
        callback: Fmi2CallbackLogger,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            instance_name: to_cstring(instance_name),
            enabled: [true, logging_on, logging_on],
        }
    }

    /// Log `message` under `category` if the category is enabled.
    pub fn log(&self, category: Category, status: Fmi2Status, message: &str) {
        if !self.enabled[category as usize] {
            return;
        }
        if let Some(cb) = self.callback {
            let cat = to_cstring(LOG_CATEGORIES[category as usize].0);
            // The logger's message is a printf format. The text is passed as the format with '%'
            // doubled, rather than through "%s", because masters that cannot read C varargs
            // (Python's ctypes: fmpy) print the format string as it is.
            let msg = to_cstring(&message.replace('%', "%%"));
            unsafe {
                cb(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    msg.as_ptr() as *const c_char,
                )
            };
        }
    }

    /// Whether a category is enabled.
    pub fn enabled(&self, category: Category) -> bool {
        self.enabled[category as usize]
    }

    /// `fmi2SetDebugLogging`: with no categories, all follow `on`; otherwise the named ones.
    pub fn set(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; LOG_CATEGORIES.len()];
            return Ok(());
        }
        let mut indices = Vec::new();
        for c in categories {
            let k = LOG_CATEGORIES
                .iter()
                .position(|(name, _)| name == c)
                .ok_or_else(|| {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    format!(
                        "unknown log category `{c}`; the categories are {}",
                        known.join(", ")
                    )
                })?;
            indices.push(k);
        }
        for k in indices {
            self.enabled[k] = on;
        }
        Ok(())
    }
}

/// A C string from any text (NULs replaced).
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs replaced")
}

/// An instance of the controller FMU.
pub struct Instance {
    /// The master's logger.
    pub logger: Logger,
    vars: Vec<Variable>,
    defaults: ParamValues,
    mode: Mode,
    params: ParamValues,
    inputs: [f64; FMU_INPUTS],
    feedback_on: bool,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    controller: Option<Controller>,
}

fn illegal(func: &str, mode: Mode, allowed: &[Mode]) -> String {
    let hint = match mode {
        Mode::Instantiated => "call fmi2EnterInitializationMode and fmi2ExitInitializationMode first",
        Mode::InitializationMode => "call fmi2ExitInitializationMode first",
        Mode::StepComplete => "the instance is already initialized (use fmi2Reset to start over)",
        Mode::Terminated => "the instance is terminated (use fmi2Reset to start over)",
        Mode::Error => "an earlier call failed; only getters, fmi2SetFMUstate, fmi2Reset and fmi2FreeInstance are allowed",
    };
    format!("{func} is not allowed in state {mode:?} (allowed in: {allowed:?}); {hint}")
}

impl Instance {
    /// Check the instantiation arguments and build an instance whose parameters start at the
    /// values of the parameter file in `resource_location` (or the built-in defaults if the master
    /// gives no location).
    pub fn new(
        instance_name: &str,
        fmu_guid: &str,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> Result<Instance, String> {
        if instance_name.is_empty() {
            return Err(
                "fmi2Instantiate: the instance name is empty; give each instance a non-empty name"
                    .into(),
            );
        }
        let default_vars =
            variables(&ControllerConfig::paper_open_loop()).map_err(|e| e.to_string())?;
        let expected = guid(&default_vars);
        if fmu_guid != expected {
            return Err(format!(
                "fmi2Instantiate: GUID `{fmu_guid}` does not match this binary's `{expected}`; the modelDescription.xml belongs to another build of the FMU — repackage it"
            ));
        }
        let config = match resource_location {
            None => {
                logger.log(
                    Category::Warning,
                    Fmi2Status::Warning,
                    "no fmuResourceLocation given; using the built-in default parameters",
                );
                ControllerConfig::paper_open_loop()
            }
            Some(uri) => {
                let dir = uri_to_path(uri).map_err(|e| format!("fmi2Instantiate: {e}"))?;
                let file = dir.join(PARAMETER_FILE);
                let text = std::fs::read_to_string(&file).map_err(|e| {
                    format!(
                        "fmi2Instantiate: cannot read the parameter file {} ({e}); the FMU's resources/ must hold {PARAMETER_FILE}",
                        file.display()
                    )
                })?;
                serde_json::from_str::<ControllerConfig>(&text).map_err(|e| {
                    format!("fmi2Instantiate: parameter file {} is not a valid controller configuration: {e}", file.display())
                })?
            }
        };
        let defaults = ParamValues::from_config(&config)
            .map_err(|e| format!("fmi2Instantiate: parameter file: {e}"))?;
        let vars = variables(&config).map_err(|e| e.to_string())?;
        Ok(Instance {
            logger,
            vars,
            params: defaults.clone(),
            defaults,
            mode: Mode::Instantiated,
            inputs: [0.0; FMU_INPUTS],
            feedback_on: true,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            controller: None,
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

    fn require(&self, func: &str, allowed: &[Mode]) -> Result<(), String> {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            Err(illegal(func, self.mode, allowed))
        }
    }

    /// Require one of `allowed` modes (for the functions this FMU does not support beyond that).
    pub fn require_mode(&self, func: &str, allowed: &[Mode]) -> Result<(), String> {
        self.require(func, allowed)
    }

    fn variable(&self, vr: u32, kind: Kind, func: &str) -> Result<&Variable, String> {
        let v = self.vars.get(vr as usize).ok_or_else(|| {
            format!("{func}: unknown value reference {vr}; this FMU's references are 0..={} (see modelDescription.xml)", self.vars.len() - 1)
        })?;
        if v.kind != kind {
            return Err(format!(
                "{func}: value reference {vr} (`{}`) is a {:?} variable; use fmi2Get/Set{:?}",
                v.name, v.kind, v.kind
            ));
        }
        Ok(v)
    }

    /// The controller for the current parameters, built on demand.
    fn controller(&mut self) -> Result<&mut Controller, String> {
        if self.controller.is_none() {
            let cfg = self.params.to_config()?;
            let c = Controller::new(&cfg).map_err(|e| format!("invalid parameters: {e}"))?;
            self.controller = Some(c);
        }
        Ok(self.controller.as_mut().expect("built above"))
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        self.require("fmi2SetupExperiment", &[Mode::Instantiated])?;
        if !start.is_finite() {
            return Err(format!(
                "fmi2SetupExperiment: startTime {start} is not finite"
            ));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!(
                    "fmi2SetupExperiment: stopTime {stop} must be finite and >= startTime {start}"
                ));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), String> {
        self.require("fmi2EnterInitializationMode", &[Mode::Instantiated])?;
        self.mode = Mode::InitializationMode;
        self.time = self.start_time;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: the parameters are checked and fixed here.
    pub fn exit_initialization_mode(&mut self) -> Result<(), String> {
        self.require("fmi2ExitInitializationMode", &[Mode::InitializationMode])?;
        self.controller()
            .map_err(|e| format!("fmi2ExitInitializationMode: {e}"))?;
        self.mode = Mode::StepComplete;
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), String> {
        self.require("fmi2Terminate", &[Mode::StepComplete])?;
        self.mode = Mode::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state after instantiation, parameters at their start values.
    pub fn reset(&mut self) -> Result<(), String> {
        self.require("fmi2Reset", STATE_ACCESS)?;
        self.mode = Mode::Instantiated;
        self.params = self.defaults.clone();
        self.inputs = [0.0; FMU_INPUTS];
        self.feedback_on = true;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.controller = None;
        Ok(())
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.require("fmi2GetReal", GETTABLE)?;
        // Outputs are read from the controller once per call, not once per value reference, and
        // only if asked for (reading a parameter must work while the parameters are invalid).
        let mut outputs: Option<([f64; 12], [f64; 4])> = None;
        for (k, &vr) in vrs.iter().enumerate() {
            let slot = self.variable(vr, Kind::Real, "fmi2GetReal")?.slot;
            if matches!(slot, Slot::Target(_) | Slot::Phase(_)) && outputs.is_none() {
                let c = self.controller()?;
                outputs = Some((c.targets(), c.phases()));
            }
            out[k] = match (slot, &outputs) {
                (Slot::Target(i), Some((targets, _))) => targets[i],
                (Slot::Phase(i), Some((_, phases))) => phases[i],
                (Slot::Input(i), _) => self.inputs[i],
                (Slot::RealParam(i), _) => self.params.reals[i],
                _ => unreachable!("only Real slots have Kind::Real"),
            };
        }
        Ok(())
    }

    /// Check that variable `v` may be set now.
    fn check_settable(&self, v: &Variable, func: &str) -> Result<(), String> {
        match v.causality {
            Causality::Output => Err(format!("{func}: `{}` is an output; outputs cannot be set", v.name)),
            Causality::Parameter if self.mode == Mode::StepComplete => Err(format!(
                "{func}: `{}` is a fixed parameter; set it before fmi2ExitInitializationMode (or call fmi2Reset first)",
                v.name
            )),
            _ => Ok(()),
        }
    }

    /// `fmi2SetReal`. All values are checked before any is stored.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        self.require("fmi2SetReal", SETTABLE)?;
        let mut slots = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.variable(vr, Kind::Real, "fmi2SetReal")?;
            self.check_settable(v, "fmi2SetReal")?;
            if !value.is_finite() {
                return Err(format!(
                    "fmi2SetReal: value {value} for `{}` is not finite; give a finite number",
                    v.name
                ));
            }
            slots.push(v.slot);
        }
        for (slot, &value) in slots.into_iter().zip(values) {
            match slot {
                Slot::Input(i) => self.inputs[i] = value,
                Slot::RealParam(i) => {
                    self.params.reals[i] = value;
                    self.controller = None;
                }
                _ => unreachable!("outputs were refused"),
            }
        }
        Ok(())
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), String> {
        self.require("fmi2GetInteger", GETTABLE)?;
        for (k, &vr) in vrs.iter().enumerate() {
            self.variable(vr, Kind::Integer, "fmi2GetInteger")?;
            out[k] = self.params.pattern;
        }
        Ok(())
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), String> {
        self.require("fmi2SetInteger", SETTABLE)?;
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.variable(vr, Kind::Integer, "fmi2SetInteger")?;
            self.check_settable(v, "fmi2SetInteger")?;
            let (lo, hi) = v.int_range.expect("the pattern has a range");
            if !(lo..=hi).contains(&value) {
                return Err(format!(
                    "fmi2SetInteger: `{}` = {value} is outside {lo}..={hi}",
                    v.name
                ));
            }
        }
        // `gait.pattern` is the only Integer variable.
        if let Some(&value) = values.last() {
            self.params.pattern = value;
            self.controller = None;
        }
        Ok(())
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), String> {
        self.require("fmi2GetBoolean", GETTABLE)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let slot = self.variable(vr, Kind::Boolean, "fmi2GetBoolean")?.slot;
            out[k] = match slot {
                Slot::FeedbackSwitch => self.feedback_on,
                Slot::UseGyro => self.params.use_gyro,
                Slot::UseFlow => self.params.use_flow,
                _ => unreachable!("only Boolean slots have Kind::Boolean"),
            };
        }
        Ok(())
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), String> {
        self.require("fmi2SetBoolean", SETTABLE)?;
        let mut slots = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let v = self.variable(vr, Kind::Boolean, "fmi2SetBoolean")?;
            self.check_settable(v, "fmi2SetBoolean")?;
            slots.push(v.slot);
        }
        for (slot, &value) in slots.into_iter().zip(values) {
            match slot {
                Slot::FeedbackSwitch => self.feedback_on = value,
                Slot::UseGyro => self.params.use_gyro = value,
                Slot::UseFlow => self.params.use_flow = value,
                _ => unreachable!("only Boolean slots have Kind::Boolean"),
            }
        }
        Ok(())
    }

    /// `fmi2GetString`/`fmi2SetString`: this FMU has no String variables, so any reference is
    /// unknown.
    pub fn check_strings(&self, func: &str, vrs: &[u32], allowed: &[Mode]) -> Result<(), String> {
        self.require(func, allowed)?;
        match vrs.first() {
            None => Ok(()),
            Some(vr) => Err(format!(
                "{func}: unknown value reference {vr}; this FMU has no String variables"
            )),
        }
    }

    /// The getter/setter mode sets, for the String functions.
    pub fn gettable_modes() -> &'static [Mode] {
        GETTABLE
    }

    /// See [`Self::gettable_modes`].
    pub fn settable_modes() -> &'static [Mode] {
        SETTABLE
    }

    /// `fmi2DoStep`: advance from `t` by `h` seconds with the inputs held.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.require("fmi2DoStep", &[Mode::StepComplete])?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "fmi2DoStep: communicationStepSize {h} must be a positive finite number"
            ));
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return Err(format!(
                "fmi2DoStep: currentCommunicationPoint {t} does not match the FMU's time {}; pass the end of the previous step (or restore an FMU state first)",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(format!("fmi2DoStep: the step to {} goes past stopTime {stop} set in fmi2SetupExperiment", t + h));
            }
        }
        let mut inputs = self.inputs;
        if !self.params.use_gyro {
            inputs[..3].fill(0.0);
        }
        if !self.params.use_flow {
            inputs[3..].fill(0.0);
        }
        let on = self.feedback_on && (self.params.use_gyro || self.params.use_flow);
        let result = self.controller()?.step(h, &inputs, on);
        match result {
            Ok(_) => {
                // Follow the master's clock, so rounding in its time arithmetic never accumulates.
                self.time = t + h;
                Ok(())
            }
            Err(e) => {
                self.mode = Mode::Error;
                Err(format!("fmi2DoStep at t = {t}: {e}"))
            }
        }
    }

    /// `fmi2GetFMUstate`.
    pub fn snapshot(&mut self) -> Result<Snapshot, String> {
        self.require("fmi2GetFMUstate", STATE_ACCESS)?;
        let dynamics = self.controller.as_ref().map(|c| Dynamics {
            cpg: *c.cpg().state(),
            time: c.time(),
            feedback: *c.feedback(),
        });
        Ok(Snapshot {
            fingerprint: crate::variables::structure_fingerprint(&self.vars),
            mode: self.mode,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            params: self.params.clone(),
            inputs: self.inputs,
            feedback_on: self.feedback_on,
            dynamics,
        })
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), String> {
        self.require("fmi2SetFMUstate", STATE_ACCESS)?;
        if s.fingerprint != crate::variables::structure_fingerprint(&self.vars) {
            return Err("fmi2SetFMUstate: the state was taken from a different FMU (variable structure differs)".into());
        }
        if s.params.reals.len() != self.params.reals.len() {
            return Err("fmi2SetFMUstate: the state holds a different number of parameters".into());
        }
        let controller = match &s.dynamics {
            None => None,
            Some(d) => {
                let cfg = s.params.to_config()?;
                let mut c = Controller::new(&cfg).map_err(|e| {
                    format!("fmi2SetFMUstate: the state's parameters are invalid: {e}")
                })?;
                c.restore(d.cpg, d.time, d.feedback);
                Some(c)
            }
        };
        self.mode = s.mode;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.params = s.params.clone();
        self.inputs = s.inputs;
        self.feedback_on = s.feedback_on;
        self.controller = controller;
        Ok(())
    }
}
