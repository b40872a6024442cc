//! The Model Exchange table (FMI 2.0.x, section 3.2.3): which function may be
//! called in which state of a model-exchange instance.
//!
//! `fmi2ExitInitializationMode` leads to `eventMode`; `fmi2Terminate` is
//! allowed from `eventMode` and `continuousTimeMode`. Getting values is
//! allowed in `error` for debugging (footnote 7 of the table).

use super::{Op, CONT, ERR, EVENT, INIT, INST, TERM};

/// The states of the Model Exchange machine (`fatal` included: nothing is allowed in it).
pub const STATES: u16 = INST | INIT | EVENT | CONT | TERM | ERR | super::State::Fatal.bit();

/// The row of `op` in the Model Exchange table (one bit per state).
pub const fn allowed(op: Op) -> u16 {
    use Op::*;
    match op {
        SetDebugLogging | Reset => INST | INIT | EVENT | CONT | TERM | ERR,
        SetupExperiment | EnterInitializationMode => INST,
        ExitInitializationMode => INIT,
        Terminate => EVENT | CONT,
        GetReal | GetInteger | GetBoolean | GetString => INIT | EVENT | CONT | TERM | ERR,
        // per-variable conditions: see set_mask (only continuous inputs in continuousTimeMode).
        // The standard's table has no continuousTimeMode for fmi2SetInteger/Boolean (there are
        // no continuous Integer or Boolean variables); here those calls reach the per-variable
        // check, which refuses every value there but a discrete input's unchanged one, passed
        // over with fmi2Warning (`Instance::held_input` in values.rs).
        SetReal | SetInteger | SetBoolean => INST | INIT | EVENT | CONT,
        SetString => INST | INIT | EVENT,
        GetFmuState | SetFmuState | FreeFmuState | SerializedFmuStateSize | SerializeFmuState | DeSerializeFmuState => {
            INST | INIT | EVENT | CONT | TERM | ERR
        }
        GetDirectionalDerivative => INIT | EVENT | CONT | TERM | ERR,
        EnterEventMode => EVENT | CONT,
        NewDiscreteStates | EnterContinuousTimeMode => EVENT,
        CompletedIntegratorStep | SetContinuousStates => CONT,
        SetTime => EVENT | CONT,
        GetEventIndicators | GetContinuousStates => INIT | EVENT | CONT | TERM | ERR,
        GetDerivatives => EVENT | CONT | TERM | ERR,
        GetNominalsOfContinuousStates => INST | EVENT | CONT | TERM | ERR,
        // co-simulation only
        SetRealInputDerivatives
        | GetRealOutputDerivatives
        | DoStep
        | CancelStep
        | GetStatus
        | GetRealStatus
        | GetIntegerStatus
        | GetBooleanStatus
        | GetStringStatus => 0,
        // FMI 3.0 only
        GetInt64
        | SetInt64
        | EnterStepMode
        | GetNumberOfEventIndicators
        | GetNumberOfContinuousStates
        | EvaluateDiscreteStates => 0,
    }
}
