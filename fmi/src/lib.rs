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
//! # Quick start
//!
//! ```no_run
//! use fmi2::{CoSimModel, Log, ModelDescription, StepOutcome, Variability, Variable};
//! use std::sync::OnceLock;
//!
//! /// y = integral of u (a one-state integrator)
//! #[derive(Clone, serde::Serialize, serde::Deserialize)]
//! pub struct Integrator { y: f64, u: f64, gain: f64 }
//!
//! impl CoSimModel for Integrator {
//!     type Snapshot = Integrator;
//!     fn description() -> &'static ModelDescription {
//!         static D: OnceLock<ModelDescription> = OnceLock::new();
//!         D.get_or_init(|| {
//!             let mut d = ModelDescription::new("Integrator", "integrator", "{0d1c8c2e-integrator}");
//!             d.variables = vec![
//!                 Variable::real("y", 0).output().initial(fmi2::Initial::Exact).start(0.0),
//!                 Variable::real("u", 1).input(0.0),
//!                 Variable::real("gain", 2).parameter(Variability::Tunable, 1.0),
//!             ];
//!             d
//!         })
//!     }
//!     fn instantiate(_resources: Option<&std::path::Path>) -> Result<Self, String> {
//!         Ok(Integrator { y: 0.0, u: 0.0, gain: 1.0 })
//!     }
//!     fn get_real(&self, vr: u32) -> Option<f64> {
//!         match vr { 0 => Some(self.y), 1 => Some(self.u), 2 => Some(self.gain), _ => None }
//!     }
//!     fn set_real(&mut self, vr: u32, value: f64) {
//!         match vr { 0 => self.y = value, 1 => self.u = value, 2 => self.gain = value, _ => {} }
//!     }
//!     fn do_step(&mut self, _t: f64, h: f64, _log: &Log) -> StepOutcome {
//!         self.y += h * self.gain * self.u;
//!         StepOutcome::Ok
//!     }
//!     fn reset(&mut self) { *self = Self::instantiate(None).unwrap(); }
//!     fn snapshot(&self) -> Integrator { self.clone() }
//!     fn restore(&mut self, s: &Integrator) { *self = s.clone(); }
//! }
//!
//! // in the cdylib crate: every fmi2* symbol
//! fmi2::export_fmi2!(Integrator);
//!
//! // at build time: modelDescription.xml
//! let d = Integrator::description();
//! d.validate().expect("valid description");
//! std::fs::write("modelDescription.xml", d.to_xml()).unwrap();
//! ```
//!
//! See `examples/decay/` for a complete (tiny) FMU with every variable kind,
//! and `examples/decay/check_with_fmpy.py` to run it through FMPy.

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
mod values;
mod xml;

pub use description::{
    BaseUnit, Boolean, Causality, DefaultExperiment, DisplayUnit, EnumItem, EnumType, Enumeration, Initial, Integer,
    Kind, LogCategory, ModelDescription, NamingConvention, Real, Start, Unit, Variability, Variable,
};
pub use instance::{FmuState, Instance, TIME_TOLERANCE};
pub use logging::Log;
pub use model::{CoSimModel, StepOutcome};
pub use state_machine::State;
pub use types::{CallbackFunctions, CallbackLogger, Status, StatusKind};
