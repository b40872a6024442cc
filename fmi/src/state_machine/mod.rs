//! The FMI 2.0 state machines: co-simulation (section 4.2.4, [`cs`]) and
//! Model Exchange (section 3.2.3, [`me`]).
//!
//! [`Op::allowed`] is the standard's table of which function may be called in
//! which state, per interface; a function of the other interface is allowed
//! in no state. The per-variable conditions for `fmi2Set*` (the tables'
//! footnotes) are in [`set_mask`]. The wrapper never enters `StepInProgress`
//! (its `fmi2DoStep` is synchronous) or `StepCanceled`, and enters `Fatal`
//! never (a panic only puts the panicking instance in `Error`: instances share
//! nothing, so the others are unaffected).

pub mod cs;
pub mod fmi3;
pub mod me;

use crate::description::{Causality, Initial, Variability, Variable};
use serde::{Deserialize, Serialize};

/// The standard an instance was instantiated through: the `fmi2*` or the
/// `fmi3*` functions. The two share the instance and its checks; they differ
/// in the C signatures, the names in messages, the state tables
/// ([`Op::allowed_by`]) and the value references (see [`crate::fmi3`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// The two interfaces of FMI 2.0 (`fmi2Type`) and FMI 3.0 (the instantiate
/// function called).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl Interface {
    /// `fmi2Type`: 0 model exchange, 1 co-simulation.
    pub fn from_c(fmu_type: std::os::raw::c_int) -> Option<Interface> {
        match fmu_type {
            crate::types::MODEL_EXCHANGE => Some(Interface::ModelExchange),
            crate::types::CO_SIMULATION => Some(Interface::CoSimulation),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "model exchange",
            Interface::CoSimulation => "co-simulation",
        }
    }
    /// The states of this interface's machine (one bit per [`State`]).
    pub const fn states(self) -> u16 {
        match self {
            Interface::ModelExchange => me::STATES,
            Interface::CoSimulation => cs::STATES,
        }
    }
}

/// The states of both machines. `Instantiated`, `InitializationMode`,
/// `Terminated`, `Error` and `Fatal` are common; `EventMode` and
/// `ContinuousTimeMode` are Model Exchange's, the `Step*` states co-simulation's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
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
    /// The state's name in `standard` (FMI 3.0 calls co-simulation's
    /// `stepComplete` *Step Mode*, and writes the states capitalized).
    pub fn name_in(self, standard: Standard) -> &'static str {
        match standard {
            Standard::Fmi2 => self.name(),
            Standard::Fmi3 => match self {
                State::Instantiated => "Instantiated",
                State::InitializationMode => "Initialization Mode",
                State::EventMode => "Event Mode",
                State::ContinuousTimeMode => "Continuous-Time Mode",
                State::StepComplete => "Step Mode",
                State::Terminated => "Terminated",
                State::Error => "error (after an fmi3Error)",
                other => other.name(),
            },
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::EventMode => "eventMode",
            State::ContinuousTimeMode => "continuousTimeMode",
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

pub(crate) const INST: u16 = State::Instantiated.bit();
pub(crate) const INIT: u16 = State::InitializationMode.bit();
pub(crate) const EVENT: u16 = State::EventMode.bit();
pub(crate) const CONT: u16 = State::ContinuousTimeMode.bit();
pub(crate) const DONE: u16 = State::StepComplete.bit();
pub(crate) const PROG: u16 = State::StepInProgress.bit();
pub(crate) const FAIL: u16 = State::StepFailed.bit();
pub(crate) const CANC: u16 = State::StepCanceled.bit();
pub(crate) const TERM: u16 = State::Terminated.bit();
pub(crate) const ERR: u16 = State::Error.bit();

/// Defines [`Op`] and [`ALL_OPS`] from one list.
macro_rules! ops {
    ($($(#[$doc:meta])* $op:ident,)*) => {
        /// The FMI functions that take an instance (`fmi2FreeInstance` is always allowed:
        /// freeing is always safe here and refusing it could only leak).
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Op {
            $($(#[$doc])* $op,)*
        }

        /// Every [`Op`], in declaration order.
        pub const ALL_OPS: [Op; OPS] = [$(Op::$op,)*];
    };
}

ops! {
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
    // co-simulation
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    // model exchange
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
    // FMI 3.0 only
    GetInt64,
    SetInt64,
    EnterStepMode,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    EvaluateDiscreteStates,
}

/// The number of [`Op`]s (the length of an instance's table of allowed states).
pub const OPS: usize = Op::EvaluateDiscreteStates as usize + 1;

impl Op {
    /// The states of `interface` in which the function may be called.
    #[inline]
    pub const fn allowed(self, interface: Interface) -> u16 {
        match interface {
            Interface::ModelExchange => me::allowed(self),
            Interface::CoSimulation => cs::allowed(self),
        }
    }

    /// The states of `interface` in which the function may be called, by the
    /// table of `standard`.
    pub const fn allowed_by(self, standard: Standard, interface: Interface) -> u16 {
        match standard {
            Standard::Fmi2 => self.allowed(interface),
            Standard::Fmi3 => fmi3::allowed(self, interface),
        }
    }

    /// Every op's row for `standard` and `interface`, indexed by `op as usize`.
    pub fn table(standard: Standard, interface: Interface) -> [u16; OPS] {
        let mut t = [0; OPS];
        for (i, row) in t.iter_mut().enumerate() {
            *row = ALL_OPS[i].allowed_by(standard, interface);
        }
        t
    }

    /// The name of the C function in `standard`.
    pub fn name_in(self, standard: Standard) -> &'static str {
        match standard {
            Standard::Fmi2 => self.name(),
            Standard::Fmi3 => fmi3::name(self),
        }
    }

    #[inline]
    pub const fn allowed_in(self, interface: Interface, state: State) -> bool {
        self.allowed(interface) & state.bit() != 0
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
            EnterEventMode => "fmi2EnterEventMode",
            NewDiscreteStates => "fmi2NewDiscreteStates",
            EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            SetTime => "fmi2SetTime",
            SetContinuousStates => "fmi2SetContinuousStates",
            GetEventIndicators => "fmi2GetEventIndicators",
            GetContinuousStates => "fmi2GetContinuousStates",
            GetDerivatives => "fmi2GetDerivatives",
            GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            GetInt64
            | SetInt64
            | EnterStepMode
            | GetNumberOfEventIndicators
            | GetNumberOfContinuousStates
            | EvaluateDiscreteStates => "(an FMI 3.0 function)",
        }
    }
}

/// Bit of the state in a [`set_mask`] (0 for states where nothing is settable).
/// `stepComplete` and `eventMode` share a bit: the same variables may be set
/// in both (inputs and tunable parameters).
#[inline]
pub(crate) const fn set_bit(state: State) -> u8 {
    const fn bit(state: State) -> u8 {
        match state {
            State::Instantiated => 1,
            State::InitializationMode => 2,
            State::StepComplete | State::EventMode => 4,
            State::ContinuousTimeMode => 8,
            _ => 0,
        }
    }
    // one load (the states in declaration order)
    const BITS: [u8; 11] = {
        use State::*;
        [
            bit(Instantiated),
            bit(InitializationMode),
            bit(EventMode),
            bit(ContinuousTimeMode),
            bit(StepComplete),
            bit(StepInProgress),
            bit(StepFailed),
            bit(StepCanceled),
            bit(Terminated),
            bit(Error),
            bit(Fatal),
        ]
    };
    BITS[state as usize]
}

/// In which states `fmi2Set*` may set this variable (the footnotes of both tables):
/// 1. instantiated: variability ≠ constant and initial = exact or approx
///    (inputs, which carry no `initial`, count as exact);
/// 2. initializationMode: variability ≠ constant and initial = exact, or causality = input;
/// 4. stepComplete (CS) and eventMode (ME): causality = input, or causality =
///    parameter with variability = tunable;
/// 8. continuousTimeMode (ME): causality = input and variability = continuous.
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
    if input && v.variability == Variability::Continuous {
        mask |= 8;
    }
    mask
}

/// A readable list of the states of `interface` a [`set_mask`] allows (error path only).
pub(crate) fn settable_states(mask: u8, interface: Interface, standard: Standard) -> String {
    let states: &[(u8, State)] = match interface {
        Interface::CoSimulation => {
            &[(1, State::Instantiated), (2, State::InitializationMode), (4, State::StepComplete)]
        }
        Interface::ModelExchange => &[
            (1, State::Instantiated),
            (2, State::InitializationMode),
            (4, State::EventMode),
            (8, State::ContinuousTimeMode),
        ],
    };
    let list: Vec<&str> = states.iter().filter(|(bit, _)| mask & bit != 0).map(|(_, s)| s.name_in(standard)).collect();
    match list.as_slice() {
        [] => "in no state".to_string(),
        [one] => format!("only in {one}"),
        [rest @ .., last] => format!("only in {} and {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [State; 11] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    #[test]
    fn set_bit_matches_the_set_rows() {
        for interface in [Interface::CoSimulation, Interface::ModelExchange] {
            for s in ALL.into_iter().filter(|s| interface.states() & s.bit() != 0) {
                assert_eq!(set_bit(s) != 0, Op::SetReal.allowed_in(interface, s), "{interface:?} {s:?}");
            }
        }
    }

    #[test]
    fn each_table_stays_in_its_own_states() {
        use Op::*;
        for op in [SetDebugLogging, Reset, GetReal, SetReal, GetFmuState, DoStep, GetStatus, Terminate, SetTime] {
            for interface in [Interface::CoSimulation, Interface::ModelExchange] {
                assert_eq!(op.allowed(interface) & !interface.states(), 0, "{op:?} {interface:?}");
                assert!(!op.allowed_in(interface, State::Fatal), "{op:?}");
            }
        }
    }

    #[test]
    fn the_op_list_is_complete_and_in_order() {
        for (i, op) in ALL_OPS.iter().enumerate() {
            assert_eq!(*op as usize, i, "{op:?}");
        }
    }

    #[test]
    fn fmi3_tables_stay_in_their_own_states() {
        for op in ALL_OPS {
            for interface in [Interface::CoSimulation, Interface::ModelExchange] {
                let row = op.allowed_by(Standard::Fmi3, interface);
                assert_eq!(row & !interface.states(), 0, "{op:?} {interface:?}");
                if op == Op::SetReal {
                    for s in ALL.into_iter().filter(|s| interface.states() & s.bit() != 0) {
                        assert_eq!(set_bit(s) != 0, row & s.bit() != 0, "{interface:?} {s:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn settable_states_reads_well() {
        assert_eq!(settable_states(0, Interface::CoSimulation, Standard::Fmi2), "in no state");
        assert_eq!(settable_states(4, Interface::ModelExchange, Standard::Fmi2), "only in eventMode");
        assert_eq!(settable_states(4, Interface::CoSimulation, Standard::Fmi3), "only in Step Mode");
        assert_eq!(
            settable_states(15, Interface::ModelExchange, Standard::Fmi2),
            "only in instantiated, initializationMode, eventMode and continuousTimeMode"
        );
    }
}
