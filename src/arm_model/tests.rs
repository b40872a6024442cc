//! The model's steps against the joint-level law, readers between a change
//! and a step, and refusals.

use super::*;
use crate::muscle::fatigue::RecoveryMode;

fn same(a: JointState, b: JointState) -> bool {
    a.capacity.to_bits() == b.capacity.to_bits() && a.fatigue_index.to_bits() == b.fatigue_index.to_bits()
}

/// `ArmModel::step` over a 30 s / 30 s cycle with an input change in the
/// middle equals stepping `fatigue::step` by hand, for every group, in both
/// recovery modes, with moments on every degree of freedom.
#[test]
fn model_steps_match_fatigue_step() {
    for mode in [RecoveryMode::Paper, RecoveryMode::Simultaneous] {
        let params = ArmParameters { recovery_mode: mode, ..ArmParameters::default() };
        let mut model = ArmModel::new(params).unwrap();
        let moved = ArmInputs::default().with(Input::LoadMass, 3.5).with(Input::Q2, 0.4).with(Input::Q3, -0.3).with(Input::Q5, 0.5);
        model.set_inputs(moved).unwrap();
        let p = *model.parameters();
        let mut state = [JointState::FRESH; N_GROUPS];
        for i in 0..3000u32 {
            if i == 1500 {
                model.set_input(Input::LoadMass, 1.0).unwrap();
            }
            model.set_resting(i % 600 >= 300);
            let dt = if i % 7 == 3 { 0.25 } else { 0.1 };
            let instant = model.instant().unwrap();
            for g in 0..N_GROUPS {
                let e = Exertion { load_ratio: instant.load_ratio(g), resting: model.inputs().resting };
                state[g] = fatigue::step(&state[g], &p.rates[g], p.recovery_mode, &e, dt);
            }
            model.step(dt, false).unwrap();
            for g in 0..N_GROUPS {
                assert!(same(model.state()[g], state[g]), "{mode:?}, step {i}, group {g}");
            }
        }
        let loaded = model.instant().unwrap().loading.loaded;
        assert!(loaded.count_ones() >= 4, "moments on several degrees of freedom: {loaded:b}");
    }
}

/// A reader between an input change and the next step sees the new
/// inputs' values, computed without being kept; the step keeps them.
#[test]
fn readers_see_changed_inputs_before_the_step() {
    let mut model = ArmModel::new(ArmParameters::default()).unwrap();
    let before = model.tau();
    model.set_input(Input::LoadMass, 3.5).unwrap();
    let mut fresh = ArmModel::new(ArmParameters::default()).unwrap();
    fresh.set_inputs(ArmInputs::default().with(Input::LoadMass, 3.5)).unwrap();
    let expected = fresh.tau();
    assert_ne!(before, expected);
    assert_eq!(model.tau(), expected);
    assert!(model.computed.torques().is_none(), "a reader keeps nothing");
    model.step(0.1, false).unwrap();
    assert_eq!(model.computed.torques(), Some(&expected));
}

/// An input outside its range, or a state a step would overflow, is
/// refused and changes nothing.
#[test]
fn overflow_is_refused() {
    let mut model = ArmModel::new(ArmParameters::default()).unwrap();
    let inputs = *model.inputs();
    assert!(matches!(model.set_input(Input::Qd2, 1e200), Err(Error::OutOfRange { .. })));
    assert_eq!(*model.inputs(), inputs);
    // 60 N·m external on a weak shoulder for a day: U overflows.
    let params = ArmParameters { load_source: LoadSource::External, ..ArmParameters::default() };
    let mut z = [0.0; N_GROUPS];
    z[SHOULDER] = -4.0;
    let mut model = ArmModel::new(ArmParameters { strength_z: z, ..params }).unwrap();
    model.set_input(Input::moment(crate::muscle::groups::Dof::ShoulderFlexion), 60.0).unwrap();
    let state = model.state();
    let err = model.step(86_400.0, false).unwrap_err();
    assert!(err.to_string().contains("shoulder_flexion"), "{err}");
    assert_eq!(model.state(), state);
}

/// Only the groups that can change are stepped: an unloaded, rested group
/// keeps its state bit for bit, and the mask follows the states.
#[test]
fn rested_unloaded_groups_are_not_stepped() {
    let params = ArmParameters { load_source: LoadSource::External, ..ArmParameters::default() };
    let mut model = ArmModel::new(params).unwrap();
    model.set_input(Input::moment(crate::muscle::groups::Dof::ElbowFlexion), -20.0).unwrap();
    model.step(10.0, false).unwrap();
    assert_eq!(model.unrecovered, 1 << Group::ElbowExtension as usize);
    for g in Group::ALL.into_iter().filter(|&g| g != Group::ElbowExtension) {
        assert_eq!(model.state()[g as usize], JointState::FRESH, "{g:?}");
    }
    model.set_resting(true);
    model.step(3600.0, false).unwrap();
    assert_eq!(model.state()[Group::ElbowExtension as usize].capacity, 1.0);
    assert_eq!(model.unrecovered, 0);
}

/// A finite input or parameter that would overflow the dynamics is refused,
/// never read as a zero load (max(0, NaN) = 0), and changes nothing.
#[test]
fn overflowing_inputs_and_parameters_are_errors() {
    let mut model = ArmModel::new(ArmParameters::default()).unwrap();
    let (inputs, state) = (*model.inputs(), model.state());
    for (input, value) in [(Input::Qd2, 1e200), (Input::LoadMass, 1e308), (Input::Thrust, 1e308)] {
        assert!(model.set_input(input, value).is_err(), "{input:?} = {value}");
    }
    assert_eq!(*model.inputs(), inputs);
    assert_eq!(model.state(), state);
    for params in [
        ArmParameters { gravity: 1e308, ..ArmParameters::default() },
        ArmParameters { tool_offset: 1e308, ..ArmParameters::default() },
    ] {
        assert!(ArmModel::new(params).is_err());
    }
    let params = ArmParameters { load_source: LoadSource::External, ..ArmParameters::default() };
    let mut model = ArmModel::new(params).unwrap();
    for dof in crate::muscle::groups::Dof::ALL {
        assert!(model.set_input(Input::moment(dof), 1e160).is_err());
        assert!(model.set_input(Input::moment(dof), f64::NAN).is_err());
    }
    assert_eq!(model.loading().unwrap().loads, [0.0; N_GROUPS]);
}
