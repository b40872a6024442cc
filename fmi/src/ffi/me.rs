//! The C side of the Model Exchange functions.

use super::{slice, slice_mut, with};
use crate::instance::Instance;
use crate::model::Model;
use crate::types::{Component, EventInfo, Status};
use std::os::raw::c_int;

/// `fmi2EventInfo*` as the shims receive it.
pub type EventInfoPtr = *mut EventInfo;

pub unsafe fn enter_event_mode<M: Model>(c: Component) -> Status {
    with::<M>(c, "fmi2EnterEventMode", |inst| inst.enter_event_mode())
}

pub unsafe fn new_discrete_states<M: Model>(c: Component, info: EventInfoPtr) -> Status {
    const F: &str = "fmi2NewDiscreteStates";
    with::<M>(c, F, |inst| match info.as_mut() {
        Some(info) => inst.new_discrete_states(info),
        None => inst.null_argument(F, "fmi2eventInfo"),
    })
}

pub unsafe fn enter_continuous_time_mode<M: Model>(c: Component) -> Status {
    with::<M>(c, "fmi2EnterContinuousTimeMode", |inst| inst.enter_continuous_time_mode())
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: Component,
    no_set_fmu_state_prior: c_int,
    enter_event_mode: *mut c_int,
    terminate_simulation: *mut c_int,
) -> Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    with::<M>(c, F, |inst| match (enter_event_mode.as_mut(), terminate_simulation.as_mut()) {
        (Some(e), Some(t)) => inst.completed_integrator_step(no_set_fmu_state_prior != 0, e, t),
        (None, _) => inst.null_argument(F, "enterEventMode"),
        (_, None) => inst.null_argument(F, "terminateSimulation"),
    })
}

pub unsafe fn set_time<M: Model>(c: Component, time: f64) -> Status {
    with::<M>(c, "fmi2SetTime", |inst| inst.set_time(time))
}

pub unsafe fn set_continuous_states<M: Model>(c: Component, x: *const f64, nx: usize) -> Status {
    set_continuous_states_named::<M>("fmi2SetContinuousStates", "x", c, x, nx)
}

/// `fmi2SetContinuousStates` / `fmi3SetContinuousStates` (`function`, the array named `argument`).
pub unsafe fn set_continuous_states_named<M: Model>(
    function: &'static str,
    argument: &'static str,
    c: Component,
    x: *const f64,
    nx: usize,
) -> Status {
    with::<M>(c, function, |inst| match slice(x, nx) {
        Some(x) => inst.set_continuous_states(x),
        None => inst.null_argument(function, argument),
    })
}

/// The getters of real vectors (`function`, the array named `argument`, the
/// instance's `method`): NULL with a non-zero length is refused.
pub unsafe fn vector<M: Model>(
    function: &'static str,
    argument: &'static str,
    c: Component,
    values: *mut f64,
    n: usize,
    method: fn(&Instance<M>, &mut [f64]) -> Status,
) -> Status {
    with::<M>(c, function, |inst| match slice_mut(values, n) {
        Some(values) => method(inst, values),
        None => inst.null_argument(function, argument),
    })
}

pub unsafe fn get_derivatives<M: Model>(c: Component, values: *mut f64, n: usize) -> Status {
    vector::<M>("fmi2GetDerivatives", "derivatives", c, values, n, Instance::get_derivatives)
}
pub unsafe fn get_event_indicators<M: Model>(c: Component, values: *mut f64, n: usize) -> Status {
    vector::<M>("fmi2GetEventIndicators", "eventIndicators", c, values, n, Instance::get_event_indicators)
}
pub unsafe fn get_continuous_states<M: Model>(c: Component, values: *mut f64, n: usize) -> Status {
    vector::<M>("fmi2GetContinuousStates", "x", c, values, n, Instance::get_continuous_states)
}
pub unsafe fn get_nominals_of_continuous_states<M: Model>(c: Component, values: *mut f64, n: usize) -> Status {
    let f = "fmi2GetNominalsOfContinuousStates";
    vector::<M>(f, "x_nominal", c, values, n, Instance::get_nominals_of_continuous_states)
}
