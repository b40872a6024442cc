//! Value reference → variable metadata, one table per base type, built once per
//! instance from the description: a dense `Vec` indexed by value reference when
//! the references are compact, a sorted `Vec` (binary search) otherwise. No
//! hashing, no strings, no allocation per call.

use crate::description::{BaseType, Kind, ModelDescription};
use crate::state_machine::set_mask;

/// What the wrapper needs to know about a variable on the hot path.
#[derive(Clone, Copy, Debug)]
pub(crate) struct VarInfo {
    /// 0-based position in `ModelDescription::variables`.
    pub index: u32,
    /// Bits of `state_machine::set_bit` in which the variable may be set.
    pub settable: u8,
    /// The independent variable (time): served by the wrapper, never set.
    pub independent: bool,
    /// Inclusive bounds (`min`/`max`, ±∞ or the i32 range if absent).
    pub lo: f64,
    pub hi: f64,
    /// Position of the enumeration type in `type_definitions`, or `u32::MAX`.
    pub enum_type: u32,
}

const NONE: u32 = u32::MAX;

enum Slots {
    Dense(Vec<u32>),
    Sparse(Vec<(u32, u32)>),
}

pub(crate) struct Table {
    slots: Slots,
    entries: Vec<VarInfo>,
}

impl Table {
    fn build(items: Vec<(u32, VarInfo)>) -> Table {
        let max = items.iter().map(|(vr, _)| *vr as usize).max();
        let entries: Vec<VarInfo> = items.iter().map(|(_, info)| *info).collect();
        let slots = match max {
            Some(max) if max <= 4 * items.len() + 64 => {
                let mut dense = vec![NONE; max + 1];
                for (slot, (vr, _)) in items.iter().enumerate() {
                    dense[*vr as usize] = slot as u32;
                }
                Slots::Dense(dense)
            }
            _ => {
                let mut sparse: Vec<(u32, u32)> =
                    items.iter().enumerate().map(|(slot, (vr, _))| (*vr, slot as u32)).collect();
                sparse.sort_unstable();
                Slots::Sparse(sparse)
            }
        };
        Table { slots, entries }
    }

    #[inline]
    pub fn get(&self, vr: u32) -> Option<&VarInfo> {
        let slot = match &self.slots {
            Slots::Dense(d) => *d.get(vr as usize)?,
            Slots::Sparse(s) => s[s.binary_search_by_key(&vr, |e| e.0).ok()?].1,
        };
        self.entries.get(slot as usize)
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
                Kind::Real(r) => (r.min.unwrap_or(f64::NEG_INFINITY), r.max.unwrap_or(f64::INFINITY), NONE),
                Kind::Integer(n) => (
                    n.min.unwrap_or(i32::MIN) as f64,
                    n.max.unwrap_or(i32::MAX) as f64,
                    NONE,
                ),
                Kind::Boolean(_) => (0.0, 1.0, NONE),
                Kind::Enumeration(e) => {
                    let t = desc.type_definitions.iter().position(|t| t.name == e.type_name);
                    let items = t.map(|t| &desc.type_definitions[t].items[..]).unwrap_or(&[]);
                    let lo = items.iter().map(|it| it.value).min().unwrap_or(i32::MIN);
                    let hi = items.iter().map(|it| it.value).max().unwrap_or(i32::MAX);
                    (lo as f64, hi as f64, t.map_or(NONE, |t| t as u32))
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
