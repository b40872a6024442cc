//! The FMI 3.0 tables (sections 2.3, 3.2 and 4.2 of the FMI 3.0 standard):
//! which function may be called in which state of a Model Exchange or a
//! co-simulation instance, and the functions' FMI 3.0 names.
//!
//! The states are those of FMI 2.0 under other names: co-simulation's *Step
//! Mode* is [`State::StepComplete`](super::State::StepComplete). This wrapper
//! declares no structural parameters, no clocks, and in co-simulation
//! `hasEventMode="false"`, so *Configuration Mode*, *Reconfiguration Mode*,
//! *Clock Activation Mode* and co-simulation's *Event Mode* are never entered.
//! Differences from FMI 2.0: `fmi3SetTime` only in *Continuous-Time Mode*;
//! `fmi3EnterEventMode` only from *Continuous-Time Mode*; there is no
//! `fmi2SetupExperiment` (its arguments come with `fmi3EnterInitializationMode`),
//! no asynchronous step and no status query (`fmi3DoStep` returns what they gave).

use super::{Interface, Op, CONT, DONE, ERR, EVENT, INIT, INST, TERM};

/// The row of `op` in the FMI 3.0 table of `interface` (one bit per state).
pub const fn allowed(op: Op, interface: Interface) -> u16 {
    use Op::*;
    let me = matches!(interface, Interface::ModelExchange);
    // the state in which the model runs: Step Mode, or Event and Continuous-Time Mode
    let running = if me { EVENT | CONT } else { DONE };
    let all = INST | INIT | running | TERM | ERR;
    match op {
        SetDebugLogging | Reset => all,
        GetFmuState | SetFmuState | FreeFmuState | SerializedFmuStateSize | SerializeFmuState | DeSerializeFmuState => {
            all
        }
        EnterInitializationMode => INST,
        ExitInitializationMode => INIT,
        Terminate => running,
        // footnote of FMI 2.0 kept: values may be read after an error, for debugging
        GetReal | GetInteger | GetInt64 | GetBoolean | GetString => INIT | running | TERM | ERR,
        // per-variable conditions: see set_mask (the same rules as FMI 2.0)
        SetReal | SetInteger | SetInt64 | SetBoolean => INST | INIT | running,
        SetString => INST | INIT | if me { EVENT } else { DONE },
        GetDirectionalDerivative => INIT | running | TERM | ERR,
        GetRealOutputDerivatives => {
            if me {
                0
            } else {
                DONE | TERM | ERR
            }
        }
        DoStep => {
            if me {
                0
            } else {
                DONE
            }
        }
        // Model Exchange only
        EnterEventMode | SetTime | SetContinuousStates | CompletedIntegratorStep if me => CONT,
        NewDiscreteStates | EnterContinuousTimeMode if me => EVENT,
        GetEventIndicators | GetContinuousStates if me => INIT | EVENT | CONT | TERM | ERR,
        GetDerivatives if me => EVENT | CONT | TERM | ERR,
        GetNominalsOfContinuousStates if me => INST | EVENT | CONT | TERM | ERR,
        GetNumberOfEventIndicators | GetNumberOfContinuousStates if me => all,
        EnterEventMode
        | SetTime
        | SetContinuousStates
        | CompletedIntegratorStep
        | NewDiscreteStates
        | EnterContinuousTimeMode
        | GetEventIndicators
        | GetContinuousStates
        | GetDerivatives
        | GetNominalsOfContinuousStates
        | GetNumberOfEventIndicators
        | GetNumberOfContinuousStates => 0,
        // co-simulation's Event Mode (hasEventMode="false"), clocks: never
        EnterStepMode | EvaluateDiscreteStates => 0,
        // FMI 2.0 only
        SetupExperiment
        | SetRealInputDerivatives
        | CancelStep
        | GetStatus
        | GetRealStatus
        | GetIntegerStatus
        | GetBooleanStatus
        | GetStringStatus => 0,
    }
}

/// The FMI 3.0 name of `op` (for messages).
pub fn name(op: Op) -> &'static str {
    use Op::*;
    match op {
        SetDebugLogging => "fmi3SetDebugLogging",
        SetupExperiment => "(fmi2SetupExperiment, not in FMI 3.0)",
        EnterInitializationMode => "fmi3EnterInitializationMode",
        ExitInitializationMode => "fmi3ExitInitializationMode",
        Terminate => "fmi3Terminate",
        Reset => "fmi3Reset",
        GetReal => "fmi3GetFloat64",
        GetInteger => "fmi3GetInt32",
        GetInt64 => "fmi3GetInt64",
        GetBoolean => "fmi3GetBoolean",
        GetString => "fmi3GetString",
        SetReal => "fmi3SetFloat64",
        SetInteger => "fmi3SetInt32",
        SetInt64 => "fmi3SetInt64",
        SetBoolean => "fmi3SetBoolean",
        SetString => "fmi3SetString",
        GetFmuState => "fmi3GetFMUState",
        SetFmuState => "fmi3SetFMUState",
        FreeFmuState => "fmi3FreeFMUState",
        SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
        SerializeFmuState => "fmi3SerializeFMUState",
        DeSerializeFmuState => "fmi3DeserializeFMUState",
        GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
        SetRealInputDerivatives => "(fmi2SetRealInputDerivatives, not in FMI 3.0)",
        GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
        DoStep => "fmi3DoStep",
        CancelStep => "(fmi2CancelStep, not in FMI 3.0)",
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            "(an fmi2Get*Status function, not in FMI 3.0)"
        }
        EnterEventMode => "fmi3EnterEventMode",
        NewDiscreteStates => "fmi3UpdateDiscreteStates",
        EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
        CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
        SetTime => "fmi3SetTime",
        SetContinuousStates => "fmi3SetContinuousStates",
        GetEventIndicators => "fmi3GetEventIndicators",
        GetContinuousStates => "fmi3GetContinuousStates",
        GetDerivatives => "fmi3GetContinuousStateDerivatives",
        GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
        EnterStepMode => "fmi3EnterStepMode",
        GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
        GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
        EvaluateDiscreteStates => "fmi3EvaluateDiscreteStates",
    }
}
