//! Model Exchange: the FMU's continuous states and event indicators.
//!
//! The states are Γcem and U of the shoulder and the elbow, in the order of
//! [`CONTINUOUS_STATES`] (the order of the `der(...)` variables in the
//! description). The model keeps the capacity x = Γcem/Γmax, as co-simulation
//! does: `fmi2GetContinuousStates` gives x·Γmax (the `strength` outputs),
//! `fmi2SetContinuousStates` stores x = Γcem/Γmax for the Γmax of the current
//! inputs, and the derivatives are the `der(...)` outputs (Eq. 1–3, from
//! [`crate::arm_model::JointView`]). Γmax depends only on q1 and q4, which are
//! discrete inputs (set in event mode only), so it is constant between events;
//! a posture change in event mode rescales Γcem with Γmax, which the wrapper
//! reports as `valuesOfContinuousStatesChanged` (docs/fmu.md).
//!
//! Event indicators: Γcem − Γ per joint (exhaustion is a state event). With
//! `stop_at_exhaustion` the event update asks the importer to end the
//! simulation when a working, loaded joint has reached its load.

use super::variables::JOINTS;
use super::ArmFmu;
use crate::arm_model::{ELBOW, SHOULDER};

/// What a continuous state is of its joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateKind {
    /// Γcem [N·m].
    Strength,
    /// U of Eq. 1 [s].
    FatigueIndex,
}

/// The continuous states, in the order of the state vector.
pub const CONTINUOUS_STATES: [(usize, StateKind); 4] = [
    (SHOULDER, StateKind::Strength),
    (SHOULDER, StateKind::FatigueIndex),
    (ELBOW, StateKind::Strength),
    (ELBOW, StateKind::FatigueIndex),
];

/// A joint counts as exhausted at an event when Γcem ≤ Γ·(1 + this): the
/// integrator locates the zero of Γcem − Γ only to its own tolerance.
pub const EVENT_TOLERANCE: f64 = 1e-9;

#[cold]
fn out_of_domain(joint: &str, what: &str, value: f64, expected: &str) -> String {
    format!("{joint}.{what} = {value} must be {expected}")
}

impl ArmFmu {
    /// `fmi2SetContinuousStates`: Γcem > 0 and U ≥ 0 for both joints, else
    /// nothing is changed. Γcem above Γmax (an integrator's overshoot near full
    /// recovery) is taken as Γmax, as co-simulation caps x at 1.
    pub(super) fn take_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        let mut state = self.model.state();
        for (&(j, what), &value) in CONTINUOUS_STATES.iter().zip(x) {
            if what == StateKind::FatigueIndex {
                if value < 0.0 {
                    return Err(out_of_domain(JOINTS[j], "U", value, ">= 0"));
                }
                state[j].fatigue_index = value;
            } else {
                if value <= 0.0 {
                    return Err(out_of_domain(JOINTS[j], "strength", value, "> 0"));
                }
                let strength_max = self.model.with_joint(j, |o| o.strength_max()).map_err(|e| e.to_string())?;
                state[j].capacity = (value / strength_max).min(1.0);
            }
        }
        self.model.set_state(state).map_err(|e| e.to_string())
    }

    /// `fmi2GetEventIndicators`: Γcem − Γ of shoulder and elbow.
    pub(super) fn exhaustion_margins(&self, z: &mut [f64]) {
        for (j, z) in z.iter_mut().enumerate().take(2) {
            *z = self.model.with_joint(j, |o| o.strength() - o.load()).unwrap_or(f64::NAN);
        }
    }

    /// The event update: with `stop_at_exhaustion`, the reason to end the
    /// simulation if a working, loaded joint has reached its load.
    pub(super) fn exhaustion_stop(&self, time: f64) -> Option<String> {
        if !self.settings.stop_at_exhaustion || self.model.inputs().resting {
            return None;
        }
        [SHOULDER, ELBOW].into_iter().find_map(|j| {
            let (strength, load) = self.model.with_joint(j, |o| (o.strength(), o.load())).ok()?;
            (load > 0.0 && strength - load <= EVENT_TOLERANCE * load).then(|| {
                format!(
                    "the {} is exhausted at t = {time} s (strength {strength} N.m, load {load} N.m): stop_at_exhaustion",
                    JOINTS[j]
                )
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2::Model;

    #[test]
    fn the_state_vector_is_in_description_order() {
        let d = ArmFmu::description();
        let names: Vec<&str> = d.states().iter().map(|&(s, _)| d.variables[s].name.as_str()).collect();
        let expected: Vec<String> = CONTINUOUS_STATES
            .iter()
            .map(|&(j, x)| format!("{}.{}", JOINTS[j], if x == StateKind::FatigueIndex { "U" } else { "strength" }))
            .collect();
        assert_eq!(names, expected);
    }
}
