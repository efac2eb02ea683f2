//! The FMI 2.0 C ABI over an [`Instance`], generic in the model: [`export_fmi2!`] turns these
//! functions into the unmangled exports of one model's shared library.
//!
//! Each function checks its pointers, runs the instance method inside `catch_unwind` (a panic
//! never crosses the C boundary: it is logged and answered with `fmi2Error`) and logs every
//! refusal under `logStatusError`. Functions no model here supports log why and return
//! `fmi2Error`.
//!
//! # Safety
//!
//! Every `unsafe fn` here has the FMI 2.0 standard's contract: the component and state pointers
//! are NULL or were returned by this library, and array pointers point to arrays of the stated
//! lengths. Pointers that are not ours are refused by their tag (a best effort, like the
//! Reference FMUs' checks), never dereferenced beyond it.
#![allow(clippy::missing_safety_doc)]

use crate::error::FmiError;
use crate::fmi2::*;
use crate::instance::{Instance, GETTABLE, SETTABLE, STATUS_MODES};
use crate::logger::{Category, Logger};
use crate::model::Model;
use crate::snapshot::{Snapshot, StateError};
use crate::variable::{Kind, Value};
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Tag at the start of every instance allocation, to refuse pointers that are not ours.
const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"
const STATE_MAGIC: u64 = 0x464d_4932_5354_4154; // "FMI2STAT"

#[repr(C)]
struct Component<M: Model> {
    magic: u64,
    instance: Instance<M>,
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
        // SAFETY: the master passes NUL-terminated strings (FMI 2.0 contract).
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize, what: &'static str) -> Result<&'a [T], FmiError> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(FmiError::NullArray { what, n })
    } else {
        // SAFETY: non-NULL and, by the FMI contract, `n` elements long.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(FmiError::NullArray { what, n })
    } else {
        // SAFETY: non-NULL and, by the FMI contract, `n` writable elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The out-argument `what` (one value the function writes), or why it cannot be written.
unsafe fn out<'a, T>(p: *mut T, what: &'static str) -> Result<&'a mut T, FmiError> {
    if p.is_null() {
        Err(FmiError::NullPointer(what))
    } else {
        // SAFETY: non-NULL and, by the FMI contract, one writable `T`.
        Ok(unsafe { &mut *p })
    }
}

fn panic_text(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown".into())
}

/// Run `f` on the instance behind `c`, turning errors and panics into a logged `fmi2Error`.
unsafe fn with_instance<M: Model>(
    c: Fmi2Component,
    func: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Result<Fmi2Status, FmiError>,
) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    let comp = c as *mut Component<M>;
    // SAFETY: non-NULL; a pointer from our fmi2Instantiate starts with the tag.
    if unsafe { (*comp).magic } != INSTANCE_MAGIC {
        return Fmi2Status::Error;
    }
    // SAFETY: tagged as ours, so a live Component<M> that only this call uses now.
    let instance = unsafe { &mut (*comp).instance };
    if instance.logger.enabled(Category::Calls) {
        instance.logger.log(Category::Calls, Fmi2Status::Ok, func);
    }
    let result = catch_unwind(AssertUnwindSafe(|| f(&mut *instance)));
    let error = match result {
        Ok(Ok(status)) => return status,
        Ok(Err(e)) => e,
        Err(panic) => FmiError::Panic {
            func,
            what: panic_text(&*panic),
        },
    };
    let message = error.to_string();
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

fn ok(r: Result<(), FmiError>) -> Result<Fmi2Status, FmiError> {
    r.map(|()| Fmi2Status::Ok)
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`. Returns NULL, after logging why, on any bad argument.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return None;
        }
        // SAFETY: non-NULL, points to the master's callback struct.
        let callbacks = unsafe { *functions };
        // SAFETY: NULL or NUL-terminated strings from the master.
        let (name, guid, resources) = unsafe {
            (
                text(instance_name),
                text(fmu_guid),
                text(fmu_resource_location),
            )
        };
        let logger = |on: bool| {
            Logger::new(
                callbacks.logger,
                callbacks.component_environment,
                name.unwrap_or("?"),
                on,
            )
        };
        let fail = |message: &str| {
            logger(true).log(Category::Error, Fmi2Status::Error, message);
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
        let Some(guid) = guid else {
            return fail("fmi2Instantiate: fmuGUID is NULL; pass the guid of modelDescription.xml");
        };
        let resources = resources.filter(|s| !s.is_empty());
        match Instance::<M>::new(name, guid, resources, logger(logging_on != FMI2_FALSE)) {
            Ok(instance) => Some(Box::into_raw(Box::new(Component {
                magic: INSTANCE_MAGIC,
                instance,
            })) as Fmi2Component),
            Err(e) => fail(&e.to_string()),
        }
    }));
    match result {
        Ok(Some(c)) => c,
        _ => std::ptr::null_mut(),
    }
}

/// `fmi2FreeInstance`.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let comp = c as *mut Component<M>;
    // SAFETY: non-NULL; our pointers start with the tag, which is cleared before the free so a
    // second free is refused.
    unsafe {
        if (*comp).magic != INSTANCE_MAGIC {
            return;
        }
        (*comp).magic = 0;
        let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(comp))));
    }
}

/// `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
            let cats = slice(categories, n_categories, "categories")?;
            let mut names = Vec::with_capacity(cats.len());
            for &p in cats {
                names.push(
                    text(p)
                        .ok_or(FmiError::NullPointer("a category name"))?
                        .to_string(),
                );
            }
            ok(inst.logger.set(logging_on != FMI2_FALSE, &names))
        })
    }
}

/// `fmi2SetupExperiment`. The tolerance is ignored (fixed-step models).
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
            let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
            ok(inst.setup_experiment(start_time, stop))
        })
    }
}

/// `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode`, `fmi2Terminate`, `fmi2Reset`.
pub unsafe fn transition<M: Model>(
    c: Fmi2Component,
    func: &'static str,
    f: fn(&mut Instance<M>) -> Result<(), FmiError>,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe { with_instance::<M>(c, func, |i| ok(f(i))) }
}

/// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`: `T` is the C type of `kind`.
pub unsafe fn get<M: Model, T>(
    c: Fmi2Component,
    func: &'static str,
    kind: Kind,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    put: fn(Value) -> T,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, func, |i| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            ok(i.get(func, kind, vrs, out, put))
        })
    }
}

/// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`: `T` is the C type of `kind`.
pub unsafe fn set<M: Model, T: Copy>(
    c: Fmi2Component,
    func: &'static str,
    kind: Kind,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    take: fn(T) -> Value,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, func, |i| {
            let vrs = slice(vr, nvr, "vr")?;
            let values = slice(value, nvr, "value")?;
            ok(i.set(func, kind, vrs, values.iter().map(|&v| take(v))))
        })
    }
}

/// `fmi2GetString`/`fmi2SetString`: no String variables.
pub unsafe fn strings<M: Model>(
    c: Fmi2Component,
    func: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    setter: bool,
) -> Fmi2Status {
    let allowed = if setter { SETTABLE } else { GETTABLE };
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, func, |i| {
            let vrs = slice(vr, nvr, "vr")?;
            ok(i.check_strings(func, vrs, allowed))
        })
    }
}

unsafe fn state_ref<'a>(state: Fmi2FmuState) -> Result<&'a StateBox, FmiError> {
    let b = state as *const StateBox;
    // SAFETY: NULL is refused first; our state pointers start with the tag.
    if b.is_null() || unsafe { (*b).magic } != STATE_MAGIC {
        return Err(StateError::NotOurs.into());
    }
    // SAFETY: tagged as ours, so a live StateBox.
    Ok(unsafe { &*b })
}

/// `fmi2GetFMUstate`: allocates a state, or overwrites the one `*state` points to.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, "fmi2GetFMUstate", |i| {
            let state = out(state, "FMUstate")?;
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
}

/// `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, "fmi2SetFMUstate", |i| {
            let s = state_ref(state)?;
            ok(i.restore(&s.snapshot))
        })
    }
}

/// `fmi2FreeFMUstate`.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, "fmi2FreeFMUstate", |_| {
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
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    const FUNC: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, FUNC, |i| {
            let s = state_ref(state)?;
            let size = out(size, "size")?;
            *size = i.serialize(FUNC, &s.snapshot)?.len();
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2SerializeFMUstate`.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    const FUNC: &str = "fmi2SerializeFMUstate";
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, FUNC, |i| {
            let s = state_ref(state)?;
            let blob = i.serialize(FUNC, &s.snapshot)?;
            if size < blob.len() {
                return Err(FmiError::Buffer {
                    given: size,
                    needed: blob.len(),
                });
            }
            let out = slice_mut(bytes as *mut u8, blob.len(), "serializedState")?;
            out.copy_from_slice(&blob);
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, "fmi2DeSerializeFMUstate", |i| {
            let state = out(state, "FMUstate")?;
            let blob = slice(bytes as *const u8, size, "serializedState")?;
            let snapshot = i.deserialize(blob)?;
            *state = Box::into_raw(Box::new(StateBox {
                magic: STATE_MAGIC,
                snapshot,
            })) as Fmi2FmuState;
            Ok(Fmi2Status::Ok)
        })
    }
}

/// A function no model here provides: logs `func is not supported (why)`.
pub unsafe fn unsupported<M: Model>(
    c: Fmi2Component,
    func: &'static str,
    why: &'static str,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe { with_instance::<M>(c, func, |_| Err(FmiError::Unsupported { func, why })) }
}

/// `fmi2DoStep`.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", |i| {
            ok(i.do_step(current_communication_point, communication_step_size))
        })
    }
}

/// A status function that answers one status kind, `wanted`, with `read`.
unsafe fn status<M: Model, T>(
    c: Fmi2Component,
    func: &'static str,
    (kind, wanted, why): (c_int, c_int, &'static str),
    value: *mut T,
    read: fn(&Instance<M>) -> T,
) -> Fmi2Status {
    // SAFETY: FMI contract (module docs).
    unsafe {
        with_instance::<M>(c, func, |i| {
            i.require_mode(func, STATUS_MODES)?;
            if kind != wanted {
                return Err(FmiError::Unsupported { func, why });
            }
            let value = out(value, "value")?;
            *value = read(i);
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` only.
pub unsafe fn get_real_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    let only = (
        kind,
        status_kind::LAST_SUCCESSFUL_TIME,
        "only fmi2LastSuccessfulTime is available",
    );
    // SAFETY: FMI contract (module docs).
    unsafe { status::<M, _>(c, "fmi2GetRealStatus", only, value, Instance::time) }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` only (the model says whether it wants to end).
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let only = (
        kind,
        status_kind::TERMINATED,
        "only fmi2Terminated is available",
    );
    let read = |i: &Instance<M>| {
        if i.terminated() {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        }
    };
    // SAFETY: FMI contract (module docs).
    unsafe { status::<M, _>(c, "fmi2GetBooleanStatus", only, value, read) }
}

/// Reads a Real [`Value`] (the getters' `put` for `fmi2GetReal`).
pub fn put_real(v: Value) -> Fmi2Real {
    match v {
        Value::Real(x) => x,
        _ => unreachable!("rows of Kind::Real give Reals"),
    }
}

/// Reads an Integer [`Value`].
pub fn put_integer(v: Value) -> Fmi2Integer {
    match v {
        Value::Integer(x) => x,
        _ => unreachable!("rows of Kind::Integer give Integers"),
    }
}

/// Reads a Boolean [`Value`] as `fmi2True`/`fmi2False`.
pub fn put_boolean(v: Value) -> Fmi2Boolean {
    match v {
        Value::Boolean(true) => FMI2_TRUE,
        Value::Boolean(false) => FMI2_FALSE,
        _ => unreachable!("rows of Kind::Boolean give Booleans"),
    }
}

/// Exports every FMI 2.0 common and Co-Simulation function, unmangled, for model `$model`
/// (one invocation per shared library). Each export is one entry: the generic function of
/// [`crate::abi`] that checks its pointers and catches panics, or the reason it is
/// unsupported.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(clippy::missing_safety_doc, missing_docs, unused_imports)]
            use super::*;
            use std::ffi::{c_char, c_int};
            use $crate::abi;
            use $crate::fmi2::*;
            use $crate::instance::Instance;
            use $crate::variable::{Kind, Value};
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::get_version()
            }

            $crate::__export_fmi2! { functions {
                fn fmi2Instantiate(
                    name: Fmi2String,
                    kind: c_int,
                    guid: Fmi2String,
                    resources: Fmi2String,
                    functions: *const Fmi2CallbackFunctions,
                    _visible: Fmi2Boolean,
                    logging_on: Fmi2Boolean,
                ) -> Fmi2Component
                    => abi::instantiate::<M>(name, kind, guid, resources, functions, logging_on);
                fn fmi2FreeInstance(c: Fmi2Component) => abi::free_instance::<M>(c);
                fn fmi2SetDebugLogging(
                    c: Fmi2Component,
                    on: Fmi2Boolean,
                    n: usize,
                    categories: *const Fmi2String,
                ) -> Fmi2Status => abi::set_debug_logging::<M>(c, on, n, categories);
                fn fmi2SetupExperiment(
                    c: Fmi2Component,
                    _tolerance_defined: Fmi2Boolean,
                    _tolerance: Fmi2Real,
                    start: Fmi2Real,
                    stop_defined: Fmi2Boolean,
                    stop: Fmi2Real,
                ) -> Fmi2Status => abi::setup_experiment::<M>(c, start, stop_defined, stop);
                fn fmi2GetString(
                    c: Fmi2Component,
                    vr: *const Fmi2ValueReference,
                    n: usize,
                    _value: *mut Fmi2String,
                ) -> Fmi2Status => abi::strings::<M>(c, "fmi2GetString", vr, n, false);
                fn fmi2SetString(
                    c: Fmi2Component,
                    vr: *const Fmi2ValueReference,
                    n: usize,
                    _value: *const Fmi2String,
                ) -> Fmi2Status => abi::strings::<M>(c, "fmi2SetString", vr, n, true);
                fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status
                    => abi::get_fmu_state::<M>(c, state);
                fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status
                    => abi::set_fmu_state::<M>(c, state);
                fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status
                    => abi::free_fmu_state::<M>(c, state);
                fn fmi2SerializedFMUstateSize(
                    c: Fmi2Component,
                    state: Fmi2FmuState,
                    size: *mut usize,
                ) -> Fmi2Status => abi::serialized_fmu_state_size::<M>(c, state, size);
                fn fmi2SerializeFMUstate(
                    c: Fmi2Component,
                    state: Fmi2FmuState,
                    bytes: *mut Fmi2Byte,
                    size: usize,
                ) -> Fmi2Status => abi::serialize_fmu_state::<M>(c, state, bytes, size);
                fn fmi2DeSerializeFMUstate(
                    c: Fmi2Component,
                    bytes: *const Fmi2Byte,
                    size: usize,
                    state: *mut Fmi2FmuState,
                ) -> Fmi2Status => abi::deserialize_fmu_state::<M>(c, bytes, size, state);
                fn fmi2DoStep(
                    c: Fmi2Component,
                    t: Fmi2Real,
                    h: Fmi2Real,
                    _no_prior_state: Fmi2Boolean,
                ) -> Fmi2Status => abi::do_step::<M>(c, t, h);
                fn fmi2GetRealStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Real)
                    -> Fmi2Status => abi::get_real_status::<M>(c, kind, value);
                fn fmi2GetBooleanStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Boolean)
                    -> Fmi2Status => abi::get_boolean_status::<M>(c, kind, value);
            } }

            // The mode changes: the instance method each one runs.
            $crate::__export_fmi2! { transitions M {
                fmi2EnterInitializationMode => Instance::enter_initialization_mode;
                fmi2ExitInitializationMode => Instance::exit_initialization_mode;
                fmi2Terminate => Instance::terminate;
                fmi2Reset => Instance::reset;
            } }

            // The getter and setter of each variable kind: its C type, and its conversions
            // from and to a `Value`.
            $crate::__export_fmi2! { values M {
                fmi2GetReal, fmi2SetReal: Fmi2Real, Kind::Real, abi::put_real, Value::Real;
                fmi2GetInteger, fmi2SetInteger:
                    Fmi2Integer, Kind::Integer, abi::put_integer, Value::Integer;
                fmi2GetBoolean, fmi2SetBoolean: Fmi2Boolean, Kind::Boolean, abi::put_boolean, |b| {
                    Value::Boolean(b != FMI2_FALSE)
                };
            } }

            // The functions no model here provides, with the reason they log.
            $crate::__export_fmi2! { unsupported M {
                fn fmi2GetDirectionalDerivative(
                    c: Fmi2Component,
                    _u: *const Fmi2ValueReference,
                    _nu: usize,
                    _k: *const Fmi2ValueReference,
                    _nk: usize,
                    _dk: *const Fmi2Real,
                    _du: *mut Fmi2Real,
                ) => "providesDirectionalDerivative=\"false\"";
                fn fmi2SetRealInputDerivatives(
                    c: Fmi2Component,
                    _vr: *const Fmi2ValueReference,
                    _n: usize,
                    _order: *const Fmi2Integer,
                    _value: *const Fmi2Real,
                ) => "canInterpolateInputs=\"false\"";
                fn fmi2GetRealOutputDerivatives(
                    c: Fmi2Component,
                    _vr: *const Fmi2ValueReference,
                    _n: usize,
                    _order: *const Fmi2Integer,
                    _value: *mut Fmi2Real,
                ) => "maxOutputDerivativeOrder=\"0\"";
                fn fmi2CancelStep(c: Fmi2Component) => "fmi2DoStep never returns fmi2Pending";
                fn fmi2GetStatus(c: Fmi2Component, _kind: c_int, _value: *mut Fmi2Status)
                    => "fmi2DoStep never returns fmi2Pending";
                fn fmi2GetIntegerStatus(c: Fmi2Component, _kind: c_int, _value: *mut Fmi2Integer)
                    => "FMI 2.0 defines no integer status";
                fn fmi2GetStringStatus(c: Fmi2Component, _kind: c_int, _value: *mut Fmi2String)
                    => "fmi2DoStep never returns fmi2Pending";
            } }
        }
    };
}

/// The exports of [`export_fmi2!`], written once for every FMI function rather than once per
/// function: the attribute, the C ABI and the safety argument. Each table's entries:
/// - `functions { fn NAME(ARGS) -> RET => CALL; }`: the body is `CALL`, into [`crate::abi`];
/// - `transitions MODEL { NAME => METHOD; }`: [`crate::abi::transition`] to the instance
///   method `METHOD`;
/// - `values MODEL { GET, SET: C_TYPE, KIND, PUT, TAKE; }`: the [`crate::abi::get`] and
///   [`crate::abi::set`] of the variables of one kind, converting with `PUT` and `TAKE`;
/// - `unsupported MODEL { fn NAME(c: Fmi2Component, ARGS) => REASON; }`:
///   [`crate::abi::unsupported`].
///
/// The functions' names are the names they log under.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2 {
    (functions {
        $(fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? => $call:expr;)*
    }) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                // SAFETY: the FMI 2.0 contract of `abi` (pointers from the master or from us),
                // which is this export's contract too.
                unsafe { $call }
            }
        )*
    };
    (transitions $model:ty { $($name:ident => $method:expr;)* }) => {
        $crate::__export_fmi2! { functions {
            $(
                fn $name(c: $crate::fmi2::Fmi2Component) -> $crate::fmi2::Fmi2Status
                    => $crate::abi::transition::<$model>(c, stringify!($name), $method);
            )*
        } }
    };
    (values $model:ty {
        $($get:ident, $set:ident: $c_type:ty, $kind:expr, $put:expr, $take:expr;)*
    }) => {
        $crate::__export_fmi2! { functions {
            $(
                fn $get(
                    c: $crate::fmi2::Fmi2Component,
                    vr: *const $crate::fmi2::Fmi2ValueReference,
                    n: usize,
                    value: *mut $c_type,
                ) -> $crate::fmi2::Fmi2Status
                    => $crate::abi::get::<$model, _>(
                        c, stringify!($get), $kind, vr, n, value, $put,
                    );
                fn $set(
                    c: $crate::fmi2::Fmi2Component,
                    vr: *const $crate::fmi2::Fmi2ValueReference,
                    n: usize,
                    value: *const $c_type,
                ) -> $crate::fmi2::Fmi2Status
                    => $crate::abi::set::<$model, _>(
                        c, stringify!($set), $kind, vr, n, value, $take,
                    );
            )*
        } }
    };
    (unsupported $model:ty {
        $(
            fn $name:ident($c:ident: Fmi2Component $(, $arg:ident: $ty:ty)* $(,)?)
                => $reason:literal;
        )*
    }) => {
        $crate::__export_fmi2! { functions {
            $(
                fn $name(
                    $c: $crate::fmi2::Fmi2Component
                    $(, $arg: $ty)*
                ) -> $crate::fmi2::Fmi2Status
                    => $crate::abi::unsupported::<$model>($c, stringify!($name), $reason);
            )*
        } }
    };
}
