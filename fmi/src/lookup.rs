//! Value reference → variable metadata, one table per base type, built once per
//! instance from the description: a dense `Vec` indexed by value reference when
//! the references are compact, a sorted `Vec` (binary search) otherwise. No
//! hashing, no strings, no allocation per call.

use crate::description::{BaseType, Kind, ModelDescription};
use crate::state_machine::set_mask;

/// What the wrapper needs to know about a variable on the hot path (24 bytes).
#[derive(Clone, Copy, Debug)]
pub(crate) struct VarInfo {
    /// Inclusive bounds: `min`/`max`, else `±f64::MAX` (Real; so that one range
    /// test also refuses NaN and ±∞) or the i32 range (Integer).
    pub lo: f64,
    pub hi: f64,
    /// 0-based position in `ModelDescription::variables` (`NONE`: no variable).
    pub index: u32,
    /// Position of the enumeration type in `type_definitions`, or `NO_ENUM`.
    pub enum_type: u16,
    /// Bits of `state_machine::set_bit` in which the variable may be set.
    pub settable: u8,
    /// The independent variable (time): served by the wrapper, never set.
    pub independent: bool,
}

pub(crate) const NONE: u32 = u32::MAX;
pub(crate) const NO_ENUM: u16 = u16::MAX;

const EMPTY: VarInfo = VarInfo { lo: 0.0, hi: 0.0, index: NONE, enum_type: NO_ENUM, settable: 0, independent: false };

/// Dense: indexed by value reference (holes are `EMPTY`); sparse: sorted by it.
pub(crate) enum Table {
    Dense(Vec<VarInfo>),
    Sparse(Vec<(u32, VarInfo)>),
}

impl Table {
    fn build(mut items: Vec<(u32, VarInfo)>) -> Table {
        let max = items.iter().map(|(vr, _)| *vr as usize).max();
        match max {
            Some(max) if max <= 4 * items.len() + 64 => {
                let mut dense = vec![EMPTY; max + 1];
                for (vr, info) in items {
                    dense[vr as usize] = info;
                }
                Table::Dense(dense)
            }
            _ => {
                items.sort_unstable_by_key(|(vr, _)| *vr);
                Table::Sparse(items)
            }
        }
    }

    #[inline]
    pub fn get(&self, vr: u32) -> Option<&VarInfo> {
        match self {
            Table::Dense(d) => d.get(vr as usize).filter(|i| i.index != NONE),
            Table::Sparse(s) => s.binary_search_by_key(&vr, |e| e.0).ok().map(|i| &s[i].1),
        }
    }
}

pub(crate) struct Lookup {
    pub real: Table,
    pub integer: Table,
    pub boolean: Table,
}

impl Lookup {
    pub fn new(desc: &ModelDescription) -> Lookup {
        let (mut real, mut integer, mut boolean) = (Vec::new(), Vec::new(), Vec::new());
        for (i, v) in desc.variables.iter().enumerate() {
            let (lo, hi, enum_type) = match &v.kind {
                Kind::Real(r) => (r.min.unwrap_or(-f64::MAX), r.max.unwrap_or(f64::MAX), NO_ENUM),
                Kind::Integer(n) => (n.min.unwrap_or(i32::MIN) as f64, n.max.unwrap_or(i32::MAX) as f64, NO_ENUM),
                Kind::Boolean(_) => (0.0, 1.0, NO_ENUM),
                Kind::Enumeration(e) => {
                    let t = desc.type_definitions.iter().position(|t| t.name == e.type_name);
                    let items = t.map(|t| &desc.type_definitions[t].items[..]).unwrap_or(&[]);
                    let lo = items.iter().map(|it| it.value).min().unwrap_or(i32::MIN);
                    let hi = items.iter().map(|it| it.value).max().unwrap_or(i32::MAX);
                    (lo as f64, hi as f64, t.map_or(NO_ENUM, |t| t.min(NO_ENUM as usize - 1) as u16))
                }
            };
            let info = VarInfo {
                index: i as u32,
                settable: set_mask(v),
                independent: v.causality == crate::description::Causality::Independent,
                lo,
                hi,
                enum_type,
            };
            let item = (v.value_reference, info);
            match v.base_type() {
                BaseType::Real => real.push(item),
                BaseType::Integer => integer.push(item),
                BaseType::Boolean => boolean.push(item),
            }
        }
        Lookup { real: Table::build(real), integer: Table::build(integer), boolean: Table::build(boolean) }
    }
}
