//! The arm on a moving torso (`arm::base`): the signs of pitch, roll and the
//! shoulder's acceleration by closed forms, and the torques of random arms,
//! postures, loads and torso motions against two oracles that share no code
//! with `src/` (tests/python/base_oracle.py, run in the project's venv):
//!
//! - tilted and accelerating, not turning: a recursive Newton–Euler of its
//!   own on a fixed base under the equivalent gravity `Rᵀ (0, 0, −g) − a`;
//! - turning as well: MuJoCo's inverse dynamics (`mj_rne`) of the same chain
//!   under a free-floating torso.
//!
//! Both to 1e-9 N·m. The venv is `.venv` of the repository (`make venv`), or
//! the interpreter named by `ARMFATIGUE_PYTHON`; without it the test fails.

mod common;

use approx::assert_relative_eq;
use armfatigue::arm::base::BaseMotion;
use armfatigue::arm::dynamics::{ArmDynamics, ExternalLoads};
use armfatigue::arm::kinematics::{JointTrig, N_JOINTS};
use armfatigue::arm::segments::{BodySegments, Segment};
use armfatigue::arm::torques;
use common::Rng;
use nalgebra::Vector3;
use serde_json::{json, Value};
use std::io::Write;
use std::process::{Command, Stdio};

const G: f64 = 9.81;

fn paper_arm() -> ArmDynamics {
    ArmDynamics::new(BodySegments::from_body(70.0, 1.70).unwrap(), G).unwrap()
}

/// Both passes; they must agree to the bit (tests/torques.rs), so the
/// closed forms below check both.
fn tau(d: &ArmDynamics, q: &[f64; 5], loads: &ExternalLoads, base: &BaseMotion) -> [f64; 5] {
    let general = d.joint_torques(q, &[0.0; 5], &[0.0; 5], loads, base);
    let special = torques::joint_torques(d, &JointTrig::new(q), &[0.0; 5], &[0.0; 5], loads, base);
    assert_eq!(general, special);
    special
}

/// First moment of the hanging arm about the shoulder per unit field, kg·m:
/// `m_u c_u + m_f (h_u + c_f)`.
fn arm_moment(s: &BodySegments) -> f64 {
    let (u, f) = (&s.upper_arm, &s.forearm);
    u.mass * u.com + f.mass * (u.length + f.com)
}

#[test]
fn gravity_in_the_base_frame() {
    // Rᵀ (0, 0, −g) with R = Ry(p) Rx(r): the third row of R is
    // (−sin p, cos p sin r, cos p cos r).
    let (p, r) = (0.3_f64, -0.7_f64);
    let base = BaseMotion { pitch: p, roll: r, ..BaseMotion::default() };
    let g_b = base.gravity_in_base(G);
    let expected = -G * Vector3::new(-p.sin(), p.cos() * r.sin(), p.cos() * r.cos());
    assert_relative_eq!(g_b, expected, epsilon = 1e-15);
    assert_relative_eq!(g_b.norm(), G, epsilon = 1e-14);
    // (B3): v̇₀ = a − g_b; upright and still it is (0, 0, g) exactly.
    let a = Vector3::new(1.0, -2.0, 0.5);
    let moving = BaseMotion { acceleration: a.into(), ..base };
    assert_relative_eq!(moving.linear_acceleration(G), a - g_b, epsilon = 1e-15);
    assert_eq!(BaseMotion::default().linear_acceleration(G), Vector3::new(0.0, 0.0, G));
    assert!(BaseMotion::default().is_at_rest() && !BaseMotion::default().rotates());
    assert!(!base.is_at_rest() && !base.rotates());
}

/// Eleven consecutive reals in the order of the fields (`repr(C)`), so an
/// importer's inputs can hold it as they are.
#[test]
fn base_motion_is_eleven_consecutive_reals() {
    let b = BaseMotion {
        pitch: 1.0,
        roll: 2.0,
        acceleration: [3.0, 4.0, 5.0],
        angular_velocity: [6.0, 7.0, 8.0],
        angular_acceleration: [9.0, 10.0, 11.0],
    };
    assert_eq!(std::mem::size_of::<BaseMotion>(), 11 * std::mem::size_of::<f64>());
    // SAFETY: a repr(C) struct of eleven f64 (size checked above) read as [f64; 11].
    let as_array: [f64; 11] = unsafe { std::mem::transmute(b) };
    assert_eq!(as_array, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0]);
}

/// Leaning forward by θ, the hanging arm swings forward (toward flexion)
/// under `g sin θ`; the shoulder and the elbow hold it with extension
/// torques, τ > 0 (flexion is negative q): τ1 = g sin θ · (first moment),
/// τ4 = g sin θ · m_f c_f. Nothing turns the other joints.
#[test]
fn leaning_forward_loads_the_extensors_of_the_hanging_arm() {
    let d = paper_arm();
    let s = *d.segments();
    for theta in [0.2_f64, 0.5, 1.0] {
        let t = tau(&d, &[0.0; 5], &ExternalLoads::default(), &BaseMotion { pitch: theta, ..BaseMotion::default() });
        assert_relative_eq!(t[0], G * theta.sin() * arm_moment(&s), max_relative = 1e-12);
        assert_relative_eq!(t[3], G * theta.sin() * s.forearm.mass * s.forearm.com, max_relative = 1e-12);
        assert!(t[0] > 0.0 && t[3] > 0.0);
        for j in [1, 2, 4] {
            assert!(t[j].abs() < 1e-12, "{t:?}");
        }
    }
}

/// Leaning to the right by φ pulls the hanging right arm away from the body
/// (abduction is negative q2: joint 2's axis points forward); joint 2 holds
/// it with τ2 = g sin φ · (first moment).
#[test]
fn leaning_right_abducts_the_hanging_arm() {
    let d = paper_arm();
    let s = *d.segments();
    for phi in [0.3_f64, -0.6] {
        let t = tau(&d, &[0.0; 5], &ExternalLoads::default(), &BaseMotion { roll: phi, ..BaseMotion::default() });
        assert_relative_eq!(t[1], G * phi.sin() * arm_moment(&s), max_relative = 1e-12);
        for j in [0, 2, 3, 4] {
            assert!(t[j].abs() < 1e-12, "{t:?}");
        }
    }
}

/// The shoulder accelerating forward at a leaves the hanging arm behind;
/// the shoulder holds it with a flexion torque, τ1 = −a · (first moment).
/// Accelerating upward at a adds to gravity: with the arm held forward
/// horizontally (q1 = −90°) the load is (g + a)/g times the still one.
#[test]
fn the_shoulder_accelerating_is_an_inertial_field() {
    let d = paper_arm();
    let s = *d.segments();
    let a = 3.0;
    let forward = BaseMotion { acceleration: [a, 0.0, 0.0], ..BaseMotion::default() };
    let t = tau(&d, &[0.0; 5], &ExternalLoads::default(), &forward);
    assert_relative_eq!(t[0], -a * arm_moment(&s), max_relative = 1e-12);
    assert_relative_eq!(t[3], -a * s.forearm.mass * s.forearm.com, max_relative = 1e-12);

    let q = [-std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0, 0.0];
    let loads = ExternalLoads { tool_mass: 2.5, ..ExternalLoads::default() };
    let still = tau(&d, &q, &loads, &BaseMotion::default());
    let up = tau(&d, &q, &loads, &BaseMotion { acceleration: [0.0, 0.0, a], ..BaseMotion::default() });
    for j in [0, 3] {
        assert_relative_eq!(up[j], still[j] * (G + a) / G, max_relative = 1e-12);
    }
}

/// The torso turning about the vertical, the upper arm hanging and the
/// forearm held forward (q4 = −90°). The elbow is on the trunk axis, so the
/// forearm's centre runs on a circle of radius c_f about it.
/// - Angular acceleration ω̇: joint 3 (humeral rotation, axis vertical
///   through shoulder and elbow) turns the upper arm about its own axis and
///   the forearm about a transverse one, `τ3 = (I_zz,u + I_xx,f + m_f c_f²) ω̇`.
/// - Steady ω: the forearm's centripetal force, `m_f ω² c_f` toward the
///   axis, acts along the forearm's line at the elbow's depth h_u below the
///   shoulder: only the shoulder's flexion axis feels it,
///   `τ1 = τ1(still) + m_f ω² c_f h_u`; every `ω × I ω` is 0 (ω is along a
///   principal axis of both segments).
#[test]
fn turning_about_the_vertical() {
    let d = paper_arm();
    let s = *d.segments();
    let (u, f) = (&s.upper_arm, &s.forearm);
    let q = [0.0, 0.0, 0.0, -std::f64::consts::FRAC_PI_2, 0.0];
    let none = ExternalLoads::default();
    let still = tau(&d, &q, &none, &BaseMotion::default());
    let wd = 2.0;
    let spin = BaseMotion { angular_acceleration: [0.0, 0.0, wd], ..BaseMotion::default() };
    let t = tau(&d, &q, &none, &spin);
    // Eq. 9's cylinder has I_xx = I_yy, so which transverse axis is vertical does not matter.
    assert_relative_eq!(t[2], (u.inertia.z + f.inertia.x + f.mass * f.com * f.com) * wd, max_relative = 1e-12);
    let w = 3.0;
    let steady = BaseMotion { angular_velocity: [0.0, 0.0, w], ..BaseMotion::default() };
    let t = tau(&d, &q, &none, &steady);
    assert_relative_eq!(t[0] - still[0], f.mass * w * w * f.com * u.length, max_relative = 1e-12);
    for j in 1..N_JOINTS {
        assert_relative_eq!(t[j], still[j], epsilon = 1e-12);
    }
}

#[test]
fn segment_parameters_are_checked_with_their_names() {
    let ok = Segment::new(1.466, 0.2685, 0.1905, [0.008, 0.008, 0.001]).unwrap();
    let message = |r: armfatigue::Result<Segment>| r.unwrap_err().to_string();
    assert!(message(Segment::new(0.0, 0.27, 0.1, [0.01, 0.01, 0.001])).contains("segment mass"));
    assert!(message(Segment::new(1.0, -0.27, 0.1, [0.01, 0.01, 0.001])).contains("segment length"));
    assert!(message(Segment::new(1.0, 0.27, 0.3, [0.01, 0.01, 0.001])).contains("within the segment"));
    assert!(message(Segment::new(1.0, 0.27, f64::NAN, [0.01, 0.01, 0.001])).contains("centre of mass"));
    assert!(message(Segment::new(1.0, 0.27, 0.1, [0.01, 0.0, 0.001])).contains("I_yy"));
    let triangle = message(Segment::new(1.0, 0.27, 0.1, [0.01, 0.004, 0.005]));
    assert!(triangle.contains("I_xx") && triangle.contains("triangle inequality"), "{triangle}");
    assert!(message(Segment::new(1.0, 0.27, 0.1, [0.1, 0.1, 0.001])).contains("mass * length^2"));
    assert!(message(Segment::new(600.0, 0.27, 0.1, [0.01, 0.01, 0.001])).contains("(0, 500] kg"));
    let mut bad = BodySegments { upper_arm: ok, forearm: ok };
    bad.forearm.com = 0.3;
    let e = ArmDynamics::new(bad, G).unwrap_err().to_string();
    assert!(e.contains("forearm centre of mass"), "{e}");
    let mut bad = BodySegments { upper_arm: ok, forearm: ok };
    bad.upper_arm.inertia.z = 0.02;
    assert!(ArmDynamics::new(bad, G).unwrap_err().to_string().contains("upper arm inertia I_zz"));
}

// ------------------------------------------------------------ the oracles

fn segment_json(s: &Segment) -> Value {
    json!({ "mass": s.mass, "length": s.length, "com": s.com, "inertia": [s.inertia.x, s.inertia.y, s.inertia.z] })
}

struct Case {
    dynamics: ArmDynamics,
    q: [f64; 5],
    qd: [f64; 5],
    qdd: [f64; 5],
    loads: ExternalLoads,
    base: BaseMotion,
}

impl Case {
    fn json(&self, rng: &mut Rng) -> Value {
        let (s, l, b) = (self.dynamics.segments(), &self.loads, &self.base);
        let v = |x: &Vector3<f64>| json!([x.x, x.y, x.z]);
        json!({
            "upper_arm": segment_json(&s.upper_arm), "forearm": segment_json(&s.forearm),
            "q": self.q, "qd": self.qd, "qdd": self.qdd,
            "tool_mass": l.tool_mass, "tool_offset": l.tool_offset, "thrust": l.thrust, "hand_force": v(&l.hand_force),
            "pitch": b.pitch, "roll": b.roll, "acceleration": b.acceleration,
            "angular_velocity": b.angular_velocity, "angular_acceleration": b.angular_acceleration,
            // The torso's own velocity: no torque may depend on it.
            "shoulder_velocity": v(&rng.vector(-3.0, 3.0)),
        })
    }
}

/// `n` random cases, ten per arm and tool (the oracle builds a MuJoCo model
/// for each): every third arm the paper's (Eq. 7–9 of a random body), the
/// others segments of their own; every fourth case still joints; the torso
/// `tilted` only, or moving in every way.
fn cases(rng: &mut Rng, n: usize, tilted: bool) -> Vec<Case> {
    let (mut dynamics, mut tool) = (paper_arm(), ExternalLoads::default());
    (0..n)
        .map(|i| {
            if i % 10 == 0 {
                tool = rng.loads();
                let segments = if i % 30 == 0 {
                    BodySegments::from_body(rng.next(40.0, 120.0), rng.next(1.5, 2.0)).unwrap()
                } else {
                    rng.segments()
                };
                dynamics = ArmDynamics::new(segments, G).unwrap();
            }
            let q = rng.array(-3.2, 3.2);
            let (qd, qdd) =
                if i % 4 == 0 { ([0.0; 5], [0.0; 5]) } else { (rng.array(-4.0, 4.0), rng.array(-20.0, 20.0)) };
            let loads = ExternalLoads { tool_mass: tool.tool_mass, tool_offset: tool.tool_offset, ..rng.loads() };
            let base = if tilted { rng.tilted_base() } else { rng.base() };
            Case { dynamics, q, qd, qdd, loads, base }
        })
        .collect()
}

fn python() -> std::path::PathBuf {
    match std::env::var_os("ARMFATIGUE_PYTHON") {
        Some(p) => p.into(),
        None => std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python"),
    }
}

/// Runs tests/python/base_oracle.py on `cases`; its JSON answer.
fn oracle(cases: &[Case], rng: &mut Rng) -> Value {
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/base_oracle.py");
    let request = json!({ "gravity": G, "cases": cases.iter().map(|c| c.json(rng)).collect::<Vec<_>>() });
    let py = python();
    let mut child = Command::new(&py)
        .arg(&script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run {}: {e} (make venv builds it, or set ARMFATIGUE_PYTHON)", py.display()));
    // A script that stops early (a missing package) closes its stdin: its
    // stderr below says why.
    let _ = child.stdin.take().unwrap().write_all(request.to_string().as_bytes());
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{} {} failed (python/requirements.txt has what it needs: make venv):\n{}",
        py.display(),
        script.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("the oracle's answer is JSON")
}

/// Largest |τ − τ_oracle| over the cases, N·m, for both passes.
fn worst(cases: &[Case], answers: &Value) -> f64 {
    let answers = answers.as_array().unwrap();
    assert_eq!(answers.len(), cases.len());
    let mut worst = 0.0_f64;
    for (i, (c, a)) in cases.iter().zip(answers).enumerate() {
        let expected: Vec<f64> = a.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let general = c.dynamics.joint_torques(&c.q, &c.qd, &c.qdd, &c.loads, &c.base);
        let special = torques::joint_torques(&c.dynamics, &JointTrig::new(&c.q), &c.qd, &c.qdd, &c.loads, &c.base);
        for j in 0..N_JOINTS {
            let e = (special[j] - expected[j]).abs().max((general[j] - expected[j]).abs());
            assert!(e <= 1e-9, "case {i}, joint {}: {special:?} vs oracle {expected:?}", j + 1);
            worst = worst.max(e);
        }
    }
    worst
}

#[test]
fn tilted_accelerating_torso_equals_a_fixed_base_under_the_equivalent_gravity() {
    let mut rng = Rng(1919);
    let cases = cases(&mut rng, 1000, true);
    let answer = oracle(&cases, &mut rng);
    let w = worst(&cases, &answer["rnea"]);
    eprintln!("1000 tilted, accelerating torsos: worst |τ − τ_RNEA(g_eq)| = {w:e} N·m");
    // MuJoCo's free torso gives the same.
    let w = worst(&cases, &answer["mujoco"]);
    eprintln!("the same against MuJoCo {}: worst {w:e} N·m", answer["mujoco_version"]);
}

#[test]
fn turning_torso_equals_mujoco_free_floating_inverse_dynamics() {
    let mut rng = Rng(2002);
    let cases = cases(&mut rng, 1000, false);
    let answer = oracle(&cases, &mut rng);
    assert!(answer["rnea"].as_array().unwrap().iter().all(Value::is_null));
    let w = worst(&cases, &answer["mujoco"]);
    eprintln!("1000 turning torsos against MuJoCo {}: worst |τ − τ_MuJoCo| = {w:e} N·m", answer["mujoco_version"]);
}
