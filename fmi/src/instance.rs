//! One FMU instance: the model plus everything FMI (state machine, time, logging,
//! value-reference table). The methods are the FMI functions with Rust arguments
//! (slices instead of pointer + length); [`crate::ffi`] turns C calls into them.
//!
//! Refusals — a call in a state the standard forbids, an unknown value reference,
//! a non-finite or out-of-range value, a value the model's `check_*` rejects, bad
//! `fmi2DoStep` arguments — return `fmi2Error`, log the reason (category
//! `logStatusError`) and change nothing; the instance stays in its state. Failures
//! of the model itself (`StepOutcome::Error`, a panic) put it in the `error` state.

use crate::description::{BaseType, ModelDescription};
use crate::logging::Log;
use crate::lookup::{Lookup, VarInfo};
use crate::model::{CoSimModel, StepOutcome};
use crate::resources::resource_path;
use crate::serialization::{decode, encode, fnv1a64};
use crate::state_machine::{settable_states, Op, State};
use crate::types::{CallbackFunctions, Status, StatusKind, CO_SIMULATION, MODEL_EXCHANGE};
use serde::{Deserialize, Serialize};
use std::any::Any;
use std::ffi::CStr;
use std::fmt;
use std::os::raw::c_int;
use std::path::{Path, PathBuf};

/// `fmi2DoStep` accepts `currentCommunicationPoint` = t when
/// `|t − time| ≤ TIME_TOLERANCE · max(1, |time|)`, `time` being the instance's
/// time (start time, then the end of the last step). The step then runs from the
/// importer's `t`, and the new time is `t + communicationStepSize`, so the
/// instance follows the importer's clock and rounding never accumulates.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The wrapper's part of an FMU state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct WrapperState {
    pub state: State,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    pub terminated: bool,
    pub last_status: Status,
}

impl WrapperState {
    fn initial() -> Self {
        WrapperState {
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminated: false,
            last_status: Status::Ok,
        }
    }

    fn plausible(&self) -> bool {
        !matches!(self.state, State::StepInProgress | State::Fatal)
            && self.time.is_finite()
            && self.start_time.is_finite()
            && self.last_successful_time.is_finite()
    }
}

const STATE_TAG: u64 = 0x464d_4932_5354_4154; // "FMI2STAT"

/// A saved FMU state (what an `fmi2FMUstate` points to): the wrapper's time,
/// state-machine state and status flags plus the model's snapshot.
/// `repr(C)` so that the guard tag is the first field whatever the model.
#[repr(C)]
pub struct FmuState<M: CoSimModel> {
    tag: u64,
    wrapper: WrapperState,
    snapshot: M::Snapshot,
}

impl<M: CoSimModel> FmuState<M> {
    /// Whether this looks like a state of model `M` (a cheap guard against a
    /// foreign or garbage `fmi2FMUstate`).
    pub(crate) fn tag_ok(&self, tag: u64) -> bool {
        self.tag == tag
    }
    /// The saved model snapshot.
    pub fn snapshot(&self) -> &M::Snapshot {
        &self.snapshot
    }
    /// The saved time.
    pub fn time(&self) -> f64 {
        self.wrapper.time
    }
    /// The saved state-machine state.
    pub fn state(&self) -> State {
        self.wrapper.state
    }
}

/// The message of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(no message)"
    }
}

/// An FMU instance of model `M`.
pub struct Instance<M: CoSimModel> {
    pub(crate) model: M,
    pub(crate) log: Log,
    pub(crate) vars: Lookup,
    pub(crate) desc: &'static ModelDescription,
    resource_dir: Option<PathBuf>,
    visible: bool,
    pub(crate) w: WrapperState,
    tag: u64,
}

// SAFETY: the only non-Send parts are the importer's logger pointer and component
// environment, which FMI lets the importer use from whichever thread calls the instance.
unsafe impl<M: CoSimModel> Send for Instance<M> {}

impl<M: CoSimModel> fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance")
            .field("model", &self.desc.model_name)
            .field("state", &self.w.state)
            .field("time", &self.w.time)
            .finish()
    }
}

impl<M: CoSimModel> Instance<M> {
    /// `fmi2Instantiate`. Checks the FMU type (co-simulation only), the GUID and the
    /// description (`validate`), parses the resource location (an unusable one is
    /// logged as a warning and ignored) and instantiates the model. `None`: refused,
    /// the reason logged.
    pub fn instantiate(
        instance_name: &CStr,
        fmu_type: c_int,
        guid: &CStr,
        resource_location: Option<&CStr>,
        callbacks: &CallbackFunctions,
        visible: bool,
        logging_on: bool,
    ) -> Option<Self> {
        let desc = M::description();
        let log = Log::new(callbacks, instance_name.to_owned(), desc, logging_on);
        let refuse = |args: fmt::Arguments<'_>| {
            log.error(format_args!("fmi2Instantiate: {args}"));
        };
        if fmu_type != CO_SIMULATION {
            let what =
                if fmu_type == MODEL_EXCHANGE { "model exchange".to_string() } else { format!("fmuType {fmu_type}") };
            refuse(format_args!("{what} is not supported; this FMU supports co-simulation (fmi2CoSimulation) only"));
            return None;
        }
        if guid.to_bytes() != desc.guid.as_bytes() {
            refuse(format_args!("GUID '{}' does not match the model's GUID '{}'", guid.to_string_lossy(), desc.guid));
            return None;
        }
        if let Err(problems) = desc.validate() {
            refuse(format_args!("the model description is invalid: {}", problems.join("; ")));
            return None;
        }
        let location = resource_location.map(|c| c.to_string_lossy());
        let resource_dir = match resource_path(location.as_deref()) {
            Ok(dir) => dir,
            Err(msg) => {
                log.warning(format_args!("fmi2Instantiate: ignoring the resource location: {msg}"));
                None
            }
        };
        let model = match M::instantiate(resource_dir.as_deref()) {
            Ok(m) => m,
            Err(msg) => {
                refuse(format_args!("{msg}"));
                return None;
            }
        };
        let tag = STATE_TAG ^ fnv1a64(desc.guid.as_bytes());
        Some(Instance {
            model,
            log,
            vars: Lookup::new(desc),
            desc,
            resource_dir,
            visible,
            w: WrapperState::initial(),
            tag,
        })
    }

    pub fn state(&self) -> State {
        self.w.state
    }
    /// The current communication point.
    pub fn time(&self) -> f64 {
        self.w.time
    }
    pub fn model(&self) -> &M {
        &self.model
    }
    pub fn log(&self) -> &Log {
        &self.log
    }
    pub fn description(&self) -> &'static ModelDescription {
        self.desc
    }
    pub fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir.as_deref()
    }
    /// `visible` of `fmi2Instantiate` (this wrapper has no user interface).
    pub fn visible(&self) -> bool {
        self.visible
    }
    pub(crate) fn state_tag(&self) -> u64 {
        self.tag
    }

    // ---------- refusals (cold: only formatted when they happen) ----------

    /// Logs an error (category `logStatusError`) and returns `fmi2Error`.
    #[cold]
    pub fn fail(&self, args: fmt::Arguments<'_>) -> Status {
        self.log.error(args);
        Status::Error
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn wrong_state(&self, op: Op) -> Status {
        self.fail(format_args!("{}: not allowed in state {}", op.name(), self.w.state.name()))
    }

    #[inline]
    pub(crate) fn check(&self, op: Op) -> Result<(), Status> {
        if op.allowed_in(self.w.state) {
            Ok(())
        } else {
            Err(self.wrong_state(op))
        }
    }

    /// Refuses a call of a function this wrapper does not provide.
    #[cold]
    pub fn unsupported(&self, function: &str, why: &str) -> Status {
        self.fail(format_args!("{function}: not supported ({why})"))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn null_argument(&self, function: &str, argument: &str) -> Status {
        self.fail(format_args!("{function}: argument '{argument}' is NULL"))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn unknown_vr(&self, op: Op, t: BaseType, vr: u32) -> Status {
        self.fail(format_args!("{}: unknown {} value reference {vr}", op.name(), t.as_str()))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn refuse_var(&self, op: Op, info: &VarInfo, args: fmt::Arguments<'_>) -> Status {
        let v = &self.desc.variables[info.index as usize];
        self.fail(format_args!(
            "{}: variable '{}' (valueReference {}): {args}; nothing was set",
            op.name(),
            v.name,
            v.value_reference
        ))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn not_settable(&self, op: Op, info: &VarInfo) -> Status {
        let v = &self.desc.variables[info.index as usize];
        self.refuse_var(
            op,
            info,
            format_args!(
                "causality={}, variability={} can be set {}, not in state {}",
                v.causality.as_str(),
                v.variability.as_str(),
                settable_states(info.settable),
                self.w.state.name()
            ),
        )
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn out_of_range(&self, op: Op, info: &VarInfo, value: f64) -> Status {
        if !value.is_finite() {
            return self.refuse_var(op, info, format_args!("{value} is not a finite number"));
        }
        let (min, max) = match &self.desc.variables[info.index as usize].kind {
            crate::description::Kind::Real(r) => (r.min, r.max),
            _ => (Some(info.lo), Some(info.hi)),
        };
        let show = |b: Option<f64>| b.map_or("unbounded".to_string(), |b| b.to_string());
        self.refuse_var(op, info, format_args!("{value} is outside [min, max] = [{}, {}]", show(min), show(max)))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn no_value(&self, op: Op, t: BaseType, vr: u32) -> Status {
        self.fail(format_args!("{}: the model has no value for {} value reference {vr}", op.name(), t.as_str()))
    }

    /// A panic caught at the C boundary: the instance goes to the error state.
    #[cold]
    pub(crate) fn on_panic(&mut self, function: &str, payload: &(dyn Any + Send)) -> Status {
        self.w.state = State::Error;
        self.log.error(format_args!(
            "{function}: panic: {}; the instance is now in the error state (fmi2Reset or fmi2FreeInstance it)",
            panic_message(payload)
        ));
        Status::Error
    }

    // ---------- common functions ----------

    /// `fmi2SetDebugLogging` (see [`Log::set_debug_logging`]).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&[u8]]) -> Status {
        if let Err(s) = self.check(Op::SetDebugLogging) {
            return s;
        }
        match self.log.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(msg) => self.fail(format_args!("fmi2SetDebugLogging: {msg}; nothing was changed")),
        }
    }

    /// `fmi2SetupExperiment`: stores the start time (which becomes the instance's
    /// time) and the stop time (recorded, not enforced); the tolerance is ignored.
    pub fn setup_experiment(&mut self, _tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(s) = self.check(Op::SetupExperiment) {
            return s;
        }
        if !start_time.is_finite() {
            return self.fail(format_args!("fmi2SetupExperiment: startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if stop.is_nan() || stop < start_time {
                return self.fail(format_args!("fmi2SetupExperiment: stopTime = {stop} < startTime = {start_time}"));
            }
        }
        self.w.start_time = start_time;
        self.w.time = start_time;
        self.w.last_successful_time = start_time;
        self.w.stop_time = stop_time;
        Status::Ok
    }

    /// The stop time given to `fmi2SetupExperiment`, if any.
    pub fn stop_time(&self) -> Option<f64> {
        self.w.stop_time
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Op::EnterInitializationMode) {
            return s;
        }
        self.w.state = State::InitializationMode;
        Status::Ok
    }

    /// `fmi2ExitInitializationMode`: calls [`CoSimModel::exit_initialization`]; if
    /// the model refuses, the model is restored and the instance stays in
    /// initialization mode.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Op::ExitInitializationMode) {
            return s;
        }
        let before = self.model.snapshot();
        match self.model.exit_initialization(self.w.start_time, &self.log) {
            Ok(()) => {
                self.w.state = State::StepComplete;
                self.w.last_successful_time = self.w.time;
                Status::Ok
            }
            Err(msg) => {
                self.model.restore(&before);
                self.fail(format_args!("fmi2ExitInitializationMode: {msg}; still in initializationMode"))
            }
        }
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check(Op::Terminate) {
            return s;
        }
        self.w.state = State::Terminated;
        Status::Ok
    }

    /// `fmi2Reset`: the model is reset, the instance is back in `instantiated` at
    /// time 0 (the logging settings are kept).
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check(Op::Reset) {
            return s;
        }
        self.model.reset();
        self.w = WrapperState::initial();
        Status::Ok
    }

    // ---------- FMU state ----------

    /// `fmi2GetFMUstate`: a copy of the complete state.
    pub fn get_fmu_state(&self) -> Result<FmuState<M>, Status> {
        self.check(Op::GetFmuState)?;
        Ok(FmuState { tag: self.tag, wrapper: self.w, snapshot: self.model.snapshot() })
    }

    /// `fmi2SetFMUstate`: back to a saved state, including time and state-machine state.
    pub fn set_fmu_state(&mut self, saved: &FmuState<M>) -> Status {
        if let Err(s) = self.check(Op::SetFmuState) {
            return s;
        }
        if !saved.tag_ok(self.tag) {
            return self.fail(format_args!("fmi2SetFMUstate: the FMU state does not belong to this model"));
        }
        self.model.restore(&saved.snapshot);
        self.w = saved.wrapper;
        Status::Ok
    }

    pub(crate) fn check_op(&self, op: Op) -> Result<(), Status> {
        self.check(op)
    }

    /// `fmi2SerializeFMUstate`'s bytes (see [`crate::serialization`]).
    pub fn serialize_fmu_state(&self, saved: &FmuState<M>) -> Result<Vec<u8>, Status> {
        self.check(Op::SerializeFmuState)?;
        self.encode_state(saved)
    }

    pub(crate) fn encode_state(&self, saved: &FmuState<M>) -> Result<Vec<u8>, Status> {
        if !saved.tag_ok(self.tag) {
            return Err(self.fail(format_args!("fmi2SerializeFMUstate: the FMU state does not belong to this model")));
        }
        encode(&self.desc.guid, &(&saved.wrapper, &saved.snapshot))
            .map_err(|msg| self.fail(format_args!("fmi2SerializeFMUstate: {msg}")))
    }

    /// `fmi2DeSerializeFMUstate`.
    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState<M>, Status> {
        self.check(Op::DeSerializeFmuState)?;
        let (wrapper, snapshot): (WrapperState, M::Snapshot) =
            decode(&self.desc.guid, bytes).map_err(|msg| self.fail(format_args!("fmi2DeSerializeFMUstate: {msg}")))?;
        if !wrapper.plausible() {
            return Err(self.fail(format_args!("fmi2DeSerializeFMUstate: the serialized wrapper state is implausible")));
        }
        Ok(FmuState { tag: self.tag, wrapper, snapshot })
    }

    // ---------- co-simulation ----------

    /// `fmi2DoStep` (synchronous: never returns `fmi2Pending`).
    /// `noSetFMUStatePriorToCurrentPoint` is accepted and ignored.
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // deliberate: NaN must fail the checks
    pub fn do_step(&mut self, current_time: f64, step: f64, _no_set_fmu_state_prior: bool) -> Status {
        const OP: Op = Op::DoStep;
        if !OP.allowed_in(self.w.state) {
            return self.wrong_state(OP);
        }
        // two comparisons: false for 0, negative, NaN and +∞
        if !(step > 0.0 && step <= f64::MAX) {
            return self.fail(format_args!("fmi2DoStep: communicationStepSize = {step} must be positive and finite"));
        }
        let now = self.w.time;
        // `now` is finite, so NaN and ±∞ fail this comparison too
        if !((current_time - now).abs() <= TIME_TOLERANCE * now.abs().max(1.0)) {
            return self.fail(format_args!(
                "fmi2DoStep: currentCommunicationPoint = {current_time} is not the instance's time {now}"
            ));
        }
        let end = current_time + step;
        match self.model.do_step(current_time, step, &self.log) {
            StepOutcome::Ok => {
                self.w.time = end;
                self.w.last_successful_time = end;
                self.w.last_status = Status::Ok;
                Status::Ok
            }
            StepOutcome::Discard { end_time } => {
                let reached = if end_time.is_nan() { current_time } else { end_time.clamp(current_time, end) };
                self.w.time = reached;
                self.w.last_successful_time = reached;
                self.w.terminated = true;
                self.w.state = State::StepFailed;
                self.w.last_status = Status::Discard;
                self.log.discard(format_args!(
                    "fmi2DoStep: the model stopped at t = {reached} (step from {current_time} to {end}); the simulation is terminated"
                ));
                Status::Discard
            }
            StepOutcome::Error(msg) => {
                self.w.state = State::Error;
                self.w.last_status = Status::Error;
                self.fail(format_args!("fmi2DoStep: step from t = {current_time} by {step} failed: {msg}"))
            }
        }
    }

    /// `fmi2CancelStep`: only allowed while a step is in progress, which never
    /// happens here (`fmi2DoStep` is synchronous), so it is always refused.
    pub fn cancel_step(&mut self) -> Status {
        match self.check(Op::CancelStep) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }

    #[cold]
    fn status_unavailable(&self, op: Op, kind: c_int) -> Status {
        match StatusKind::from_c(kind) {
            Some(k) => {
                self.log.discard(format_args!("{}: {} is not available from this function", op.name(), k.name()));
                Status::Discard
            }
            None => self.fail(format_args!("{}: unknown fmi2StatusKind {kind}", op.name())),
        }
    }

    /// `fmi2GetStatus`: `fmi2DoStepStatus` gives the status of the last `fmi2DoStep`
    /// (there is never one pending). Other kinds: `fmi2Discard`.
    pub fn get_status(&self, kind: c_int, value: &mut Status) -> Status {
        if let Err(s) = self.check(Op::GetStatus) {
            return s;
        }
        match StatusKind::from_c(kind) {
            Some(StatusKind::DoStepStatus) => {
                *value = self.w.last_status;
                Status::Ok
            }
            _ => self.status_unavailable(Op::GetStatus, kind),
        }
    }

    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`. Other kinds: `fmi2Discard`.
    pub fn get_real_status(&self, kind: c_int, value: &mut f64) -> Status {
        if let Err(s) = self.check(Op::GetRealStatus) {
            return s;
        }
        match StatusKind::from_c(kind) {
            Some(StatusKind::LastSuccessfulTime) => {
                *value = self.w.last_successful_time;
                Status::Ok
            }
            _ => self.status_unavailable(Op::GetRealStatus, kind),
        }
    }

    /// `fmi2GetIntegerStatus`: no kind is defined for it: `fmi2Discard`.
    pub fn get_integer_status(&self, kind: c_int, _value: &mut c_int) -> Status {
        if let Err(s) = self.check(Op::GetIntegerStatus) {
            return s;
        }
        self.status_unavailable(Op::GetIntegerStatus, kind)
    }

    /// `fmi2GetBooleanStatus`: `fmi2Terminated`. Other kinds: `fmi2Discard`.
    pub fn get_boolean_status(&self, kind: c_int, value: &mut c_int) -> Status {
        if let Err(s) = self.check(Op::GetBooleanStatus) {
            return s;
        }
        match StatusKind::from_c(kind) {
            Some(StatusKind::Terminated) => {
                *value = self.w.terminated as c_int;
                Status::Ok
            }
            _ => self.status_unavailable(Op::GetBooleanStatus, kind),
        }
    }

    /// `fmi2GetStringStatus`: `fmi2PendingStatus` only means something for an
    /// asynchronous step, so every kind gives `fmi2Discard`.
    pub fn get_string_status(&self, kind: c_int) -> Status {
        if let Err(s) = self.check(Op::GetStringStatus) {
            return s;
        }
        self.status_unavailable(Op::GetStringStatus, kind)
    }
}
