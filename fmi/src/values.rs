//! `fmi2Get*` / `fmi2Set*` on an [`Instance`] (the hot path: no allocation, no
//! hashing; messages are formatted only when something is refused).
//!
//! Getters: state check, then per value reference a table lookup and the model's
//! `get_*` (the independent variable is answered with the instance's time).
//! Setters: every element is checked — known value reference, settable in this
//! state (causality/variability/initial, FMI 2.0 CS table footnotes 1–3), finite
//! and within `min`/`max`, an item of its enumeration, accepted by the model's
//! `check_*` — before any is applied, so a refused call changes nothing.
//! `values` must be at least as long as `vrs`.

use crate::description::BaseType;
use crate::instance::Instance;
use crate::lookup::NO_ENUM;
use crate::model::CoSimModel;
use crate::state_machine::{set_bit, Op};
use crate::types::Status;
use std::os::raw::c_int;

/// `fmi2Get*`: state check, then a single-element fast path (the common
/// `nvr = 1` call: no loop, so only the requested value is computed) or a loop.
macro_rules! get_values {
    ($self:ident, $op:expr, $one:ident, $vrs:ident, $values:ident) => {{
        if !$op.allowed_in($self.w.state) {
            return $self.wrong_state($op);
        }
        if let ([vr], [out, ..]) = ($vrs, &mut *$values) {
            return match $self.$one(*vr) {
                Ok(v) => {
                    *out = v;
                    Status::Ok
                }
                Err(status) => status,
            };
        }
        let values = &mut $values[..$vrs.len()];
        for i in 0..$vrs.len() {
            match $self.$one($vrs[i]) {
                Ok(v) => values[i] = v,
                Err(status) => return status,
            }
        }
        Status::Ok
    }};
}

/// `fmi2Set*`: every element is checked before any is applied; a single-element
/// fast path avoids the two loops.
macro_rules! set_values {
    ($self:ident, $op:expr, $check:ident, $vrs:ident, $values:ident, $apply:expr) => {{
        // set_bit is non-zero exactly in the states where fmi2Set* is allowed
        let bit = set_bit($self.w.state);
        if bit == 0 {
            return $self.wrong_state($op);
        }
        let apply = $apply;
        if let ([vr], [v, ..]) = ($vrs, $values) {
            if let Err(status) = $self.$check(bit, *vr, *v) {
                return status;
            }
            apply(&mut $self.model, *vr, *v);
            return Status::Ok;
        }
        let values = &$values[..$vrs.len()];
        for i in 0..$vrs.len() {
            if let Err(status) = $self.$check(bit, $vrs[i], values[i]) {
                return status;
            }
        }
        for i in 0..$vrs.len() {
            apply(&mut $self.model, $vrs[i], values[i]);
        }
        Status::Ok
    }};
}

impl<M: CoSimModel> Instance<M> {
    #[inline(always)]
    fn get_real_one(&self, vr: u32) -> Result<f64, Status> {
        match self.vars.real.get(vr) {
            Some(info) if info.independent => Ok(self.w.time),
            Some(_) => match self.model.get_real(vr) {
                Some(v) => Ok(v),
                None => Err(self.no_value(Op::GetReal, BaseType::Real, vr)),
            },
            None => Err(self.unknown_vr(Op::GetReal, BaseType::Real, vr)),
        }
    }

    #[inline(always)]
    fn get_integer_one(&self, vr: u32) -> Result<c_int, Status> {
        if self.vars.integer.get(vr).is_none() {
            return Err(self.unknown_vr(Op::GetInteger, BaseType::Integer, vr));
        }
        match self.model.get_integer(vr) {
            Some(v) => Ok(v),
            None => Err(self.no_value(Op::GetInteger, BaseType::Integer, vr)),
        }
    }

    #[inline(always)]
    fn get_boolean_one(&self, vr: u32) -> Result<c_int, Status> {
        if self.vars.boolean.get(vr).is_none() {
            return Err(self.unknown_vr(Op::GetBoolean, BaseType::Boolean, vr));
        }
        match self.model.get_boolean(vr) {
            Some(v) => Ok(v as c_int),
            None => Err(self.no_value(Op::GetBoolean, BaseType::Boolean, vr)),
        }
    }

    pub fn get_real(&self, vrs: &[u32], values: &mut [f64]) -> Status {
        get_values!(self, Op::GetReal, get_real_one, vrs, values)
    }

    pub fn get_integer(&self, vrs: &[u32], values: &mut [c_int]) -> Status {
        get_values!(self, Op::GetInteger, get_integer_one, vrs, values)
    }

    /// Booleans as `fmi2Boolean` (`fmi2True` = 1, `fmi2False` = 0).
    pub fn get_boolean(&self, vrs: &[u32], values: &mut [c_int]) -> Status {
        get_values!(self, Op::GetBoolean, get_boolean_one, vrs, values)
    }

    /// There are no String variables: an empty request is fine, any value reference is unknown.
    pub fn get_string(&self, vrs: &[u32]) -> Status {
        if let Err(s) = self.check(Op::GetString) {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => self.fail(format_args!(
                "fmi2GetString: unknown String value reference {vr} (the model has no String variables)"
            )),
        }
    }

    // ---------- setters: validate every element, then apply all ----------

    /// Every check of one element of `fmi2SetReal` (state `bit`, see `set_bit`).
    #[inline(always)]
    fn check_real_one(&self, bit: u8, vr: u32, v: f64) -> Result<(), Status> {
        const OP: Op = Op::SetReal;
        let Some(info) = self.vars.real.get(vr) else {
            return Err(self.unknown_vr(OP, BaseType::Real, vr));
        };
        if info.settable & bit == 0 {
            return Err(self.not_settable(OP, info));
        }
        // one test: the bounds are finite, so NaN and ±∞ fail it too
        if !(v >= info.lo && v <= info.hi) {
            return Err(self.out_of_range(OP, info, v));
        }
        match self.model.check_real(vr, v) {
            Ok(()) => Ok(()),
            Err(msg) => Err(self.refuse_var(OP, info, format_args!("{v} refused: {msg}"))),
        }
    }

    #[inline(always)]
    fn check_integer_one(&self, bit: u8, vr: u32, v: c_int) -> Result<(), Status> {
        const OP: Op = Op::SetInteger;
        let Some(info) = self.vars.integer.get(vr) else {
            return Err(self.unknown_vr(OP, BaseType::Integer, vr));
        };
        if info.settable & bit == 0 {
            return Err(self.not_settable(OP, info));
        }
        if (v as f64) < info.lo || (v as f64) > info.hi {
            return Err(self.out_of_range(OP, info, v as f64));
        }
        if info.enum_type != NO_ENUM
            && !self.desc.type_definitions[info.enum_type as usize].items.iter().any(|it| it.value == v)
        {
            return Err(self.refuse_var(OP, info, format_args!("{v} is not an item of its enumeration type")));
        }
        match self.model.check_integer(vr, v) {
            Ok(()) => Ok(()),
            Err(msg) => Err(self.refuse_var(OP, info, format_args!("{v} refused: {msg}"))),
        }
    }

    #[inline(always)]
    fn check_boolean_one(&self, bit: u8, vr: u32, v: c_int) -> Result<(), Status> {
        const OP: Op = Op::SetBoolean;
        let Some(info) = self.vars.boolean.get(vr) else {
            return Err(self.unknown_vr(OP, BaseType::Boolean, vr));
        };
        if info.settable & bit == 0 {
            return Err(self.not_settable(OP, info));
        }
        match self.model.check_boolean(vr, v != 0) {
            Ok(()) => Ok(()),
            Err(msg) => Err(self.refuse_var(OP, info, format_args!("{} refused: {msg}", v != 0))),
        }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        set_values!(self, Op::SetReal, check_real_one, vrs, values, |m: &mut M, vr, v| m.set_real(vr, v))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[c_int]) -> Status {
        set_values!(self, Op::SetInteger, check_integer_one, vrs, values, |m: &mut M, vr, v| m.set_integer(vr, v))
    }

    /// Booleans as `fmi2Boolean`; any non-zero value is true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[c_int]) -> Status {
        set_values!(self, Op::SetBoolean, check_boolean_one, vrs, values, |m: &mut M, vr, v: c_int| m
            .set_boolean(vr, v != 0))
    }

    pub fn set_string(&mut self, vrs: &[u32]) -> Status {
        if let Err(s) = self.check(Op::SetString) {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => self.fail(format_args!(
                "fmi2SetString: unknown String value reference {vr} (the model has no String variables)"
            )),
        }
    }
}
