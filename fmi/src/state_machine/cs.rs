//! The co-simulation table (FMI 2.0.x, section 4.2.4): which function may be
//! called in which state of a co-simulation slave.

use super::{Op, CANC, DONE, ERR, FAIL, INIT, INST, PROG, TERM};

/// The states of the co-simulation machine (`fatal` included: nothing is allowed in it).
pub const STATES: u16 = INST | INIT | DONE | PROG | FAIL | CANC | TERM | ERR | super::State::Fatal.bit();

/// The row of `op` in the co-simulation table (one bit per state).
pub const fn allowed(op: Op) -> u16 {
    use Op::*;
    match op {
        SetDebugLogging => INST | INIT | DONE | PROG | FAIL | CANC | TERM | ERR,
        SetupExperiment | EnterInitializationMode => INST,
        ExitInitializationMode => INIT,
        Terminate => DONE | FAIL | CANC,
        Reset => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
        // footnotes 7/8: in stepFailed/stepCanceled/error values are for debugging
        GetReal | GetInteger | GetBoolean | GetString => INIT | DONE | FAIL | CANC | TERM | ERR,
        // per-variable conditions: see set_mask
        SetReal | SetInteger | SetBoolean | SetString => INST | INIT | DONE,
        GetFmuState | SetFmuState | FreeFmuState | SerializedFmuStateSize | SerializeFmuState | DeSerializeFmuState => {
            INST | INIT | DONE | FAIL | CANC | TERM | ERR
        }
        GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR,
        SetRealInputDerivatives => INST | INIT | DONE,
        GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
        DoStep => DONE,
        CancelStep => PROG,
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            DONE | PROG | FAIL | CANC | TERM
        }
        // Model Exchange only
        EnterEventMode
        | NewDiscreteStates
        | EnterContinuousTimeMode
        | CompletedIntegratorStep
        | SetTime
        | SetContinuousStates
        | GetEventIndicators
        | GetContinuousStates
        | GetDerivatives
        | GetNominalsOfContinuousStates => 0,
        // FMI 3.0 only
        GetInt64
        | SetInt64
        | EnterStepMode
        | GetNumberOfEventIndicators
        | GetNumberOfContinuousStates
        | EvaluateDiscreteStates => 0,
    }
}
