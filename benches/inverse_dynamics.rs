//! `cargo bench --bench inverse_dynamics`: the 5-joint recursive Newton–Euler
//! (`ArmDynamics::joint_torques`, the general algorithm) beside the pass
//! written for this chain (`torques::joint_torques`, given the posture's
//! `JointTrig`), static and moving, on the paper's still, upright torso and
//! on a moving one (`BaseMotion`); the trigonometry itself; and the full
//! per-input evaluation the FMU caches (torques + strengths + stress +
//! discomfort + hand position), forced by alternating an input.
//!
//! With `BENCH_CALLS=N` in the environment nothing is timed: the benchmarks
//! the filter selects run their body exactly N times, so that callgrind
//! counts instructions per call from two run lengths,
//! `(Ir(N2) − Ir(N1)) / (N2 − N1)`, e.g.
//! `BENCH_CALLS=100000 valgrind --tool=callgrind target/release/deps/inverse_dynamics-… 'torques::joint_torques static'`.

#[path = "../bench/harness.rs"]
mod harness;

use std::hint::black_box;

use armfatigue::arm::base::BaseMotion;
use armfatigue::arm::dynamics::{ArmDynamics, ExternalLoads};
use armfatigue::arm::kinematics::JointTrig;
use armfatigue::arm::segments::BodySegments;
use armfatigue::arm::torques;
use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input};
use nalgebra::Vector3;

/// [`harness::bench`], or with `BENCH_CALLS=N` `f` called N times untimed
/// (when the filter, the first argument that is not a flag, selects `name`).
fn bench<F: FnMut()>(name: &str, mut f: F) {
    match std::env::var("BENCH_CALLS").ok().and_then(|n| n.parse::<u64>().ok()) {
        None => {
            harness::bench(name, f);
        }
        Some(n) => {
            if std::env::args().skip(1).find(|a| !a.starts_with('-')).is_none_or(|p| name.contains(&p)) {
                for _ in 0..n {
                    f();
                }
            }
        }
    }
}

/// `torques::joint_torques` as one call, as the model makes it
/// (`#[inline(always)]` would otherwise spread it into each benchmark's loop).
#[inline(never)]
fn specialised(
    dynamics: &ArmDynamics,
    trig: &JointTrig,
    qd: &[f64; 5],
    qdd: &[f64; 5],
    loads: &ExternalLoads,
    base: &BaseMotion,
) -> [f64; 5] {
    torques::joint_torques(dynamics, trig, qd, qdd, loads, base)
}

fn main() {
    let dynamics = ArmDynamics::new(BodySegments::from_body(70.0, 1.70).unwrap(), 9.81).unwrap();
    let q = *ArmInputs::default().q(); // drilling posture: q1 = -30 deg, q4 = -90 deg
    let zero = [0.0; 5];
    let loads = ExternalLoads { tool_mass: 3.5, tool_offset: 0.02, thrust: 24.525, hand_force: Vector3::zeros() };
    let rest = BaseMotion::default();
    // A running torso: leaning 10° forward and 3° to the right, the shoulder
    // bouncing, the trunk turning.
    let leaning = BaseMotion { pitch: 0.17, roll: 0.05, acceleration: [0.8, -0.3, 4.0], ..BaseMotion::default() };
    let turning = BaseMotion { angular_velocity: [0.2, -0.4, 1.5], angular_acceleration: [-1.0, 2.0, 8.0], ..leaning };

    bench("joint_torques static (drilling posture)", || {
        black_box(dynamics.joint_torques(
            black_box(&q),
            black_box(&zero),
            black_box(&zero),
            black_box(&loads),
            black_box(&rest),
        ));
    });
    let qd = [0.3, -0.2, 0.1, 0.5, -0.4];
    let qdd = [1.0, 0.5, -0.7, 2.0, 0.3];
    bench("joint_torques moving (qd, qdd != 0)", || {
        black_box(dynamics.joint_torques(
            black_box(&q),
            black_box(&qd),
            black_box(&qdd),
            black_box(&loads),
            black_box(&rest),
        ));
    });
    bench("joint_torques moving, torso turning", || {
        black_box(dynamics.joint_torques(
            black_box(&q),
            black_box(&qd),
            black_box(&qdd),
            black_box(&loads),
            black_box(&turning),
        ));
    });
    bench("JointTrig::new (5 sin_cos)", || {
        black_box(JointTrig::new(black_box(&q)));
    });
    let trig = JointTrig::new(&q);
    let special = |qd: &[f64; 5], qdd: &[f64; 5], base: &BaseMotion| {
        black_box(specialised(
            black_box(&dynamics),
            black_box(&trig),
            black_box(qd),
            black_box(qdd),
            black_box(&loads),
            black_box(base),
        ));
    };
    bench("torques::joint_torques static (trig given)", || special(&zero, &zero, &rest));
    bench("torques::joint_torques moving (trig given)", || special(&qd, &qdd, &rest));
    bench("torques::joint_torques static, torso leaning and accelerating", || special(&zero, &zero, &leaning));
    bench("torques::joint_torques moving, torso leaning and accelerating", || special(&qd, &qdd, &leaning));
    bench("torques::joint_torques static, torso turning", || special(&zero, &zero, &turning));
    bench("torques::joint_torques moving, torso turning", || special(&qd, &qdd, &turning));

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
