//! What a model implements: [`CoSimModel`].

use crate::description::ModelDescription;
use crate::logging::Log;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::path::Path;

/// The result of [`CoSimModel::do_step`].
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step reached `current_time + step`.
    Ok,
    /// The model cannot go beyond `end_time` (clamped by the wrapper to
    /// `[current_time, current_time + step]`) and the simulation is over:
    /// `fmi2DoStep` returns `fmi2Discard`, the instance goes to `stepFailed`,
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)` gives `end_time` and
    /// `fmi2GetBooleanStatus(fmi2Terminated)` gives `fmi2True`. The model's
    /// values should be those at `end_time`.
    Discard { end_time: f64 },
    /// The step failed: `fmi2DoStep` returns `fmi2Error` (message logged) and the
    /// instance goes to the `error` state (only reset, free, get (for debugging) and
    /// set-FMU-state are allowed after it).
    Error(String),
}

/// A co-simulation model. The wrapper ([`crate::Instance`]) owns one value of it
/// per FMU instance and does everything FMI: states, time, argument and value
/// reference checks, logging, FMU state (de)serialization. The model only
/// answers for its variables and advances itself.
///
/// Calls the model can rely on:
/// * every `vr` passed to `get_*`, `check_*`, `set_*` is a value reference of the
///   right base type in [`CoSimModel::description`] (Enumerations use the
///   `*_integer` methods), set only in a state where the standard allows it, with
///   a finite value within the variable's `min`/`max` (and, for an enumeration, one
///   of its items);
/// * a batch `fmi2Set*` calls `check_*` for every element first and `set_*` only if
///   all were accepted, so a refused call changes nothing;
/// * the independent variable (causality `independent`, the time) is answered by
///   the wrapper, never asked of the model;
/// * all calls are on one instance from one thread at a time (`&mut self`).
pub trait CoSimModel: Send + Sized + 'static {
    /// Plain-data copy of the model's state for `fmi2Get/SetFMUstate` and
    /// (with postcard) `fmi2SerializeFMUstate`. Often just `Self` (derive
    /// `Clone, Serialize, Deserialize` and return `self.clone()`).
    type Snapshot: Serialize + DeserializeOwned + 'static;

    /// The model's interface, built once (e.g. in a `static OnceLock`).
    fn description() -> &'static ModelDescription;

    /// A new model with all variables at their start values. `resource_dir` is the
    /// FMU's unzipped `resources/` folder, if the importer said where it is.
    /// `Err(message)`: `fmi2Instantiate` logs it and returns NULL.
    fn instantiate(resource_dir: Option<&Path>) -> Result<Self, String>;

    /// The value of a Real variable (`None` only for a value reference the model
    /// does not know, which is a bug: `fmi2GetReal` then returns `fmi2Error`).
    fn get_real(&self, vr: u32) -> Option<f64>;
    /// The value of an Integer or Enumeration variable.
    fn get_integer(&self, _vr: u32) -> Option<i32> {
        None
    }
    /// The value of a Boolean variable.
    fn get_boolean(&self, _vr: u32) -> Option<bool> {
        None
    }

    /// Model-specific acceptance of a value, before anything is changed
    /// (e.g. `Err("mass must be positive")`). The wrapper already checked
    /// finiteness and `min`/`max`. This is inlined into the wrapper's
    /// `fmi2Set*`: keep message formatting in a `#[cold]` function.
    fn check_real(&self, _vr: u32, _value: f64) -> Result<(), String> {
        Ok(())
    }
    fn check_integer(&self, _vr: u32, _value: i32) -> Result<(), String> {
        Ok(())
    }
    fn check_boolean(&self, _vr: u32, _value: bool) -> Result<(), String> {
        Ok(())
    }

    /// Stores an accepted value. Must not fail.
    fn set_real(&mut self, vr: u32, value: f64);
    fn set_integer(&mut self, _vr: u32, _value: i32) {}
    fn set_boolean(&mut self, _vr: u32, _value: bool) {}

    /// `fmi2ExitInitializationMode`: compute what depends on the parameters (and
    /// may reject a combination of them). On `Err` the wrapper logs the message,
    /// returns `fmi2Error`, restores the model to its state before this call and
    /// stays in initialization mode, so the importer may correct and retry.
    fn exit_initialization(&mut self, _start_time: f64, _log: &Log) -> Result<(), String> {
        Ok(())
    }

    /// Advance from `current_time` (the communication point, already checked
    /// against the instance's time) by `step` (> 0, finite).
    fn do_step(&mut self, current_time: f64, step: f64, log: &Log) -> StepOutcome;

    /// `fmi2Reset`: back to the state right after [`CoSimModel::instantiate`].
    fn reset(&mut self);

    /// A copy of the complete state (everything `do_step` and `get_*` depend on).
    fn snapshot(&self) -> Self::Snapshot;
    /// Back to a copy made by [`CoSimModel::snapshot`] (maybe by another instance
    /// of the same model, maybe deserialized).
    fn restore(&mut self, snapshot: &Self::Snapshot);
}
