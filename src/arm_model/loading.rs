//! The loads against the strengths: what drives the fatigue of every muscle
//! group at the current inputs.

use super::parameters::{group_error, ArmParameters};
use crate::error::{Error, Result};
use crate::muscle::groups::{Group, N_DOFS, N_GROUPS};
use crate::posture::discomfort::stress_index;

/// Every group's load, strength and load ratio, by [`Group`] index.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loading {
    /// Γ ≥ 0 [N·m]: the magnitude of the moment that pulls on the group.
    pub loads: [f64; N_GROUPS],
    /// Γmax [N·m].
    pub strengths: [f64; N_GROUPS],
    /// Γ/Γmax.
    pub load_ratios: [f64; N_GROUPS],
    /// Eq. 11 over the groups: Σ (Γ/Γmax)².
    pub stress_index: f64,
    /// The groups with a load: bit `g` for group `g`.
    pub loaded: u16,
}

impl Default for Loading {
    fn default() -> Self {
        Loading { loads: [0.0; N_GROUPS], strengths: [1.0; N_GROUPS], load_ratios: [0.0; N_GROUPS], stress_index: 0.0, loaded: 0 }
    }
}

impl Loading {
    /// The loading of `moments` (about the five degrees of freedom, OpenSim's
    /// signs) against `strengths`. A moment or a ratio that is not finite (a
    /// load beyond what the model represents) is an error.
    pub fn new(moments: &[f64; N_DOFS], strengths: [f64; N_GROUPS]) -> Result<Loading> {
        let mut l = Loading { strengths, ..Loading::default() };
        for g in Group::ALL {
            let k = g as usize;
            let load = g.load(moments);
            let ratio = load / strengths[k];
            if !ratio.is_finite() {
                return Err(not_finite(g, load, ratio));
            }
            (l.loads[k], l.load_ratios[k]) = (load, ratio);
            l.loaded |= ((load > 0.0) as u16) << k;
        }
        l.stress_index = stress_index(&l.load_ratios);
        Ok(l)
    }

    /// Γmax of group `g`.
    #[inline]
    pub fn strength(&self, g: Group) -> f64 {
        self.strengths[g as usize]
    }

    /// Γ/Γmax of group `g`.
    #[inline]
    pub fn load_ratio(&self, g: Group) -> f64 {
        self.load_ratios[g as usize]
    }
}

#[cold]
fn not_finite(g: Group, load: f64, ratio: f64) -> Error {
    let (what, value) = if load.is_finite() { ("load ratio", ratio) } else { ("load", load) };
    Error::NotFinite { name: format!("the {} {what}", g.name()), value, cause: "the inputs overflow the model" }
}

/// Γmax of every group whose strength does not depend on the posture: every
/// group in fixed mode, all but the two flexion groups in posture mode
/// (their entries are then recomputed per posture,
/// [`posture_strengths`]).
pub fn fixed_strengths(params: &ArmParameters) -> Result<[f64; N_GROUPS]> {
    let mut s = [0.0; N_GROUPS];
    for g in Group::ALL {
        if params.posture_strength.is_some() && g.is_flexion() {
            continue;
        }
        let k = g as usize;
        let p = params.populations[k];
        let (mean, sd, z) = (p.mean, p.sd, params.strength_z[k]);
        if !(mean.is_finite() && mean > 0.0 && sd.is_finite() && sd >= 0.0) {
            return Err(group_error(g, "strength mean and SD", if mean > 0.0 { sd } else { mean }, "mean > 0, SD >= 0"));
        }
        let value = mean + z * sd;
        if !(value.is_finite() && value > 0.0) {
            return Err(group_error(g, "strength mean + z·SD", value, "a positive strength"));
        }
        s[k] = value;
    }
    Ok(s)
}

/// `fixed` with the two flexion groups' Γmax at posture (q1, q4) from the
/// posture regression, if the parameters have one.
#[inline]
pub fn posture_strengths(params: &ArmParameters, fixed: &[f64; N_GROUPS], q1: f64, q4: f64) -> Result<[f64; N_GROUPS]> {
    let Some(c) = &params.posture_strength else { return Ok(*fixed) };
    let mut s = *fixed;
    let a = c.angles.angles(q1, q4);
    let (shoulder, elbow) = (Group::ShoulderFlexion as usize, Group::ElbowFlexion as usize);
    s[shoulder] = c.shoulder.population(a)?.at(params.strength_z[shoulder])?;
    s[elbow] = c.elbow.population(a)?.at(params.strength_z[elbow])?;
    Ok(s)
}
