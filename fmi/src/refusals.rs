//! The messages of refused calls (cold: only formatted when they happen). Each
//! logs an error (category `logStatusError`) and gives `fmi2Error`; none
//! changes the instance, except [`Instance::on_panic`].

use crate::description::{BaseType, Kind};
use crate::instance::Instance;
use crate::lookup::VarInfo;
use crate::model::Model;
use crate::state_machine::{settable_states, Interface, Op, State};
use crate::types::Status;
use std::any::Any;
use std::fmt;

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

impl<M: Model> Instance<M> {
    /// Logs an error (category `logStatusError`) and returns `fmi2Error`.
    #[cold]
    pub fn fail(&self, args: fmt::Arguments<'_>) -> Status {
        self.log.error(args);
        Status::Error
    }

    /// A call in a state where its interface's table does not allow it, or a
    /// function of the other interface.
    #[cold]
    #[inline(never)]
    pub(crate) fn wrong_state(&self, op: Op) -> Status {
        if op.allowed(self.interface) == 0 {
            let other = match self.interface {
                Interface::CoSimulation => Interface::ModelExchange,
                Interface::ModelExchange => Interface::CoSimulation,
            };
            return self.fail(format_args!(
                "{}: a {} function, not allowed in a {} instance (state {})",
                op.name(),
                other.name(),
                self.interface.name(),
                self.w.state.name()
            ));
        }
        self.fail(format_args!("{}: not allowed in state {}", op.name(), self.w.state.name()))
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
    pub(crate) fn wrong_length(&self, op: Op, argument: &str, given: usize, expected: usize, what: &str) -> Status {
        self.fail(format_args!("{}: {argument} = {given}, but the model has {expected} {what}", op.name()))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn unknown_vr(&self, op: Op, t: BaseType, vr: u32) -> Status {
        self.fail(format_args!("{}: unknown {} value reference {vr}", op.name(), t.as_str()))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn refuse_var<V>(&self, op: Op, info: &VarInfo<V>, args: fmt::Arguments<'_>) -> Status {
        self.refuse_index(op, info.index as usize, args)
    }

    /// A refusal about the variable at `index` in the description.
    #[cold]
    #[inline(never)]
    pub(crate) fn refuse_index(&self, op: Op, index: usize, args: fmt::Arguments<'_>) -> Status {
        let v = &self.desc.variables[index];
        self.fail(format_args!(
            "{}: variable '{}' (valueReference {}): {args}; nothing was set",
            op.name(),
            v.name,
            v.value_reference
        ))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn not_settable(&self, op: Op, index: u32, settable: u8) -> Status {
        let v = &self.desc.variables[index as usize];
        self.refuse_index(
            op,
            index as usize,
            format_args!(
                "causality={}, variability={} can be set {}, not in state {}",
                v.causality.as_str(),
                v.variability.as_str(),
                settable_states(settable, self.interface),
                self.w.state.name()
            ),
        )
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn out_of_range<V>(&self, op: Op, info: &VarInfo<V>, value: f64) -> Status {
        if !value.is_finite() {
            return self.refuse_var(op, info, format_args!("{value} is not a finite number"));
        }
        let (min, max) = match &self.desc.variables[info.index as usize].kind {
            Kind::Real(r) => (r.min, r.max),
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
}
