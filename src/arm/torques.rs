//! Joint torques of the 5-joint arm by a Newton–Euler pass written for its
//! chain (paper Sec. 4.4): the recursion of [`crate::arm::dynamics`] with every
//! product that this chain makes zero left out.
//!
//! What the chain fixes (Table 3, [`crate::arm::kinematics`]):
//! - every `α_j` is ±π/2 and every `d_j` is 0, so a link rotation
//!   `R_j = Rx(α_j) Rz(θ_j)` is a 2-D rotation by `θ_j` and a signed swap of
//!   two axes: `R v` and `Rᵀ v` take 4 products instead of 9;
//! - only joint 3 has `r ≠ 0`: the frame origins of links 1, 2, 4 and 5
//!   coincide with their parents', so only `v̇_3` and `n_2` carry a lever arm;
//! - links 1, 2 and 4 are massless, the centres of mass of links 3 and 5
//!   (and the tool, and the hand) lie on their link's z axis, and the
//!   segments' inertias are principal in the link axes (diagonal);
//! - only `z · n_0`, τ1, is needed from the last step of the backward pass.
//!
//! What the torso does ([`BaseMotion`], (B1)–(B3) of [`crate::arm::base`])
//! picks one of three passes:
//! - still and upright (the paper's case, checked by one `or` per value):
//!   `ω_0 = ω̇_0 = 0`, `v̇_0 = (0, 0, g)`, so link 1 moves only by its joint;
//! - tilted or accelerating but not turning: the same pass from `v̇_0` of (B3);
//! - turning: link 1 takes `ω_0` and `ω̇_0` as every other link takes its
//!   parent's (out of line, so the paper's case stays as small as it was).
//!
//! Within each, when every `q̇` and `q̈` is 0 and the torso does not turn,
//! the terms in `ω` and `ω̇`, all zero, are skipped. The remaining products
//! are taken in the order [`ArmDynamics::joint_torques_with`] takes them, so
//! the torques are those of the general algorithm (the tests hold them to it
//! within 1e-12 and count the cases equal to the bit).

use crate::arm::base::{all_zero, BaseMotion};
use crate::arm::dynamics::{ArmDynamics, ExternalLoads};
use crate::arm::kinematics::{JointTrig, N_JOINTS, SIN_ALPHA};
use nalgebra::Vector3;

/// `Rᵀ v` for the link rotation of [`crate::arm::kinematics::times_link`]:
/// `(c v₀ + σ s v₂, −s v₀ + σ c v₂, −σ v₁)`.
#[inline(always)]
fn into_link((sigma, s, c): (f64, f64, f64), v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(c * v.x + sigma * s * v.z, -s * v.x + sigma * c * v.z, -sigma * v.y)
}

/// `R v`: `(c v₀ − s v₁, −σ v₂, σ s v₀ + σ c v₁)`.
#[inline(always)]
fn out_of_link((sigma, s, c): (f64, f64, f64), v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(c * v.x + -s * v.y, -sigma * v.z, sigma * s * v.x + sigma * c * v.y)
}

/// Motion of a link frame in its own coordinates: `(ω, ω̇, v̇)`.
type Motion = (Vector3<f64>, Vector3<f64>, Vector3<f64>);

/// One step of the forward pass into link `j` with rotation `rot`:
/// `ω_j = Rᵀ ω + q̇ z`, `ω̇_j = Rᵀ ω̇ + q̈ z + (Rᵀ ω) × q̇ z`, `v̇_j = Rᵀ v̇'`,
/// where `v̇'` is the parent's `v̇` moved to the link origin (done by the
/// caller). A still arm (`MOVING = false`) keeps `ω = ω̇ = 0`.
#[inline(always)]
fn forward<const MOVING: bool>(
    rot: (f64, f64, f64),
    (w, wd, _): &Motion,
    vd: &Vector3<f64>,
    qd: f64,
    qdd: f64,
) -> Motion {
    if !MOVING {
        return (Vector3::zeros(), Vector3::zeros(), into_link(rot, vd));
    }
    let w_in = into_link(rot, w);
    let wd_in = into_link(rot, wd);
    (
        Vector3::new(w_in.x, w_in.y, w_in.z + qd),
        // (Rᵀ ω) × (0, 0, q̇) = (ω_y q̇, −ω_x q̇, 0).
        Vector3::new(wd_in.x + w_in.y * qd, wd_in.y - w_in.x * qd, wd_in.z + qdd),
        into_link(rot, vd),
    )
}

/// Inertial force of a point mass `m` at `(0, 0, l)` on the link axis:
/// `F = m (v̇ + ω̇ × c + ω × (ω × c))`; its moment `c × F = (−l F_y, l F_x, 0)`
/// is left to the caller.
#[inline(always)]
fn axial_point_force<const MOVING: bool>(m: f64, l: f64, (w, wd, vd): &Motion) -> Vector3<f64> {
    if !MOVING {
        return m * vd;
    }
    // ω × c = (ω_y l, −ω_x l, 0) =: u;  ω × u = (−ω_z u_y, ω_z u_x, ω_x u_y − ω_y u_x).
    let (ux, uy) = (w.y * l, -(w.x * l));
    m * Vector3::new(vd.x + wd.y * l - w.z * uy, vd.y - wd.x * l + w.z * ux, vd.z + (w.x * uy - w.y * ux))
}

/// Inertial wrench `(F, N)` of a body of mass `m`, centre `(0, 0, l)` and
/// principal moments `inertia` about its centre (link axes): the point mass
/// plus `I ω̇ + ω × I ω`, `I` diagonal.
#[inline(always)]
fn axial_body_wrench<const MOVING: bool>(
    m: f64,
    l: f64,
    inertia: &Vector3<f64>,
    motion: &Motion,
) -> (Vector3<f64>, Vector3<f64>) {
    let (w, wd, _) = motion;
    let f = axial_point_force::<MOVING>(m, l, motion);
    let n = Vector3::new(-(l * f.y), l * f.x, 0.0);
    if !MOVING {
        return (f, n);
    }
    (f, n + inertia.component_mul(wd) + w.cross(&inertia.component_mul(w)))
}

/// Actuator torques `τ` (N·m) of `dynamics`'s arm at the posture whose
/// trigonometry is `trig`, with velocities `qd` (rad/s), accelerations `qdd`
/// (rad/s²) and `loads`, the torso moving as `base` says:
/// [`ArmDynamics::joint_torques`] for this chain. Inlined into its caller
/// (the model has one call): the checks of the torso and the joints are
/// then all that is added to the paper's pass.
#[inline(always)]
pub fn joint_torques(
    dynamics: &ArmDynamics,
    trig: &JointTrig,
    qd: &[f64; N_JOINTS],
    qdd: &[f64; N_JOINTS],
    loads: &ExternalLoads,
    base: &BaseMotion,
) -> [f64; N_JOINTS] {
    if !base.is_at_rest() {
        return with_moving_base(dynamics, trig, (qd, qdd), loads, base);
    }
    let start = (Vector3::zeros(), Vector3::zeros(), Vector3::new(0.0, 0.0, dynamics.gravity()));
    if all_zero(&[qd[0], qd[1], qd[2], qd[3], qd[4], qdd[0], qdd[1], qdd[2], qdd[3], qdd[4]]) {
        torques::<false, false>(dynamics, trig, (qd, qdd), loads, &start)
    } else {
        torques::<true, false>(dynamics, trig, (qd, qdd), loads, &start)
    }
}

/// [`joint_torques`] with the torso not still or not upright: (B1)–(B3).
#[inline(never)]
fn with_moving_base(
    dynamics: &ArmDynamics,
    trig: &JointTrig,
    joints: (&[f64; N_JOINTS], &[f64; N_JOINTS]),
    loads: &ExternalLoads,
    base: &BaseMotion,
) -> [f64; N_JOINTS] {
    let start = (
        Vector3::from(base.angular_velocity),
        Vector3::from(base.angular_acceleration),
        base.linear_acceleration(dynamics.gravity()),
    );
    if base.rotates() {
        torques::<true, true>(dynamics, trig, joints, loads, &start)
    } else if all_zero(joints.0.iter().chain(joints.1)) {
        torques::<false, false>(dynamics, trig, joints, loads, &start)
    } else {
        torques::<true, false>(dynamics, trig, joints, loads, &start)
    }
}

/// [`joint_torques`] from the base motion `start = (ω_0, ω̇_0, v̇_0)`: an arm
/// whose joints and torso are still (`MOVING = false`: `ω = ω̇ = 0`
/// throughout) or not; a torso that turns (`ROTATING`, then `MOVING`) or
/// not (`ω_0 = ω̇_0 = 0`, whatever `start` holds).
#[inline(always)]
fn torques<const MOVING: bool, const ROTATING: bool>(
    dynamics: &ArmDynamics,
    trig: &JointTrig,
    (qd, qdd): (&[f64; N_JOINTS], &[f64; N_JOINTS]),
    loads: &ExternalLoads,
    start: &Motion,
) -> [f64; N_JOINTS] {
    let rot: [(f64, f64, f64); N_JOINTS] = std::array::from_fn(|j| {
        let (s, c) = trig.sin_cos(j);
        (SIN_ALPHA[j], s, c)
    });
    // P_3 = (0, p, 0) in frame 2: p = −r_3 sin α_3 = −RL3.
    let p = dynamics.chain().upper_arm_length * SIN_ALPHA[2];

    // Forward pass. Link 1 from a torso that does not turn: ω_1 = q̇_1 z,
    // ω̇_1 = q̈_1 z, v̇_1 = R_1ᵀ v̇_0 (P_1 = 0); from one that does, as every
    // other link from its parent.
    let m1: Motion = if ROTATING {
        forward::<true>(rot[0], start, &start.2, qd[0], qdd[0])
    } else {
        (Vector3::new(0.0, 0.0, qd[0]), Vector3::new(0.0, 0.0, qdd[0]), into_link(rot[0], &start.2))
    };
    let m2 = forward::<MOVING>(rot[1], &m1, &m1.2, qd[1], qdd[1]);
    // v̇ at o_3 = v̇_2 + ω̇_2 × P_3 + ω_2 × (ω_2 × P_3), with
    // ω × P_3 = (−ω_z p, 0, ω_x p) =: u and ω × u = (ω_y u_z, ω_z u_x − ω_x u_z, −ω_y u_x).
    let (w, wd, vd) = &m2;
    let vd3 = if MOVING {
        let (ux, uz) = (-(w.z * p), w.x * p);
        Vector3::new(vd.x - wd.z * p + w.y * uz, vd.y + (w.z * ux - w.x * uz), vd.z + wd.x * p - w.y * ux)
    } else {
        *vd
    };
    let m3 = forward::<MOVING>(rot[2], &m2, &vd3, qd[2], qdd[2]);
    let m4 = forward::<MOVING>(rot[3], &m3, &m3.2, qd[3], qdd[3]);
    let m5 = forward::<MOVING>(rot[4], &m4, &m4.2, qd[4], qdd[4]);
    // The hand force in frame 5 (zero stays zero).
    let mut hand_force = loads.hand_force;
    if !all_zero(&hand_force) {
        for r in rot {
            hand_force = into_link(r, &hand_force);
        }
    }

    // Link 3, the upper arm: centre at (0, 0, h_u − com_u).
    let u = &dynamics.segments().upper_arm;
    let (f3, n3) = axial_body_wrench::<MOVING>(u.mass, u.length - u.com, &u.inertia, &m3);

    // Link 5: forearm, tool at (0, 0, −(h_f + offset)) and the hand force
    // f_h = hand force + thrust z at (0, 0, −h_f), whose moment is
    // (0, 0, −h_f) × f_h = (h_f f_y, −h_f f_x, 0).
    let fa = &dynamics.segments().forearm;
    let (ff, nf) = axial_body_wrench::<MOVING>(fa.mass, -fa.com, &fa.inertia, &m5);
    let tool = -(fa.length + loads.tool_offset);
    let ft = axial_point_force::<MOVING>(loads.tool_mass, tool, &m5);
    let nt = Vector3::new(-(tool * ft.y), tool * ft.x, 0.0);
    let f_hand = Vector3::new(hand_force.x, hand_force.y, hand_force.z + loads.thrust);
    let h = fa.length;
    let f5 = ff + ft - f_hand;
    let n5 = Vector3::new(nf.x + nt.x - h * f_hand.y, nf.y + nt.y + h * f_hand.x, nf.z + nt.z);

    // Backward pass, τ_j = z · n_j: n_4 = R_5 n_5 (P_5 = 0, link 4 massless),
    // n_3 = R_4 n_4 + N_3, n_2 = R_3 n_3 + P_3 × R_3 f_3 with
    // P_3 × f = (p f_z, 0, −p f_x), and τ1 = z · R_2 n_2.
    let (f4, n4) = (out_of_link(rot[4], &f5), out_of_link(rot[4], &n5));
    let (f3, n3) = (out_of_link(rot[3], &f4) + f3, out_of_link(rot[3], &n4) + n3);
    let (f2, n2) = (out_of_link(rot[2], &f3), out_of_link(rot[2], &n3));
    let n2 = Vector3::new(n2.x + p * f2.z, n2.y, n2.z - p * f2.x);
    let (sigma, s, c) = rot[1];
    let n1z = sigma * s * n2.x + sigma * c * n2.y;
    [n1z, n2.z, n3.z, n4.z, n5.z]
}
