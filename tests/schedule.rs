//! Work–rest cycles (Fig. 10–11) against a step-by-step simulation and the
//! closed forms of Eq. 2 and Eq. 4.

mod common;

use armfatigue::muscle::endurance::{capacity_after_rest, endurance_time};
use armfatigue::muscle::fatigue::{step, Exertion, JointState, Rates, RecoveryMode};
use armfatigue::muscle::schedule::{shortest_rest, CycleModel, Schedule, SHIFT};
use armfatigue::muscle::strength::TABLE5_SHOULDER;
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

mod shift {
    use super::rel;
    use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input, ELBOW, SHOULDER};
    use armfatigue::muscle::fatigue::{JointState, Rates};
    use armfatigue::muscle::schedule::{holes_in_shift, run_shift, Schedule, SHIFT};

    fn arm(mass: f64, height: f64, z: [f64; 2], load: f64) -> ArmModel {
        let params = ArmParameters { body_mass: mass, body_height: height, strength_z: z, ..ArmParameters::default() };
        let mut m = ArmModel::new(params).unwrap();
        m.set_inputs(ArmInputs::default().with(Input::LoadMass, load)).unwrap();
        m
    }

    /// The exhaustion time and holes of one joint from the closed forms of the
    /// paper's mode, written out here: Eq. 2 while drilling, x → x e^{−k f w};
    /// Eq. 3 while resting, x → 1 − (1 − x) e^{−R r}; within the hole that
    /// exhausts, x e^{−k f t} = f at t = ln(x/f)/(k f).
    fn closed_form(f: f64, work: f64, rest: f64, holes: u64) -> Option<(f64, u64)> {
        let r = Rates::paper();
        let mut x: f64 = 1.0;
        for hole in 0..holes {
            let after_work = x * (-r.fatigue * f * work).exp();
            if after_work <= f {
                let t = if x <= f { 0.0 } else { (x / f).ln() / (r.fatigue * f) };
                return Some((hole as f64 * (work + rest) + t, hole));
            }
            x = 1.0 - (1.0 - after_work) * (-r.recovery * rest).exp();
        }
        None
    }

    #[test]
    fn a_shift_ends_where_the_closed_forms_say() {
        let mut exhausted = [0; 2];
        let mut completed = 0;
        for (mass, height) in [(70.0, 1.70), (85.5, 1.756), (55.0, 1.55)] {
            for z in [[-2.0, -2.0], [0.0, -1.5], [1.0, 0.5], [2.5, 2.5]] {
                for load in [2.5, 3.5] {
                    for rest in [0.0, 5.0, 10.0, 30.0, 60.0] {
                        let mut m = arm(mass, height, z, load);
                        let schedule = Schedule::new(30.0, rest).unwrap();
                        let n = holes_in_shift(&schedule, SHIFT);
                        let i = m.instant().unwrap();
                        let ends = [SHOULDER, ELBOW].map(|j| closed_form(i.load_ratio(j), 30.0, rest, n));
                        let out = run_shift(&mut m, &schedule, SHIFT).unwrap();
                        let case = format!("{mass} kg {height} m z {z:?} {load} kg rest {rest}");
                        assert_eq!(out.holes_planned, n, "{case}");
                        let first = ends.iter().flatten().map(|e| e.0).fold(f64::INFINITY, f64::min);
                        match out.exhaustion {
                            None => {
                                assert!(ends.iter().all(Option::is_none), "{case}: {ends:?}");
                                assert_eq!(out.holes_completed, n);
                                completed += 1;
                            }
                            Some(e) => {
                                assert!(rel(e.time, first) < 1e-9, "{case}: {} vs {first}", e.time);
                                for j in [SHOULDER, ELBOW] {
                                    let gives_out = ends[j].is_some_and(|(t, _)| rel(t, first) < 1e-9);
                                    assert_eq!(e.joints[j], gives_out, "{case}: joint {j}");
                                    if gives_out {
                                        assert_eq!(out.holes_completed, ends[j].unwrap().1, "{case}");
                                        exhausted[j] += 1;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        // The grid covers both outcomes and both limiting joints.
        assert!(completed > 0 && exhausted[SHOULDER] > 0, "{completed} {exhausted:?}");
    }

    #[test]
    fn continuous_work_exhausts_at_the_endurance_time() {
        // Table 6, 2.5 kg, z = 0: the shoulder's endurance 233.984 s.
        let mut m = arm(70.0, 1.70, [0.0; 2], 2.5);
        let out = run_shift(&mut m, &Schedule::new(30.0, 0.0).unwrap(), SHIFT).unwrap();
        let e = out.exhaustion.unwrap();
        assert!(rel(e.time, 233.984) < 5e-4, "{}", e.time);
        assert_eq!(e.joints, [true, false]);
        assert_eq!(out.holes_completed, 7);
        // The arm is left at exhaustion, its `resting` input as on entry.
        let s = m.state()[SHOULDER].capacity;
        assert!(rel(s, m.instant().unwrap().load_ratio(SHOULDER)) < 1e-15);
        assert!(!m.inputs().resting);
    }

    #[test]
    fn a_load_above_the_strength_stops_at_time_zero() {
        let mut m = arm(70.0, 1.70, [-4.0, 0.0], 3.5);
        let out = run_shift(&mut m, &Schedule::new(30.0, 30.0).unwrap(), SHIFT).unwrap();
        assert_eq!(out.exhaustion.map(|e| (e.time, e.joints)), Some((0.0, [true, false])));
        assert_eq!(out.holes_completed, 0);
    }

    #[test]
    fn holes_are_those_whose_work_fits() {
        let s = |rest| Schedule::new(30.0, rest).unwrap();
        assert_eq!(holes_in_shift(&s(30.0), SHIFT), 480);
        assert_eq!(holes_in_shift(&s(0.0), SHIFT), 960);
        assert_eq!(holes_in_shift(&s(30.0), 29.0), 0);
        assert_eq!(holes_in_shift(&s(30.0), 30.0), 1);
        assert_eq!(holes_in_shift(&s(30.0), 90.0), 2);
        assert_eq!(holes_in_shift(&s(1e9), SHIFT), 1);
    }

    #[test]
    fn bad_arguments_change_nothing() {
        let mut m = arm(70.0, 1.70, [0.0; 2], 3.5);
        m.set_state([JointState { capacity: 0.8, fatigue_index: 3.0 }; 2]).unwrap();
        m.set_resting(true);
        for (work, rest, duration) in
            [(0.0, 1.0, 10.0), (30.0, -1.0, 10.0), (30.0, 1.0, f64::NAN), (f64::NAN, 1.0, 1.0)]
        {
            let schedule = Schedule { work, rest };
            assert!(run_shift(&mut m, &schedule, duration).is_err(), "{work} {rest} {duration}");
            assert_eq!(m.state(), [JointState { capacity: 0.8, fatigue_index: 3.0 }; 2]);
            assert!(m.inputs().resting);
        }
    }
}
