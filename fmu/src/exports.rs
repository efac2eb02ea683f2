//! The FMI 2.0 C ABI: every common and Co-Simulation function, exported unmangled.
//!
//! Each function checks its pointers, runs the [`Instance`] method inside `catch_unwind` (a panic
//! never crosses the C boundary: it is logged and answered with `fmi2Error`) and logs every
//! refusal under `logStatusError`. Functions this FMU does not support log why and return
//! `fmi2Error`. The safety contract of every function is the FMI 2.0 standard's: pointers come
//! from the master and point to arrays of the stated lengths.
#![allow(clippy::missing_safety_doc)]

use crate::fmi2::*;
use crate::instance::{Category, Instance, Logger, Mode};
use crate::snapshot::Snapshot;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Tag at the start of every instance allocation, to refuse pointers that are not ours.
const INSTANCE_MAGIC: u64 = 0x4350_475f_464d_5532; // "CPG_FMU2"
const STATE_MAGIC: u64 = 0x4350_475f_5354_4154; // "CPG_STAT"

#[repr(C)]
struct Component {
    magic: u64,
    instance: Instance,
}

#[repr(C)]
struct StateBox {
    magic: u64,
    snapshot: Snapshot,
}

unsafe fn text<'a>(p: Fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!("{what} is NULL but {n} elements were announced"))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!("{what} is NULL but {n} elements were announced"))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// Run `f` on the instance behind `c`, turning errors and panics into a logged `fmi2Error`.
unsafe fn with_instance(
    c: Fmi2Component,
    func: &str,
    f: impl FnOnce(&mut Instance) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    let comp = c as *mut Component;
    if (*comp).magic != INSTANCE_MAGIC {
        return Fmi2Status::Error;
    }
    if (*comp).instance.logger.enabled(Category::Calls) {
        (*comp)
            .instance
            .logger
            .log(Category::Calls, Fmi2Status::Ok, func);
    }
    let result = catch_unwind(AssertUnwindSafe(|| f(&mut (*comp).instance)));
    let instance = &mut (*comp).instance;
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            let message = if message.starts_with("fmi2") {
                message
            } else {
                format!("{func}: {message}")
            };
            instance
                .logger
                .log(Category::Error, Fmi2Status::Error, &message);
            Fmi2Status::Error
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| panic.downcast_ref::<&str>().copied())
                .unwrap_or("unknown");
            instance.logger.log(
                Category::Error,
                Fmi2Status::Error,
                &format!(
                    "{func}: internal error ({what}); please report it. The instance can be reset."
                ),
            );
            Fmi2Status::Error
        }
    }
}

fn ok(r: Result<(), String>) -> Result<Fmi2Status, String> {
    r.map(|()| Fmi2Status::Ok)
}

/// `fmi2GetTypesPlatform`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`. Returns NULL, after logging why, on any bad argument.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return None;
        }
        let callbacks = *functions;
        let name = text(instance_name);
        let logger = Logger::new(
            callbacks.logger,
            callbacks.component_environment,
            name.unwrap_or("?"),
            logging_on != FMI2_FALSE,
        );
        let fail = |message: &str| {
            logger.log(Category::Error, Fmi2Status::Error, message);
            None
        };
        let Some(name) = name else {
            return fail(
                "fmi2Instantiate: instanceName is NULL or not UTF-8; give each instance a name",
            );
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return fail("fmi2Instantiate: this FMU supports Co-Simulation only (fmuType must be fmi2CoSimulation)");
        }
        let Some(guid) = text(fmu_guid) else {
            return fail("fmi2Instantiate: fmuGUID is NULL; pass the guid of modelDescription.xml");
        };
        let resources = text(fmu_resource_location).filter(|s| !s.is_empty());
        match Instance::new(name, guid, resources, logger) {
            Ok(instance) => Some(Box::into_raw(Box::new(Component {
                magic: INSTANCE_MAGIC,
                instance,
            })) as Fmi2Component),
            Err(message) => {
                // the logger moved into Instance::new; log through a fresh one
                let logger = Logger::new(
                    callbacks.logger,
                    callbacks.component_environment,
                    name,
                    true,
                );
                logger.log(Category::Error, Fmi2Status::Error, &message);
                None
            }
        }
    }));
    match result {
        Ok(Some(c)) => c,
        _ => std::ptr::null_mut(),
    }
}

/// `fmi2FreeInstance`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let comp = c as *mut Component;
    if (*comp).magic != INSTANCE_MAGIC {
        return;
    }
    (*comp).magic = 0;
    let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(comp))));
}

/// `fmi2SetDebugLogging`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with_instance(c, "fmi2SetDebugLogging", |inst| {
        let cats = slice(categories, n_categories, "categories")?;
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            names.push(text(p).ok_or("a category name is NULL")?.to_string());
        }
        ok(inst.logger.set(logging_on != FMI2_FALSE, &names))
    })
}

/// `fmi2SetupExperiment`. The tolerance is ignored (fixed-step integration).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2SetupExperiment", |inst| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        ok(inst.setup_experiment(start_time, stop))
    })
}

/// `fmi2EnterInitializationMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |i| {
        ok(i.enter_initialization_mode())
    })
}

/// `fmi2ExitInitializationMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |i| {
        ok(i.exit_initialization_mode())
    })
}

/// `fmi2Terminate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2Terminate", |i| ok(i.terminate()))
}

/// `fmi2Reset`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2Reset", |i| ok(i.reset()))
}

/// `fmi2GetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2GetReal", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        ok(i.get_real(vrs, out))
    })
}

/// `fmi2GetInteger`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    with_instance(c, "fmi2GetInteger", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        ok(i.get_integer(vrs, out))
    })
}

/// `fmi2GetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, "fmi2GetBoolean", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        let mut values = vec![false; nvr];
        i.get_boolean(vrs, &mut values)?;
        for (o, v) in out.iter_mut().zip(values) {
            *o = if v { FMI2_TRUE } else { FMI2_FALSE };
        }
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2GetString`: no String variables.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance(c, "fmi2GetString", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        ok(i.check_strings("fmi2GetString", vrs, Instance::gettable_modes()))
    })
}

/// `fmi2SetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2SetReal", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        ok(i.set_real(vrs, values))
    })
}

/// `fmi2SetInteger`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    with_instance(c, "fmi2SetInteger", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        ok(i.set_integer(vrs, values))
    })
}

/// `fmi2SetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, "fmi2SetBoolean", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        let values: Vec<bool> = slice(value, nvr, "value")?
            .iter()
            .map(|&b| b != FMI2_FALSE)
            .collect();
        ok(i.set_boolean(vrs, &values))
    })
}

/// `fmi2SetString`: no String variables.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *const Fmi2String,
) -> Fmi2Status {
    with_instance(c, "fmi2SetString", |i| {
        let vrs = slice(vr, nvr, "vr")?;
        ok(i.check_strings("fmi2SetString", vrs, Instance::settable_modes()))
    })
}

/// `fmi2GetFMUstate`: allocates a state, or overwrites the one `*state` points to.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_instance(c, "fmi2GetFMUstate", |i| {
        if state.is_null() {
            return Err("FMUstate is NULL".into());
        }
        let snapshot = i.snapshot()?;
        let existing = *state as *mut StateBox;
        if !existing.is_null() && (*existing).magic == STATE_MAGIC {
            (*existing).snapshot = snapshot;
        } else {
            *state = Box::into_raw(Box::new(StateBox {
                magic: STATE_MAGIC,
                snapshot,
            })) as Fmi2FmuState;
        }
        Ok(Fmi2Status::Ok)
    })
}

unsafe fn state_ref<'a>(state: Fmi2FmuState) -> Result<&'a StateBox, String> {
    let b = state as *const StateBox;
    if b.is_null() || (*b).magic != STATE_MAGIC {
        return Err("FMUstate is NULL or was not made by this FMU's fmi2GetFMUstate".into());
    }
    Ok(&*b)
}

/// `fmi2SetFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    with_instance(c, "fmi2SetFMUstate", |i| {
        let s = state_ref(state)?;
        ok(i.restore(&s.snapshot))
    })
}

/// `fmi2FreeFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(c, "fmi2FreeFMUstate", |_| {
        if state.is_null() || (*state).is_null() {
            return Ok(Fmi2Status::Ok);
        }
        state_ref(*state)?;
        let b = *state as *mut StateBox;
        (*b).magic = 0;
        drop(Box::from_raw(b));
        *state = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SerializedFMUstateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with_instance(c, "fmi2SerializedFMUstateSize", |i| {
        i.require_mode(
            "fmi2SerializedFMUstateSize",
            crate::instance::STATE_ACCESS_MODES,
        )?;
        let s = state_ref(state)?;
        if size.is_null() {
            return Err("size is NULL".into());
        }
        *size = s.snapshot.to_bytes().len();
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with_instance(c, "fmi2SerializeFMUstate", |i| {
        i.require_mode("fmi2SerializeFMUstate", crate::instance::STATE_ACCESS_MODES)?;
        let s = state_ref(state)?;
        let blob = s.snapshot.to_bytes();
        if size < blob.len() {
            return Err(format!(
                "buffer of {size} bytes is too small; fmi2SerializedFMUstateSize says {}",
                blob.len()
            ));
        }
        let out = slice_mut(bytes as *mut u8, blob.len(), "serializedState")?;
        out.copy_from_slice(&blob);
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2DeSerializeFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(c, "fmi2DeSerializeFMUstate", |i| {
        i.require_mode(
            "fmi2DeSerializeFMUstate",
            crate::instance::STATE_ACCESS_MODES,
        )?;
        if state.is_null() {
            return Err("FMUstate is NULL".into());
        }
        let blob = slice(bytes as *const u8, size, "serializedState")?;
        let snapshot = Snapshot::from_bytes(blob)?;
        *state = Box::into_raw(Box::new(StateBox {
            magic: STATE_MAGIC,
            snapshot,
        })) as Fmi2FmuState;
        Ok(Fmi2Status::Ok)
    })
}

fn unsupported(func: &str, why: &str) -> Result<Fmi2Status, String> {
    Err(format!("{func} is not supported by this FMU ({why})"))
}

/// `fmi2GetDirectionalDerivative`: not provided.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: usize,
    _known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2GetDirectionalDerivative", |_| {
        unsupported(
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative=\"false\"",
        )
    })
}

/// `fmi2SetRealInputDerivatives`: inputs are held, not interpolated.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2SetRealInputDerivatives", |_| {
        unsupported(
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs=\"false\"",
        )
    })
}

/// `fmi2GetRealOutputDerivatives`: not provided.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2GetRealOutputDerivatives", |_| {
        unsupported(
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder=\"0\"",
        )
    })
}

/// `fmi2DoStep`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, "fmi2DoStep", |i| {
        ok(i.do_step(current_communication_point, communication_step_size))
    })
}

/// `fmi2CancelStep`: steps are synchronous, so there is nothing to cancel.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2CancelStep", |_| {
        unsupported("fmi2CancelStep", "fmi2DoStep never returns fmi2Pending")
    })
}

/// `fmi2GetStatus`: no asynchronous step is ever pending.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    with_instance(c, "fmi2GetStatus", |_| {
        unsupported("fmi2GetStatus", "fmi2DoStep never returns fmi2Pending")
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` only.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2GetRealStatus", |i| {
        i.require_mode(
            "fmi2GetRealStatus",
            &[Mode::StepComplete, Mode::Terminated, Mode::Error],
        )?;
        if kind != status_kind::LAST_SUCCESSFUL_TIME {
            return unsupported(
                "fmi2GetRealStatus",
                "only fmi2LastSuccessfulTime is available",
            );
        }
        if value.is_null() {
            return Err("value is NULL".into());
        }
        *value = i.time();
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2GetIntegerStatus`: no integer status exists in FMI 2.0 CS.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    with_instance(c, "fmi2GetIntegerStatus", |_| {
        unsupported("fmi2GetIntegerStatus", "FMI 2.0 defines no integer status")
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` only (always false: the controller never ends a run).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, "fmi2GetBooleanStatus", |i| {
        i.require_mode(
            "fmi2GetBooleanStatus",
            &[Mode::StepComplete, Mode::Terminated, Mode::Error],
        )?;
        if kind != status_kind::TERMINATED {
            return unsupported("fmi2GetBooleanStatus", "only fmi2Terminated is available");
        }
        if value.is_null() {
            return Err("value is NULL".into());
        }
        *value = FMI2_FALSE;
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2GetStringStatus`: no pending step, so no status text.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance(c, "fmi2GetStringStatus", |_| {
        unsupported(
            "fmi2GetStringStatus",
            "fmi2DoStep never returns fmi2Pending",
        )
    })
}
