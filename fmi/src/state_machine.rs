//! The FMI 2.0 co-simulation state machine (FMI 2.0.x, section 4.2.4).
//!
//! [`Op::allowed`] is the standard's table of which function may be called in
//! which state. The per-variable conditions for `fmi2Set*` (the table's
//! footnotes 1–3) are in `set_mask`. The wrapper never enters
//! `StepInProgress` (its `fmi2DoStep` is synchronous) or `StepCanceled`, and
//! enters `Fatal` never (a panic only puts the panicking instance in `Error`:
//! instances share nothing, so the others are unaffected).

use crate::description::{Causality, Initial, Variability, Variable};
use serde::{Deserialize, Serialize};

/// The states of a co-simulation slave.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl State {
    #[inline]
    pub const fn bit(self) -> u16 {
        1 << self as u16
    }
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }
}

const INST: u16 = State::Instantiated.bit();
const INIT: u16 = State::InitializationMode.bit();
const DONE: u16 = State::StepComplete.bit();
const PROG: u16 = State::StepInProgress.bit();
const FAIL: u16 = State::StepFailed.bit();
const CANC: u16 = State::StepCanceled.bit();
const TERM: u16 = State::Terminated.bit();
const ERR: u16 = State::Error.bit();

/// The FMI functions that take an instance (`fmi2FreeInstance` is always allowed:
/// freeing is always safe here and refusing it could only leak).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Op {
    /// The states in which the function may be called (one bit per [`State`]).
    #[inline]
    pub const fn allowed(self) -> u16 {
        use Op::*;
        match self {
            SetDebugLogging => INST | INIT | DONE | PROG | FAIL | CANC | TERM | ERR,
            SetupExperiment | EnterInitializationMode => INST,
            ExitInitializationMode => INIT,
            Terminate => DONE | FAIL | CANC,
            Reset => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            // footnotes 7/8: in stepFailed/stepCanceled/error values are for debugging
            GetReal | GetInteger | GetBoolean | GetString => INIT | DONE | FAIL | CANC | TERM | ERR,
            // per-variable conditions 1, 2, 3: see set_mask
            SetReal | SetInteger | SetBoolean | SetString => INST | INIT | DONE,
            GetFmuState
            | SetFmuState
            | FreeFmuState
            | SerializedFmuStateSize
            | SerializeFmuState
            | DeSerializeFmuState => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR,
            SetRealInputDerivatives => INST | INIT | DONE,
            GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
            DoStep => DONE,
            CancelStep => PROG,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                DONE | PROG | FAIL | CANC | TERM
            }
        }
    }

    #[inline]
    pub const fn allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }

    pub fn name(self) -> &'static str {
        use Op::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFmuState => "fmi2GetFMUstate",
            SetFmuState => "fmi2SetFMUstate",
            FreeFmuState => "fmi2FreeFMUstate",
            SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            SerializeFmuState => "fmi2SerializeFMUstate",
            DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

/// Bit of the state in a [`set_mask`] (0 for states where nothing is settable).
#[inline]
pub(crate) const fn set_bit(state: State) -> u8 {
    match state {
        State::Instantiated => 1,
        State::InitializationMode => 2,
        State::StepComplete => 4,
        _ => 0,
    }
}

/// In which states `fmi2Set*` may set this variable (FMI 2.0 CS table, footnotes):
/// 1. instantiated: variability ≠ constant and initial = exact or approx
///    (inputs, which carry no `initial`, count as exact);
/// 2. initializationMode: variability ≠ constant and initial = exact, or causality = input;
/// 3. stepComplete: causality = parameter with variability = tunable, or causality = input.
pub(crate) fn set_mask(v: &Variable) -> u8 {
    let input = v.causality == Causality::Input;
    let not_constant = v.variability != Variability::Constant;
    let init = v.effective_initial();
    let mut mask = 0;
    if not_constant && (input || matches!(init, Some(Initial::Exact | Initial::Approx))) {
        mask |= 1;
    }
    if not_constant && (input || init == Some(Initial::Exact)) {
        mask |= 2;
    }
    if input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable) {
        mask |= 4;
    }
    mask
}

/// A readable reason for a refused set (error path only).
pub(crate) fn settable_states(mask: u8) -> &'static str {
    match mask & 7 {
        0 => "in no state",
        1 => "only in instantiated",
        2 => "only in initializationMode",
        3 => "only in instantiated and initializationMode",
        4 => "only in stepComplete",
        5 => "only in instantiated and stepComplete",
        6 => "only in initializationMode and stepComplete",
        _ => "in instantiated, initializationMode and stepComplete",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    #[test]
    fn set_bit_matches_the_set_row() {
        for s in ALL {
            assert_eq!(set_bit(s) != 0, Op::SetReal.allowed_in(s), "{s:?}");
        }
    }

    #[test]
    fn nothing_is_allowed_in_fatal() {
        use Op::*;
        for op in [SetDebugLogging, Reset, GetReal, SetReal, GetFmuState, DoStep, GetStatus, Terminate] {
            assert!(!op.allowed_in(State::Fatal), "{op:?}");
        }
    }
}
