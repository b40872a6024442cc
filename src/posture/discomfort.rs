//! Stress index and VSR discomfort (Sec. 5.1.3, Eq. 10–15).
//!
//! The discomfort index is Yang et al.'s (2004), as the paper prints it. The
//! paper gives no joint limits, neutral positions or weights γ; the defaults
//! here are assumptions stated in `docs/model.md` and are parameters.
//! Angles are *flexion* angles in radians (flexion positive; the chain's
//! q1 and q4 are the negatives of these).

use std::f64::consts::{FRAC_PI_2, PI};

use serde::{Deserialize, Serialize};

use crate::error::{finite, non_negative, Error, Result};
use crate::math;

/// Eq. 12's constant G.
pub const G: f64 = 1.0e6;

/// Eq. 11: the stress index Σ (Γi/Γmax,i)².
pub fn stress_index(load_ratios: &[f64]) -> f64 {
    load_ratios.iter().map(|f| f * f).sum()
}

/// One joint's range of motion, neutral position and weight (Table 7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointRange {
    /// q^L [rad].
    pub lower: f64,
    /// q^U [rad].
    pub upper: f64,
    /// q^N [rad].
    pub neutral: f64,
    /// γ [-].
    pub weight: f64,
}

impl JointRange {
    /// Limits in degrees (lower < upper), neutral inside, weight ≥ 0.
    pub fn from_degrees(lower: f64, upper: f64, neutral: f64, weight: f64) -> Result<Self> {
        JointRange { lower: lower.to_radians(), upper: upper.to_radians(), neutral: neutral.to_radians(), weight }
            .checked()
    }

    /// Validates the range.
    pub fn checked(self) -> Result<Self> {
        for (name, v) in
            [("joint lower limit", self.lower), ("joint upper limit", self.upper), ("neutral position", self.neutral)]
        {
            finite(name, v)?;
        }
        non_negative("discomfort weight γ", self.weight)?;
        if self.lower >= self.upper {
            return Err(Error::InvalidParameter {
                name: "joint upper limit",
                value: self.upper,
                expected: "upper > lower",
            });
        }
        if self.neutral < self.lower || self.neutral > self.upper {
            return Err(Error::InvalidParameter {
                name: "neutral position",
                value: self.neutral,
                expected: "lower <= neutral <= upper",
            });
        }
        Ok(self)
    }

    /// Eq. 13: (q − q^N)/(q^U − q^L).
    pub fn normalized_deviation(&self, q: f64) -> f64 {
        (q - self.neutral) / (self.upper - self.lower)
    }

    /// Eq. 14: the penalty near the upper limit.
    pub fn upper_penalty(&self, q: f64, form: PenaltyForm) -> f64 {
        form.penalty((self.upper - q) / (self.upper - self.lower))
    }

    /// Eq. 15: the penalty near the lower limit.
    pub fn lower_penalty(&self, q: f64, form: PenaltyForm) -> f64 {
        form.penalty((q - self.lower) / (self.upper - self.lower))
    }

    /// Eq. 12 for this joint: (1/G)[γ Δq² + G·QU + G·QL]. A penalty is left
    /// out where it is at most 2⁻¹⁰⁰ and the γ Δq²/G term at least 2⁻⁴⁶, so
    /// that adding it cannot change the sum: the result is, bit for bit,
    /// `γ Δq²/G + upper_penalty + lower_penalty` (see `PenaltyForm::beside`).
    pub fn discomfort(&self, q: f64, form: PenaltyForm) -> f64 {
        let d = self.normalized_deviation(q);
        let deviation = self.weight * d * d / G;
        let span = self.upper - self.lower;
        deviation + form.beside(deviation, (self.upper - q) / span) + form.beside(deviation, (q - self.lower) / span)
    }
}

/// The limit penalty of Eq. 14–15, (½ sin(5 s + π/2) + c)^100, with s the
/// distance to the limit as a fraction of the range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum PenaltyForm {
    /// c = ½: the penalty is 1 at the limit and below 1e-11 from 20 % of the
    /// range inwards, so with G = 10⁶ it acts only near the limits, as Yang et
    /// al. (2004) describe it. The default (docs/model.md).
    #[default]
    VanishingInside,
    /// c = 1, as printed in the paper: (1.5)^100 ≈ 4·10¹⁷ at the limit and
    /// above 10⁻⁸ over most of the range, so it swamps the γΔq² term.
    AsPrinted,
}

/// Where [`PenaltyForm::VanishingInside`] is at most 2⁻¹⁰⁰: the argument
/// `x = 5 s + π/2` of its sine (as computed) in `[π + 1/64, 2π − 1/64]`,
/// i.e. `s` in about `[0.317, 0.939]`. There `sin x ≤ −sin(1/64) < 0` (libm's
/// sine is within an ulp or two, far less than 0.0156), so the base
/// `½ sin x + ½` rounds to a value in `[0, ½]`, and a product of factors in
/// `[0, ½]` rounds to at most the same product of ½'s, which is exact:
/// `(…)^100 ≤ 2⁻¹⁰⁰`.
const SMALL_PENALTY_X: (f64, f64) = (PI + 1.0 / 64.0, 2.0 * PI - 1.0 / 64.0);

/// 2⁻⁴⁶: a penalty ≤ 2⁻¹⁰⁰ added to a sum `a ≥ 2⁻⁴⁶` leaves it unchanged.
/// `a + p` rounds to `a` when `0 ≤ p < ulp(a)/2`, and `ulp(a)/2 > a·2⁻⁵⁴ ≥ 2⁻¹⁰⁰`.
const PENALTY_NEGLIGIBLE_BESIDE: f64 = 1.0 / (1u64 << 46) as f64;

impl PenaltyForm {
    fn penalty(self, s: f64) -> f64 {
        let c = match self {
            PenaltyForm::VanishingInside => 0.5,
            PenaltyForm::AsPrinted => 1.0,
        };
        (0.5 * math::sin(5.0 * s + FRAC_PI_2) + c).powi(100)
    }

    /// The penalty at `s` as a term of a sum that is already `≥ a`
    /// (`a ≥ 0`): 0 where the penalty is at most 2⁻¹⁰⁰ (see
    /// [`SMALL_PENALTY_X`]) and `a ≥ 2⁻⁴⁶`, since there adding it changes no
    /// bit of the sum; the penalty elsewhere. This skips the sine over most of
    /// the range of motion.
    #[inline]
    fn beside(self, a: f64, s: f64) -> f64 {
        let x = 5.0 * s + FRAC_PI_2;
        let negligible = self == PenaltyForm::VanishingInside
            && a >= PENALTY_NEGLIGIBLE_BESIDE
            && x >= SMALL_PENALTY_X.0
            && x <= SMALL_PENALTY_X.1;
        if negligible {
            0.0
        } else {
            self.penalty(s)
        }
    }
}

/// The ranges of the two joints the paper's posture study moves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DiscomfortParameters {
    /// Shoulder flexion (−q1).
    pub shoulder: JointRange,
    /// Elbow flexion (−q4).
    pub elbow: JointRange,
    /// Which form of Eq. 14–15.
    #[serde(default)]
    pub penalty: PenaltyForm,
}

impl Default for DiscomfortParameters {
    /// Assumptions (docs/model.md): shoulder flexion −60°…180°, neutral 0°
    /// (arm hanging); elbow flexion 0°…150°, neutral 70°; γ = 1.
    fn default() -> Self {
        DiscomfortParameters {
            shoulder: JointRange {
                lower: (-60f64).to_radians(),
                upper: 180f64.to_radians(),
                neutral: 0.0,
                weight: 1.0,
            },
            elbow: JointRange { lower: 0.0, upper: 150f64.to_radians(), neutral: 70f64.to_radians(), weight: 1.0 },
            penalty: PenaltyForm::default(),
        }
    }
}

/// Discomfort of each joint and their sum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Discomfort {
    pub shoulder: f64,
    pub elbow: f64,
    pub total: f64,
}

/// The range of joint `j` (0 the shoulder, 1 the elbow).
impl std::ops::Index<usize> for DiscomfortParameters {
    type Output = JointRange;
    fn index(&self, j: usize) -> &JointRange {
        [&self.shoulder, &self.elbow][j]
    }
}

impl std::ops::IndexMut<usize> for DiscomfortParameters {
    fn index_mut(&mut self, j: usize) -> &mut JointRange {
        match j {
            0 => &mut self.shoulder,
            _ => &mut self.elbow,
        }
    }
}

impl DiscomfortParameters {
    /// Validates both ranges.
    pub fn checked(self) -> Result<Self> {
        Ok(DiscomfortParameters { shoulder: self.shoulder.checked()?, elbow: self.elbow.checked()?, ..self })
    }

    /// Eq. 12 at shoulder flexion `shoulder` and elbow flexion `elbow` [rad].
    pub fn evaluate(&self, shoulder: f64, elbow: f64) -> Discomfort {
        let s = self.shoulder.discomfort(shoulder, self.penalty);
        let e = self.elbow.discomfort(elbow, self.penalty);
        Discomfort { shoulder: s, elbow: e, total: s + e }
    }
}

/// Eq. 10: w1·fatigue/max(fatigue) + w2·discomfort/max(discomfort).
pub fn combined_objective(
    w1: f64,
    fatigue: f64,
    max_fatigue: f64,
    w2: f64,
    discomfort: f64,
    max_discomfort: f64,
) -> f64 {
    let part = |w: f64, v: f64, m: f64| if m > 0.0 { w * v / m } else { 0.0 };
    part(w1, fatigue, max_fatigue) + part(w2, discomfort, max_discomfort)
}
