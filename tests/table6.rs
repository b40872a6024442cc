//! Table 6 of the paper, recomputed from the model: endurance times, "U of
//! 30 s", recovery times and holes, for both tools, both joints, −2σ…+2σ.
//! The joint loads are those the model's own inverse dynamics gives at the
//! paper's posture (Table 5, checked to 0.002 N·m in tests/dynamics.rs).

mod common;

use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input, ELBOW, SHOULDER};
use armfatigue::muscle::endurance::{capacity_after_work_euler, endurance_time, holes, recovery_time};
use armfatigue::muscle::fatigue::{step, Exertion, JointState, Rates, RecoveryMode};
use armfatigue::muscle::strength::{TABLE5_ELBOW, TABLE5_SHOULDER};
use common::{rel, TABLE6, Z};

/// (shoulder, elbow) flexion loads of the model at the paper's posture.
fn model_loads(mass: f64) -> (f64, f64) {
    let mut m = ArmModel::new(ArmParameters::default()).unwrap();
    m.set_inputs(ArmInputs::default().with(Input::LoadMass, mass)).unwrap();
    let i = m.instant().unwrap();
    (i.load(SHOULDER), i.load(ELBOW))
}

/// One (tool mass, joint) row group of Table 6.
struct Case {
    /// The model's flexion load [N·m].
    load: f64,
    mean: f64,
    sd: f64,
    endurance: [f64; 5],
    u30: [f64; 5],
    recovery: [f64; 5],
}

fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    for t in &TABLE6 {
        let (ls, le) = model_loads(t.mass);
        let (s, e) = (TABLE5_SHOULDER, TABLE5_ELBOW);
        v.push(Case {
            load: ls,
            mean: s.mean,
            sd: s.sd,
            endurance: t.shoulder_endurance,
            u30: t.shoulder_u30,
            recovery: t.shoulder_recovery,
        });
        v.push(Case {
            load: le,
            mean: e.mean,
            sd: e.sd,
            endurance: t.elbow_endurance,
            u30: t.elbow_u30,
            recovery: t.elbow_recovery,
        });
    }
    v
}

#[test]
fn endurance_times_within_0_05_percent() {
    let k = Rates::paper().fatigue;
    let mut worst: f64 = 0.0;
    for Case { load, mean, sd, endurance: printed, .. } in cases() {
        for (n, z) in Z.iter().enumerate() {
            let et = endurance_time(load / (mean + z * sd), k);
            worst = worst.max(rel(et, printed[n]));
            assert!(rel(et, printed[n]) < 5e-4, "ET {et} vs printed {}", printed[n]);
        }
    }
    eprintln!("worst relative difference of ET: {worst:.2e}");
}

#[test]
fn endurance_equals_the_exact_stepper_reaching_the_load() {
    // Integrate Eq. 2 exactly to the printed endurance time: Γcem must equal Γ.
    let rates = Rates::paper();
    for Case { load, mean, sd, endurance: printed, .. } in cases() {
        for (n, z) in Z.iter().enumerate() {
            let gmax = mean + z * sd;
            let e = Exertion::new(load, gmax, false).unwrap();
            let s = step(&JointState::FRESH, &rates, RecoveryMode::Paper, &e, printed[n]);
            assert!(rel(s.capacity * gmax, load) < 5e-4);
        }
    }
}

#[test]
fn u_of_30_s_is_the_fatigue_level_within_0_001() {
    let rates = Rates::paper();
    for Case { load, mean, sd, u30: printed, .. } in cases() {
        for (n, z) in Z.iter().enumerate() {
            let e = Exertion::new(load, mean + z * sd, false).unwrap();
            let s = step(&JointState::FRESH, &rates, RecoveryMode::Paper, &e, 30.0);
            let level = s.fatigue_level();
            assert!((level - printed[n]).abs() <= 1e-3, "U30 {level} vs printed {}", printed[n]);
        }
    }
}

#[test]
fn recovery_times_with_the_papers_euler_within_0_02_percent_and_exact_beside() {
    let rates = Rates::paper();
    let mut worst_exact: f64 = 0.0;
    for Case { load, mean, sd, recovery: printed, .. } in cases() {
        for (n, z) in Z.iter().enumerate() {
            let f = load / (mean + z * sd);
            let euler = capacity_after_work_euler(f, rates.fatigue, 30.0, 1.0);
            let t_euler = recovery_time(euler, 0.99, rates.recovery);
            assert!(rel(t_euler, printed[n]) < 2e-4, "recovery {t_euler} vs printed {}", printed[n]);
            let exact = step(
                &JointState::FRESH,
                &rates,
                RecoveryMode::Paper,
                &Exertion { load_ratio: f, resting: false },
                30.0,
            );
            let t_exact = recovery_time(exact.capacity, 0.99, rates.recovery);
            // Recomputed: the exact exponential gives values up to 0.14 % lower.
            assert!(t_exact < t_euler && rel(t_exact, printed[n]) < 1.5e-3);
            worst_exact = worst_exact.max(rel(t_exact, printed[n]));
        }
    }
    eprintln!("exact recovery times differ from the printed ones by at most {:.3} %", worst_exact * 100.0);
}

#[test]
fn exact_recovery_from_the_exact_30_s_state_reaches_99_percent() {
    let rates = Rates::paper();
    for Case { load, mean, sd, .. } in cases() {
        for z in Z {
            let gmax = mean + z * sd;
            let worked =
                step(&JointState::FRESH, &rates, RecoveryMode::Paper, &Exertion::new(load, gmax, false).unwrap(), 30.0);
            let t = recovery_time(worked.capacity, 0.99, rates.recovery);
            let rested = step(&worked, &rates, RecoveryMode::Paper, &Exertion::new(load, gmax, true).unwrap(), t);
            assert!(rel(rested.capacity, 0.99) < 1e-12);
        }
    }
}

#[test]
fn holes_are_floor_of_endurance_over_30_s() {
    let k = Rates::paper().fatigue;
    for t in &TABLE6 {
        let (ls, le) = model_loads(t.mass);
        for (n, z) in Z.iter().enumerate() {
            let es = endurance_time(ls / (TABLE5_SHOULDER.mean + z * TABLE5_SHOULDER.sd), k);
            let ee = endurance_time(le / (TABLE5_ELBOW.mean + z * TABLE5_ELBOW.sd), k);
            let h = holes(es.min(ee), 30.0).unwrap();
            // The printed counts mix rounding and truncation (233.98 s → 8, 349.22 s → 11): the
            // floor is the printed count or one less.
            assert!(h == t.holes[n] || h + 1 == t.holes[n], "{h} vs {}", t.holes[n]);
            assert_eq!(h, (t.shoulder_endurance[n].min(t.elbow_endurance[n]) / 30.0).floor() as u64);
        }
    }
}

#[test]
fn the_model_stops_at_the_exact_endurance_time() {
    use armfatigue::arm_model::StepOutcome;
    let k = Rates::paper().fatigue;
    for t in &TABLE6 {
        for z in Z {
            let mut strength_z = [0.0; armfatigue::muscle::groups::N_GROUPS];
            (strength_z[SHOULDER], strength_z[ELBOW]) = (z, z);
            let params = ArmParameters { strength_z, ..ArmParameters::default() };
            let mut m = ArmModel::new(params).unwrap();
            m.set_inputs(ArmInputs::default().with(Input::LoadMass, t.mass)).unwrap();
            let f = m.instant().unwrap().load_ratio(SHOULDER);
            let expected = endurance_time(f, k);
            match m.step(10_000.0, true).unwrap() {
                StepOutcome::Exhausted { elapsed, group } => {
                    assert_eq!(group, SHOULDER);
                    assert!(rel(elapsed, expected) < 1e-12);
                }
                other => panic!("expected exhaustion, got {other:?}"),
            }
            // Starting exhausted, the next step stops at once and changes nothing.
            let before = m.state();
            assert_eq!(m.step(1.0, true).unwrap(), StepOutcome::Exhausted { elapsed: 0.0, group: SHOULDER });
            assert_eq!(m.state(), before);
        }
    }
}
