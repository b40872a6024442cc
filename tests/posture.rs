//! Discomfort (Eq. 12–15), stress (Eq. 11), the reach posture and the
//! working-distance sweep (Eq. 10) of Sec. 5.1.3.

use approx::assert_relative_eq;
use armfatigue::arm::dynamics::ExternalLoads;
use armfatigue::arm_model::{ArmModel, ArmParameters, PAPER_THRUST};
use armfatigue::posture::discomfort::{stress_index, DiscomfortParameters, JointRange, PenaltyForm, G};
use armfatigue::posture::working_distance::{posture_at, HoleGeometry, PostureStudy};
use std::f64::consts::PI;

#[test]
fn eq_13_to_15_by_hand() {
    let j = JointRange::from_degrees(0.0, 150.0, 70.0, 2.0).unwrap();
    let q = 100f64.to_radians();
    assert_relative_eq!(j.normalized_deviation(q), 30.0 / 150.0, max_relative = 1e-14);
    // Eq. 14 as printed: (½ sin(5·50/150 + π/2) + 1)^100.
    let printed = (0.5 * (5.0 * 50.0 / 150.0 + PI / 2.0).sin() + 1.0).powi(100);
    assert_relative_eq!(j.upper_penalty(q, PenaltyForm::AsPrinted), printed, max_relative = 1e-12);
    let vanishing = (0.5 * (5.0 * 100.0 / 150.0 + PI / 2.0).sin() + 0.5).powi(100);
    assert_relative_eq!(j.lower_penalty(q, PenaltyForm::VanishingInside), vanishing, max_relative = 1e-12);
    // At the limit the vanishing form is exactly 1, and the printed one 1.5^100.
    assert_relative_eq!(j.upper_penalty(150f64.to_radians(), PenaltyForm::VanishingInside), 1.0, max_relative = 1e-12);
    assert_relative_eq!(
        j.upper_penalty(150f64.to_radians(), PenaltyForm::AsPrinted),
        1.5f64.powi(100),
        max_relative = 1e-12
    );
    // Eq. 12 for one joint.
    let d = j.discomfort(q, PenaltyForm::VanishingInside);
    let expected = 2.0 * 0.04 / G + j.upper_penalty(q, PenaltyForm::VanishingInside) + vanishing;
    assert_relative_eq!(d, expected, max_relative = 1e-14);
    assert_relative_eq!(stress_index(&[0.5, 0.1]), 0.26, max_relative = 1e-15);
}

#[test]
fn bad_ranges_are_errors() {
    assert!(JointRange::from_degrees(10.0, 0.0, 5.0, 1.0).is_err());
    assert!(JointRange::from_degrees(0.0, 10.0, 20.0, 1.0).is_err());
    assert!(JointRange::from_degrees(0.0, 10.0, 5.0, -1.0).is_err());
    assert!(JointRange::from_degrees(0.0, f64::NAN, 5.0, 1.0).is_err());
}

#[test]
fn the_reach_posture_puts_the_drill_tip_on_the_hole() {
    let m = ArmModel::new(ArmParameters::default()).unwrap();
    let chain = m.dynamics().chain();
    let g = HoleGeometry::default();
    for d in [0.35, 0.45, 0.53, 0.65, 0.75] {
        let p = posture_at(chain.upper_arm_length, chain.forearm_length, &g, d).unwrap();
        let q = p.q();
        // Independent check through the 3-D chain: tip = hand + tool_length · forearm axis.
        let tip = chain.hand_position(&q) + chain.forearm_axis(&q) * g.tool_length;
        assert!((tip.x - d).abs() < 1e-12 && tip.y.abs() < 1e-12 && (tip.z - g.hole_height).abs() < 1e-12);
        assert!(p.elbow >= 0.0);
    }
    assert!(posture_at(chain.upper_arm_length, chain.forearm_length, &g, 2.0).is_err());
}

#[test]
fn the_sweep_normalises_eq_10_and_finds_its_minimum() {
    let m = ArmModel::new(ArmParameters::default()).unwrap();
    let strength = m.parameters().flexion_strength();
    let study = PostureStudy {
        dynamics: m.dynamics(),
        loads: ExternalLoads {
            tool_mass: 2.5,
            tool_offset: 0.02,
            thrust: PAPER_THRUST,
            hand_force: Default::default(),
        },
        strength: &strength,
        strength_z: [0.0; 2],
        discomfort: DiscomfortParameters::default(),
        geometry: HoleGeometry::default(),
    };
    let s = study.sweep(0.40, 0.75, 71, 1.0, 1.0).unwrap();
    let max_stress = s.points.iter().map(|p| p.stress).fold(0.0, f64::max);
    let max_disc = s.points.iter().map(|p| p.discomfort.total).fold(0.0, f64::max);
    for pt in &s.points {
        assert_relative_eq!(
            pt.objective,
            pt.stress / max_stress + pt.discomfort.total / max_disc,
            max_relative = 1e-14
        );
        assert!(s.points[s.optimum].objective <= pt.objective);
    }
    // The longer the distance, the more stress (Sec. 5.1.3, Fig. 12).
    assert!(s.points.windows(2).all(|w| w[1].stress > w[0].stress));
    let opt = s.points[s.optimum];
    eprintln!(
        "optimum at {:.3} m: shoulder {:.1} deg, elbow {:.1} deg (paper: 0.53 m, 22 deg, 98 deg)",
        opt.distance,
        opt.posture.shoulder.to_degrees(),
        opt.posture.elbow.to_degrees()
    );
}

/// Eq. 12 of one joint, its three terms added as printed, with no term left out.
fn eq_12_in_full(j: &JointRange, q: f64, form: PenaltyForm) -> f64 {
    let d = j.normalized_deviation(q);
    j.weight * d * d / G + j.upper_penalty(q, form) + j.lower_penalty(q, form)
}

/// `JointRange::discomfort` leaves out a limit penalty only where adding it
/// changes no bit: it equals the full sum of Eq. 12's terms, to the bit, over
/// the range and beyond it, close to the neutral position (where the γΔq²/G
/// term is tiny, so nothing may be left out) and at the limits, for several
/// ranges and weights and both penalty forms.
#[test]
fn discomfort_equals_the_full_sum_to_the_bit() {
    let defaults = DiscomfortParameters::default();
    let ranges = [
        defaults.shoulder,
        defaults.elbow,
        JointRange::from_degrees(-10.0, 20.0, 0.0, 1e3).unwrap(),
        JointRange::from_degrees(0.0, 150.0, 70.0, 0.0).unwrap(),
        JointRange::from_degrees(-170.0, 170.0, 5.0, 1e-9).unwrap(),
        JointRange::from_degrees(0.0, 150.0, 0.0, 1e6).unwrap(),
    ];
    let mut checked = 0;
    for j in &ranges {
        let span = j.upper - j.lower;
        let near_neutral = (-300..=300).map(|k: i32| {
            let t = 10f64.powf(-8.0 + (k.abs() as f64) / 50.0);
            j.neutral + span * t.copysign(k as f64)
        });
        let sweep = (0..=20_000).map(|k| j.lower + span * (-0.2 + 1.4 * k as f64 / 20_000.0));
        for q in sweep.chain(near_neutral).chain([j.lower, j.upper, j.neutral]) {
            for form in [PenaltyForm::VanishingInside, PenaltyForm::AsPrinted] {
                let (fast, full) = (j.discomfort(q, form), eq_12_in_full(j, q, form));
                assert_eq!(fast.to_bits(), full.to_bits(), "q = {q:e} in {j:?}, {form:?}: {fast:e} vs {full:e}");
                checked += 1;
            }
        }
    }
    assert!(checked > 200_000);
}

/// The band where the sine may be skipped: 5 s + π/2 in [π + 1/64, 2π − 1/64],
/// s in about [0.3173, 0.9394]. There the vanishing penalty is at most 2⁻¹⁰⁰
/// (the bound the skip relies on); just outside it, it is far larger.
#[test]
fn the_vanishing_penalty_is_below_2_to_the_minus_100_where_it_can_be_skipped() {
    // On [0, 1] the lower penalty at q is the penalty of s = q.
    let unit = JointRange { lower: 0.0, upper: 1.0, neutral: 0.5, weight: 1.0 };
    let (from, to) = ((PI + 1.0 / 64.0 - PI / 2.0) / 5.0, (2.0 * PI - 1.0 / 64.0 - PI / 2.0) / 5.0);
    let bound = 2f64.powi(-100);
    for k in 0..=100_000 {
        let s = from + (to - from) * k as f64 / 100_000.0;
        let p = unit.lower_penalty(s, PenaltyForm::VanishingInside);
        assert!((0.0..=bound).contains(&p), "s = {s}: penalty {p:e}");
    }
    // 0.02 outside, the base is ½ + ½ sin(0.1 − 1/64) ≈ 0.542 and its 100th power ≈ 2e-27.
    for s in [from - 0.02, to + 0.02] {
        assert!(unit.lower_penalty(s, PenaltyForm::VanishingInside) > 1e-35, "s = {s}");
    }
}
