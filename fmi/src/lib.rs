//! `fmi2` — a generic FMI 2.0 co-simulation wrapper.
//!
//! This crate knows the FMI 2.0 standard and nothing about the model it wraps.
//! A model is one type implementing [`CoSimModel`] (its interface described as
//! plain data in a [`ModelDescription`]); one line, [`export_fmi2!`], in the
//! model's `cdylib` crate then defines every FMI 2.0 C function.  This is the
//! split of the Modelica Association's Reference FMUs (one generic
//! `fmi2Functions.c`, one small `model.c` per FMU), in Rust idiom.
//!
//! What the wrapper does, so that the model does not have to:
//!
//! * the co-simulation state machine ([`State`], [`state_machine`]): every
//!   call in a state where the standard forbids it returns `fmi2Error`, is
//!   logged, and changes nothing;
//! * value-reference dispatch through a table built once per instance
//!   (unknown value references, NaN/Inf, `min`/`max`, enumeration items,
//!   causality/variability versus the current state are all checked here, and a
//!   batch `fmi2Set*` validates every element before applying any);
//! * time keeping, `fmi2DoStep` argument checks, `Discard` / status queries;
//! * logging with categories ([`Log`]), printf-safe (`"%s"` format);
//! * FMU state get/set/free and a versioned, checksummed serialization
//!   ([`serialization`]);
//! * `modelDescription.xml` generation ([`ModelDescription::to_xml`]) and
//!   validation ([`ModelDescription::validate`]);
//! * `catch_unwind` around every exported function: a panic never crosses the
//!   C ABI.
//!
//! There is no global mutable state: each instance owns everything it uses, so
//! any number of instances may run in parallel threads.
//!
//! See `examples/decay/` for a complete (tiny) FMU.

pub mod description;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logging;
mod lookup;
pub mod model;
pub mod resources;
pub mod serialization;
pub mod state_machine;
pub mod types;
mod validate;
mod xml;

pub use description::{
    BaseUnit, Boolean, Causality, DefaultExperiment, DisplayUnit, EnumItem, EnumType,
    Enumeration, Initial, Integer, Kind, LogCategory, ModelDescription, NamingConvention, Real,
    Start, Unit, Variability, Variable,
};
pub use instance::{FmuState, Instance, TIME_TOLERANCE};
pub use logging::Log;
pub use model::{CoSimModel, StepOutcome};
pub use state_machine::State;
pub use types::{CallbackFunctions, CallbackLogger, Status, StatusKind};
