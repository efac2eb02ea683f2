//! The few FMI 2.0 C types the FMUs need (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).
//!
//! Written by hand rather than generated: they are a dozen stable declarations, and bindgen would
//! add libclang to every build of the FMU.

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance pointer handed to the master.
pub type Fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's opaque pointer passed back to the logger.
pub type Fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque saved state.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type Fmi2Real = f64;
/// `fmi2Integer`.
pub type Fmi2Integer = c_int;
/// `fmi2Boolean` (an int; `fmi2True` = 1).
pub type Fmi2Boolean = c_int;
/// `fmi2String`.
pub type Fmi2String = *const c_char;
/// `fmi2Byte`.
pub type Fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: Fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi2Status {
    /// All well.
    Ok = 0,
    /// Something is not quite right, but the computation can go on.
    Warning = 1,
    /// The step could not be completed (not used by this FMU).
    Discard = 2,
    /// The call failed; the instance may still be usable as the message says.
    Error = 3,
    /// The instance is unusable.
    Fatal = 4,
    /// An asynchronous step is in progress (not used by this FMU).
    Pending = 5,
}

/// `fmi2Type`.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;
/// `fmi2Type` value for co-simulation.
pub const FMI2_CO_SIMULATION: c_int = 1;

/// `fmi2StatusKind` values.
pub mod status_kind {
    use std::ffi::c_int;
    /// `fmi2DoStepStatus`.
    pub const DO_STEP_STATUS: c_int = 0;
    /// `fmi2PendingStatus`.
    pub const PENDING_STATUS: c_int = 1;
    /// `fmi2LastSuccessfulTime`.
    pub const LAST_SUCCESSFUL_TIME: c_int = 2;
    /// `fmi2Terminated`.
    pub const TERMINATED: c_int = 3;
}

/// `fmi2CallbackLogger`: variadic, printf-like.
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        Fmi2ComponentEnvironment,
        Fmi2String,
        Fmi2Status,
        Fmi2String,
        Fmi2String,
        ...
    ),
>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    /// Logger.
    pub logger: Fmi2CallbackLogger,
    /// `allocateMemory` (unused: the model description says `canNotUseMemoryManagementFunctions`).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory` (unused).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished` (unused: steps are synchronous).
    pub step_finished: Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status)>,
    /// Passed back to the logger.
    pub component_environment: Fmi2ComponentEnvironment,
}
