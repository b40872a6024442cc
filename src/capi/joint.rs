//! Joint-level functions: the exact fatigue/recovery step (Eq. 1–3), time to
//! exhaustion, the closed forms of Table 6 (Eq. 2, Eq. 5, holes), the stress
//! index (Eq. 11) and the discomfort (Eq. 12).

use std::ffi::c_int;

use super::{all_finite, guard, input, invalid, output, AfStatus, Failure};
use crate::posture::discomfort::{stress_index, DiscomfortParameters};
use crate::muscle::endurance;
use crate::error::{non_negative, positive};
use crate::muscle::fatigue::{self, Exertion, JointState, Rates, RecoveryMode};
use crate::muscle::schedule;

/// When recovery acts; one of the `AF_RECOVERY_` constants. (An `int`, not a C
/// enum, so that any value a caller passes can be checked and refused.)
pub type AfRecoveryMode = c_int;

/// The paper's rule (Sec. 5.1.2): fatigue by Eq. 2 while working, recovery by
/// Eq. 3 only while resting.
pub const AF_RECOVERY_PAPER: AfRecoveryMode = 0;
/// Fatigue and recovery at once: dx/dt = −k f x + R (1 − x).
pub const AF_RECOVERY_SIMULTANEOUS: AfRecoveryMode = 1;

pub(crate) fn recovery_mode(mode: AfRecoveryMode) -> Result<RecoveryMode, Failure> {
    match mode {
        AF_RECOVERY_PAPER => Ok(RecoveryMode::Paper),
        AF_RECOVERY_SIMULTANEOUS => Ok(RecoveryMode::Simultaneous),
        other => Err(invalid(format!(
            "invalid recovery mode = {other}: expected AF_RECOVERY_PAPER or AF_RECOVERY_SIMULTANEOUS"
        ))),
    }
}

/// The fatigue state of one joint.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfJointState {
    /// Capacity fraction x = Γcem/Γmax, in (0, 1]; 1 = rested.
    pub capacity: f64,
    /// Fatigue index U of Eq. 1 [s], ≥ 0.
    pub fatigue_index: f64,
}

impl AfJointState {
    pub(crate) fn checked(&self) -> Result<JointState, Failure> {
        if !(self.capacity > 0.0 && self.capacity <= 1.0) {
            return Err(invalid(format!("invalid capacity = {}: expected 0 < capacity <= 1", self.capacity)));
        }
        non_negative("fatigue index U", self.fatigue_index)?;
        Ok(JointState { capacity: self.capacity, fatigue_index: self.fatigue_index })
    }

    pub(crate) fn from_model(s: &JointState) -> Self {
        AfJointState { capacity: s.capacity, fatigue_index: s.fatigue_index }
    }
}

/// Advances one joint by `dt` seconds under a constant load, exactly (the
/// closed-form solution of Eq. 2 and Eq. 3 in x = Γcem/Γmax, and Eq. 1 for U).
/// `load` Γ ≥ 0 and `strength_max` Γmax > 0 in N·m; `resting` nonzero means
/// no fatigue (recovery by Eq. 3); rates k and R > 0 per second; `dt` ≥ 0 [s].
/// `in` and `out` may point to the same object.
///
/// # Safety
/// `in` and `out` are NULL or valid, aligned pointers.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn af_joint_step(
    r#in: *const AfJointState,
    load: f64,
    strength_max: f64,
    resting: c_int,
    fatigue_rate_per_s: f64,
    recovery_rate_per_s: f64,
    mode: AfRecoveryMode,
    dt: f64,
    out: *mut AfJointState,
) -> AfStatus {
    guard("af_joint_step", || {
        let state = input(r#in, "in")?.checked()?;
        let out = output(out, "out")?;
        let exertion = Exertion::new(load, strength_max, resting != 0)?;
        let rates = Rates::new(fatigue_rate_per_s, recovery_rate_per_s)?;
        let mode = recovery_mode(mode)?;
        non_negative("time step dt", dt)?;
        let s = fatigue::step(&state, &rates, mode, &exertion, dt);
        out.write(AfJointState { capacity: s.capacity, fatigue_index: s.fatigue_index });
        Ok(())
    })
}

/// Time [s] from `state` until Γcem falls to the load Γ under constant
/// working conditions (Eq. 2, or Eq. 2 with Eq. 3 in simultaneous mode):
/// 0 when already exhausted, `INFINITY` when it never happens (zero load, or
/// recovery balancing the load). Units as in `af_joint_step`.
///
/// # Safety
/// `state` and `out` are NULL or valid, aligned pointers.
#[no_mangle]
pub unsafe extern "C" fn af_time_to_exhaustion(
    state: *const AfJointState,
    load: f64,
    strength_max: f64,
    fatigue_rate_per_s: f64,
    recovery_rate_per_s: f64,
    mode: AfRecoveryMode,
    out: *mut f64,
) -> AfStatus {
    guard("af_time_to_exhaustion", || {
        let state = input(state, "state")?.checked()?;
        let out = output(out, "out")?;
        let exertion = Exertion::new(load, strength_max, false)?;
        let rates = Rates::new(fatigue_rate_per_s, recovery_rate_per_s)?;
        let t = fatigue::time_to_exhaustion(&state, &rates, recovery_mode(mode)?, &exertion);
        out.write(t.unwrap_or(f64::INFINITY));
        Ok(())
    })
}

/// Endurance time [s] of a rested joint under a constant load ratio
/// f = Γ/Γmax ≥ 0 (Eq. 2 integrated, Table 6): t = −ln f / (k f); 0 for f ≥ 1,
/// `INFINITY` for f = 0. `fatigue_rate_per_s` k > 0 [1/s].
///
/// # Safety
/// `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_endurance_time(load_ratio: f64, fatigue_rate_per_s: f64, out: *mut f64) -> AfStatus {
    guard("af_endurance_time", || {
        let out = output(out, "out")?;
        non_negative("load ratio", load_ratio)?;
        positive("fatigue rate k", fatigue_rate_per_s)?;
        out.write(endurance::endurance_time(load_ratio, fatigue_rate_per_s));
        Ok(())
    })
}

/// Rest time [s] for a joint to recover from capacity fraction `capacity`
/// (Γcem/Γmax in [0, 1]) to `p`·Γmax, 0 < p < 1: Eq. 5 with its missing `ln`,
/// t = −(1/R) ln((1 − p)/(1 − x)); 0 when already there.
/// `recovery_rate_per_s` R > 0 [1/s].
///
/// # Safety
/// `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_recovery_time(capacity: f64, p: f64, recovery_rate_per_s: f64, out: *mut f64) -> AfStatus {
    guard("af_recovery_time", || {
        let out = output(out, "out")?;
        if !(0.0..=1.0).contains(&capacity) {
            return Err(invalid(format!("invalid capacity = {capacity}: expected 0 <= capacity <= 1")));
        }
        if !(p > 0.0 && p < 1.0) {
            return Err(invalid(format!("invalid recovery level p = {p}: expected 0 < p < 1")));
        }
        positive("recovery rate R", recovery_rate_per_s)?;
        out.write(endurance::recovery_time(capacity, p, recovery_rate_per_s));
        Ok(())
    })
}

/// Holes drilled in continuous work (Table 6): floor(endurance / hole_time),
/// `UINT64_MAX` for an infinite endurance. `endurance` ≥ 0 [s] (may be
/// `INFINITY`), `hole_time` > 0 [s] (the paper: 30 s).
///
/// # Safety
/// `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_holes(endurance: f64, hole_time: f64, out: *mut u64) -> AfStatus {
    guard("af_holes", || {
        let out = output(out, "out")?;
        if endurance.is_nan() || endurance < 0.0 {
            return Err(invalid(format!("invalid endurance = {endurance}: expected a number >= 0")));
        }
        positive("hole time", hole_time)?;
        out.write(endurance::holes(endurance, hole_time)?);
        Ok(())
    })
}

/// Longest finite `horizon_s` accepted by `af_shortest_rest` [s] (about 116 days).
pub const AF_MAX_HORIZON: f64 = 1.0e7;

/// The shortest rest [s] after each work phase of `work_s` seconds (> 0) for
/// which a rested joint under load ratio f = `load_ratio` (Γ/Γmax, ≥ 0) never
/// falls to its load (Sec. 5.1.2): over the ⌈horizon/(work + rest)⌉ cycles
/// that start within `horizon_s` seconds (0 < horizon ≤ `AF_MAX_HORIZON`), or
/// in the long run when `horizon_s` is `INFINITY`. In the paper's mode the long
/// run has the closed form −ln((E − f)/(E (1 − f)))/R with E = e^{−k f w};
/// otherwise bisection on the exact cycle map, to 1e-9 s. 0 when no rest is
/// needed, `INFINITY` when one work phase alone exhausts the joint (no rest
/// helps). Rates k and R > 0 per second.
///
/// # Safety
/// `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_shortest_rest(
    work_s: f64,
    load_ratio: f64,
    fatigue_rate_per_s: f64,
    recovery_rate_per_s: f64,
    mode: AfRecoveryMode,
    horizon_s: f64,
    out: *mut f64,
) -> AfStatus {
    guard("af_shortest_rest", || {
        let out = output(out, "out")?;
        positive("work time", work_s)?;
        non_negative("load ratio", load_ratio)?;
        let rates = Rates::new(fatigue_rate_per_s, recovery_rate_per_s)?;
        let mode = recovery_mode(mode)?;
        let horizon = if horizon_s == f64::INFINITY {
            None
        } else if horizon_s > 0.0 && horizon_s <= AF_MAX_HORIZON {
            Some(horizon_s)
        } else {
            return Err(invalid(format!(
                "invalid horizon = {horizon_s}: expected 0 < horizon <= {AF_MAX_HORIZON} s or INFINITY"
            )));
        };
        // With the arguments checked, the one error left is a work phase that
        // alone exhausts the joint: no rest helps.
        out.write(schedule::shortest_rest(work_s, load_ratio, rates, mode, horizon).unwrap_or(f64::INFINITY));
        Ok(())
    })
}

/// Stress index of Eq. 11: Σ fᵢ² over `n` load ratios fᵢ = Γᵢ/Γmax,ᵢ (each
/// finite, ≥ 0). `load_ratios` may be NULL when `n` is 0 (the index is then 0).
///
/// # Safety
/// `load_ratios` is NULL or points to `n` valid `double`; `out` is NULL or a
/// valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_stress_index(load_ratios: *const f64, n: usize, out: *mut f64) -> AfStatus {
    guard("af_stress_index", || {
        let out = output(out, "out")?;
        let ratios = if n == 0 {
            &[][..]
        } else {
            input(load_ratios, "load_ratios")?;
            std::slice::from_raw_parts(load_ratios, n)
        };
        all_finite("load ratio", ratios)?;
        if let Some(f) = ratios.iter().find(|f| **f < 0.0) {
            return Err(invalid(format!("invalid load ratio = {f}: expected >= 0")));
        }
        out.write(stress_index(ratios));
        Ok(())
    })
}

/// VSR discomfort of Eq. 12–15 per joint and in total (dimensionless).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfDiscomfort {
    /// Shoulder flexion term.
    pub shoulder: f64,
    /// Elbow flexion term.
    pub elbow: f64,
    /// Their sum.
    pub total: f64,
}

/// Discomfort of Eq. 12 (with Eq. 13–15) at shoulder flexion and elbow flexion
/// angles [rad, flexion positive: −q1 and −q4 of the chain], with the default
/// parameters (assumptions, docs/model.md): shoulder −60°…180°, neutral 0°;
/// elbow 0°…150°, neutral 70°; γ = 1; G = 10⁶; the penalty that vanishes
/// inside the range.
///
/// # Safety
/// `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_discomfort(shoulder_flexion: f64, elbow_flexion: f64, out: *mut AfDiscomfort) -> AfStatus {
    guard("af_discomfort", || {
        let out = output(out, "out")?;
        all_finite("flexion angle", &[shoulder_flexion, elbow_flexion])?;
        let d = DiscomfortParameters::default().evaluate(shoulder_flexion, elbow_flexion);
        out.write(AfDiscomfort { shoulder: d.shoulder, elbow: d.elbow, total: d.total });
        Ok(())
    })
}
