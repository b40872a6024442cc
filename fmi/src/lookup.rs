//! Value reference → variable metadata and the model's own handle of the
//! variable ([`crate::Model::Var`]), one table per base type, built once per
//! instance from the description: a dense `Vec` indexed by value reference when
//! the references are compact, a sorted `Vec` (binary search) otherwise. No
//! hashing, no strings, no allocation per call; the model is handed the
//! resolved handle and never looks the value reference up again. The
//! independent variable (the time, served by the wrapper) is kept apart, so
//! that a table entry always holds a handle: finding a variable's entry is one
//! bounds check and one test.

use crate::description::{BaseType, Causality, Kind, ModelDescription};
use crate::state_machine::set_mask;

/// What the wrapper needs to know about a variable on the hot path.
#[derive(Clone, Copy, Debug)]
pub(crate) struct VarInfo<V> {
    /// Inclusive bounds: `min`/`max`, else `±f64::MAX` (Real; so that one range
    /// test also refuses NaN and ±∞) or the i32 range (Integer).
    pub lo: f64,
    pub hi: f64,
    /// The model's handle.
    pub var: V,
    /// 0-based position in `ModelDescription::variables`.
    pub index: u32,
    /// Position of the enumeration type in `type_definitions`, or `NO_ENUM`.
    pub enum_type: u16,
    /// Bits of `state_machine::set_bit` in which the variable may be set.
    pub settable: u8,
}

pub(crate) const NO_ENUM: u16 = u16::MAX;

/// The variables of one base type: `dense`, indexed by value reference (holes
/// are `None`), when the references are compact, else `sparse`, sorted by it
/// (the other one is empty).
pub(crate) struct Table<V> {
    dense: Vec<Option<VarInfo<V>>>,
    sparse: Vec<(u32, VarInfo<V>)>,
}

impl<V: Copy> Table<V> {
    fn build(mut items: Vec<(u32, VarInfo<V>)>) -> Table<V> {
        let max = items.iter().map(|(vr, _)| *vr as usize).max();
        match max {
            Some(max) if max <= 4 * items.len() + 64 => {
                let mut dense = vec![None; max + 1];
                for (vr, info) in items {
                    dense[vr as usize] = Some(info);
                }
                Table { dense, sparse: Vec::new() }
            }
            _ => {
                items.sort_unstable_by_key(|(vr, _)| *vr);
                Table { dense: Vec::new(), sparse: items }
            }
        }
    }

    #[inline(always)]
    pub fn get(&self, vr: u32) -> Option<&VarInfo<V>> {
        match self.dense.get(vr as usize) {
            Some(entry) => entry.as_ref(),
            None => self.get_sparse(vr),
        }
    }

    /// The sorted table's lookup, and a value reference beyond the dense
    /// table's end. Cold: a model with compact references (the declarations
    /// number them so) never comes here for a known variable, and the dense
    /// lookup then falls through, with no jump, to its caller's next test.
    #[cold]
    #[inline(never)]
    fn get_sparse(&self, vr: u32) -> Option<&VarInfo<V>> {
        let s = &self.sparse;
        s.binary_search_by_key(&vr, |e| e.0).ok().map(|i| &s[i].1)
    }
}

/// The independent variable (Real; the wrapper answers it with the time).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Independent {
    pub value_reference: u32,
    /// 0-based position in `ModelDescription::variables`.
    pub index: u32,
}

pub(crate) struct Lookup<V> {
    pub real: Table<V>,
    pub integer: Table<V>,
    pub boolean: Table<V>,
    pub independent: Option<Independent>,
}

impl<V: Copy> Lookup<V> {
    /// The tables of `desc`, each variable resolved once by `resolve`
    /// ([`crate::Model::resolve`]). `Err` names a variable the model does not know.
    pub fn new(desc: &ModelDescription, resolve: impl Fn(BaseType, u32) -> Option<V>) -> Result<Lookup<V>, String> {
        let (mut real, mut integer, mut boolean) = (Vec::new(), Vec::new(), Vec::new());
        let mut independent = None;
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
            if v.causality == Causality::Independent {
                independent = Some(Independent { value_reference: v.value_reference, index: i as u32 });
                continue;
            }
            let Some(var) = resolve(v.base_type(), v.value_reference) else {
                return Err(format!(
                    "the model does not know its variable '{}' ({} value reference {})",
                    v.name,
                    v.base_type().as_str(),
                    v.value_reference
                ));
            };
            let info = VarInfo { lo, hi, var, index: i as u32, enum_type, settable: set_mask(v) };
            let item = (v.value_reference, info);
            match v.base_type() {
                BaseType::Real => real.push(item),
                BaseType::Integer => integer.push(item),
                BaseType::Boolean => boolean.push(item),
            }
        }
        Ok(Lookup {
            real: Table::build(real),
            integer: Table::build(integer),
            boolean: Table::build(boolean),
            independent,
        })
    }
}
