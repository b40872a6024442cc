//! What [`ArmModel`](super::ArmModel) computed from its inputs: the arm's
//! torques and the loading, each kept until an input it depends on changes
//! ([`Input::affects`](super::Input::affects)), and the trigonometry of the
//! posture the torques belong to, so that a new posture costs a `sin_cos`
//! only for the joints that moved.

use super::inputs::Parts;
use super::loading::Loading;
use crate::arm::kinematics::{JointTrig, N_JOINTS};

#[derive(Debug, Clone)]
pub(super) struct Computed {
    /// The parts that no longer belong to the inputs.
    stale: Parts,
    /// The trigonometry of the posture of `torques` (of an earlier posture
    /// while they are stale).
    trig: JointTrig,
    torques: [f64; N_JOINTS],
    loading: Loading,
}

impl Computed {
    /// Nothing computed yet; `q` is a posture to start the trigonometry from.
    pub fn stale(q: &[f64; N_JOINTS]) -> Computed {
        Computed {
            stale: Parts { torques: true, drivers: true },
            trig: JointTrig::new(q),
            torques: [0.0; N_JOINTS],
            loading: Loading::default(),
        }
    }

    /// Forgets the parts set in `parts`.
    #[inline]
    pub fn mark_stale(&mut self, parts: Parts) {
        self.stale.torques |= parts.torques;
        self.stale.drivers |= parts.drivers;
    }

    /// The torques, if they are the inputs'.
    #[inline]
    pub fn torques(&self) -> Option<&[f64; N_JOINTS]> {
        (!self.stale.torques).then_some(&self.torques)
    }

    /// The loading, if it is the inputs'.
    #[inline]
    pub fn loading(&self) -> Option<&Loading> {
        (!self.stale.drivers).then_some(&self.loading)
    }

    /// The torques last computed, whether or not they are the inputs'.
    #[inline]
    pub fn kept_torques(&self) -> &[f64; N_JOINTS] {
        &self.torques
    }

    /// The trigonometry of posture `q`, from the one kept.
    #[inline]
    pub fn trig_at(&self, q: &[f64; N_JOINTS]) -> JointTrig {
        let mut trig = self.trig;
        trig.update(q);
        trig
    }

    /// The kept trigonometry, brought to posture `q`, to compute the torques
    /// of `q` with ([`Computed::keep_torques`]).
    #[inline]
    pub fn trig_mut(&mut self, q: &[f64; N_JOINTS]) -> &JointTrig {
        self.trig.update(q);
        &self.trig
    }

    /// Keeps the torques of the posture of the trigonometry.
    pub fn keep_torques(&mut self, torques: [f64; N_JOINTS]) {
        (self.torques, self.stale.torques) = (torques, false);
    }

    pub fn keep_loading(&mut self, loading: Loading) {
        (self.loading, self.stale.drivers) = (loading, false);
    }
}
