//! The exact step maps of every muscle group's last step working and last
//! step resting, kept for its next step of the same size under the same load
//! ratio: an importer's fixed communication step at a constant posture then
//! evaluates no exponential, and while resting none either (the rest law does
//! not depend on the load).
//!
//! Each phase also remembers the step size and the loading its maps were
//! last checked against ([`StepCache::maps`]): a step under the same ones
//! uses them without checking each group again.

use super::set_bits;
use crate::muscle::fatigue::{Exertion, Rates, RecoveryMode, StepMap};
use crate::muscle::groups::N_GROUPS;

/// The maps of one phase, and what they were last checked against: every
/// group in `checked` has its map for a step of `dt` under the loading
/// numbered `loading` (0 while resting, whose maps depend on no load). Each
/// group's map holds its own step size and effective load ratio
/// ([`StepMap::dt`], [`StepMap::f`]): zero at first, which no step has.
#[derive(Debug, Clone, Copy)]
struct Phase {
    dt: f64,
    loading: u64,
    checked: u16,
    groups: [StepMap; N_GROUPS],
}

/// The maps of every group, working (`[0]`) and resting (`[1]`). The rates
/// and the recovery mode are the model's, fixed for its life.
#[derive(Debug, Clone, Copy)]
pub(super) struct StepCache([Phase; 2]);

impl Default for StepCache {
    fn default() -> Self {
        StepCache([Phase { dt: f64::NAN, loading: 0, checked: 0, groups: [StepMap::IDENTITY; N_GROUPS] }; 2])
    }
}

/// What a group's map depends on beyond the step size and the phase: the
/// load ratios, the rates and the recovery mode.
#[derive(Debug, Clone, Copy)]
pub(super) struct MapInputs<'a> {
    pub load_ratios: &'a [f64; N_GROUPS],
    pub rates: &'a [Rates; N_GROUPS],
    pub mode: RecoveryMode,
}

/// The maps of one step, by group (only those of the groups asked for are
/// the step's).
pub(super) struct StepMaps<'a>(&'a [StepMap; N_GROUPS]);

impl StepMaps<'_> {
    #[inline(always)]
    pub fn get(&self, g: usize) -> &StepMap {
        &self.0[g]
    }
}

impl StepCache {
    /// The maps of the groups in `moving` for a step of `dt`, `resting` or
    /// not, under the loading numbered `loading` whose ratios (and the
    /// model's rates and mode) `inputs` gives: the kept ones if the phase was
    /// last checked against the same step size and loading for them all, else
    /// each group's kept map if it fits and a new one if not.
    #[inline(always)]
    pub fn maps<'m>(
        &mut self,
        dt: f64,
        resting: bool,
        loading: u64,
        moving: u16,
        inputs: impl FnOnce() -> MapInputs<'m>,
    ) -> StepMaps<'_> {
        let loading = if resting { 0 } else { loading };
        let phase = &mut self.0[resting as usize];
        if !(phase.dt == dt && phase.loading == loading && moving & !phase.checked == 0) {
            phase.check(dt, resting, loading, moving, &inputs());
        }
        StepMaps(&phase.groups)
    }
}

impl Phase {
    /// Brings the maps of the groups in `moving` to a step of `dt`, `resting`
    /// or not, under the loading numbered `loading` and `inputs`, reusing
    /// each group's if its step size and load ratio are the same.
    #[cold]
    #[inline(never)]
    fn check(&mut self, dt: f64, resting: bool, loading: u64, moving: u16, inputs: &MapInputs) {
        if !(self.dt == dt && self.loading == loading) {
            (self.dt, self.loading, self.checked) = (dt, loading, 0);
        }
        for g in set_bits(moving) {
            let exertion = Exertion { load_ratio: inputs.load_ratios[g], resting };
            let f = exertion.effective_ratio();
            let kept = &mut self.groups[g];
            if !(kept.dt() == dt && kept.f() == f) {
                *kept = StepMap::new(&inputs.rates[g], inputs.mode, &exertion, dt);
            }
        }
        self.checked |= moving;
    }
}
