//! Independent checks of `segments`, `kinematics` and `dynamics`.
//!
//! Everything the library is compared with is recomputed here from the paper
//! (Table 3, Eq. 6–9), from Table 5 and from the segment values of two OpenSim
//! models (Hamner, Seth & Delp 2010's subject 02; OpenSim's arm26), with code
//! that shares nothing with
//! `src/`: the forward kinematics below composes elementary 4×4 transforms,
//! it is generic over a scalar so that it runs on a tiny complex type, and
//! derivatives are taken by complex-step differentiation,
//! `f'(x) = Im f(x + i h) / h`, which has no subtraction error: with
//! `h = 1e-30` the results are exact to rounding, so the dynamics is checked
//! to 1e-9 relative.

// Index loops over small fixed matrices read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

mod common;

use approx::assert_relative_eq;
use armfatigue::arm::base::BaseMotion;
use armfatigue::arm::dynamics::{ArmDynamics, ExternalLoads};
use armfatigue::arm::kinematics::{ArmChain, N_JOINTS};
use armfatigue::arm::segments::{ArmSegmentParameters, BodySegments, Segment, SegmentParameters};
use common::Rng;
use nalgebra::Vector3;
use std::f64::consts::FRAC_PI_2;
use std::ops::{Add, Mul, Neg, Sub};

const G: f64 = 9.81;
const BODY_MASS: f64 = 70.0;
const BODY_HEIGHT: f64 = 1.70;
const STEP: f64 = 1e-30;

// ---------------------------------------------------------------- scalars

/// What the test kinematics needs of a number.
trait Num: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self> {
    fn of(x: f64) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
}

impl Num for f64 {
    fn of(x: f64) -> Self {
        x
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
}

/// `re + i im`, only what complex-step differentiation needs.
#[derive(Clone, Copy, Debug)]
struct Cx {
    re: f64,
    im: f64,
}

impl Add for Cx {
    type Output = Cx;
    fn add(self, o: Cx) -> Cx {
        Cx { re: self.re + o.re, im: self.im + o.im }
    }
}
impl Sub for Cx {
    type Output = Cx;
    fn sub(self, o: Cx) -> Cx {
        Cx { re: self.re - o.re, im: self.im - o.im }
    }
}
impl Mul for Cx {
    type Output = Cx;
    fn mul(self, o: Cx) -> Cx {
        Cx { re: self.re * o.re - self.im * o.im, im: self.re * o.im + self.im * o.re }
    }
}
impl Neg for Cx {
    type Output = Cx;
    fn neg(self) -> Cx {
        Cx { re: -self.re, im: -self.im }
    }
}
impl Num for Cx {
    fn of(x: f64) -> Self {
        Cx { re: x, im: 0.0 }
    }
    fn sin(self) -> Self {
        Cx { re: self.re.sin() * self.im.cosh(), im: self.re.cos() * self.im.sinh() }
    }
    fn cos(self) -> Self {
        Cx { re: self.re.cos() * self.im.cosh(), im: -self.re.sin() * self.im.sinh() }
    }
}

/// `q + i h dir`.
fn perturbed(q: &[f64; 5], dir: &[f64; 5]) -> [Cx; 5] {
    std::array::from_fn(|k| Cx { re: q[k], im: STEP * dir[k] })
}

fn unit(k: usize) -> [f64; 5] {
    std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 })
}

// ------------------------------------------------------ test kinematics

type V3<T> = [T; 3];
type M3<T> = [[T; 3]; 3];
type M4<T> = [[T; 4]; 4];

fn mat4<T: Num>(rows: [[f64; 4]; 4]) -> M4<T> {
    rows.map(|r| r.map(T::of))
}

fn mul4<T: Num>(a: &M4<T>, b: &M4<T>) -> M4<T> {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..4).fold(T::of(0.0), |s, k| s + a[i][k] * b[k][j])))
}

fn rot_x<T: Num>(a: T) -> M4<T> {
    let (c, s, o, l) = (a.cos(), a.sin(), T::of(0.0), T::of(1.0));
    [[l, o, o, o], [o, c, -s, o], [o, s, c, o], [o, o, o, l]]
}

fn rot_z<T: Num>(a: T) -> M4<T> {
    let (c, s, o, l) = (a.cos(), a.sin(), T::of(0.0), T::of(1.0));
    [[c, -s, o, o], [s, c, o, o], [o, o, l, o], [o, o, o, l]]
}

fn trans<T: Num>(x: f64, z: f64) -> M4<T> {
    mat4([[1.0, 0.0, 0.0, x], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, z], [0.0, 0.0, 0.0, 1.0]])
}

/// The test model's arm: masses, lengths, centres of mass from the
/// proximal joint, principal moments about them (link axes, z along the segment).
struct Arm {
    m_u: f64,
    m_f: f64,
    h_u: f64,
    h_f: f64,
    c_u: f64,
    c_f: f64,
    i_u: [f64; 3],
    i_f: [f64; 3],
}

/// The arm of the paper, retyped from Eq. 7–9 (radii h/8, centres at mid-length).
fn arm() -> Arm {
    let (h_u, h_f) = (0.186 * BODY_HEIGHT, 0.146 * BODY_HEIGHT);
    let (m_u, m_f) = (0.549 * 0.051 * BODY_MASS, 0.451 * 0.051 * BODY_MASS);
    let (i_u, i_f) = (cylinder(m_u, 0.125 * h_u, h_u), cylinder(m_f, 0.125 * h_f, h_f));
    Arm { m_u, m_f, h_u, h_f, c_u: h_u / 2.0, c_f: h_f / 2.0, i_u, i_f }
}

/// An arm of random segments: the test model's and the library's from the
/// same numbers.
fn random_arm(rng: &mut Rng) -> (Arm, BodySegments) {
    let mut one = || {
        let (m, h) = (rng.next(0.5, 4.0), rng.next(0.15, 0.45));
        let c = rng.next(0.0, 1.0) * h;
        // A uniform box's principal moments, long side along z.
        let (a, b, l) = (rng.next(0.02, 0.15), rng.next(0.02, 0.15), rng.next(0.5, 1.2) * h);
        (m, h, c, [m * (b * b + l * l) / 12.0, m * (a * a + l * l) / 12.0, m * (a * a + b * b) / 12.0])
    };
    let ((m_u, h_u, c_u, i_u), (m_f, h_f, c_f, i_f)) = (one(), one());
    let segments = BodySegments {
        upper_arm: Segment::new(m_u, h_u, c_u, i_u).unwrap(),
        forearm: Segment::new(m_f, h_f, c_f, i_f).unwrap(),
    };
    (Arm { m_u, m_f, h_u, h_f, c_u, c_f, i_u, i_f }, segments)
}

/// Frames 1..5 in base coordinates: `T_0j = Π Rx(α) Tx(d) Rz(q + θ_ini) Tz(r)`.
fn test_frames<T: Num>(arm: &Arm, q: &[T; 5]) -> [M4<T>; 5] {
    let alpha = [-FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2];
    let r = [0.0, 0.0, -arm.h_u, 0.0, 0.0];
    let theta_ini = [-FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, 0.0, 0.0];
    let mut t: M4<T> = mat4([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    std::array::from_fn(|j| {
        let step = mul4(&rot_x(T::of(alpha[j])), &trans(0.0, 0.0));
        let step = mul4(&step, &rot_z(q[j] + T::of(theta_ini[j])));
        t = mul4(&t, &mul4(&step, &trans(0.0, r[j])));
        t
    })
}

fn origin<T: Num>(t: &M4<T>) -> V3<T> {
    [t[0][3], t[1][3], t[2][3]]
}
fn z_axis<T: Num>(t: &M4<T>) -> V3<T> {
    [t[0][2], t[1][2], t[2][2]]
}
fn rot<T: Num>(t: &M4<T>) -> M3<T> {
    std::array::from_fn(|i| std::array::from_fn(|j| t[i][j]))
}
fn along<T: Num>(p: V3<T>, s: f64, d: V3<T>) -> V3<T> {
    std::array::from_fn(|i| p[i] + T::of(s) * d[i])
}
fn minus<T: Num>(a: V3<T>, b: V3<T>) -> V3<T> {
    std::array::from_fn(|i| a[i] - b[i])
}
fn cross<T: Num>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn dot<T: Num>(a: V3<T>, b: V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// A rigid body of the test model: mass, centre of mass, axes, principal inertia.
struct Body<T> {
    mass: f64,
    com: V3<T>,
    axes: M3<T>,
    inertia: [f64; 3],
    /// Index of the last joint that moves it.
    link: usize,
}

/// Cylinder inertia about its centre, z along the axis (Eq. 9).
fn cylinder(m: f64, r: f64, h: f64) -> [f64; 3] {
    let t = m * (3.0 * r * r + h * h) / 12.0;
    [t, t, m * r * r / 2.0]
}

/// The shoulder is o1, the elbow o3, the forearm runs from the elbow along
/// −z5 to the hand; each centre of mass is its distance from the proximal
/// joint along the segment.
fn bodies<T: Num>(arm: &Arm, q: &[T; 5], tool: f64, offset: f64) -> [Body<T>; 3] {
    let f = test_frames(arm, q);
    let (shoulder, elbow) = (origin(&f[0]), origin(&f[2]));
    let forearm_axis = z_axis(&f[4]).map(|v| -v);
    [
        Body {
            mass: arm.m_u,
            com: std::array::from_fn(|i| shoulder[i] + T::of(arm.c_u / arm.h_u) * (elbow[i] - shoulder[i])),
            axes: rot(&f[2]),
            inertia: arm.i_u,
            link: 2,
        },
        Body { mass: arm.m_f, com: along(elbow, arm.c_f, forearm_axis), axes: rot(&f[4]), inertia: arm.i_f, link: 4 },
        Body {
            mass: tool,
            com: along(elbow, arm.h_f + offset, forearm_axis),
            axes: rot(&f[4]),
            inertia: [0.0; 3],
            link: 4,
        },
    ]
}

fn hand<T: Num>(arm: &Arm, q: &[T; 5]) -> V3<T> {
    let f = test_frames(arm, q);
    along(origin(&f[4]), -arm.h_f, z_axis(&f[4]))
}

/// `∂p/∂q` by complex step, p a point of the test model (3 × 5, column k = ∂p/∂q_k).
fn point_jacobian(q: &[f64; 5], point: impl Fn(&[Cx; 5]) -> V3<Cx>) -> [[f64; 5]; 3] {
    let mut j = [[0.0; 5]; 3];
    for k in 0..5 {
        let p = point(&perturbed(q, &unit(k)));
        for i in 0..3 {
            j[i][k] = p[i].im / STEP;
        }
    }
    j
}

/// `−Σ Jᵀ F` for forces `F` at `point(q)`.
fn add_generalized(tau: &mut [f64; 5], jac: &[[f64; 5]; 3], force: [f64; 3]) {
    for k in 0..5 {
        tau[k] -= (0..3).map(|i| jac[i][k] * force[i]).sum::<f64>();
    }
}

// ------------------------------------------------------ Euler–Lagrange

/// `M(q) = Σ m Jvᵀ Jv + Jωᵀ R I Rᵀ Jω`, Jacobians of the test frames
/// (column k: `z_k × (c − o_k)`, `z_k`, for the joints that move the body).
fn mass_matrix<T: Num>(arm: &Arm, q: &[T; 5], tool: f64, offset: f64) -> [[T; 5]; 5] {
    let f = test_frames(arm, q);
    let mut m = [[T::of(0.0); 5]; 5];
    for b in bodies(arm, q, tool, offset) {
        let jv: [V3<T>; 5] = std::array::from_fn(|k| {
            if k <= b.link {
                cross(z_axis(&f[k]), minus(b.com, origin(&f[k])))
            } else {
                [T::of(0.0); 3]
            }
        });
        let jw: [V3<T>; 5] = std::array::from_fn(|k| if k <= b.link { z_axis(&f[k]) } else { [T::of(0.0); 3] });
        // Angular Jacobian in body axes: Rᵀ z_k; then I is diagonal.
        let jb: [V3<T>; 5] = std::array::from_fn(|k| {
            std::array::from_fn(|a| (0..3).fold(T::of(0.0), |s, i| s + b.axes[i][a] * jw[k][i]))
        });
        for r in 0..5 {
            for c in 0..5 {
                let rot_part = (0..3).fold(T::of(0.0), |s, a| s + T::of(b.inertia[a]) * jb[r][a] * jb[c][a]);
                m[r][c] = m[r][c] + T::of(b.mass) * dot(jv[r], jv[c]) + rot_part;
            }
        }
    }
    m
}

/// `V = −Σ m g·c` in the uniform field `g` (base coordinates; `(0, 0, −g)`
/// for the paper's still, upright torso).
fn potential<T: Num>(arm: &Arm, q: &[T; 5], tool: f64, offset: f64, g: [f64; 3]) -> T {
    bodies(arm, q, tool, offset)
        .iter()
        .fold(T::of(0.0), |v, b| v - T::of(b.mass) * (0..3).fold(T::of(0.0), |s, i| s + T::of(g[i]) * b.com[i]))
}

/// `τ = M q̈ + (Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q) + ∂V/∂q − J_handᵀ F_hand` in the field `g`.
fn euler_lagrange(q: &[f64; 5], qd: &[f64; 5], qdd: &[f64; 5], loads: &ExternalLoads, g: [f64; 3]) -> [f64; 5] {
    euler_lagrange_of(&arm(), q, qd, qdd, loads, g)
}

fn euler_lagrange_of(
    a: &Arm,
    q: &[f64; 5],
    qd: &[f64; 5],
    qdd: &[f64; 5],
    loads: &ExternalLoads,
    g: [f64; 3],
) -> [f64; 5] {
    let (tool, off) = (loads.tool_mass, loads.tool_offset);
    let m = mass_matrix(a, &q.map(f64::of), tool, off);
    let m_dot = mass_matrix(a, &perturbed(q, qd), tool, off);
    let mut tau = [0.0; 5];
    for r in 0..5 {
        for c in 0..5 {
            tau[r] += m[r][c] * qdd[c] + m_dot[r][c].im / STEP * qd[c];
        }
    }
    for k in 0..5 {
        let mk = mass_matrix(a, &perturbed(q, &unit(k)), tool, off);
        let quad: f64 =
            (0..5).flat_map(|r| (0..5).map(move |c| (r, c))).map(|(r, c)| qd[r] * mk[r][c].im * qd[c]).sum();
        tau[k] += -0.5 * quad / STEP + potential(a, &perturbed(q, &unit(k)), tool, off, g).im / STEP;
    }
    let f5 = test_frames(a, &q.map(f64::of));
    let z5 = z_axis(&f5[4]);
    let force = std::array::from_fn(|i| loads.thrust * z5[i] + loads.hand_force[i]);
    add_generalized(&mut tau, &point_jacobian(q, |q| hand(a, q)), force);
    tau
}

// ----------------------------------------------------------- helpers

fn dynamics() -> ArmDynamics {
    ArmDynamics::new(BodySegments::from_body(BODY_MASS, BODY_HEIGHT).unwrap(), G).unwrap()
}

/// `max_k |a_k − b_k| / max(1, max_k |b_k|)`: relative to the vector's scale,
/// since single components pass through zero.
fn rel_err(a: &[f64; 5], b: &[f64; 5]) -> f64 {
    let scale = b.iter().fold(1.0_f64, |s, v| s.max(v.abs()));
    a.iter().zip(b).fold(0.0_f64, |e, (x, y)| e.max((x - y).abs())) / scale
}

fn paper_posture() -> [f64; 5] {
    [-30f64.to_radians(), 0.0, 0.0, -90f64.to_radians(), 0.0]
}

fn drilling(tool_mass: f64) -> ExternalLoads {
    ExternalLoads { tool_mass, tool_offset: 0.02, thrust: 24.525, hand_force: Vector3::zeros() }
}

// -------------------------------------------------------------- tests

#[test]
fn segments_follow_eq_7_to_9() {
    let s = BodySegments::from_body(BODY_MASS, BODY_HEIGHT).unwrap();
    // Eq. 7: 0.451·0.051·70, 0.549·0.051·70. Eq. 8: 0.146·1.70, 0.186·1.70, r = h/8.
    assert_relative_eq!(s.forearm.mass, 1.61007, max_relative = 1e-12);
    assert_relative_eq!(s.upper_arm.mass, 1.95993, max_relative = 1e-12);
    assert_relative_eq!(s.forearm.length, 0.2482, max_relative = 1e-12);
    assert_relative_eq!(s.upper_arm.length, 0.3162, max_relative = 1e-12);
    assert_relative_eq!(s.forearm.com, 0.1241, max_relative = 1e-12);
    assert_relative_eq!(s.upper_arm.com, 0.1581, max_relative = 1e-12);
    // Eq. 9 with r_f = 0.031025, r_u = 0.039525 m: m(3r² + h²)/12 and m r²/2, worked by hand.
    let (u, f) = (s.upper_arm.inertia, s.forearm.inertia);
    assert_relative_eq!(u[0], 0.017_095_345_186_4, max_relative = 1e-10);
    assert_relative_eq!(u[1], 0.017_095_345_186_4, max_relative = 1e-10);
    assert_relative_eq!(u[2], 0.001_530_926_434_6, max_relative = 1e-10);
    assert_relative_eq!(f[0], 0.008_652_904_190_1, max_relative = 1e-10);
    assert_relative_eq!(f[1], 0.008_652_904_190_1, max_relative = 1e-10);
    assert_relative_eq!(f[2], 0.000_774_886_942_4, max_relative = 1e-10);
    assert_eq!(s, BodySegments::from_parameters(BODY_MASS, BODY_HEIGHT, &ArmSegmentParameters::default()).unwrap());
}

/// The segments of two OpenSim models, as their users bring them (the
/// models' own masses, joint-to-joint lengths and the forearm's centre of
/// mass): what is given is kept, the rest follows from it (a centre at
/// mid-length, Eq. 9's cylinder of the given mass and length with r = h/8),
/// and what is not given of a segment comes from body mass and height.
#[test]
fn segments_of_opensim_models() {
    let cylinder_of = |m: f64, h: f64| cylinder(m, 0.125 * h, h);
    // Hamner, Seth & Delp 2010, subject 02 (65.9 kg, 1.83 m).
    let given = ArmSegmentParameters {
        upper_arm: SegmentParameters { mass: Some(1.782), length: Some(0.2724), ..SegmentParameters::default() },
        forearm: SegmentParameters {
            mass: Some(1.466),
            length: Some(0.2685),
            com: Some(0.1905),
            ..SegmentParameters::default()
        },
    };
    let s = BodySegments::from_parameters(65.9, 1.83, &given).unwrap();
    assert_eq!((s.upper_arm.mass, s.upper_arm.length, s.upper_arm.com), (1.782, 0.2724, 0.2724 / 2.0));
    assert_eq!((s.forearm.mass, s.forearm.length, s.forearm.com), (1.466, 0.2685, 0.1905));
    assert_relative_eq!(Vector3::from(cylinder_of(1.782, 0.2724)), s.upper_arm.inertia, max_relative = 1e-15);
    assert_relative_eq!(Vector3::from(cylinder_of(1.466, 0.2685)), s.forearm.inertia, max_relative = 1e-15);
    // OpenSim's arm26: only the forearm's mass and centre and the upper arm's
    // mass and length given; the forearm's length is Eq. 8's, 0.146 H.
    let given = ArmSegmentParameters {
        upper_arm: SegmentParameters { mass: Some(1.8646), length: Some(0.2907), ..SegmentParameters::default() },
        forearm: SegmentParameters { mass: Some(1.5343), com: Some(0.1815), ..SegmentParameters::default() },
    };
    let s = BodySegments::from_parameters(70.0, 1.70, &given).unwrap();
    assert_relative_eq!(s.forearm.length, 0.146 * 1.70, max_relative = 1e-15);
    assert_relative_eq!(Vector3::from(cylinder_of(1.5343, 0.146 * 1.70)), s.forearm.inertia, max_relative = 1e-15);
    // Its elbow at 90° (forearm horizontal, upper arm hanging): the forearm's
    // weight at its centre, 1.5343 × 9.81 × 0.1815 = 2.7319 N·m (≈ 2.73).
    let d = ArmDynamics::new(s, G).unwrap();
    let tau = d.joint_torques(
        &[0.0, 0.0, 0.0, -FRAC_PI_2, 0.0],
        &[0.0; 5],
        &[0.0; 5],
        &ExternalLoads::default(),
        &BaseMotion::default(),
    );
    assert_relative_eq!(tau[3], -1.5343 * G * 0.1815, max_relative = 1e-12);
    assert_relative_eq!(-tau[3], 2.73, epsilon = 0.005);
    // A given inertia is taken as given; one given out of the segment is an error, named.
    let given = ArmSegmentParameters {
        forearm: SegmentParameters { inertia: Some([0.009, 0.008, 0.0012]), ..SegmentParameters::default() },
        ..ArmSegmentParameters::default()
    };
    assert_eq!(
        BodySegments::from_parameters(70.0, 1.7, &given).unwrap().forearm.inertia,
        Vector3::new(0.009, 0.008, 0.0012)
    );
    let given = ArmSegmentParameters {
        forearm: SegmentParameters { com: Some(0.26), ..SegmentParameters::default() },
        ..ArmSegmentParameters::default()
    };
    let e = BodySegments::from_parameters(70.0, 1.7, &given).unwrap_err().to_string();
    assert!(e.contains("forearm centre of mass") && e.contains("0.26"), "{e}");
}

/// A torso that leans and accelerates but does not turn is, for the arm, a
/// still base in the uniform field `Rᵀ (0, 0, −g) − a` (R = Ry(pitch)
/// Rx(roll), built here from elementary rotations): the library's
/// Newton–Euler with the base motion against the test model's
/// Euler–Lagrange in that field, random segments of their own.
#[test]
fn tilted_accelerating_base_equals_euler_lagrange_in_the_equivalent_field() {
    let mut rng = Rng(77);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        let (a, segments) = random_arm(&mut rng);
        let dynamics = ArmDynamics::new(segments, G).unwrap();
        let (pitch, roll) = (rng.next(-1.3, 1.3), rng.next(-1.3, 1.3));
        let acc = [rng.next(-15.0, 15.0), rng.next(-15.0, 15.0), rng.next(-15.0, 15.0)];
        let base = BaseMotion { pitch, roll, acceleration: acc, ..BaseMotion::default() };
        let (c, s) = (roll.cos(), roll.sin());
        let rx = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
        let (c, s) = (pitch.cos(), pitch.sin());
        let ry = [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]];
        let r: [[f64; 3]; 3] =
            std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| ry[i][k] * rx[k][j]).sum()));
        let field: [f64; 3] = std::array::from_fn(|i| r[2][i] * -G - acc[i]);
        let (q, qd, qdd) = (rng.array(-3.2, 3.2), rng.array(-4.0, 4.0), rng.array(-20.0, 20.0));
        let loads = rng.loads();
        let lib = dynamics.joint_torques(&q, &qd, &qdd, &loads, &base);
        worst = worst.max(rel_err(&lib, &euler_lagrange_of(&a, &q, &qd, &qdd, &loads, field)));
    }
    eprintln!("tilted, accelerating base against Euler–Lagrange: worst relative error {worst:e}");
    assert!(worst < 1e-9, "mismatch {worst:e}");
}

#[test]
fn arm_hangs_down_at_zero() {
    let chain = ArmChain::new(0.3162, 0.2482).unwrap();
    let q = [0.0; 5];
    let e = chain.elbow_position(&q);
    let h = chain.hand_position(&q);
    assert_relative_eq!(e, Vector3::new(0.0, 0.0, -0.3162), epsilon = 1e-15);
    assert_relative_eq!(h, Vector3::new(0.0, 0.0, -0.5644), epsilon = 1e-15);
    assert_relative_eq!(chain.forearm_axis(&q), Vector3::new(0.0, 0.0, -1.0), epsilon = 1e-15);
    let f = chain.frames(&q);
    assert_relative_eq!(f.pos[0], Vector3::zeros(), epsilon = 1e-15);
    assert_relative_eq!(f.pos[1], Vector3::zeros(), epsilon = 1e-15);
    for j in 2..5 {
        assert_relative_eq!(f.pos[j], e, epsilon = 1e-15);
    }
}

#[test]
fn paper_posture_by_trigonometry() {
    let s = BodySegments::from_body(BODY_MASS, BODY_HEIGHT).unwrap();
    let chain = ArmChain::from_segments(&s);
    let q = paper_posture();
    let (c, sn) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    // Upper arm 30° forward of straight down; forearm 90° further, i.e. 30° above horizontal.
    let elbow = Vector3::new(0.3162 * sn, 0.0, -0.3162 * c);
    let axis = Vector3::new(c, 0.0, sn);
    assert_relative_eq!(chain.elbow_position(&q), elbow, epsilon = 1e-15);
    assert_relative_eq!(chain.elbow_position(&q), Vector3::new(0.1581, 0.0, -0.273_837), epsilon = 1e-6);
    assert_relative_eq!(chain.forearm_axis(&q), axis, epsilon = 1e-15);
    assert_relative_eq!(chain.hand_position(&q), elbow + 0.2482 * axis, epsilon = 1e-15);
}

#[test]
fn kinematics_match_test_frames_and_complex_step() {
    let a = arm();
    let chain = ArmChain::new(a.h_u, a.h_f).unwrap();
    let mut rng = Rng(7);
    let mut worst: f64 = 0.0;
    for _ in 0..60 {
        let q = rng.array(-3.2, 3.2);
        let (lib, test) = (chain.frames(&q), test_frames(&a, &q));
        for j in 0..N_JOINTS {
            for r in 0..3 {
                worst = worst.max((lib.pos[j][r] - test[j][r][3]).abs());
                for c in 0..3 {
                    worst = worst.max((lib.rot[j][(r, c)] - test[j][r][c]).abs());
                }
            }
        }
        // Jacobian of a point 0.1 m down the forearm, against ∂p/∂q and ω from Ṙ Rᵀ.
        let jac = chain.jacobian(&q, 0.1);
        let f = test_frames(&a, &q);
        let numeric =
            point_jacobian(&q, |q| along(origin(&test_frames(&a, q)[2]), -0.1, z_axis(&test_frames(&a, q)[4])));
        for k in 0..5 {
            let dr = test_frames(&a, &perturbed(&q, &unit(k)))[4].map(|r| r.map(|x| x.im / STEP));
            // ω̂ = (∂R/∂q_k) Rᵀ; ω = (ω̂32, ω̂13, ω̂21).
            let w = |i: usize, j: usize| (0..3).map(|m| dr[i][m] * f[4][j][m]).sum::<f64>();
            let omega = [w(2, 1), w(0, 2), w(1, 0)];
            for i in 0..3 {
                worst = worst.max((jac[(i, k)] - numeric[i][k]).abs());
                worst = worst.max((jac[(3 + i, k)] - omega[i]).abs());
            }
        }
    }
    assert!(worst < 1e-14, "kinematics mismatch {worst:e}");
}

#[test]
fn table_5_torques() {
    let dynamics = dynamics();
    let q = paper_posture();
    let a = arm();
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    for (tool, paper_shoulder, paper_elbow) in [(2.5, 23.043, 7.394), (3.5, 26.873, 9.672)] {
        let tau = dynamics.joint_torques(&q, &[0.0; 5], &[0.0; 5], &drilling(tool), &BaseMotion::default());
        // Hand statics in the sagittal plane: horizontal lever arms × weights;
        // the thrust along the forearm acts at RL3 from the shoulder, 0 from the elbow.
        let x_elbow = a.h_u * s;
        let shoulder = G
            * (a.m_u * x_elbow / 2.0 + a.m_f * (x_elbow + a.h_f / 2.0 * c) + tool * (x_elbow + (a.h_f + 0.02) * c))
            + 24.525 * a.h_u;
        let elbow = G * (a.m_f * a.h_f / 2.0 * c + tool * (a.h_f + 0.02) * c);
        // Loads extend the arm (positive q); the actuators hold in flexion: τ < 0.
        assert_relative_eq!(tau[0], -paper_shoulder, epsilon = 0.002);
        assert_relative_eq!(tau[3], -paper_elbow, epsilon = 0.002);
        assert_relative_eq!(tau[0], -shoulder, max_relative = 1e-12);
        assert_relative_eq!(tau[3], -elbow, max_relative = 1e-12);
        // All forces and lever arms lie in the x–z plane; joints 2, 3 and 5 have
        // axes in that plane, so no load turns them.
        for j in [1, 2, 4] {
            assert!(tau[j].abs() < 1e-12, "tau[{j}] = {}", tau[j]);
        }
        eprintln!("Table 5, {tool} kg: tau = {tau:?}; paper |tau1|, |tau4| = {paper_shoulder}, {paper_elbow}");
    }
}

#[test]
fn statics_equal_sum_of_jacobian_transpose_forces() {
    let dynamics = dynamics();
    let a = arm();
    let mut rng = Rng(2010);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        let q = rng.array(-3.2, 3.2);
        let loads = rng.loads();
        let lib = dynamics.joint_torques(&q, &[0.0; 5], &[0.0; 5], &loads, &BaseMotion::default());
        let mut expected = [0.0; 5];
        for b in 0..3 {
            let jac = point_jacobian(&q, |q| bodies(&a, q, loads.tool_mass, loads.tool_offset)[b].com);
            let mass = bodies(&a, &q, loads.tool_mass, loads.tool_offset)[b].mass;
            add_generalized(&mut expected, &jac, [0.0, 0.0, -mass * G]);
        }
        let z5 = z_axis(&test_frames(&a, &q)[4]);
        let hand_force = std::array::from_fn(|i| loads.thrust * z5[i] + loads.hand_force[i]);
        add_generalized(&mut expected, &point_jacobian(&q, |q| hand(&a, q)), hand_force);
        worst = worst.max(rel_err(&lib, &expected));
    }
    eprintln!("statics: worst relative error {worst:e}");
    assert!(worst < 1e-9, "statics mismatch {worst:e}");
}

#[test]
fn full_dynamics_equal_euler_lagrange() {
    let dynamics = dynamics();
    let mut rng = Rng(42);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        let (q, qd, qdd) = (rng.array(-3.2, 3.2), rng.array(-4.0, 4.0), rng.array(-20.0, 20.0));
        let loads = rng.loads();
        let lib = dynamics.joint_torques(&q, &qd, &qdd, &loads, &BaseMotion::default());
        worst = worst.max(rel_err(&lib, &euler_lagrange(&q, &qd, &qdd, &loads, [0.0, 0.0, -G])));
    }
    // Pure velocity terms (q̈ = 0, no gravity, no loads) are small: check them alone.
    let no_gravity = ArmDynamics::new(BodySegments::from_body(BODY_MASS, BODY_HEIGHT).unwrap(), 0.0).unwrap();
    for _ in 0..50 {
        let (q, qd) = (rng.array(-3.2, 3.2), rng.array(-4.0, 4.0));
        let loads = ExternalLoads { tool_mass: rng.next(0.0, 5.0), ..ExternalLoads::default() };
        let lib = no_gravity.joint_torques(&q, &qd, &[0.0; 5], &loads, &BaseMotion::default());
        let el = euler_lagrange(&q, &qd, &[0.0; 5], &loads, [0.0; 3]);
        let scale = el.iter().fold(1e-3_f64, |s, v| s.max(v.abs()));
        let err = lib.iter().zip(&el).fold(0.0_f64, |e, (x, y)| e.max((x - y).abs())) / scale;
        worst = worst.max(err);
    }
    eprintln!("Euler–Lagrange: worst relative error {worst:e}");
    assert!(worst < 1e-9, "dynamics mismatch {worst:e}");
}

#[test]
fn bad_parameters_are_errors() {
    for (m, h) in [
        (0.0, 1.7),
        (-70.0, 1.7),
        (f64::NAN, 1.7),
        (600.0, 1.7),
        (70.0, f64::NAN),
        (70.0, 0.0),
        (70.0, 3.5),
        (70.0, f64::INFINITY),
    ] {
        assert!(BodySegments::from_body(m, h).is_err(), "from_body({m}, {h})");
    }
    let s = BodySegments::from_body(BODY_MASS, BODY_HEIGHT).unwrap();
    for g in [f64::NAN, f64::INFINITY, -9.81] {
        assert!(ArmDynamics::new(s, g).is_err(), "gravity {g}");
    }
    let mut bad = s;
    bad.forearm.mass = 0.0;
    assert!(ArmDynamics::new(bad, G).is_err());
    let mut bad = s;
    bad.upper_arm.inertia.x = f64::NAN;
    assert!(ArmDynamics::new(bad, G).is_err());
    assert!(Segment::cylinder(1.0, -0.3, 0.04).is_err());
    assert!(ArmChain::new(f64::NAN, 0.25).is_err());
    assert!(ArmChain::new(0.3, 0.0).is_err());
    assert!(ExternalLoads { thrust: f64::NAN, ..ExternalLoads::default() }.validate().is_err());
    assert!(ExternalLoads { tool_mass: -1.0, ..ExternalLoads::default() }.validate().is_err());
    assert!(drilling(2.5).validate().is_ok());
    // Non-finite joint values do not panic; they give non-finite torques.
    let tau = dynamics().joint_torques(&[f64::NAN; 5], &[0.0; 5], &[0.0; 5], &drilling(2.5), &BaseMotion::default());
    assert!(tau.iter().any(|t| t.is_nan()));
}
