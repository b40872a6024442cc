//! The exact step maps of the last step working and the last step resting,
//! kept for the next step of the same size under the same load ratios: an
//! importer's fixed communication step at a constant posture then evaluates
//! no exponential, and while resting none either (the rest law does not
//! depend on the load).

use crate::muscle::fatigue::{Exertion, Rates, RecoveryMode, StepMap};

/// Both joints' maps of one phase, for a step of `dt` under `ratios`.
#[derive(Debug, Clone, Copy)]
struct PhaseMaps {
    /// NaN until the first step: no step size equals it.
    dt: f64,
    /// The effective load ratios ([`Exertion::effective_ratio`], 0 while resting).
    ratios: [f64; 2],
    maps: [StepMap; 2],
}

/// The maps of the last step working (`[0]`) and resting (`[1]`). The rates
/// and the recovery mode are the model's, fixed for its life.
#[derive(Debug, Clone, Copy)]
pub(super) struct StepCache([PhaseMaps; 2]);

impl Default for StepCache {
    fn default() -> Self {
        StepCache([PhaseMaps { dt: f64::NAN, ratios: [0.0; 2], maps: [StepMap::IDENTITY; 2] }; 2])
    }
}

impl StepCache {
    /// The maps of a step of `dt` under `ratios`, `resting` or not: the kept
    /// ones if they fit, else new ones, kept.
    #[inline(always)]
    pub fn maps(
        &mut self,
        rates: &[Rates; 2],
        mode: RecoveryMode,
        ratios: [f64; 2],
        resting: bool,
        dt: f64,
    ) -> &[StepMap; 2] {
        // resting, the effective load ratios are 0 whatever the load
        let effective = if resting { [0.0; 2] } else { ratios };
        let phase = &mut self.0[resting as usize];
        if !(phase.dt == dt && phase.ratios == effective) {
            phase.refill(rates, mode, ratios, resting, dt);
        }
        &phase.maps
    }
}

impl PhaseMaps {
    /// The maps of a step of `dt` under `ratios`, in place.
    #[cold]
    #[inline(never)]
    fn refill(&mut self, rates: &[Rates; 2], mode: RecoveryMode, ratios: [f64; 2], resting: bool, dt: f64) {
        self.dt = dt;
        for j in 0..2 {
            let exertion = Exertion { load_ratio: ratios[j], resting };
            self.ratios[j] = exertion.effective_ratio();
            self.maps[j] = StepMap::new(&rates[j], mode, &exertion, dt);
        }
    }
}
