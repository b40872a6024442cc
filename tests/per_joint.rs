//! Per-group parameters of the arm: each muscle group's fatigue and recovery
//! rates (Eq. 2, Eq. 3) and population position z (Sec. 4.5) act on that
//! group alone (here the paper's two, shoulder and elbow flexion).
//! Expected values are the closed forms of Eq. 2 and Eq. 4 written here.

mod common;

use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input, ELBOW, SHOULDER};
use armfatigue::muscle::fatigue::Rates;
use armfatigue::muscle::groups::N_GROUPS;
use armfatigue::muscle::strength::{TABLE5_ELBOW, TABLE5_SHOULDER};
use armfatigue::Error;
use common::rel;

fn model(params: ArmParameters) -> ArmModel {
    let mut m = ArmModel::new(params).unwrap();
    m.set_inputs(ArmInputs::default().with(Input::LoadMass, 3.5)).unwrap();
    m
}

#[test]
fn each_joint_fatigues_and_recovers_at_its_own_rates() {
    let shoulder = Rates::per_minute(2.0, 1.2).unwrap();
    let elbow = Rates::per_minute(0.5, 3.0).unwrap();
    let mut rates = [Rates::paper(); N_GROUPS];
    rates[SHOULDER] = shoulder;
    rates[ELBOW] = elbow;
    let mut m = model(ArmParameters { rates, ..ArmParameters::default() });
    let i = m.instant().unwrap();
    let f = |j: usize| i.load_ratio(j);
    for j in [SHOULDER, ELBOW] {
        // Endurance from rest: −ln f / (k f).
        let et = -f(j).ln() / (rates[j].fatigue * f(j));
        assert!(rel(m.group_outputs(j).unwrap().endurance, et) < 1e-12, "joint {j}");
    }
    m.step(30.0, false).unwrap();
    let worked = m.state();
    for j in [SHOULDER, ELBOW] {
        // Eq. 2 from rest: x = e^{−k f t}.
        assert!(rel(worked[j].capacity, (-rates[j].fatigue * f(j) * 30.0).exp()) < 1e-12, "joint {j}");
    }
    m.set_resting(true);
    m.step(40.0, false).unwrap();
    for j in [SHOULDER, ELBOW] {
        // Eq. 4: x = 1 + (x0 − 1) e^{−R t}.
        let expected = 1.0 + (worked[j].capacity - 1.0) * (-rates[j].recovery * 40.0).exp();
        assert!(rel(m.state()[j].capacity, expected) < 1e-12, "joint {j}");
    }
}

#[test]
fn the_default_rates_are_the_papers_at_both_joints() {
    let p = ArmParameters::default();
    for j in [SHOULDER, ELBOW] {
        assert_eq!(p.rates[j].fatigue, 1.0 / 60.0);
        assert_eq!(p.rates[j].recovery, 2.4 / 60.0);
        assert_eq!(p.strength_z[j], 0.0);
    }
}

#[test]
fn each_joint_has_its_own_strength_position() {
    let m = model(ArmParameters { strength_z: z(-2.0, 1.5), ..ArmParameters::default() });
    let i = m.instant().unwrap();
    assert!(rel(i.strength(SHOULDER), TABLE5_SHOULDER.mean - 2.0 * TABLE5_SHOULDER.sd) < 1e-15);
    assert!(rel(i.strength(ELBOW), TABLE5_ELBOW.mean + 1.5 * TABLE5_ELBOW.sd) < 1e-15);
}

/// z of shoulder and elbow flexion, every other group's 0.
fn z(shoulder: f64, elbow: f64) -> [f64; N_GROUPS] {
    let mut z = [0.0; N_GROUPS];
    (z[SHOULDER], z[ELBOW]) = (shoulder, elbow);
    z
}

fn refused_name(params: ArmParameters) -> String {
    match ArmModel::new(params) {
        Err(Error::Invalid { name, .. }) => name,
        other => panic!("expected an invalid parameter, got {other:?}"),
    }
}

#[test]
fn bad_per_joint_values_are_refused_by_name() {
    let d = ArmParameters::default();
    let mut rates = d.rates;
    rates[ELBOW].fatigue = 0.0;
    assert_eq!(refused_name(ArmParameters { rates, ..d }), "elbow_flexion fatigue rate k");
    let mut rates = d.rates;
    rates[SHOULDER].recovery = f64::NAN;
    assert_eq!(refused_name(ArmParameters { rates, ..d }), "shoulder_flexion recovery rate R");
    assert_eq!(refused_name(ArmParameters { strength_z: z(0.0, 4.5), ..d }), "elbow_flexion population position z");
    assert_eq!(
        refused_name(ArmParameters { strength_z: z(f64::INFINITY, 0.0), ..d }),
        "shoulder_flexion population position z"
    );
}
