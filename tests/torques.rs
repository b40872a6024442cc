//! The Newton–Euler pass written for this chain (`arm::torques`), the shared
//! joint trigonometry (`JointTrig`) and the chain-specific hand position
//! against the general recursive Newton–Euler and kinematics of `dynamics`
//! and `kinematics`, which tests/dynamics.rs checks against Euler–Lagrange
//! and the statics Jᵀ F and tests/base_motion.rs against MuJoCo and a
//! Newton–Euler of its own; and the model that uses them against both.

mod common;

use armfatigue::arm::base::BaseMotion;
use armfatigue::arm::dynamics::{ArmDynamics, ExternalLoads};
use armfatigue::arm::kinematics::{ArmChain, JointTrig, N_JOINTS};
use armfatigue::arm::segments::BodySegments;
use armfatigue::arm::torques;
use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input};
use common::Rng;
use nalgebra::Vector3;

/// `|a − b| ≤ 1e-12 max(1, |b|)` componentwise: 1e-12 relative, 1e-12 N·m
/// absolute near zero.
fn within_1e12(a: &[f64; N_JOINTS], b: &[f64; N_JOINTS]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1.0))
}

type Case = (ArmDynamics, [f64; 5], [f64; 5], [f64; 5], ExternalLoads, BaseMotion);

/// One random case: the arm, posture, velocities, accelerations, loads and
/// the torso's motion. Every fourth arm is still (q̇ = q̈ = 0), every third
/// has no hand force, every fifth has segments of its own (centre of mass
/// off the middle, three different principal moments), every seventh no
/// gravity. The torso, by `i mod 6`: still and upright; leaning only;
/// accelerating only; both; turning only (ω, or ω and ω̇); everything.
fn case(rng: &mut Rng, i: usize) -> Case {
    let segments = if i.is_multiple_of(5) {
        rng.segments()
    } else {
        BodySegments::from_body(rng.next(30.0, 150.0), rng.next(1.4, 2.1)).unwrap()
    };
    let gravity = if i.is_multiple_of(7) { 0.0 } else { rng.next(0.0, 20.0) };
    let dynamics = ArmDynamics::new(segments, gravity).unwrap();
    let q = rng.array(-3.2, 3.2);
    let (qd, qdd) =
        if i.is_multiple_of(4) { ([0.0; 5], [0.0; 5]) } else { (rng.array(-4.0, 4.0), rng.array(-20.0, 20.0)) };
    let mut loads = rng.loads();
    if i.is_multiple_of(3) {
        loads.hand_force = Vector3::zeros();
    }
    let full = rng.base();
    let still = BaseMotion::default();
    let base = match i % 6 {
        0 => still,
        1 => BaseMotion { pitch: full.pitch, roll: full.roll, ..still },
        2 => BaseMotion { acceleration: full.acceleration, ..still },
        3 => BaseMotion { angular_velocity: [0.0; 3], angular_acceleration: [0.0; 3], ..full },
        4 if i.is_multiple_of(4) => BaseMotion { angular_velocity: full.angular_velocity, ..still },
        4 => BaseMotion {
            angular_velocity: full.angular_velocity,
            angular_acceleration: full.angular_acceleration,
            ..still
        },
        _ => full,
    };
    (dynamics, q, qd, qdd, loads, base)
}

#[test]
fn specialised_newton_euler_equals_the_general_one() {
    let mut rng = Rng(9);
    let (mut worst, mut exact, n) = (0.0_f64, 0, 3000);
    for i in 0..n {
        let (dynamics, q, qd, qdd, loads, base) = case(&mut rng, i);
        let general = dynamics.joint_torques(&q, &qd, &qdd, &loads, &base);
        let special = torques::joint_torques(&dynamics, &JointTrig::new(&q), &qd, &qdd, &loads, &base);
        assert!(within_1e12(&special, &general), "case {i}: {special:?} vs {general:?}");
        let scale = general.iter().fold(1.0_f64, |s, v| s.max(v.abs()));
        worst = worst.max(special.iter().zip(&general).fold(0.0_f64, |e, (a, b)| e.max((a - b).abs())) / scale);
        exact += usize::from(special == general);
    }
    eprintln!("{n} cases: worst difference {worst:e} (relative to max(1, |τ|)); {exact} equal to the bit");
    // The pass leaves out only products by zero and keeps the order of the
    // others, so it rounds as the general one does, the torso moving or not.
    assert_eq!(exact, n, "the specialised pass no longer rounds as the general one");
}

/// A torso whose motion is NaN anywhere gives NaN torques, in both passes:
/// no NaN is read as "still".
#[test]
fn non_finite_base_motion_gives_non_finite_torques() {
    let dynamics = ArmDynamics::with_standard_gravity(BodySegments::from_body(70.0, 1.7).unwrap()).unwrap();
    let (q, loads) = ([0.1, 0.4, 0.2, -1.0, 0.3], ExternalLoads::default());
    let trig = JointTrig::new(&q);
    for k in 0..11 {
        for bad in [f64::NAN, f64::INFINITY] {
            let mut base = BaseMotion::default();
            match k {
                0 => base.pitch = bad,
                1 => base.roll = bad,
                2..=4 => base.acceleration[k - 2] = bad,
                5..=7 => base.angular_velocity[k - 5] = bad,
                _ => base.angular_acceleration[k - 8] = bad,
            }
            assert!(!base.is_at_rest() && base.validate().is_err(), "{base:?}");
            let special = torques::joint_torques(&dynamics, &trig, &[0.0; 5], &[0.0; 5], &loads, &base);
            let general = dynamics.joint_torques(&q, &[0.0; 5], &[0.0; 5], &loads, &base);
            assert!(special.iter().any(|t| t.is_nan()), "{base:?}: {special:?}");
            assert!(general.iter().any(|t| t.is_nan()), "{base:?}: {general:?}");
        }
    }
    // −0 is still and upright, and gives the same torques as +0.
    let minus_zero = BaseMotion {
        pitch: -0.0,
        roll: -0.0,
        acceleration: [-0.0, -0.0, -0.0],
        angular_velocity: [-0.0, 0.0, -0.0],
        angular_acceleration: [0.0, -0.0, -0.0],
    };
    assert!(minus_zero.is_at_rest() && !minus_zero.rotates());
    let at = |b: &BaseMotion| torques::joint_torques(&dynamics, &trig, &[0.5; 5], &[0.0; 5], &loads, b);
    assert_eq!(at(&minus_zero), at(&BaseMotion::default()));
}

#[test]
fn non_finite_posture_gives_non_finite_torques() {
    let dynamics = ArmDynamics::with_standard_gravity(BodySegments::from_body(70.0, 1.7).unwrap()).unwrap();
    let loads = ExternalLoads::default();
    for bad in [f64::NAN, f64::INFINITY] {
        let q = [0.1, bad, 0.2, -1.0, 0.3];
        let tau = torques::joint_torques(
            &dynamics,
            &JointTrig::new(&q),
            &[0.0; 5],
            &[0.0; 5],
            &loads,
            &BaseMotion::default(),
        );
        assert!(tau.iter().any(|t| t.is_nan()), "{tau:?}");
    }
}

#[test]
fn joint_trig_updates_only_what_changed_and_equals_a_fresh_one() {
    let mut rng = Rng(5);
    let mut q = rng.array(-3.2, 3.2);
    let mut trig = JointTrig::new(&q);
    let same = |a: &JointTrig, b: &JointTrig| {
        (0..N_JOINTS).all(|j| {
            let ((sa, ca), (sb, cb)) = (a.sin_cos(j), b.sin_cos(j));
            sa.to_bits() == sb.to_bits() && ca.to_bits() == cb.to_bits() && a.q()[j].to_bits() == b.q()[j].to_bits()
        })
    };
    for i in 0..500 {
        // Change a random subset of the joints; now and then to −0, +0 or NaN.
        for qj in q.iter_mut() {
            if rng.next(0.0, 1.0) < 0.4 {
                *qj = match i % 11 {
                    3 => -0.0,
                    4 => 0.0,
                    5 => f64::NAN,
                    _ => rng.next(-3.2, 3.2),
                };
            }
        }
        trig.update(&q);
        assert!(same(&trig, &JointTrig::new(&q)), "update {i}: {trig:?}");
    }
    // By definition: θ_j = q_j + θ_ini,j of Table 3, the quarter turns exact:
    // sin(q − π/2) = −cos q, cos(q − π/2) = sin q (cos(−π/2) in floating
    // point would be 6.1e-17).
    let t = JointTrig::new(&[0.0, 0.0, 0.0, 0.5, -0.25]);
    assert_eq!(t.sin_cos(0), (-1.0, 0.0));
    let (s, c) = 0.3f64.sin_cos();
    assert_eq!(JointTrig::new(&[0.3, 0.0, 0.0, 0.0, 0.0]).sin_cos(0), (-c, s));
    assert_eq!(t.sin_cos(3), 0.5f64.sin_cos());
    assert_eq!(t.sin_cos(4), (-0.25f64).sin_cos());
}

#[test]
fn chain_hand_position_equals_the_composed_frames() {
    let mut rng = Rng(11);
    for _ in 0..1000 {
        let chain = ArmChain::new(rng.next(0.1, 0.6), rng.next(0.1, 0.5)).unwrap();
        let q = rng.array(-3.2, 3.2);
        let trig = JointTrig::new(&q);
        // Same products in the same order: equal to the bit (up to the sign of a zero).
        assert_eq!(chain.hand_of(&trig), chain.hand_position(&q), "q = {q:?}");
    }
}

/// The model's cached evaluation, moved joint by joint through `set_input`
/// (so that its trigonometry is brought up to date one joint at a time),
/// gives the general algorithms' torques and hand position.
#[test]
fn model_evaluation_equals_the_general_algorithms() {
    let mut rng = Rng(3);
    let mut model = ArmModel::new(ArmParameters::default()).unwrap();
    let params = *model.parameters();
    let inputs = ArmInputs::default()
        .with(Input::LoadMass, 3.5)
        .with(Input::ForceX, 1.0)
        .with(Input::ForceY, -2.0)
        .with(Input::ForceZ, 3.0);
    model.set_inputs(inputs).unwrap();
    for i in 0..400 {
        let j = i % N_JOINTS;
        model.set_input(Input::q(j), rng.next(-2.0, 1.0)).unwrap();
        if i.is_multiple_of(3) {
            model.set_input(Input::qd(j), rng.next(-2.0, 2.0)).unwrap();
        }
        if i.is_multiple_of(50) {
            let still = (0..N_JOINTS).fold(*model.inputs(), |x, k| x.with(Input::qd(k), 0.0));
            model.set_inputs(still).unwrap();
        }
        let x = *model.inputs();
        let loads = ExternalLoads {
            tool_mass: x.get(Input::LoadMass),
            tool_offset: params.tool_offset,
            thrust: x.get(Input::Thrust),
            hand_force: (*x.hand_force()).into(),
        };
        let instant = model.instant().unwrap();
        let general = model.dynamics().joint_torques(x.q(), x.qd(), x.qdd(), &loads, &BaseMotion::default());
        assert_eq!(instant.tau, general, "step {i}");
        if i.is_multiple_of(7) {
            // a step keeps the torques; what it keeps is what was computed
            model.step(0.1, false).unwrap();
            assert_eq!(model.instant().unwrap().tau, instant.tau, "step {i}, kept");
        }
        let hand = model.dynamics().chain().hand_position(x.q());
        assert_eq!(instant.hand, [hand.x, hand.y, hand.z], "step {i}");
    }
}
