//! The FMI 2.0 C functions as generic Rust functions, one per FMI function.
//! [`crate::export_fmi2!`] defines the `#[no_mangle] extern "C"` symbols as thin
//! shims calling these.
//!
//! Each function: a NULL instance → `fmi2Error` (there is nothing to log to);
//! NULL arrays with a non-zero length → `fmi2Error`, logged; the body runs
//! inside `catch_unwind` (free on the non-panic path), and a panic is logged,
//! puts the instance in the `error` state and returns `fmi2Error` — it never
//! crosses the C ABI.
//!
//! # Safety
//! All functions here are `unsafe`: the caller (the importer) must pass what the
//! FMI 2.0 standard says — `c` NULL or returned by [`instantiate`] for the same
//! model `M` and not yet freed, arrays of at least the given length, strings
//! NUL-terminated, FMU states NULL or returned by this instance's model.
//! (This section applies to every function below.)
//!
//! The `fmi2Component` is a `Box<Instance<M>>` turned into a raw pointer, so
//! Rust code holding one may look at the instance through `&*(c as *const Instance<M>)`.
#![allow(clippy::missing_safety_doc)]

use crate::instance::{panic_message, FmuState, Instance};
use crate::logging::Log;
use crate::model::CoSimModel;
use crate::state_machine::Op;
use crate::types::{CallbackFunctions, Component, EventInfo, FmuStatePtr, Status};
use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// Runs `f` on the instance behind `c`, catching panics.
#[inline(always)]
unsafe fn with<M: CoSimModel>(
    c: Component,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    let Some(inst) = (c as *mut Instance<M>).as_mut() else {
        return Status::Error;
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(status) => status,
        Err(payload) => catch_unwind(AssertUnwindSafe(move || {
            let status = inst.on_panic(function, &*payload);
            drop(payload);
            status
        }))
        .unwrap_or(Status::Error),
    }
}

#[inline(always)]
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

#[inline(always)]
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

/// `fmi2GetTypesPlatform`: `"default"`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: Component,
    logging_on: c_int,
    n_categories: usize,
    categories: *const *const c_char,
) -> Status {
    const F: &str = "fmi2SetDebugLogging";
    with::<M>(c, F, |inst| {
        let Some(list) = slice(categories, n_categories) else {
            return inst.null_argument(F, "categories");
        };
        let mut names = Vec::with_capacity(list.len());
        for &p in list {
            if p.is_null() {
                return inst.null_argument(F, "categories[i]");
            }
            names.push(CStr::from_ptr(p).to_bytes());
        }
        inst.set_debug_logging(logging_on != 0, &names)
    })
}

/// `fmi2Instantiate`. NULL (with a logged reason, if there is a logger) when the
/// FMU type is not co-simulation, the GUID does not match, `instanceName` or
/// `fmuGUID` is NULL, the description is invalid or the model refuses.
/// The memory callbacks are never called.
pub unsafe fn instantiate<M: CoSimModel>(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    visible: c_int,
    logging_on: c_int,
) -> Component {
    let callbacks = if functions.is_null() { CallbackFunctions::default() } else { *functions };
    let name = (!instance_name.is_null()).then(|| CStr::from_ptr(instance_name));
    let result = catch_unwind(AssertUnwindSafe(|| {
        let Some(name) = name else {
            Log::bare(&callbacks, CString::default()).error(format_args!("fmi2Instantiate: instanceName is NULL"));
            return ptr::null_mut();
        };
        if guid.is_null() {
            Log::bare(&callbacks, name.to_owned()).error(format_args!("fmi2Instantiate: fmuGUID is NULL"));
            return ptr::null_mut();
        }
        let resources = (!resource_location.is_null()).then(|| CStr::from_ptr(resource_location));
        match Instance::<M>::instantiate(
            name,
            fmu_type,
            CStr::from_ptr(guid),
            resources,
            &callbacks,
            visible != 0,
            logging_on != 0,
        ) {
            Some(inst) => Box::into_raw(Box::new(inst)) as Component,
            None => ptr::null_mut(),
        }
    }));
    result.unwrap_or_else(|payload| {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            let name = name.map(CStr::to_owned).unwrap_or_default();
            Log::bare(&callbacks, name).error(format_args!("fmi2Instantiate: panic: {}", panic_message(&*payload)));
        }));
        ptr::null_mut()
    })
}

/// `fmi2FreeInstance` (NULL is ignored; allowed in every state).
pub unsafe fn free_instance<M: CoSimModel>(c: Component) {
    if !c.is_null() {
        let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(c as *mut Instance<M>))));
    }
}

pub unsafe fn setup_experiment<M: CoSimModel>(
    c: Component,
    tolerance_defined: c_int,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: c_int,
    stop_time: f64,
) -> Status {
    with::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

pub unsafe fn enter_initialization_mode<M: CoSimModel>(c: Component) -> Status {
    with::<M>(c, "fmi2EnterInitializationMode", |inst| inst.enter_initialization_mode())
}

pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: Component) -> Status {
    with::<M>(c, "fmi2ExitInitializationMode", |inst| inst.exit_initialization_mode())
}

pub unsafe fn terminate<M: CoSimModel>(c: Component) -> Status {
    with::<M>(c, "fmi2Terminate", |inst| inst.terminate())
}

pub unsafe fn reset<M: CoSimModel>(c: Component) -> Status {
    with::<M>(c, "fmi2Reset", |inst| inst.reset())
}

macro_rules! getter {
    ($name:ident, $method:ident, $t:ty, $fname:literal) => {
        pub unsafe fn $name<M: CoSimModel>(c: Component, vr: *const u32, nvr: usize, value: *mut $t) -> Status {
            with::<M>(c, $fname, |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
                (Some(vrs), Some(values)) => inst.$method(vrs, values),
                (None, _) => inst.null_argument($fname, "vr"),
                (_, None) => inst.null_argument($fname, "value"),
            })
        }
    };
}

macro_rules! setter {
    ($name:ident, $method:ident, $t:ty, $fname:literal) => {
        pub unsafe fn $name<M: CoSimModel>(c: Component, vr: *const u32, nvr: usize, value: *const $t) -> Status {
            with::<M>(c, $fname, |inst| match (slice(vr, nvr), slice(value, nvr)) {
                (Some(vrs), Some(values)) => inst.$method(vrs, values),
                (None, _) => inst.null_argument($fname, "vr"),
                (_, None) => inst.null_argument($fname, "value"),
            })
        }
    };
}

getter!(get_real, get_real, f64, "fmi2GetReal");
getter!(get_integer, get_integer, c_int, "fmi2GetInteger");
getter!(get_boolean, get_boolean, c_int, "fmi2GetBoolean");
setter!(set_real, set_real, f64, "fmi2SetReal");
setter!(set_integer, set_integer, c_int, "fmi2SetInteger");
setter!(set_boolean, set_boolean, c_int, "fmi2SetBoolean");

pub unsafe fn get_string<M: CoSimModel>(c: Component, vr: *const u32, nvr: usize, value: *mut *const c_char) -> Status {
    const F: &str = "fmi2GetString";
    with::<M>(c, F, |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
        (Some(vrs), Some(_)) => inst.get_string(vrs),
        (None, _) => inst.null_argument(F, "vr"),
        (_, None) => inst.null_argument(F, "value"),
    })
}

pub unsafe fn set_string<M: CoSimModel>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const *const c_char,
) -> Status {
    const F: &str = "fmi2SetString";
    with::<M>(c, F, |inst| match (slice(vr, nvr), slice(value, nvr)) {
        (Some(vrs), Some(_)) => inst.set_string(vrs),
        (None, _) => inst.null_argument(F, "vr"),
        (_, None) => inst.null_argument(F, "value"),
    })
}

/// Stores `new` in `*slot`: reuses the state `*slot` points to if it is one of
/// this model's (the standard's "previously returned FMUstate"), else allocates.
unsafe fn store_state<M: CoSimModel>(
    inst: &Instance<M>,
    function: &str,
    slot: *mut FmuStatePtr,
    new: FmuState<M>,
) -> Status {
    let existing = *slot as *mut FmuState<M>;
    if existing.is_null() {
        *slot = Box::into_raw(Box::new(new)) as FmuStatePtr;
        Status::Ok
    } else if (*existing).tag_ok(inst.state_tag()) {
        *existing = new;
        Status::Ok
    } else {
        inst.fail(format_args!("{function}: *FMUstate is neither NULL nor an FMU state of this model"))
    }
}

/// `fmi2GetFMUstate`: `*state` NULL → a new state is allocated (Rust `Box`);
/// otherwise the given state is overwritten.
pub unsafe fn get_fmu_state<M: CoSimModel>(c: Component, state: *mut FmuStatePtr) -> Status {
    const F: &str = "fmi2GetFMUstate";
    with::<M>(c, F, |inst| {
        if state.is_null() {
            return inst.null_argument(F, "FMUstate");
        }
        match inst.get_fmu_state() {
            Ok(new) => store_state(inst, F, state, new),
            Err(status) => status,
        }
    })
}

pub unsafe fn set_fmu_state<M: CoSimModel>(c: Component, state: FmuStatePtr) -> Status {
    const F: &str = "fmi2SetFMUstate";
    with::<M>(c, F, |inst| match (state as *const FmuState<M>).as_ref() {
        Some(saved) => inst.set_fmu_state(saved),
        None => inst.null_argument(F, "FMUstate"),
    })
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL (`*state` NULL: nothing to do).
pub unsafe fn free_fmu_state<M: CoSimModel>(c: Component, state: *mut FmuStatePtr) -> Status {
    const F: &str = "fmi2FreeFMUstate";
    with::<M>(c, F, |inst| {
        if let Err(status) = inst.check_op(Op::FreeFmuState) {
            return status;
        }
        if state.is_null() {
            return inst.null_argument(F, "FMUstate");
        }
        let p = *state as *mut FmuState<M>;
        if p.is_null() {
            return Status::Ok;
        }
        if !(*p).tag_ok(inst.state_tag()) {
            return inst.fail(format_args!("{F}: not an FMU state of this model"));
        }
        drop(Box::from_raw(p));
        *state = ptr::null_mut();
        Status::Ok
    })
}

pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(c: Component, state: FmuStatePtr, size: *mut usize) -> Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with::<M>(c, F, |inst| {
        if let Err(status) = inst.check_op(Op::SerializedFmuStateSize) {
            return status;
        }
        let Some(saved) = (state as *const FmuState<M>).as_ref() else {
            return inst.null_argument(F, "FMUstate");
        };
        if size.is_null() {
            return inst.null_argument(F, "size");
        }
        match inst.encode_state(saved) {
            Ok(bytes) => {
                *size = bytes.len();
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi2SerializeFMUstate`: `size` must be at least `fmi2SerializedFMUstateSize`
/// (exactly that many bytes are written).
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: Component,
    state: FmuStatePtr,
    buffer: *mut c_char,
    size: usize,
) -> Status {
    const F: &str = "fmi2SerializeFMUstate";
    with::<M>(c, F, |inst| {
        let Some(saved) = (state as *const FmuState<M>).as_ref() else {
            return inst.null_argument(F, "FMUstate");
        };
        let bytes = match inst.serialize_fmu_state(saved) {
            Ok(bytes) => bytes,
            Err(status) => return status,
        };
        if size < bytes.len() {
            return inst.fail(format_args!("{F}: the buffer has {size} bytes, {} are needed", bytes.len()));
        }
        let Some(out) = slice_mut(buffer as *mut u8, bytes.len()) else {
            return inst.null_argument(F, "serializedState");
        };
        out.copy_from_slice(&bytes);
        Status::Ok
    })
}

/// `fmi2DeSerializeFMUstate`: `*state` NULL → allocated; otherwise overwritten.
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    c: Component,
    buffer: *const c_char,
    size: usize,
    state: *mut FmuStatePtr,
) -> Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with::<M>(c, F, |inst| {
        let Some(bytes) = slice(buffer as *const u8, size) else {
            return inst.null_argument(F, "serializedState");
        };
        if state.is_null() {
            return inst.null_argument(F, "FMUstate");
        }
        match inst.deserialize_fmu_state(bytes) {
            Ok(new) => store_state(inst, F, state, new),
            Err(status) => status,
        }
    })
}

/// Refuses a function this wrapper does not provide (logged, `fmi2Error`).
pub unsafe fn unsupported<M: CoSimModel>(c: Component, function: &'static str, why: &'static str) -> Status {
    with::<M>(c, function, |inst| inst.unsupported(function, why))
}

/// The model-exchange functions exist (importers refuse a library with a
/// missing symbol) but always refuse: this FMU is co-simulation only.
pub unsafe fn model_exchange_only<M: CoSimModel>(c: Component, function: &'static str) -> Status {
    unsupported::<M>(c, function, "this FMU supports co-simulation only")
}

pub unsafe fn do_step<M: CoSimModel>(
    c: Component,
    current_time: f64,
    step: f64,
    no_set_fmu_state_prior: c_int,
) -> Status {
    with::<M>(c, "fmi2DoStep", |inst| inst.do_step(current_time, step, no_set_fmu_state_prior != 0))
}

pub unsafe fn cancel_step<M: CoSimModel>(c: Component) -> Status {
    with::<M>(c, "fmi2CancelStep", |inst| inst.cancel_step())
}

pub unsafe fn get_status<M: CoSimModel>(c: Component, kind: c_int, value: *mut Status) -> Status {
    const F: &str = "fmi2GetStatus";
    with::<M>(c, F, |inst| match value.as_mut() {
        Some(v) => inst.get_status(kind, v),
        None => inst.null_argument(F, "value"),
    })
}

pub unsafe fn get_real_status<M: CoSimModel>(c: Component, kind: c_int, value: *mut f64) -> Status {
    const F: &str = "fmi2GetRealStatus";
    with::<M>(c, F, |inst| match value.as_mut() {
        Some(v) => inst.get_real_status(kind, v),
        None => inst.null_argument(F, "value"),
    })
}

pub unsafe fn get_integer_status<M: CoSimModel>(c: Component, kind: c_int, value: *mut c_int) -> Status {
    const F: &str = "fmi2GetIntegerStatus";
    with::<M>(c, F, |inst| match value.as_mut() {
        Some(v) => inst.get_integer_status(kind, v),
        None => inst.null_argument(F, "value"),
    })
}

pub unsafe fn get_boolean_status<M: CoSimModel>(c: Component, kind: c_int, value: *mut c_int) -> Status {
    const F: &str = "fmi2GetBooleanStatus";
    with::<M>(c, F, |inst| match value.as_mut() {
        Some(v) => inst.get_boolean_status(kind, v),
        None => inst.null_argument(F, "value"),
    })
}

pub unsafe fn get_string_status<M: CoSimModel>(c: Component, kind: c_int, value: *mut *const c_char) -> Status {
    const F: &str = "fmi2GetStringStatus";
    with::<M>(c, F, |inst| {
        if value.is_null() {
            return inst.null_argument(F, "value");
        }
        inst.get_string_status(kind)
    })
}

/// Only for the signature of the `fmi2NewDiscreteStates` stub.
pub type EventInfoPtr = *mut EventInfo;
