//! Strength (Sec. 4.5, Table 5): fixed mode, the posture regression, the
//! coefficient file, and bad values.

use approx::assert_relative_eq;
use armfatigue::muscle::strength::{Population, StrengthCoefficients, StrengthModel, TABLE5_ELBOW, TABLE5_SHOULDER};

const PAPER_Q1: f64 = -30.0 * std::f64::consts::PI / 180.0;
const PAPER_Q4: f64 = -90.0 * std::f64::consts::PI / 180.0;

#[test]
fn fixed_mode_gives_table5_mean_plus_z_sd() {
    let m = StrengthModel::default();
    for z in [-2.0, -1.0, 0.0, 1.0, 2.0] {
        let s = m.strengths(0.3, -1.0, [z, z]).unwrap();
        assert_relative_eq!(s.shoulder, 75.620 + z * 17.476, max_relative = 1e-15);
        assert_relative_eq!(s.elbow, 75.141 + z * 18.470, max_relative = 1e-15);
    }
}

#[test]
fn each_joint_has_its_own_population_position() {
    // Fixed mode: Table 5's mean + z_j SD_j per joint.
    let m = StrengthModel::default();
    let s = m.strengths(0.3, -1.0, [-2.0, 1.5]).unwrap();
    assert_relative_eq!(s.shoulder, 75.620 - 2.0 * 17.476, max_relative = 1e-15);
    assert_relative_eq!(s.elbow, 75.141 + 1.5 * 18.470, max_relative = 1e-15);
    // Posture mode: the regression's mean and SD at the posture, with z_j.
    let m = StrengthModel::Posture(StrengthCoefficients::stobbe_scaled_to_table5());
    let (q1, q4) = (-0.9, -1.2);
    let (ps, pe) = m.populations(q1, q4).unwrap();
    let s = m.strengths(q1, q4, [1.0, -3.0]).unwrap();
    assert_relative_eq!(s.shoulder, ps.mean + ps.sd, max_relative = 1e-15);
    assert_relative_eq!(s.elbow, pe.mean - 3.0 * pe.sd, max_relative = 1e-15);
    // One joint out of range is enough to refuse.
    assert!(m.strengths(q1, q4, [0.0, 4.5]).is_err());
    assert!(m.strengths(q1, q4, [f64::NAN, 0.0]).is_err());
}

#[test]
fn the_regression_reproduces_table5_at_the_papers_posture() {
    let m = StrengthModel::Posture(StrengthCoefficients::stobbe_scaled_to_table5());
    let (s, e) = m.populations(PAPER_Q1, PAPER_Q4).unwrap();
    assert_relative_eq!(s.mean, TABLE5_SHOULDER.mean, max_relative = 1e-12);
    assert_relative_eq!(s.sd, TABLE5_SHOULDER.sd, max_relative = 1e-12);
    assert_relative_eq!(e.mean, TABLE5_ELBOW.mean, max_relative = 1e-12);
    assert_relative_eq!(e.sd, TABLE5_ELBOW.sd, max_relative = 1e-12);
    // The scale factors of docs/sources.md: 75.141/361.40 and 75.620/247.948.
    let c = StrengthCoefficients::stobbe_scaled_to_table5();
    assert_relative_eq!(c.elbow.mean_scale, 0.20792, max_relative = 1e-4);
    assert_relative_eq!(c.shoulder.mean_scale, 0.30498, max_relative = 1e-4);
    assert_relative_eq!(c.elbow.sd_scale, 0.05111, max_relative = 1e-3);
    assert_relative_eq!(c.shoulder.sd_scale, 0.07048, max_relative = 1e-3);
}

#[test]
fn elbow_strength_peaks_near_91_degrees_included_angle() {
    // dP_E/dα_E = 1.544 − 2·0.0085 α_E = 0 at α_E = 90.8°, i.e. q4 = −89.2°.
    let m = StrengthModel::Posture(StrengthCoefficients::stobbe_scaled_to_table5());
    let at = |deg: f64| m.populations(PAPER_Q1, (deg - 180.0).to_radians()).unwrap().1.mean;
    let peak = 1.544 / (2.0 * 0.0085);
    assert!(at(peak) > at(peak - 1.0) && at(peak) > at(peak + 1.0));
}

#[test]
fn the_shipped_coefficient_file_is_the_default() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/strength_coefficients.json")).unwrap();
    let c = StrengthCoefficients::from_json(&text).unwrap();
    let d = StrengthCoefficients::stobbe_scaled_to_table5();
    for (a, b) in [(c.shoulder, d.shoulder), (c.elbow, d.elbow)] {
        assert_relative_eq!(a.mean_scale, b.mean_scale, max_relative = 1e-12);
        assert_relative_eq!(a.sd_scale, b.sd_scale, max_relative = 1e-12);
        assert_eq!((a.intercept, a.elbow, a.shoulder), (b.intercept, b.elbow, b.shoulder));
    }
}

#[test]
fn bad_values_are_errors() {
    let m = StrengthModel::default();
    assert!(m.strengths(0.0, 0.0, [4.5, 4.5]).is_err());
    assert!(m.strengths(0.0, 0.0, [f64::NAN, f64::NAN]).is_err());
    // mean − 4.4 SD < 0 for the elbow (75.141 / 18.470 = 4.07).
    assert!(m.strengths(0.0, 0.0, [-4.1, -4.1]).is_err());
    let bad = StrengthModel::Fixed { shoulder: Population { mean: -1.0, sd: 1.0 }, elbow: TABLE5_ELBOW };
    assert!(bad.strengths(0.0, 0.0, [0.0, 0.0]).is_err());
    assert!(StrengthCoefficients::from_json("{").is_err());
    assert!(StrengthCoefficients::from_json(r#"{"shoulder":1}"#).is_err());
    let posture = StrengthModel::Posture(StrengthCoefficients::stobbe_scaled_to_table5());
    assert!(posture.strengths(f64::NAN, 0.0, [0.0, 0.0]).is_err());
}
