//! The FMU's computed outputs, each as a function of the model: what
//! [`Model::resolve`](fmi2::Model::resolve) hands the wrapper for an output
//! variable, so that `fmi2GetReal` calls the one function that computes it,
//! with the joint and the coordinate fixed in it, and nothing else.

use super::variables::{JointVar, RealVar};
use crate::arm_model::{ArmModel, JointView, ELBOW, SHOULDER};

/// Reads one output of the model.
pub type Output = fn(&ArmModel) -> f64;

/// `tau[K]`. Not simply `m.tau()[K]`: with the computation behind a tail call
/// (`tau_computed`, which returns the `f64` itself) the known case compiles
/// to a compare, a load and a return, with no stack frame (`m.tau()[K]`,
/// whose cold call returns a reference indexed after it, costs 3 instructions
/// more per read, measured with bench/callgrind.sh). The same for
/// [`of_joint`] and the stress index.
fn tau<const K: usize>(m: &ArmModel) -> f64 {
    match m.tau_if_known() {
        Some(tau) => tau[K],
        None => tau_computed::<K>(m),
    }
}

#[cold]
#[inline(never)]
fn tau_computed<const K: usize>(m: &ArmModel) -> f64 {
    m.tau()[K]
}

fn hand<const K: usize>(m: &ArmModel) -> f64 {
    m.hand()[K]
}

/// `f` of joint `J`'s view, NaN when its drivers cannot be computed (a
/// posture outside the strength regression's domain). The drivers are almost
/// always known when an output is read (a step computed them); computing them
/// is left to [`joint_computed`], out of line.
#[inline(always)]
fn of_joint<const J: usize>(m: &ArmModel, f: impl Fn(&JointView) -> f64) -> f64 {
    match m.joint_if_known(J) {
        Some(o) => f(&o),
        None => joint_computed::<J>(m, f),
    }
}

#[cold]
#[inline(never)]
fn joint_computed<const J: usize>(m: &ArmModel, f: impl Fn(&JointView) -> f64) -> f64 {
    m.joint(J).map_or(f64::NAN, |o| f(&o))
}

#[cold]
#[inline(never)]
fn stress_index_computed(m: &ArmModel) -> f64 {
    m.drivers().map_or(f64::NAN, |d| d.stress_index)
}

fn joint<const J: usize>(x: JointVar) -> Output {
    match x {
        JointVar::Load => |m| of_joint::<J>(m, |o| o.load()),
        JointVar::StrengthMax => |m| of_joint::<J>(m, |o| o.strength_max()),
        JointVar::Strength => |m| of_joint::<J>(m, |o| o.strength()),
        JointVar::U => |m| m.state()[J].fatigue_index,
        JointVar::FatigueLevel => |m| m.state()[J].fatigue_level(),
        JointVar::LoadRatio => |m| of_joint::<J>(m, |o| o.load_ratio()),
        JointVar::Endurance => |m| of_joint::<J>(m, |o| o.endurance()),
        JointVar::Discomfort => |m| of_joint::<J>(m, |o| o.discomfort()),
        JointVar::DerStrength => |m| of_joint::<J>(m, |o| o.strength_rate()),
        JointVar::DerU => |m| of_joint::<J>(m, |o| o.fatigue_index_rate()),
    }
}

/// The function of an output variable; `None` for the others.
pub fn output(var: RealVar) -> Option<Output> {
    use RealVar::*;
    const TAU: [Output; 5] = [tau::<0>, tau::<1>, tau::<2>, tau::<3>, tau::<4>];
    const HAND: [Output; 3] = [hand::<0>, hand::<1>, hand::<2>];
    Some(match var {
        Tau(k) => *TAU.get(k as usize)?,
        Hand(k) => *HAND.get(k as usize)?,
        Joint(0, x) => joint::<SHOULDER>(x),
        Joint(1, x) => joint::<ELBOW>(x),
        StressIndex => |m| m.drivers_if_known().map_or_else(|| stress_index_computed(m), |d| d.stress_index),
        Discomfort => |m| m.discomfort().total,
        _ => return None,
    })
}
