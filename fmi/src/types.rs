//! The C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h`, as Rust sees them.
//!
//! `fmi2Real` is `f64`, `fmi2Integer` and `fmi2Boolean` are `c_int`,
//! `fmi2ValueReference` is `u32` (`unsigned int`), `fmi2String` is
//! `*const c_char`, `fmi2Byte` is `c_char`, `fmi2Component`,
//! `fmi2ComponentEnvironment` and `fmi2FMUstate` are `*mut c_void`.

use serde::{Deserialize, Serialize};
use std::os::raw::{c_char, c_int, c_void};

/// `fmi2Component`: the opaque instance pointer handed to the importer.
pub type Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's opaque pointer, passed back to the logger.
pub type ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque pointer to a saved [`crate::FmuState`].
pub type FmuStatePtr = *mut c_void;
/// `fmi2ValueReference`.
pub type ValueReference = u32;

/// `fmi2Type` value for model exchange.
pub const MODEL_EXCHANGE: c_int = 0;
/// `fmi2Type` value for co-simulation.
pub const CO_SIMULATION: c_int = 1;
/// `fmi2True`.
pub const TRUE: c_int = 1;
/// `fmi2False`.
pub const FALSE: c_int = 0;

/// `fmi2Status`. `#[repr(C)]`, so it has the size and values of the C enum.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The name used in the standard (`"fmi2OK"`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

/// `fmi2StatusKind`. Received from C as a plain `c_int` (see [`StatusKind::from_c`]),
/// never as this enum, so that an out-of-range value is an error and not UB.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus = 0,
    PendingStatus = 1,
    LastSuccessfulTime = 2,
    Terminated = 3,
}

impl StatusKind {
    pub fn from_c(kind: c_int) -> Option<StatusKind> {
        match kind {
            0 => Some(StatusKind::DoStepStatus),
            1 => Some(StatusKind::PendingStatus),
            2 => Some(StatusKind::LastSuccessfulTime),
            3 => Some(StatusKind::Terminated),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            StatusKind::DoStepStatus => "fmi2DoStepStatus",
            StatusKind::PendingStatus => "fmi2PendingStatus",
            StatusKind::LastSuccessfulTime => "fmi2LastSuccessfulTime",
            StatusKind::Terminated => "fmi2Terminated",
        }
    }
}

/// `fmi2CallbackLogger`: `void (*)(fmi2ComponentEnvironment, fmi2String instanceName,
/// fmi2Status, fmi2String category, fmi2String message, ...)`.
///
/// The message is printf-like; the wrapper always passes `"%s"` as `message` and
/// the real text as the single variadic argument, so `%` in a text is harmless.
pub type CallbackLogger =
    unsafe extern "C" fn(ComponentEnvironment, *const c_char, Status, *const c_char, *const c_char, ...);
/// `fmi3LogMessageCallback`: `void (*)(fmi3InstanceEnvironment, fmi3Status,
/// fmi3String category, fmi3String message)` (not variadic; `fmi3Status` has
/// the values of [`Status`] but `Pending`, which FMI 3.0 does not have and this
/// wrapper never returns through FMI 3.0).
pub type LogMessageCallback = unsafe extern "C" fn(ComponentEnvironment, Status, *const c_char, *const c_char);
/// `fmi2CallbackAllocateMemory` (never called by this wrapper).
pub type CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory` (never called by this wrapper).
pub type CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished` (never called: `fmi2DoStep` is synchronous).
pub type StepFinished = unsafe extern "C" fn(ComponentEnvironment, Status);

/// `fmi2CallbackFunctions`. Function pointers are `Option` so that NULL is representable.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct CallbackFunctions {
    pub logger: Option<CallbackLogger>,
    pub allocate_memory: Option<CallbackAllocateMemory>,
    pub free_memory: Option<CallbackFreeMemory>,
    pub step_finished: Option<StepFinished>,
    pub component_environment: ComponentEnvironment,
}

impl Default for CallbackFunctions {
    fn default() -> Self {
        CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        }
    }
}

/// `fmi2EventInfo`: what `fmi2NewDiscreteStates` reports (Model Exchange).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate_simulation: c_int,
    pub nominals_of_continuous_states_changed: c_int,
    pub values_of_continuous_states_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}
