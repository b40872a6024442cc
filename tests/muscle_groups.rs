//! The ten muscle groups: a moment about a degree of freedom loads the group
//! it pulls on by its magnitude and no other group.
//!
//! External mode: for each degree of freedom and each sign, a constant moment
//! loads exactly its group, whose Γcem follows Eq. 2's closed form
//! Γcem(t) = Γmax e^{−kΓt/Γmax} and whose U follows Eq. 1 integrated in closed
//! form; every other group stays rested.
//!
//! Arm mode: postures and loads whose moments are known by statics or by
//! Euler's equation about one axis, written here from the geometry alone
//! (segments given, so that the lengths and inertias are the test's own):
//! with the arm hanging, a sideways force F at the wrist needs the moment
//! F·(l_u + l_f) about the shoulder's adduction axis; with the elbow at 90°
//! and the forearm forward, the same force needs F·l_f about the humerus
//! (rotation) and F·l_u about the adduction axis; an angular acceleration α of the forearm about its own axis
//! needs I_axial·α (pronation). The base frame has x forward, y to the left
//! of the right arm, z up; positive q2, q3 and q5 are adduction, internal
//! rotation and pronation (OpenSim's `arm_add`, `arm_rot`, `pro_sup`).

mod common;

use armfatigue::arm::segments::{ArmSegmentParameters, SegmentParameters};
use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input, LoadSource};
use armfatigue::muscle::fatigue::{JointState, Rates};
use armfatigue::muscle::groups::{default_populations, Dof, Group, N_GROUPS};
use common::rel;

/// Γcem and U after working `t` seconds from rest against `load` (Eq. 1–2).
fn worked(gmax: f64, k: f64, load: f64, t: f64) -> (f64, f64) {
    let a = k * load / gmax;
    (gmax * (-a * t).exp(), gmax * load / (gmax * gmax) * (2.0 * a * t).exp_m1() / (2.0 * a))
}

#[test]
fn a_constant_moment_loads_exactly_its_group() {
    let pop = default_populations();
    // Rates that differ per group, so that a mix-up shows.
    let rates: [Rates; N_GROUPS] = std::array::from_fn(|g| Rates::per_minute(0.6 + 0.1 * g as f64, 2.4).unwrap());
    let params = ArmParameters { load_source: LoadSource::External, rates, ..ArmParameters::default() };
    for g in Group::ALL {
        let k = g as usize;
        // 40 % of the group's mean strength, with the group's sign.
        let sign = if g.pulls_positive() { 1.0 } else { -1.0 };
        let load = 0.4 * pop[k].mean;
        let mut m = ArmModel::new(params).unwrap();
        m.set_inputs(ArmInputs::at_rest().with(Input::moment(g.dof()), sign * load)).unwrap();
        let t = 45.0;
        m.step(t, false).unwrap();
        let (strength, u) = worked(pop[k].mean, rates[k].fatigue, load, t);
        for other in 0..N_GROUPS {
            let o = m.group_outputs(other).unwrap();
            if other == k {
                assert_eq!(o.load, load, "{g:?}");
                assert!(rel(o.strength, strength) < 1e-12, "{g:?}: {} vs {strength}", o.strength);
                assert!(rel(o.fatigue_index, u) < 1e-12, "{g:?}: {} vs {u}", o.fatigue_index);
            } else {
                assert_eq!(o.load, 0.0, "{g:?} loads group {other}");
                assert_eq!(m.state()[other], JointState::FRESH, "{g:?} moves group {other}");
            }
        }
    }
}

/// Segments of the test's own: upper arm 0.30 m, forearm 0.25 m, the
/// forearm's axial inertia 0.0015 kg·m².
const UPPER: f64 = 0.30;
const FORE: f64 = 0.25;
const AXIAL: f64 = 0.0015;

fn arm() -> ArmModel {
    let segment = |mass: f64, length: f64, inertia: [f64; 3]| SegmentParameters {
        mass: Some(mass),
        length: Some(length),
        com: Some(0.45 * length),
        inertia: Some(inertia),
    };
    let segments = ArmSegmentParameters {
        upper_arm: segment(2.0, UPPER, [0.015, 0.015, 0.002]),
        forearm: segment(1.5, FORE, [0.008, 0.008, AXIAL]),
    };
    ArmModel::new(ArmParameters { segments, ..ArmParameters::default() }).unwrap()
}

/// The loads of every group at `inputs` (arm mode).
fn loads(inputs: ArmInputs) -> [f64; N_GROUPS] {
    let mut m = arm();
    m.set_inputs(inputs).unwrap();
    m.instant().unwrap().loading.loads
}

/// Group `g` carries `expected` (1e-12 relative) and `opposite`, the other
/// direction of its degree of freedom, nothing.
fn assert_loads(l: &[f64; N_GROUPS], g: Group, opposite: Group, expected: f64) {
    assert!(rel(l[g as usize], expected) < 1e-12, "{g:?}: {} vs {expected}", l[g as usize]);
    assert_eq!(l[opposite as usize], 0.0, "{opposite:?}");
}

#[test]
fn a_sideways_force_on_the_hanging_arm_loads_the_adductors_or_the_abductors() {
    let f = 20.0;
    // Pulled out to the right (−y), away from the body: the adductors hold it.
    let out = loads(ArmInputs::at_rest().with(Input::ForceY, -f));
    // Pushed across the body (+y): the abductors.
    let across = loads(ArmInputs::at_rest().with(Input::ForceY, f));
    let expected = f * (UPPER + FORE);
    for (l, g) in [(out, Group::ShoulderAdduction), (across, Group::ShoulderAbduction)] {
        assert!(rel(l[g as usize], expected) < 1e-12, "{g:?}: {} vs {expected}", l[g as usize]);
        for other in Group::ALL.into_iter().filter(|&o| o != g) {
            assert!(l[other as usize].abs() < 1e-12, "{g:?}: {other:?} = {}", l[other as usize]);
        }
    }
}

#[test]
fn a_sideways_force_on_the_forward_forearm_loads_the_rotators() {
    let f = 15.0;
    // Elbow at 90° (flexion is negative q4): the forearm points forward.
    let bent = ArmInputs::at_rest().with(Input::Q4, -std::f64::consts::FRAC_PI_2);
    // The hand pulled out (−y) turns the humerus outward: the internal rotators hold it.
    let out = loads(bent.with(Input::ForceY, -f));
    let across = loads(bent.with(Input::ForceY, f));
    let expected = f * FORE;
    for (l, g, opposite) in [
        (out, Group::ShoulderInternalRotation, Group::ShoulderExternalRotation),
        (across, Group::ShoulderExternalRotation, Group::ShoulderInternalRotation),
    ] {
        assert_loads(&l, g, opposite, expected);
        // The same force acts on the upper arm's length about the shoulder's
        // ab/adduction axis (x): out to the right the adductors hold it,
        // across the body the abductors. The forearm's weight loads the flexors.
        let (adduction, abduction) = (l[Group::ShoulderAdduction as usize], l[Group::ShoulderAbduction as usize]);
        let expected_side = if g == Group::ShoulderInternalRotation { (f * UPPER, 0.0) } else { (0.0, f * UPPER) };
        assert!(rel(adduction.max(abduction), f * UPPER) < 1e-12 && adduction.min(abduction) == 0.0);
        assert_eq!((adduction > 0.0, abduction > 0.0), (expected_side.0 > 0.0, expected_side.1 > 0.0), "{g:?}");
        assert_eq!(l[Group::ForearmPronation as usize] + l[Group::ForearmSupination as usize], 0.0);
        assert!(l[Group::ElbowFlexion as usize] > 0.0 && l[Group::ElbowExtension as usize] == 0.0);
    }
}

#[test]
fn turning_the_forearm_loads_the_pronators_or_the_supinators() {
    let alpha = 40.0; // rad/s²
    let pronating = loads(ArmInputs::at_rest().with(Input::Qdd5, alpha));
    let supinating = loads(ArmInputs::at_rest().with(Input::Qdd5, -alpha));
    let expected = AXIAL * alpha;
    for (l, g, opposite) in [
        (pronating, Group::ForearmPronation, Group::ForearmSupination),
        (supinating, Group::ForearmSupination, Group::ForearmPronation),
    ] {
        assert_loads(&l, g, opposite, expected);
    }
}

#[test]
fn every_degree_of_freedom_names_its_two_groups() {
    for dof in Dof::ALL {
        let groups: Vec<Group> = Group::ALL.into_iter().filter(|g| g.dof() == dof).collect();
        assert_eq!(groups.len(), 2, "{dof:?}");
        assert!(groups[0].pulls_positive() && !groups[1].pulls_positive());
        assert_eq!(groups[0].name(), dof.name());
    }
}
