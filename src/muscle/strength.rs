//! Shoulder and elbow flexion strength (Sec. 4.5, Table 5, Fig. 5).
//!
//! Γmax = mean + z·SD, where z is the worker's position in the population
//! (z = −2…+2 spans the paper's 95 % band), one z per joint (a worker may be
//! strong at the shoulder and weak at the elbow). Two ways to get mean and SD:
//!
//! * [`StrengthModel::Fixed`] — mean and SD given directly; the defaults are
//!   Table 5's values, quoted by the paper from Chaffin's *Occupational
//!   Biomechanics* at α_E = α_S = 90°.
//! * [`StrengthModel::Posture`] — a Chaffin-form regression in the elbow and
//!   shoulder angles whose coefficients are data (serde; loadable from JSON).
//!   The paper does not print its regression; the default coefficients are
//!   an **assumption** documented in `docs/model.md` (the form attributed to
//!   Stobbe (1982) via Chaffin, scaled so that α_E = α_S = 90° gives Table 5).

use serde::{Deserialize, Serialize};

use crate::error::{finite, positive, Error, Result};

/// The population positions accepted: |z| ≤ this.
pub const MAX_ABS_Z: f64 = 4.0;

/// Mean and standard deviation of a joint strength [N·m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Population {
    pub mean: f64,
    pub sd: f64,
}

impl Population {
    /// Γmax = mean + z·SD; an error when z is outside ±[`MAX_ABS_Z`] or the
    /// result is not positive.
    pub fn at(&self, z: f64) -> Result<f64> {
        check_z("population position z", z)?;
        let value = self.mean + z * self.sd;
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(Error::InvalidParameter {
                name: "strength mean + z·SD",
                value,
                expected: "a positive strength (mean + z·SD > 0)",
            })
        }
    }

    fn checked(self, name: &'static str) -> Result<Self> {
        positive(name, self.mean)?;
        if !(self.sd.is_finite() && self.sd >= 0.0) {
            return Err(Error::InvalidParameter { name, value: self.sd, expected: "an SD >= 0" });
        }
        Ok(self)
    }
}

/// Checks a population position z; `name` names it in the error.
pub fn check_z(name: &'static str, z: f64) -> Result<f64> {
    if z.is_finite() && z.abs() <= MAX_ABS_Z {
        Ok(z)
    } else {
        Err(Error::InvalidParameter { name, value: z, expected: "|z| <= 4" })
    }
}

/// The angles Chaffin's regressions take, in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChaffinAngles {
    /// α_E: included elbow angle, 180° = arm straight.
    pub elbow: f64,
    /// α_S: shoulder angle of the regression.
    pub shoulder: f64,
}

/// How the chain's joint variables map to Chaffin's angles (degrees):
/// α_E = 180° + q4 (flexion is negative q4), α_S = shoulder_offset − q1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AngleMap {
    /// α_S at q1 = 0 [deg]. Default 60°: maps the paper's Δq1 = −30° to the
    /// α_S = 90° of Table 5's caption (an assumption; 0 reads α_S as plain
    /// shoulder flexion).
    pub shoulder_offset_deg: f64,
}

impl Default for AngleMap {
    fn default() -> Self {
        AngleMap { shoulder_offset_deg: 60.0 }
    }
}

impl AngleMap {
    /// Chaffin's angles for shoulder flexion q1 and elbow flexion q4 [rad].
    pub fn angles(&self, q1: f64, q4: f64) -> ChaffinAngles {
        ChaffinAngles { elbow: 180.0 + q4.to_degrees(), shoulder: self.shoulder_offset_deg - q1.to_degrees() }
    }
}

/// P = c0 + cE α_E + cEE α_E² + cS α_S + cSS α_S² (degrees); mean = mean_scale·P,
/// SD = sd_scale·P.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Regression {
    pub intercept: f64,
    pub elbow: f64,
    pub elbow_squared: f64,
    pub shoulder: f64,
    pub shoulder_squared: f64,
    pub mean_scale: f64,
    pub sd_scale: f64,
}

impl Regression {
    /// Mean and SD at the given angles; an error where the regression is not
    /// positive (outside the range it was fitted on).
    pub fn population(&self, a: ChaffinAngles) -> Result<Population> {
        let p = self.intercept
            + a.elbow * (self.elbow + self.elbow_squared * a.elbow)
            + a.shoulder * (self.shoulder + self.shoulder_squared * a.shoulder);
        Population { mean: self.mean_scale * p, sd: self.sd_scale * p }.checked("regression strength")
    }
}

/// Regressions for both joints, plus the angle map: the data a user may load
/// from a JSON file to replace every default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StrengthCoefficients {
    pub shoulder: Regression,
    pub elbow: Regression,
    #[serde(default)]
    pub angles: AngleMap,
}

impl StrengthCoefficients {
    /// Parses coefficients from JSON text (the format of
    /// `resources/strength_coefficients.json`).
    pub fn from_json(text: &str) -> Result<Self> {
        let c: StrengthCoefficients = serde_json::from_str(text).map_err(|e| Error::InvalidData(e.to_string()))?;
        for r in [&c.shoulder, &c.elbow] {
            for v in [r.intercept, r.elbow, r.elbow_squared, r.shoulder, r.shoulder_squared] {
                finite("regression coefficient", v)?;
            }
            positive("regression mean_scale", r.mean_scale)?;
            if !(r.sd_scale.is_finite() && r.sd_scale >= 0.0) {
                return Err(Error::InvalidData("regression sd_scale must be >= 0".into()));
            }
        }
        finite("angle map shoulder_offset_deg", c.angles.shoulder_offset_deg)?;
        Ok(c)
    }

    /// Reads [`StrengthCoefficients::from_json`] from a file.
    pub fn from_file(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::InvalidData(format!("{}: {e}", path.display())))?;
        Self::from_json(&text)
    }

    /// Default coefficients — an assumption (docs/model.md, docs/sources.md): the
    /// Stobbe/Chaffin form P_E = 336.29 + 1.544 α_E − 0.0085 α_E² − 0.5 α_S,
    /// P_S = 227.338 + 0.525 α_E − 0.296 α_S, each scaled so that at
    /// α_E = α_S = 90° mean and SD are Table 5's.
    pub fn stobbe_scaled_to_table5() -> Self {
        let scaled = |raw: [f64; 5], pop: Population| {
            let r = Regression {
                intercept: raw[0],
                elbow: raw[1],
                elbow_squared: raw[2],
                shoulder: raw[3],
                shoulder_squared: raw[4],
                mean_scale: 1.0,
                sd_scale: 1.0,
            };
            let p = r.population(ChaffinAngles { elbow: 90.0, shoulder: 90.0 }).map(|p| p.mean).unwrap_or(1.0);
            Regression { mean_scale: pop.mean / p, sd_scale: pop.sd / p, ..r }
        };
        StrengthCoefficients {
            shoulder: scaled([227.338, 0.525, 0.0, -0.296, 0.0], TABLE5_SHOULDER),
            elbow: scaled([336.29, 1.544, -0.0085, -0.5, 0.0], TABLE5_ELBOW),
            angles: AngleMap::default(),
        }
    }
}

/// Table 5: shoulder flexion 75.620 ± 17.476 N·m.
pub const TABLE5_SHOULDER: Population = Population { mean: 75.620, sd: 17.476 };
/// Table 5: elbow flexion 75.141 ± 18.470 N·m.
pub const TABLE5_ELBOW: Population = Population { mean: 75.141, sd: 18.470 };

/// Where a joint's strength comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum StrengthModel {
    /// Strength depends on posture through the regressions.
    Posture(StrengthCoefficients),
    /// Mean and SD given, independent of posture.
    Fixed { shoulder: Population, elbow: Population },
}

impl Default for StrengthModel {
    fn default() -> Self {
        StrengthModel::Fixed { shoulder: TABLE5_SHOULDER, elbow: TABLE5_ELBOW }
    }
}

/// Shoulder and elbow flexion strength [N·m] at one posture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointStrengths {
    pub shoulder: f64,
    pub elbow: f64,
}

impl StrengthModel {
    /// Mean and SD of (shoulder, elbow) flexion strength at shoulder
    /// flexion q1 and elbow flexion q4 [rad, chain convention].
    pub fn populations(&self, q1: f64, q4: f64) -> Result<(Population, Population)> {
        match self {
            StrengthModel::Fixed { shoulder, elbow } => {
                Ok((shoulder.checked("shoulder strength")?, elbow.checked("elbow strength")?))
            }
            StrengthModel::Posture(c) => {
                finite("q1", q1)?;
                finite("q4", q4)?;
                let a = c.angles.angles(q1, q4);
                Ok((c.shoulder.population(a)?, c.elbow.population(a)?))
            }
        }
    }

    /// Γmax of both joints at posture (q1, q4) for the population positions
    /// z = [z_shoulder, z_elbow]: Γmax,j = mean_j + z_j·SD_j.
    pub fn strengths(&self, q1: f64, q4: f64, z: [f64; 2]) -> Result<JointStrengths> {
        let (s, e) = self.populations(q1, q4)?;
        Ok(JointStrengths { shoulder: s.at(z[0])?, elbow: e.at(z[1])? })
    }
}
