//! `fmi2Get*` / `fmi2Set*` on an [`Instance`] (the hot path: no allocation, no
//! hashing; messages are formatted only when something is refused).
//!
//! Getters: state check, then per value reference a table lookup and the model's
//! `get_*` with the variable's resolved handle (the independent variable is
//! answered with the instance's time). Setters: every element is checked —
//! known value reference, settable in this state (causality/variability/initial,
//! the footnotes of the FMI 2.0 CS and ME tables), finite
//! and within `min`/`max`, an item of its enumeration, accepted by the model's
//! `check_*` — before any is applied, so a refused call changes nothing. A
//! settable variable that the model says already holds the value
//! ([`Model::holds_real`]: an importer re-setting all its inputs every step)
//! is passed over: neither checked again nor set.
//! `values` must be at least as long as `vrs`.

use crate::description::{BaseType, Causality};
use crate::instance::Instance;
use crate::lookup::{Table, VarInfo, NO_ENUM};
use crate::model::Model;
use crate::state_machine::{set_bit, set_mask, Op, State};
use crate::types::Status;
use std::mem::MaybeUninit;
use std::os::raw::c_int;

/// `fmi2Get*`: state check, then a single-element fast path (the common
/// `nvr = 1` call: no loop, so only the requested value is computed) or a loop.
macro_rules! get_values {
    ($self:ident, $op:expr, $one:ident, $vrs:ident, $values:ident) => {{
        if !$op.allowed_in($self.interface, $self.w.state) {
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
        for (out, &vr) in $values.iter_mut().zip($vrs) {
            match $self.$one(vr) {
                Ok(v) => *out = v,
                Err(status) => return status,
            }
        }
        Status::Ok
    }};
}

/// `fmi2Set*`: every element is checked before any is applied; a single-element
/// fast path avoids the two loops. The checks return the model's handles of the
/// variables, borrowed from the instance's table; they are applied without a
/// second lookup (a batch keeps up to [`RESOLVED`] of them on the stack). A
/// check that passes an element over (`Err(Status::Warning)`: a held input set
/// to its value, see `held_input`) makes the call apply the others and return
/// `fmi2Warning` (only the first 64 elements of a batch can be passed over; a
/// later one is refused).
macro_rules! set_values {
    ($self:ident, $op:expr, $check:ident, $table:ident, $vrs:ident, $values:ident, $holds:expr, $apply:expr, $batch:ident) => {{
        let state = $self.w.state;
        if !$op.allowed_in($self.interface, state) {
            return $self.wrong_state($op);
        }
        // non-zero in every state where fmi2Set* is allowed
        let bit = set_bit(state);
        // an importer re-setting inputs that did not change: nothing to check or set
        if $self.all_held(&$self.vars.$table, bit, $vrs, $values, $holds) {
            return Status::Ok;
        }
        if let ([vr], [v, ..]) = ($vrs, $values) {
            match $self.$check(&$self.vars.$table, bit, *vr, *v) {
                Ok(Some(var)) => $apply(&mut $self.model, var, *v),
                Ok(None) => {}
                Err(status) => return status,
            }
            return Status::Ok;
        }
        $self.$batch(bit, $vrs, $values)
    }};
}

/// The batch part of [`set_values`], in the function `$batch` (state `bit`).
macro_rules! set_batch {
    ($self:ident, $check:ident, $table:ident, $bit:ident, $vrs:ident, $values:ident, $apply:expr) => {{
        let (bit, apply, table) = ($bit, $apply, &$self.vars.$table);
        let (vrs, values) = ($vrs, &$values[..$vrs.len()]);
        // the first `kept` elements' handles are kept for applying them
        let kept = vrs.len().min(RESOLVED);
        // `None`: an input set to the value it has, nothing to apply
        let mut resolved = [const { MaybeUninit::<Option<&M::Var>>::uninit() }; RESOLVED];
        // elements (below 64) passed over: held inputs at their value (cold)
        let mut held = 0u64;
        for (i, slot) in resolved[..kept].iter_mut().enumerate() {
            match $self.$check(table, bit, vrs[i], values[i]) {
                Ok(var) => {
                    slot.write(var);
                }
                Err(Status::Warning) => held |= 1 << i,
                Err(status) => return status,
            }
        }
        for i in kept..vrs.len() {
            match $self.$check(table, bit, vrs[i], values[i]) {
                Ok(_) => {}
                Err(Status::Warning) if i < 64 => held |= 1 << i,
                Err(status) => return status,
            }
        }
        if held != 0 {
            for i in (0..vrs.len()).filter(|i| held >> i & 1 == 0) {
                if let Some(info) = table.get(vrs[i]) {
                    apply(&mut $self.model, &info.var, values[i]);
                }
            }
            return Status::Warning;
        }
        for (var, &v) in resolved[..kept].iter().zip(values) {
            // SAFETY: with no element passed over (held == 0), the first loop
            // wrote every one of the first `kept` (it returns on a refusal)
            if let Some(var) = unsafe { var.assume_init() } {
                apply(&mut $self.model, var, v);
            }
        }
        for i in kept..vrs.len() {
            if let Some(info) = table.get(vrs[i]) {
                apply(&mut $self.model, &info.var, values[i]);
            }
        }
        Status::Ok
    }};
}

/// How many resolved handles a batch `fmi2Set*` keeps on the stack.
const RESOLVED: usize = 16;

impl<M: Model> Instance<M> {
    #[inline(always)]
    fn get_real_one(&self, vr: u32) -> Result<f64, Status> {
        match self.vars.real.get(vr) {
            Some(info) => match self.model.get_real(&info.var) {
                Some(v) => Ok(v),
                None => Err(self.no_value(Op::GetReal, BaseType::Real, vr)),
            },
            None => self.time_or_unknown(vr),
        }
    }

    /// `fmi2GetReal` of a value reference not in the table: the independent
    /// variable (the time), or unknown.
    #[cold]
    #[inline(never)]
    fn time_or_unknown(&self, vr: u32) -> Result<f64, Status> {
        match self.vars.independent {
            Some(t) if t.value_reference == vr => Ok(self.w.time),
            _ => Err(self.unknown_vr(Op::GetReal, BaseType::Real, vr)),
        }
    }

    #[inline(always)]
    fn get_integer_one(&self, vr: u32) -> Result<c_int, Status> {
        let Some(info) = self.vars.integer.get(vr) else {
            return Err(self.unknown_vr(Op::GetInteger, BaseType::Integer, vr));
        };
        match self.model.get_integer(&info.var) {
            Some(v) => Ok(v),
            None => Err(self.no_value(Op::GetInteger, BaseType::Integer, vr)),
        }
    }

    #[inline(always)]
    fn get_boolean_one(&self, vr: u32) -> Result<c_int, Status> {
        let Some(info) = self.vars.boolean.get(vr) else {
            return Err(self.unknown_vr(Op::GetBoolean, BaseType::Boolean, vr));
        };
        match self.model.get_boolean(&info.var) {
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

    /// The first checks of every `fmi2Set*` element: a known value reference,
    /// settable in this state (state `bit`, see `set_bit`). The variable's
    /// table entry and the model's handle, borrowed from `table`;
    /// `Err(Status::Warning)` for a held input set to the value it has, which
    /// `unchanged` tells (see `held_input`).
    #[inline(always)]
    fn settable<'v>(
        &self,
        table: &'v Table<M::Var>,
        op: Op,
        base_type: BaseType,
        bit: u8,
        vr: u32,
        unchanged: impl FnOnce(&M::Var) -> bool,
    ) -> Result<(&'v VarInfo<M::Var>, &'v M::Var), Status> {
        let Some(info) = table.get(vr) else {
            return Err(self.not_in_table(op, base_type, vr));
        };
        if info.settable & bit != 0 {
            Ok((info, &info.var))
        } else if self.held_input(op, info, bit, || unchanged(&info.var)) {
            Err(Status::Warning)
        } else {
            Err(self.not_settable(op, info.index, info.settable))
        }
    }

    /// `fmi2Set*` of a value reference not in the table: the independent
    /// variable (never settable), or unknown.
    #[cold]
    #[inline(never)]
    fn not_in_table(&self, op: Op, base_type: BaseType, vr: u32) -> Status {
        match self.vars.independent {
            Some(t) if base_type == BaseType::Real && t.value_reference == vr => {
                self.not_settable(op, t.index, set_mask(&self.desc.variables[t.index as usize]))
            }
            _ => self.unknown_vr(op, base_type, vr),
        }
    }

    /// A discrete input (settable in eventMode, not in continuousTimeMode) set in
    /// continuousTimeMode to exactly the value it has: the standard does not
    /// allow the call, but it changes nothing, and an importer that re-applies
    /// all its inputs while it integrates makes it (fmpy 0.3.32's CVode root
    /// function does). It is passed over with `fmi2Warning` (message in
    /// `logStatusWarning`) instead of refused; any other value is refused with
    /// `fmi2Error` as usual.
    #[cold]
    #[inline(never)]
    fn held_input(&self, op: Op, info: &VarInfo<M::Var>, bit: u8, unchanged: impl FnOnce() -> bool) -> bool {
        let v = &self.desc.variables[info.index as usize];
        let held = bit == set_bit(State::ContinuousTimeMode)
            && info.settable & set_bit(State::EventMode) != 0
            && v.causality == Causality::Input;
        if !(held && unchanged()) {
            return false;
        }
        self.log.warning(format_args!(
            "{}: variable '{}' (valueReference {}) is a discrete input and cannot change in state {}; \
             the value given is the one it has, so nothing was set",
            op.name(),
            v.name,
            v.value_reference,
            self.w.state.name()
        ));
        true
    }

    /// Whether every element is settable in this state (`bit`) and held by the
    /// model already ([`Model::holds_real`] and its kin): then the call has
    /// nothing to check or set, as the general path would conclude element by
    /// element. `false` sends the call down the general path, from its start.
    #[inline(always)]
    fn all_held<T: Copy>(
        &self,
        table: &Table<M::Var>,
        bit: u8,
        vrs: &[u32],
        values: &[T],
        holds: impl Fn(&M, &M::Var, T) -> bool,
    ) -> bool {
        vrs.len() <= values.len()
            && vrs.iter().zip(values).all(|(&vr, &v)| match table.get(vr) {
                Some(info) => info.settable & bit != 0 && holds(&self.model, &info.var, v),
                None => false,
            })
    }

    /// Every check of one element of `fmi2SetReal` (state `bit`, see `set_bit`).
    /// `Ok(None)`: the model holds the value already ([`Model::holds_real`]).
    #[inline(always)]
    fn check_real_one<'v>(
        &self,
        table: &'v Table<M::Var>,
        bit: u8,
        vr: u32,
        v: f64,
    ) -> Result<Option<&'v M::Var>, Status> {
        const OP: Op = Op::SetReal;
        let (info, var) =
            self.settable(table, OP, BaseType::Real, bit, vr, move |var| self.model.get_real(var) == Some(v))?;
        if self.model.holds_real(var, v) {
            return Ok(None);
        }
        // one test: the bounds are finite, so NaN and ±∞ fail it too
        if !(v >= info.lo && v <= info.hi) {
            return Err(self.out_of_range(OP, info, v));
        }
        match self.model.check_real(var, v) {
            Ok(()) => Ok(Some(var)),
            Err(msg) => Err(self.refuse_var(OP, info, format_args!("{v} refused: {msg}"))),
        }
    }

    #[inline(always)]
    fn check_integer_one<'v>(
        &self,
        table: &'v Table<M::Var>,
        bit: u8,
        vr: u32,
        v: c_int,
    ) -> Result<Option<&'v M::Var>, Status> {
        const OP: Op = Op::SetInteger;
        let (info, var) =
            self.settable(table, OP, BaseType::Integer, bit, vr, move |var| self.model.get_integer(var) == Some(v))?;
        if self.model.holds_integer(var, v) {
            return Ok(None);
        }
        if (v as f64) < info.lo || (v as f64) > info.hi {
            return Err(self.out_of_range(OP, info, v as f64));
        }
        if info.enum_type != NO_ENUM
            && !self.desc.type_definitions[info.enum_type as usize].items.iter().any(|it| it.value == v)
        {
            return Err(self.refuse_var(OP, info, format_args!("{v} is not an item of its enumeration type")));
        }
        match self.model.check_integer(var, v) {
            Ok(()) => Ok(Some(var)),
            Err(msg) => Err(self.refuse_var(OP, info, format_args!("{v} refused: {msg}"))),
        }
    }

    #[inline(always)]
    fn check_boolean_one<'v>(
        &self,
        table: &'v Table<M::Var>,
        bit: u8,
        vr: u32,
        v: c_int,
    ) -> Result<Option<&'v M::Var>, Status> {
        const OP: Op = Op::SetBoolean;
        let (info, var) = self
            .settable(table, OP, BaseType::Boolean, bit, vr, move |var| self.model.get_boolean(var) == Some(v != 0))?;
        if self.model.holds_boolean(var, v != 0) {
            return Ok(None);
        }
        match self.model.check_boolean(var, v != 0) {
            Ok(()) => Ok(Some(var)),
            Err(msg) => Err(self.refuse_var(OP, info, format_args!("{} refused: {msg}", v != 0))),
        }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        set_values!(self, Op::SetReal, check_real_one, real, vrs, values, M::holds_real, M::set_real, set_real_batch)
    }

    /// Inlined into `fmi2SetReal`, unlike the Integer and Boolean batches: an
    /// importer sets its Real inputs in batches, its few Integer and Boolean
    /// inputs more often one at a time, whose path then keeps a small frame.
    #[inline(always)]
    fn set_real_batch(&mut self, bit: u8, vrs: &[u32], values: &[f64]) -> Status {
        set_batch!(self, check_real_one, real, bit, vrs, values, |m: &mut M, var, v| m.set_real(var, v))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[c_int]) -> Status {
        set_values!(
            self,
            Op::SetInteger,
            check_integer_one,
            integer,
            vrs,
            values,
            M::holds_integer,
            M::set_integer,
            set_integer_batch
        )
    }

    #[inline(never)]
    fn set_integer_batch(&mut self, bit: u8, vrs: &[u32], values: &[c_int]) -> Status {
        set_batch!(self, check_integer_one, integer, bit, vrs, values, |m: &mut M, var, v| m.set_integer(var, v))
    }

    /// Booleans as `fmi2Boolean`; any non-zero value is true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[c_int]) -> Status {
        let holds = |m: &M, var: &M::Var, v: c_int| m.holds_boolean(var, v != 0);
        let apply = |m: &mut M, var: &M::Var, v: c_int| m.set_boolean(var, v != 0);
        set_values!(self, Op::SetBoolean, check_boolean_one, boolean, vrs, values, holds, apply, set_boolean_batch)
    }

    #[inline(never)]
    fn set_boolean_batch(&mut self, bit: u8, vrs: &[u32], values: &[c_int]) -> Status {
        set_batch!(self, check_boolean_one, boolean, bit, vrs, values, |m: &mut M, var, v: c_int| m
            .set_boolean(var, v != 0))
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
