//! FMI 3.0: the same model, the same [`Instance`], another C interface.
//!
//! [`export_fmi3!`](crate::export_fmi3) defines every `fmi3*` function of the
//! standard for a [`Model`]; [`ModelDescription::to_xml_fmi3`] writes its
//! FMI 3.0 `modelDescription.xml`. One binary may carry both the `fmi2*` and
//! the `fmi3*` symbols (the names do not clash), so that the same library goes
//! into both FMUs. What the two standards share is written once: the
//! description, the value checks, the state machines' logic, the events, the
//! FMU state and its serialization, logging. What differs is here: the C
//! signatures and types (`fmi3Boolean` is a C `bool`, `fmi3GetInt64` reads
//! enumerations), the instantiate functions (`instantiationToken`, a
//! `resourcePath` that is a directory, `fmi3LogMessageCallback`), `fmi3DoStep`'s
//! output arguments, `fmi3UpdateDiscreteStates`, the state table
//! ([`crate::state_machine::fmi3`]) and the XML.
//!
//! # Value references
//!
//! FMI 2.0 numbers the variables of each base type on their own; FMI 3.0
//! wants one value reference per variable across all types. The FMI 3.0
//! value reference of a variable is its FMI 2.0 one plus an offset by type:
//!
//! | FMI 2.0 type                  | FMI 3.0 type          | FMI 3.0 value reference |
//! |-------------------------------|-----------------------|-------------------------|
//! | Real                          | Float64               | the same                |
//! | Integer                       | Int32                 | + [`INTEGER_OFFSET`]    |
//! | Enumeration                   | Enumeration (Int64)   | + [`INTEGER_OFFSET`]    |
//! | Boolean                       | Boolean               | + [`BOOLEAN_OFFSET`]    |
//!
//! FMI 2.0 value references must therefore stay below 1 000 000
//! ([`ModelDescription::validate`] checks it). FMI 3.0 also wants exactly one
//! independent variable and each event indicator declared as a variable; a
//! description that declares no independent variable gets `time` at
//! [`TIME`], and the event indicators are `eventIndicator[i]` (i = 1 … ni;
//! local, continuous Float64) at [`EVENT_INDICATORS`] + i − 1, answered by the
//! wrapper from [`Model::event_indicators`]. Names, units, start values and
//! ranges are those of the FMI 2.0 description.

mod exports;
pub mod ffi;
mod instance;
mod xml;

pub use instance::{DoStepResult, UpdateDiscreteStates};
pub use xml::event_indicator_name;

use crate::description::{BaseType, Causality, ModelDescription};
use crate::instance::Instance;
use crate::model::Model;
use crate::state_machine::Standard;
use crate::types::Status;

/// Added to an Integer or Enumeration value reference in FMI 3.0.
pub const INTEGER_OFFSET: u32 = 1_000_000;
/// Added to a Boolean value reference in FMI 3.0.
pub const BOOLEAN_OFFSET: u32 = 2_000_000;
/// FMI 3.0 value reference of `time` when the description declares no independent variable.
pub const TIME: u32 = 3_000_000;
/// FMI 3.0 value reference of the first event indicator variable.
pub const EVENT_INDICATORS: u32 = 3_000_001;

/// The value reference of a variable (its FMI 2.0 value reference `vr` and base type) in `standard`.
pub fn value_reference(standard: Standard, base_type: BaseType, vr: u32) -> u32 {
    match (standard, base_type) {
        (Standard::Fmi2, _) | (Standard::Fmi3, BaseType::Real) => vr,
        (Standard::Fmi3, BaseType::Integer) => vr.wrapping_add(INTEGER_OFFSET),
        (Standard::Fmi3, BaseType::Boolean) => vr.wrapping_add(BOOLEAN_OFFSET),
    }
}

/// The FMI 3.0 name of a base type (Integer: `Int32` or an Enumeration, both reached as integers).
pub fn type_name(base_type: BaseType) -> &'static str {
    match base_type {
        BaseType::Real => "Float64",
        BaseType::Integer => "Int32/Enumeration",
        BaseType::Boolean => "Boolean",
    }
}

/// Whether the FMI 3.0 description gets the wrapper's own `time` variable.
pub fn synthesizes_time(desc: &ModelDescription) -> bool {
    !desc.variables.iter().any(|v| v.causality == Causality::Independent)
}

impl<M: Model> Instance<M> {
    /// `fmi3GetFloat64` of a value reference the wrapper answers itself: its
    /// own `time`, or an event indicator. `None`: not one of them.
    pub(crate) fn fmi3_own_float64(&self, vr: u32) -> Option<Result<f64, Status>> {
        if self.standard != Standard::Fmi3 {
            return None;
        }
        if vr == TIME && synthesizes_time(self.desc) {
            return Some(Ok(self.w.time));
        }
        let ni = self.desc.number_of_event_indicators;
        let i = vr.checked_sub(EVENT_INDICATORS).map(|i| i as usize).filter(|&i| i < ni)?;
        let mut z = vec![0.0; ni];
        self.model.event_indicators(&mut z);
        Some(Ok(z[i]))
    }
}
