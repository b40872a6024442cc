//! The FMI 3.0 functions whose arguments or results differ from FMI 2.0's, on
//! an [`Instance`]: `fmi3DoStep`, `fmi3UpdateDiscreteStates`, the two counts,
//! the variable types this wrapper does not have.

use crate::co_simulation::StepEnd;
use crate::instance::Instance;
use crate::model::Model;
use crate::state_machine::Op;
use crate::types::{EventInfo, Status};

/// The output arguments of `fmi3DoStep`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DoStepResult {
    /// `eventHandlingNeeded`: never (the co-simulation interface has no event mode).
    pub event_handling_needed: bool,
    /// `terminateSimulation`: the model ended the simulation ([`crate::StepOutcome::Discard`]).
    pub terminate_simulation: bool,
    /// `earlyReturn`: the step ended before its end, which only an importer
    /// that allowed it (`earlyReturnAllowed`) is told.
    pub early_return: bool,
    /// `lastSuccessfulTime`: the time the step reached.
    pub last_successful_time: f64,
}

/// The output arguments of `fmi3UpdateDiscreteStates`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UpdateDiscreteStates {
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time_defined: bool,
    pub next_event_time: f64,
}

impl<M: Model> Instance<M> {
    /// `earlyReturnAllowed` of `fmi3InstantiateCoSimulation`.
    pub fn set_early_return_allowed(&mut self, allowed: bool) {
        self.early_return_allowed = allowed;
    }

    /// `fmi3DoStep`. A step the model ends early ([`crate::StepOutcome::Discard`],
    /// e.g. at exhaustion) returns `fmi3OK` with `terminateSimulation = true`
    /// and `lastSuccessfulTime` the time reached, with `earlyReturn = true` if
    /// the importer allowed early returns and the step ended before its end;
    /// the importer must then call `fmi3Terminate` (a further `fmi3DoStep` is
    /// refused). The instance stays in Step Mode.
    #[inline(always)]
    pub fn do_step_fmi3(
        &mut self,
        current_time: f64,
        step: f64,
        _no_set_fmu_state_prior: bool,
    ) -> (Status, DoStepResult) {
        let at = |time| DoStepResult { last_successful_time: time, ..Default::default() };
        if self.w.terminated {
            return (self.terminated_step(), at(self.w.last_successful_time));
        }
        match self.step(current_time, step) {
            Ok(StepEnd::Completed) => (Status::Ok, at(self.w.time)),
            Ok(StepEnd::Stopped { reached, end }) => (Status::Ok, self.stopped(current_time, reached, end)),
            Err(status) => (status, at(self.w.last_successful_time)),
        }
    }

    /// `fmi3DoStep` after the model ended the simulation: refused, as a step
    /// in a state that allows none, or as one the simulation has ended for.
    #[cold]
    #[inline(never)]
    fn terminated_step(&self) -> Status {
        if self.allowed_now(Op::DoStep) {
            self.already_terminated()
        } else {
            self.wrong_state(Op::DoStep)
        }
    }

    /// The outputs of a step the model ended at `reached` (before `end`, maybe).
    #[cold]
    #[inline(never)]
    fn stopped(&self, current_time: f64, reached: f64, end: f64) -> DoStepResult {
        let early_return = self.early_return_allowed && reached < end;
        self.log.event(format_args!(
            "fmi3DoStep: the model ended the simulation at t = {reached:?} (step from {current_time:?} to {end:?}): \
             terminateSimulation{}",
            if early_return { ", earlyReturn" } else { "" }
        ));
        DoStepResult {
            event_handling_needed: false,
            terminate_simulation: true,
            early_return,
            last_successful_time: reached,
        }
    }

    /// `fmi3UpdateDiscreteStates`: the event update of `fmi2NewDiscreteStates`.
    pub fn update_discrete_states(&mut self) -> (Status, UpdateDiscreteStates) {
        let mut info = EventInfo::default();
        let status = self.new_discrete_states(&mut info);
        let r = UpdateDiscreteStates {
            discrete_states_need_update: info.new_discrete_states_needed != 0,
            terminate_simulation: info.terminate_simulation != 0,
            nominals_of_continuous_states_changed: info.nominals_of_continuous_states_changed != 0,
            values_of_continuous_states_changed: info.values_of_continuous_states_changed != 0,
            next_event_time_defined: info.next_event_time_defined != 0,
            next_event_time: info.next_event_time,
        };
        (status, r)
    }

    /// `fmi3EnterStepMode`: co-simulation's event mode is never entered
    /// (`hasEventMode="false"`), so this is refused in every state.
    pub fn enter_step_mode(&mut self) -> Status {
        match self.check(Op::EnterStepMode) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }

    /// `fmi3GetNumberOfEventIndicators`.
    pub fn number_of_event_indicators(&self) -> Result<usize, Status> {
        self.check(Op::GetNumberOfEventIndicators)?;
        Ok(self.desc.number_of_event_indicators)
    }

    /// `fmi3GetNumberOfContinuousStates`.
    pub fn number_of_continuous_states(&self) -> Result<usize, Status> {
        self.check(Op::GetNumberOfContinuousStates)?;
        Ok(self.number_of_states())
    }

    /// `fmi3Get*` / `fmi3Set*` of a type the model has no variable of
    /// (`function`, type `type_name`): allowed in the states of the other
    /// getters (`set`: setters); an empty request is fine, any value reference unknown.
    pub fn absent_type(&self, function: &str, type_name: &str, set: bool, vrs: &[u32]) -> Status {
        let op = if set { Op::SetString } else { Op::GetString };
        if !self.allowed_now(op) {
            return self.fail(format_args!("{function}: not allowed in state {}", self.state_name()));
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => self.fail(format_args!(
                "{function}: unknown {type_name} value reference {vr} (the model has no {type_name} variables)"
            )),
        }
    }
}
