//! The exact step maps of every muscle group's last step working and last
//! step resting, kept for its next step of the same size under the same load
//! ratio: an importer's fixed communication step at a constant posture then
//! evaluates no exponential, and while resting none either (the rest law does
//! not depend on the load).

use crate::muscle::fatigue::{Exertion, Rates, RecoveryMode, StepMap};
use crate::muscle::groups::N_GROUPS;

/// One group's map of one phase, for a step of `dt` under the effective load
/// ratio `f` ([`Exertion::effective_ratio`], 0 while resting).
#[derive(Debug, Clone, Copy)]
struct GroupMap {
    /// NaN until the first step: no step size equals it.
    dt: f64,
    f: f64,
    map: StepMap,
}

/// The maps of every group, working (`[0]`) and resting (`[1]`). The rates
/// and the recovery mode are the model's, fixed for its life.
#[derive(Debug, Clone, Copy)]
pub(super) struct StepCache([[GroupMap; N_GROUPS]; 2]);

impl Default for StepCache {
    fn default() -> Self {
        StepCache([[GroupMap { dt: f64::NAN, f: 0.0, map: StepMap::IDENTITY }; N_GROUPS]; 2])
    }
}

impl StepCache {
    /// Group `g`'s map of a step of `dt` under `load_ratio`, `resting` or
    /// not: the kept one if it fits, else a new one, kept.
    #[inline(always)]
    pub fn map(&mut self, g: usize, rates: &Rates, mode: RecoveryMode, load_ratio: f64, resting: bool, dt: f64) -> &StepMap {
        let exertion = Exertion { load_ratio, resting };
        let f = exertion.effective_ratio();
        let kept = &mut self.0[resting as usize][g];
        if !(kept.dt == dt && kept.f == f) {
            kept.refill(rates, mode, &exertion, dt);
        }
        &kept.map
    }
}

impl GroupMap {
    #[cold]
    #[inline(never)]
    fn refill(&mut self, rates: &Rates, mode: RecoveryMode, exertion: &Exertion, dt: f64) {
        *self = GroupMap { dt, f: exertion.effective_ratio(), map: StepMap::new(rates, mode, exertion, dt) };
    }
}
