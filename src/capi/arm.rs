//! The whole arm behind an opaque handle: inverse dynamics (Sec. 4.4), hand
//! position (Eq. 6), strengths (Sec. 4.5) and the fatigue of shoulder and
//! elbow stepped exactly (Eq. 1–3).

use std::ffi::c_int;

use super::joint::{recovery_mode, AfRecoveryMode, AF_RECOVERY_PAPER, AF_RECOVERY_SIMULTANEOUS};
use super::{all_finite, guard, input, input_array, invalid, null, output, AfStatus, Failure};
use crate::arm_model::{ArmInputs, ArmModel, ArmParameters, JointOutputs, StepOutcome, ELBOW, SHOULDER};
use crate::dynamics::ExternalLoads;
use crate::fatigue::{Rates, RecoveryMode};
use crate::error::{non_negative, positive};
use crate::strength::{Population, StrengthCoefficients, StrengthModel, TABLE5_ELBOW, TABLE5_SHOULDER};
use crate::units::to_per_minute;

/// Where strengths come from; one of the `AF_STRENGTH_` constants (an `int`, so
/// that any value can be checked).
pub type AfStrengthMode = c_int;

/// Γmax = mean + z·SD with the mean and SD of `AfArmParameters`, whatever the posture.
pub const AF_STRENGTH_FIXED: AfStrengthMode = 0;
/// Γmax from the posture regressions with the default coefficients (an
/// assumption: the Stobbe/Chaffin form scaled to Table 5 at α_E = α_S = 90°,
/// docs/model.md); the mean and SD fields of `AfArmParameters` are checked
/// but not used.
pub const AF_STRENGTH_POSTURE: AfStrengthMode = 1;

/// Everything fixed for an arm. `af_arm_parameters_default` fills in the
/// paper's values; change fields from there.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfArmParameters {
    /// Body mass M [kg], in (0, 500] (paper: 70).
    pub body_mass: f64,
    /// Body height H [m], in (0, 3] (paper: 1.70).
    pub body_height: f64,
    /// Gravity g [m/s²], > 0 (paper: 9.81).
    pub gravity: f64,
    /// Tool's centre of mass beyond the wrist on the forearm axis [m], ≥ 0 (0.02).
    pub tool_offset: f64,
    /// Fatigue rate k [1/min], > 0 (Table 1: 1).
    pub fatigue_rate_per_min: f64,
    /// Recovery rate R [1/min], > 0 (Table 1: 2.4).
    pub recovery_rate_per_min: f64,
    /// Population position z, |z| ≤ 4: Γmax = mean + z·SD (0 = the mean worker).
    pub strength_z: f64,
    /// `AF_STRENGTH_FIXED` (default) or `AF_STRENGTH_POSTURE`.
    pub strength_mode: AfStrengthMode,
    /// Shoulder flexion strength mean [N·m] (Table 5: 75.620), fixed mode.
    pub shoulder_mean: f64,
    /// Shoulder flexion strength SD [N·m] (Table 5: 17.476), fixed mode.
    pub shoulder_sd: f64,
    /// Elbow flexion strength mean [N·m] (Table 5: 75.141), fixed mode.
    pub elbow_mean: f64,
    /// Elbow flexion strength SD [N·m] (Table 5: 18.470), fixed mode.
    pub elbow_sd: f64,
    /// `AF_RECOVERY_PAPER` (default) or `AF_RECOVERY_SIMULTANEOUS`.
    pub recovery_mode: AfRecoveryMode,
    /// Endurance reported when the load is never reached [s], > 0 (86400).
    pub endurance_cap: f64,
}

impl AfArmParameters {
    fn from_model(p: &ArmParameters) -> Self {
        let (shoulder, elbow) = match p.strength {
            StrengthModel::Fixed { shoulder, elbow } => (shoulder, elbow),
            StrengthModel::Posture(_) => (TABLE5_SHOULDER, TABLE5_ELBOW),
        };
        AfArmParameters {
            body_mass: p.body_mass,
            body_height: p.body_height,
            gravity: p.gravity,
            tool_offset: p.tool_offset,
            fatigue_rate_per_min: to_per_minute(p.rates.fatigue),
            recovery_rate_per_min: to_per_minute(p.rates.recovery),
            strength_z: p.strength_z,
            strength_mode: AF_STRENGTH_FIXED,
            shoulder_mean: shoulder.mean,
            shoulder_sd: shoulder.sd,
            elbow_mean: elbow.mean,
            elbow_sd: elbow.sd,
            recovery_mode: match p.recovery_mode {
                RecoveryMode::Paper => AF_RECOVERY_PAPER,
                RecoveryMode::Simultaneous => AF_RECOVERY_SIMULTANEOUS,
            },
            endurance_cap: p.endurance_cap,
        }
    }

    fn to_model(self) -> Result<ArmParameters, Failure> {
        // Checked in both modes, so that no NaN passes unnoticed.
        positive("shoulder strength mean", self.shoulder_mean)?;
        non_negative("shoulder strength SD", self.shoulder_sd)?;
        positive("elbow strength mean", self.elbow_mean)?;
        non_negative("elbow strength SD", self.elbow_sd)?;
        let strength = match self.strength_mode {
            AF_STRENGTH_FIXED => StrengthModel::Fixed {
                shoulder: Population { mean: self.shoulder_mean, sd: self.shoulder_sd },
                elbow: Population { mean: self.elbow_mean, sd: self.elbow_sd },
            },
            AF_STRENGTH_POSTURE => StrengthModel::Posture(StrengthCoefficients::stobbe_scaled_to_table5()),
            other => return Err(invalid(format!("invalid strength mode = {other}: expected AF_STRENGTH_FIXED or AF_STRENGTH_POSTURE"))),
        };
        Ok(ArmParameters {
            body_mass: self.body_mass,
            body_height: self.body_height,
            gravity: self.gravity,
            tool_offset: self.tool_offset,
            rates: Rates::per_minute(self.fatigue_rate_per_min, self.recovery_rate_per_min)?,
            strength,
            strength_z: self.strength_z,
            recovery_mode: recovery_mode(self.recovery_mode)?,
            endurance_cap: self.endurance_cap,
            ..ArmParameters::default()
        })
    }
}

/// An arm: its parameters, current inputs and the fatigue state of shoulder
/// and elbow. Opaque; created by `af_arm_new`, owned by the caller, released
/// by `af_arm_free`. Not for use from two threads at once.
pub struct AfArm(ArmModel);

/// Loads on the hand for `af_arm_joint_torques`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfLoads {
    /// Tool mass [kg], ≥ 0: a point mass `tool_offset` beyond the wrist.
    pub tool_mass: f64,
    /// Thrust along the forearm axis, pushing the hand toward the elbow [N].
    pub thrust: f64,
    /// Any further force on the hand, base frame (x forward, z up) [N].
    pub hand_force: [f64; 3],
}

/// What the arm does now; held constant over each `af_arm_step`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfArmInputs {
    /// Joint variables [rad] (modified DH; 0 = arm hanging, flexion is
    /// negative q1 (shoulder) and q4 (elbow)).
    pub q: [f64; 5],
    /// Joint velocities [rad/s].
    pub qd: [f64; 5],
    /// Joint accelerations [rad/s²].
    pub qdd: [f64; 5],
    /// Tool mass held in the hand [kg], ≥ 0.
    pub load_mass: f64,
    /// Thrust along the forearm axis, pushing the hand toward the elbow [N].
    pub thrust: f64,
    /// Extra force on the hand, base frame [N].
    pub hand_force: [f64; 3],
    /// Nonzero: the arm rests (no fatigue, recovery by Eq. 3).
    pub resting: c_int,
}

impl AfArmInputs {
    fn from_model(i: &ArmInputs) -> Self {
        AfArmInputs {
            q: i.q,
            qd: i.qd,
            qdd: i.qdd,
            load_mass: i.load_mass,
            thrust: i.thrust,
            hand_force: i.hand_force,
            resting: i.resting.into(),
        }
    }
}

/// Outputs of one joint.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfJointOutputs {
    /// Flexion load Γ = max(0, −τ) [N·m].
    pub load: f64,
    /// Strength Γmax [N·m] (Sec. 4.5).
    pub strength_max: f64,
    /// Current strength Γcem [N·m] (Eq. 2–3).
    pub strength: f64,
    /// Fatigue index U of Eq. 1 [s].
    pub fatigue_index: f64,
    /// Fatigue level ln(Γmax/Γcem) (Table 6's "U of 30 s").
    pub fatigue_level: f64,
    /// Load ratio Γ/Γmax.
    pub load_ratio: f64,
    /// Time left at this load until Γcem = Γ [s], at most the endurance cap.
    pub endurance: f64,
    /// 1 when Γcem ≤ Γ (exhausted), else 0.
    pub exhausted: c_int,
    /// dΓcem/dt [N·m/s].
    pub strength_rate: f64,
    /// dU/dt (dimensionless).
    pub fatigue_index_rate: f64,
}

impl From<JointOutputs> for AfJointOutputs {
    fn from(o: JointOutputs) -> Self {
        AfJointOutputs {
            load: o.load,
            strength_max: o.strength_max,
            strength: o.strength,
            fatigue_index: o.fatigue_index,
            fatigue_level: o.fatigue_level,
            load_ratio: o.load_ratio,
            endurance: o.endurance,
            exhausted: o.exhausted.into(),
            strength_rate: o.strength_rate,
            fatigue_index_rate: o.fatigue_index_rate,
        }
    }
}

/// Everything the arm reports for its current inputs and state.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfArmOutputs {
    /// Actuator torques τ [N·m], robotics sign convention (Sec. 4.4).
    pub tau: [f64; 5],
    /// Wrist position, base frame [m] (Eq. 6).
    pub hand: [f64; 3],
    /// Stress index of Eq. 11.
    pub stress_index: f64,
    /// Discomfort of Eq. 12, shoulder plus elbow, default parameters.
    pub discomfort: f64,
    /// Shoulder flexion (joint 1).
    pub shoulder: AfJointOutputs,
    /// Elbow flexion (joint 4).
    pub elbow: AfJointOutputs,
}

/// Shoulder and elbow flexion strength Γmax [N·m].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AfStrengths {
    /// Shoulder flexion.
    pub shoulder: f64,
    /// Elbow flexion.
    pub elbow: f64,
}

/// Fills `out` with the paper's worker: 70 kg, 1.70 m, g = 9.81 m/s², tool
/// 0.02 m beyond the wrist, k = 1 min⁻¹, R = 2.4 min⁻¹ (Table 1), fixed
/// strengths of Table 5 at z = 0, the paper's recovery rule, cap 86400 s.
///
/// # Safety
/// `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_arm_parameters_default(out: *mut AfArmParameters) -> AfStatus {
    guard("af_arm_parameters_default", || {
        output(out, "out")?.write(AfArmParameters::from_model(&ArmParameters::default()));
        Ok(())
    })
}

/// Fills `out` with the paper's drilling case (Table 5): q1 = −30°, q4 = −90°,
/// static, 2.5 kg tool, 24.525 N thrust, working.
///
/// # Safety
/// `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_arm_inputs_default(out: *mut AfArmInputs) -> AfStatus {
    guard("af_arm_inputs_default", || {
        output(out, "out")?.write(AfArmInputs::from_model(&ArmInputs::default()));
        Ok(())
    })
}

/// Creates an arm from `params` (validated), rested, with the inputs of
/// `af_arm_inputs_default`. On success `*out` receives a new handle that the
/// caller owns and must release with `af_arm_free`; on error `*out` is untouched.
///
/// # Safety
/// `params` and `out` are NULL or valid, aligned pointers.
#[no_mangle]
pub unsafe extern "C" fn af_arm_new(params: *const AfArmParameters, out: *mut *mut AfArm) -> AfStatus {
    guard("af_arm_new", || {
        let params = input(params, "params")?.to_model()?;
        let out = output(out, "out")?;
        let arm = ArmModel::new(params)?;
        out.write(Box::into_raw(Box::new(AfArm(arm))));
        Ok(())
    })
}

/// Releases an arm made by `af_arm_new`. NULL is accepted and ignored; freeing
/// the same handle twice is undefined behaviour.
///
/// # Safety
/// `arm` is NULL or a handle from `af_arm_new` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn af_arm_free(arm: *mut AfArm) {
    if !arm.is_null() {
        // Dropping plain data cannot panic; nothing to catch.
        drop(Box::from_raw(arm));
    }
}

/// Inverse dynamics (Newton–Euler, Sec. 4.4, segments of Eq. 7–9): actuator
/// torques `tau_out[5]` [N·m] of the arm at joint angles `q[5]` [rad],
/// velocities `qd[5]` [rad/s] and accelerations `qdd[5]` [rad/s²] with `loads`,
/// the tool at the arm's `tool_offset`. Robotics convention: flexion loads
/// are −τ1 (shoulder) and −τ4 (elbow). The arm's state is not changed.
///
/// # Safety
/// `arm` is NULL or a live handle; the arrays are NULL or hold 5 `double`;
/// `loads` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_arm_joint_torques(
    arm: *const AfArm,
    q: *const f64,
    qd: *const f64,
    qdd: *const f64,
    loads: *const AfLoads,
    tau_out: *mut f64,
) -> AfStatus {
    guard("af_arm_joint_torques", || {
        let arm = &input(arm, "arm")?.0;
        let (q, qd, qdd) = (input_array::<5>(q, "q")?, input_array::<5>(qd, "qd")?, input_array::<5>(qdd, "qdd")?);
        let loads = input(loads, "loads")?;
        let tau_out = output(tau_out.cast::<[f64; 5]>(), "tau_out")?;
        for (name, v) in [("q", &q), ("qd", &qd), ("qdd", &qdd)] {
            all_finite(name, v)?;
        }
        let loads = ExternalLoads {
            tool_mass: loads.tool_mass,
            tool_offset: arm.parameters().tool_offset,
            thrust: loads.thrust,
            hand_force: loads.hand_force.into(),
        };
        loads.validate()?;
        tau_out.write(arm.dynamics().joint_torques(&q, &qd, &qdd, &loads));
        Ok(())
    })
}

/// Forward kinematics (Eq. 6, corrected; Table 3): the wrist position
/// `out[3]` [m] in the base frame (x forward, z up, origin at the shoulder)
/// at joint angles `q[5]` [rad].
///
/// # Safety
/// `arm` is NULL or a live handle; `q` and `out` are NULL or hold 5 and 3 `double`.
#[no_mangle]
pub unsafe extern "C" fn af_arm_hand_position(arm: *const AfArm, q: *const f64, out: *mut f64) -> AfStatus {
    guard("af_arm_hand_position", || {
        let arm = &input(arm, "arm")?.0;
        let q = input_array::<5>(q, "q")?;
        let out = output(out.cast::<[f64; 3]>(), "out")?;
        all_finite("q", &q)?;
        let p = arm.dynamics().chain().hand_position(&q);
        out.write([p.x, p.y, p.z]);
        Ok(())
    })
}

/// Shoulder and elbow flexion strength Γmax = mean + z·SD [N·m] (Sec. 4.5,
/// Table 5) with the arm's strength model, at shoulder angle `q1` and elbow
/// angle `q4` [rad, chain convention; used in posture mode only] and
/// population position `z` (|z| ≤ 4; the arm's own `strength_z` is not used).
///
/// # Safety
/// `arm` is NULL or a live handle; `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_strength(arm: *const AfArm, q1: f64, q4: f64, z: f64, out: *mut AfStrengths) -> AfStatus {
    guard("af_strength", || {
        let arm = &input(arm, "arm")?.0;
        let out = output(out, "out")?;
        all_finite("q1, q4", &[q1, q4])?;
        let s = arm.parameters().strength.strengths(q1, q4, z)?;
        out.write(AfStrengths { shoulder: s.shoulder, elbow: s.elbow });
        Ok(())
    })
}

/// Replaces the arm's inputs (validated: finite, load mass ≥ 0); on error
/// nothing changes. The fatigue state is kept.
///
/// # Safety
/// `arm` is NULL or a live handle; `inputs` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_arm_set_inputs(arm: *mut AfArm, inputs: *const AfArmInputs) -> AfStatus {
    guard("af_arm_set_inputs", || {
        let arm = &mut arm.as_mut().ok_or_else(|| null("arm"))?.0;
        let i = input(inputs, "inputs")?;
        arm.set_inputs(ArmInputs {
            q: i.q,
            qd: i.qd,
            qdd: i.qdd,
            load_mass: i.load_mass,
            thrust: i.thrust,
            hand_force: i.hand_force,
            resting: i.resting != 0,
        })?;
        Ok(())
    })
}

/// Advances shoulder and elbow by `dt` seconds (> 0) under the current
/// inputs, exactly (Eq. 1–3). With `stop_at_exhaustion` nonzero the step ends
/// early at the instant a joint's Γcem reaches its load. `*elapsed_out`
/// receives the time actually advanced [s] (`dt`, or less when stopped);
/// `elapsed_out` may be NULL.
///
/// # Safety
/// `arm` is NULL or a live handle; `elapsed_out` is NULL or a valid pointer.
#[no_mangle]
pub unsafe extern "C" fn af_arm_step(arm: *mut AfArm, dt: f64, stop_at_exhaustion: c_int, elapsed_out: *mut f64) -> AfStatus {
    guard("af_arm_step", || {
        let arm = &mut arm.as_mut().ok_or_else(|| null("arm"))?.0;
        let elapsed = match arm.step(dt, stop_at_exhaustion != 0)? {
            StepOutcome::Completed => dt,
            StepOutcome::Exhausted { elapsed, .. } => elapsed,
        };
        if !elapsed_out.is_null() {
            elapsed_out.write(elapsed);
        }
        Ok(())
    })
}

/// The arm's outputs for its current inputs and fatigue state: torques,
/// hand position, stress index (Eq. 11), discomfort (Eq. 12) and, per joint,
/// load, Γmax, Γcem, U (Eq. 1), endurance and rates.
///
/// # Safety
/// `arm` is NULL or a live handle; `out` is NULL or a valid, aligned pointer.
#[no_mangle]
pub unsafe extern "C" fn af_arm_outputs(arm: *const AfArm, out: *mut AfArmOutputs) -> AfStatus {
    guard("af_arm_outputs", || {
        let arm = &input(arm, "arm")?.0;
        let out = output(out, "out")?;
        let i = arm.instant()?;
        let (shoulder, elbow) = (arm.joint_outputs(SHOULDER)?, arm.joint_outputs(ELBOW)?);
        out.write(AfArmOutputs {
            tau: i.tau,
            hand: i.hand,
            stress_index: i.stress_index,
            discomfort: i.discomfort,
            shoulder: shoulder.into(),
            elbow: elbow.into(),
        });
        Ok(())
    })
}
