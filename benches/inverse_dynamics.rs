//! `cargo bench --bench inverse_dynamics`: the 5-joint recursive Newton–Euler
//! (`ArmDynamics::joint_torques`, the general algorithm) beside the pass
//! written for this chain (`torques::joint_torques`, given the posture's
//! `JointTrig`), static and moving; the trigonometry itself; and the full
//! per-input evaluation the FMU caches (torques + strengths + stress +
//! discomfort + hand position), forced by alternating an input.

#[path = "../bench/harness.rs"]
mod harness;

use std::hint::black_box;

use armfatigue::arm::dynamics::{ArmDynamics, ExternalLoads};
use armfatigue::arm::kinematics::JointTrig;
use armfatigue::arm::segments::BodySegments;
use armfatigue::arm::torques;
use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input};
use harness::bench;
use nalgebra::Vector3;

fn main() {
    let dynamics = ArmDynamics::new(BodySegments::from_body(70.0, 1.70).unwrap(), 9.81).unwrap();
    let q = *ArmInputs::default().q(); // drilling posture: q1 = -30 deg, q4 = -90 deg
    let zero = [0.0; 5];
    let loads = ExternalLoads { tool_mass: 3.5, tool_offset: 0.02, thrust: 24.525, hand_force: Vector3::zeros() };

    bench("joint_torques static (drilling posture)", || {
        black_box(dynamics.joint_torques(black_box(&q), black_box(&zero), black_box(&zero), black_box(&loads)));
    });
    let qd = [0.3, -0.2, 0.1, 0.5, -0.4];
    let qdd = [1.0, 0.5, -0.7, 2.0, 0.3];
    bench("joint_torques moving (qd, qdd != 0)", || {
        black_box(dynamics.joint_torques(black_box(&q), black_box(&qd), black_box(&qdd), black_box(&loads)));
    });
    bench("JointTrig::new (5 sin_cos)", || {
        black_box(JointTrig::new(black_box(&q)));
    });
    let trig = JointTrig::new(&q);
    bench("torques::joint_torques static (trig given)", || {
        black_box(torques::joint_torques(
            black_box(&dynamics),
            black_box(&trig),
            black_box(&zero),
            black_box(&zero),
            black_box(&loads),
        ));
    });
    bench("torques::joint_torques moving (trig given)", || {
        black_box(torques::joint_torques(
            black_box(&dynamics),
            black_box(&trig),
            black_box(&qd),
            black_box(&qdd),
            black_box(&loads),
        ));
    });

    // What a changed input costs the model: ArmModel::set_inputs re-evaluates
    // the Instant (inverse dynamics and everything derived from the posture).
    let mut model = ArmModel::new(ArmParameters::default()).unwrap();
    let a = ArmInputs::default().with(Input::LoadMass, 3.5);
    let b = ArmInputs::default().with(Input::LoadMass, 3.6);
    let mut flip = false;
    bench("ArmModel::set_inputs (changed: full evaluation)", || {
        flip = !flip;
        model.set_inputs(black_box(if flip { a } else { b })).unwrap();
    });
    black_box(model.instant().unwrap());
}
