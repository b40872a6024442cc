//! Work–rest cycles (Fig. 10–11) against a step-by-step simulation and the
//! closed forms of Eq. 2 and Eq. 4.

mod common;

use armfatigue::endurance::{capacity_after_rest, endurance_time};
use armfatigue::fatigue::{step, Exertion, JointState, Rates, RecoveryMode};
use armfatigue::schedule::{shortest_rest, CycleModel, Schedule, SHIFT};
use armfatigue::strength::TABLE5_SHOULDER;
use common::rel;

/// 3.5 kg shoulder load ratio at z (Table 5 load, Table 5 strength).
fn ratio(z: f64) -> f64 {
    26.873 / (TABLE5_SHOULDER.mean + z * TABLE5_SHOULDER.sd)
}

#[test]
fn a_cycle_is_eq_2_then_eq_4() {
    let r = Rates::paper();
    let f = ratio(0.0);
    let m = CycleModel::new(Schedule::new(30.0, 30.0).unwrap(), f, r, RecoveryMode::Paper).unwrap();
    let end = m.cycle(&JointState::FRESH);
    let after_work = (-r.fatigue * f * 30.0).exp();
    assert!(rel(end.after_work.capacity, after_work) < 1e-14);
    assert!(rel(end.after_rest.capacity, capacity_after_rest(after_work, r.recovery, 30.0)) < 1e-14);
}

#[test]
fn steady_state_is_the_limit_of_many_cycles() {
    let r = Rates::paper();
    for rest in [30.0, 60.0] {
        for z in [-1.0, 0.0, 2.0] {
            let m = CycleModel::new(Schedule::new(30.0, rest).unwrap(), ratio(z), r, RecoveryMode::Paper).unwrap();
            let mut s = JointState::FRESH;
            for _ in 0..2000 {
                s = m.cycle(&s).after_rest;
            }
            let ss = m.steady_state();
            assert!(rel(s.capacity, ss.cycle_start) < 1e-12);
            assert!(rel(m.cycle(&s).after_work.capacity, ss.lowest) < 1e-12);
        }
    }
}

#[test]
fn holes_before_exhaustion_match_a_brute_force_simulation() {
    let r = Rates::paper();
    for rest in [0.0, 30.0, 60.0] {
        for z in [-2.0, -1.0, 0.0] {
            let f = ratio(z);
            let m = CycleModel::new(Schedule::new(30.0, rest).unwrap(), f, r, RecoveryMode::Paper).unwrap();
            // Brute force: 0.5 s exact steps, count holes completed before x ≤ f.
            let (mut s, mut holes, mut t) = (JointState::FRESH, 0u64, 0.0);
            let expected = 'sim: loop {
                for _ in 0..60 {
                    s = step(&s, &r, RecoveryMode::Paper, &Exertion { load_ratio: f, resting: false }, 0.5);
                    if s.capacity <= f {
                        break 'sim Some(holes);
                    }
                }
                holes += 1;
                s = step(&s, &r, RecoveryMode::Paper, &Exertion { load_ratio: f, resting: true }, rest.max(1e-300));
                t += 30.0 + rest;
                if t >= SHIFT {
                    break None;
                }
            };
            assert_eq!(m.holes_before_exhaustion(SHIFT), expected, "rest {rest} z {z}");
        }
    }
    // Continuous work: floor(ET / 30 s) holes.
    let f = ratio(0.0);
    let m = CycleModel::new(Schedule::new(30.0, 0.0).unwrap(), f, r, RecoveryMode::Paper).unwrap();
    assert_eq!(m.holes_before_exhaustion(SHIFT), Some((endurance_time(f, r.fatigue) / 30.0).floor() as u64));
}

#[test]
fn shortest_rest_is_the_boundary_of_sustainability() {
    let r = Rates::paper();
    for z in [-1.0, 0.0, 1.0, 2.0] {
        let f = ratio(z);
        for mode in [RecoveryMode::Paper, RecoveryMode::Simultaneous] {
            for horizon in [None, Some(SHIFT)] {
                let rest = shortest_rest(30.0, f, r, mode, horizon).unwrap();
                let sustain = |rest: f64| {
                    let m = CycleModel::new(Schedule::new(30.0, rest).unwrap(), f, r, mode).unwrap();
                    m.sustainable(horizon.map(|h| (h / m.schedule.period()).ceil() as u64))
                };
                if rest > 0.0 {
                    assert!(sustain(rest * (1.0 + 1e-6)), "z {z} {mode:?} {horizon:?}");
                    assert!(!sustain(rest * (1.0 - 1e-6)), "z {z} {mode:?} {horizon:?}");
                }
            }
        }
        // Paper mode, long run: the closed form equals the bisection's boundary
        // computed from the steady state (lowest capacity = f).
        let rest = shortest_rest(30.0, f, r, RecoveryMode::Paper, None).unwrap();
        let m = CycleModel::new(Schedule::new(30.0, rest).unwrap(), f, r, RecoveryMode::Paper).unwrap();
        assert!(rel(m.steady_state().lowest, f) < 1e-12);
    }
    // −2σ at 3.5 kg: ET = 37.6 s > 30 s, so one hole alone does not exhaust the
    // shoulder and some rest suffices; at f = 0.99 (ET = 0.6 s) no rest can help.
    assert!(shortest_rest(30.0, ratio(-2.0), r, RecoveryMode::Paper, None).is_ok());
    assert!(shortest_rest(30.0, 0.99, r, RecoveryMode::Paper, None).is_err());
}
