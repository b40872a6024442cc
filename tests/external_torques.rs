//! External joint moments (`LoadSource::External`): the fatigue loads are the
//! moments given as inputs, each loading the group it pulls on by its
//! magnitude (a positive flexion moment the flexors, a negative one the
//! extensors); the strength still follows the posture or the fixed mean and
//! SD; the arm's own torques are reported but do not drive the fatigue.
//!
//! The reference is an exact integration of Eq. 2–3 (and Eq. 1 for U) over
//! piecewise-constant torques, written here in Γcem and Γmax directly:
//! working, Γcem(t) = Γcem(0) e^{−k Γ t/Γmax} and
//! U(t) = U(0) + Γmax Γ/Γcem(0)² · (e^{2kΓt/Γmax} − 1)/(2kΓ/Γmax);
//! resting, Γcem(t) = Γmax + (Γcem(0) − Γmax) e^{−R t} (Eq. 4).

mod common;

use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input, LoadSource, StepOutcome, ELBOW, SHOULDER};
use armfatigue::muscle::fatigue::{JointState, Rates};
use armfatigue::muscle::groups::{default_populations, Dof, Group, N_GROUPS};
use armfatigue::muscle::strength::{StrengthCoefficients, TABLE5_ELBOW, TABLE5_SHOULDER};
use common::{rel, TABLE5_LOADS};

/// One phase of the schedule: duration [s], shoulder and elbow moments [N·m], resting.
struct Phase(f64, f64, f64, bool);

/// Moments of either sign, zero, rest phases with moments still applied, and a
/// phase long enough to exhaust the shoulder (the model goes on past it: no stop).
const SCHEDULE: [Phase; 7] = [
    Phase(20.0, 30.0, 10.0, false),
    Phase(15.0, -5.0, 12.5, false),
    Phase(10.0, 40.0, 40.0, true),
    Phase(25.0, 42.0, -3.0, false),
    Phase(30.0, 0.0, 0.0, false),
    Phase(45.0, 22.0, 8.0, true),
    Phase(200.0, 55.0, 60.0, false),
];

/// Γcem and U of one joint, integrated phase by phase in closed form.
#[derive(Debug, Clone, Copy)]
struct Reference {
    gmax: f64,
    k: f64,
    r: f64,
    strength: f64,
    u: f64,
}

impl Reference {
    fn new(gmax: f64, rates: Rates) -> Self {
        Reference { gmax, k: rates.fatigue, r: rates.recovery, strength: gmax, u: 0.0 }
    }

    fn advance(&mut self, load: f64, resting: bool, t: f64) {
        if resting {
            self.strength = self.gmax + (self.strength - self.gmax) * (-self.r * t).exp();
        } else if load > 0.0 {
            let a = self.k * load / self.gmax;
            self.u += self.gmax * load / (self.strength * self.strength) * (2.0 * a * t).exp_m1() / (2.0 * a);
            self.strength *= (-a * t).exp();
        }
    }
}

fn external(params: ArmParameters) -> ArmModel {
    ArmModel::new(ArmParameters { load_source: LoadSource::External, ..params }).unwrap()
}

fn set_moments(m: &mut ArmModel, shoulder: f64, elbow: f64, resting: bool) {
    let mut inputs =
        m.inputs().with(Input::moment(Dof::ShoulderFlexion), shoulder).with(Input::moment(Dof::ElbowFlexion), elbow);
    inputs.resting = resting;
    m.set_inputs(inputs).unwrap();
}

/// The four groups the two flexion moments load: flexors by a positive
/// moment, extensors by a negative one.
const FLEXION_GROUPS: [(Group, usize, f64); 4] = [
    (Group::ShoulderFlexion, 0, 1.0),
    (Group::ShoulderExtension, 0, -1.0),
    (Group::ElbowFlexion, 1, 1.0),
    (Group::ElbowExtension, 1, -1.0),
];

#[test]
fn external_mode_integrates_eq_2_and_3_over_piecewise_constant_torques() {
    let mut rates = [Rates::paper(); N_GROUPS];
    rates[ELBOW] = Rates::per_minute(1.5, 2.0).unwrap();
    rates[Group::ShoulderExtension as usize] = Rates::per_minute(0.8, 3.0).unwrap();
    let mut strength_z = [0.0; N_GROUPS];
    (strength_z[SHOULDER], strength_z[ELBOW], strength_z[Group::ElbowExtension as usize]) = (-1.0, 0.5, 0.3);
    let params = ArmParameters { rates, strength_z, ..ArmParameters::default() };
    let mut m = external(params);
    let pop = default_populations();
    let gmax: [f64; N_GROUPS] = std::array::from_fn(|g| pop[g].mean + strength_z[g] * pop[g].sd);
    assert!(rel(gmax[SHOULDER], TABLE5_SHOULDER.mean - TABLE5_SHOULDER.sd) < 1e-15);
    assert!(rel(gmax[ELBOW], TABLE5_ELBOW.mean + 0.5 * TABLE5_ELBOW.sd) < 1e-15);
    let mut reference: [Reference; N_GROUPS] = std::array::from_fn(|g| Reference::new(gmax[g], rates[g]));
    for (i, &Phase(duration, shoulder, elbow, resting)) in SCHEDULE.iter().enumerate() {
        set_moments(&mut m, shoulder, elbow, resting);
        // Γ = the moment's magnitude on the group it pulls on, exactly.
        let loads = m.instant().unwrap().loading.loads;
        for (g, k, sign) in FLEXION_GROUPS {
            assert_eq!(loads[g as usize], (sign * [shoulder, elbow][k]).max(0.0), "phase {i}, {g:?}");
        }
        // Three uneven steps per phase: the result does not depend on the cut.
        for part in [0.5, 0.2, 0.3] {
            m.step(part * duration, false).unwrap();
        }
        for (g, k, sign) in FLEXION_GROUPS {
            reference[g as usize].advance((sign * [shoulder, elbow][k]).max(0.0), resting, duration);
        }
        for g in 0..N_GROUPS {
            let o = m.group_outputs(g).unwrap();
            assert!(rel(o.strength_max, gmax[g]) < 1e-15, "phase {i}, group {g}");
            assert!(rel(o.strength, reference[g].strength) < 1e-12, "phase {i}, group {g}: {o:?}");
            if reference[g].u == 0.0 {
                assert_eq!(o.fatigue_index, 0.0, "phase {i}, group {g}");
            } else {
                assert!(rel(o.fatigue_index, reference[g].u) < 1e-12, "phase {i}, group {g}: {o:?}");
            }
        }
    }
    // The last phase drove both flexor groups below their loads.
    assert!([(SHOULDER, 55.0), (ELBOW, 60.0)].iter().all(|&(g, load)| reference[g].strength < load));
}

#[test]
fn the_arms_torques_are_reported_but_do_not_drive_the_fatigue() {
    let (mass, shoulder, elbow) = TABLE5_LOADS[0];
    let mut m = external(ArmParameters::default());
    set_moments(&mut m, 10.0, 5.0, false);
    let i = m.instant().unwrap();
    // Table 5 at the default posture and 2.5 kg tool: τ1 = −23.043, τ4 = −7.394.
    assert_eq!(m.inputs().get(Input::LoadMass), mass);
    assert!((i.tau[0] + shoulder).abs() < 2e-3 && (i.tau[3] + elbow).abs() < 2e-3);
    let mut expected = [0.0; N_GROUPS];
    (expected[SHOULDER], expected[ELBOW]) = (10.0, 5.0);
    assert_eq!(i.loading.loads, expected);
    // Stress index Eq. 11 from the external loads.
    let f = [10.0 / TABLE5_SHOULDER.mean, 5.0 / TABLE5_ELBOW.mean];
    assert!(rel(i.loading.stress_index, f[0] * f[0] + f[1] * f[1]) < 1e-15);
}

#[test]
fn arm_mode_ignores_the_external_torques() {
    let mut arm = ArmModel::new(ArmParameters::default()).unwrap();
    let before = arm.instant().unwrap();
    set_moments(&mut arm, 500.0, -500.0, false);
    assert_eq!(arm.instant().unwrap(), before);
    assert_eq!([before.load(SHOULDER), before.load(ELBOW)], [-before.tau[0], -before.tau[3]]);
}

#[test]
fn a_negative_moment_loads_the_extensors_only() {
    let mut m = external(ArmParameters::default());
    set_moments(&mut m, -20.0, -0.0, false);
    let extension = Group::ShoulderExtension as usize;
    let mut expected = [0.0; N_GROUPS];
    expected[extension] = 20.0;
    assert_eq!(m.instant().unwrap().loading.loads, expected);
    // 600 s of work: the shoulder's extensors fatigue by Eq. 2, nothing else moves.
    m.step(600.0, false).unwrap();
    let gmax = default_populations()[extension].mean;
    let mut reference = Reference::new(gmax, Rates::paper());
    reference.advance(20.0, false, 600.0);
    for (g, s) in m.state().iter().enumerate() {
        if g == extension {
            assert!(rel(s.capacity * gmax, reference.strength) < 1e-12);
        } else {
            assert_eq!(*s, JointState::FRESH, "group {g}");
        }
    }
    assert_eq!(m.group_outputs(SHOULDER).unwrap().endurance, m.parameters().endurance_cap);
}

#[test]
fn the_exhaustion_stop_uses_the_external_load() {
    // A constant 30 N·m on the mean shoulder: ET = −ln f / (k f), f = 30/75.620.
    let mut m = external(ArmParameters::default());
    set_moments(&mut m, 30.0, 0.0, false);
    let f = 30.0 / TABLE5_SHOULDER.mean;
    let et = -f.ln() / (Rates::paper().fatigue * f);
    match m.step(10_000.0, true).unwrap() {
        StepOutcome::Exhausted { elapsed, group } => {
            assert_eq!(group, SHOULDER);
            assert!(rel(elapsed, et) < 1e-12);
        }
        other => panic!("expected exhaustion, got {other:?}"),
    }
}

#[test]
fn posture_mode_strength_follows_the_posture_in_external_mode() {
    // The same posture in arm mode and in external mode gives the same Γmax;
    // the loads are the external ones.
    let coefficients = StrengthCoefficients::stobbe_scaled_to_table5();
    let mut strength_z = [0.0; N_GROUPS];
    (strength_z[SHOULDER], strength_z[ELBOW]) = (0.7, -1.2);
    let params = ArmParameters { posture_strength: Some(coefficients), strength_z, ..ArmParameters::default() };
    let inputs = ArmInputs::default()
        .with_posture([-0.9, 0.1, 0.0, -1.3, 0.0])
        .with(Input::moment(Dof::ShoulderFlexion), 12.0)
        .with(Input::moment(Dof::ElbowFlexion), 9.0);
    let mut arm = ArmModel::new(params).unwrap();
    let mut ext = external(params);
    arm.set_inputs(inputs).unwrap();
    ext.set_inputs(inputs).unwrap();
    let (a, e) = (arm.instant().unwrap(), ext.instant().unwrap());
    assert_eq!(a.loading.strengths, e.loading.strengths);
    assert_eq!(a.tau, e.tau);
    assert_eq!([e.load(SHOULDER), e.load(ELBOW)], [12.0, 9.0]);
    let angles = coefficients.angles.angles(inputs.get(Input::Q1), inputs.get(Input::Q4));
    let (s, el) = (coefficients.shoulder.population(angles).unwrap(), coefficients.elbow.population(angles).unwrap());
    assert!(rel(e.strength(SHOULDER), s.mean + 0.7 * s.sd) < 1e-15);
    assert!(rel(e.strength(ELBOW), el.mean - 1.2 * el.sd) < 1e-15);
}

#[test]
fn non_finite_torques_are_refused_and_change_nothing() {
    let mut m = external(ArmParameters::default());
    set_moments(&mut m, 25.0, 8.0, false);
    m.step(12.0, false).unwrap();
    let (inputs, instant, state) = (*m.inputs(), m.instant().unwrap(), m.state());
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e12, -1e300] {
        for dof in Dof::ALL {
            let x = inputs.with(Input::moment(dof), bad);
            assert!(m.set_inputs(x).is_err(), "{bad} about {dof:?}");
            assert_eq!(*m.inputs(), inputs);
            assert_eq!(m.instant().unwrap(), instant);
            assert_eq!(m.state(), state);
        }
    }
}
