//! What is fixed for a simulation: the worker, the tool's geometry, where the
//! loads come from, and each muscle group's rates and strength.

use serde::{Deserialize, Serialize};

use crate::arm::segments::ArmSegmentParameters;
use crate::error::{non_negative, positive, Error, Result};
use crate::muscle::fatigue::{Rates, RecoveryMode};
use crate::muscle::groups::{default_populations, Group, N_GROUPS};
use crate::muscle::strength::{check_z, Population, StrengthCoefficients, StrengthModel};
use crate::posture::discomfort::DiscomfortParameters;

/// Where the moments that load the muscle groups come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum LoadSource {
    /// The built-in arm's inverse dynamics (Sec. 4.4): its torques τ1…τ5,
    /// turned into moments with OpenSim's signs
    /// ([`moments_of_torques`](crate::muscle::groups::moments_of_torques)).
    #[default]
    Arm,
    /// The five joint moments given as inputs (for example by a digital human
    /// model's inverse dynamics). The arm's torques are still computed and
    /// reported but load nothing.
    External,
}

/// Everything fixed for a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmParameters {
    /// M [kg].
    pub body_mass: f64,
    /// H [m].
    pub body_height: f64,
    /// g [m/s²].
    pub gravity: f64,
    /// Tool's centre of mass beyond the wrist on the forearm axis [m].
    pub tool_offset: f64,
    /// What loads the muscle groups: the built-in arm or external moments.
    pub load_source: LoadSource,
    /// k and R [1/s] of every group, by [`Group`] index (the paper: 1 and
    /// 2.4 min⁻¹).
    pub rates: [Rates; N_GROUPS],
    /// The population of every group's Γmax (mean and SD, N·m), by
    /// [`Group`] index. The two flexion groups' are used when
    /// [`ArmParameters::posture_strength`] is `None`.
    pub populations: [Population; N_GROUPS],
    /// The posture regression of the two flexion groups (Sec. 4.5, Fig. 5),
    /// or `None` for their [`ArmParameters::populations`].
    pub posture_strength: Option<StrengthCoefficients>,
    /// The worker's position z in every group's population, by [`Group`]
    /// index: Γmax = mean + z·SD.
    pub strength_z: [f64; N_GROUPS],
    pub recovery_mode: RecoveryMode,
    pub discomfort: DiscomfortParameters,
    /// Value reported as endurance when Γcem never falls to the load [s].
    pub endurance_cap: f64,
    /// The segments' values given by the caller (a human model's own); the
    /// rest follow from the body mass and height (Eq. 7–9).
    #[serde(default)]
    pub segments: ArmSegmentParameters,
}

/// Default endurance cap: 24 hours.
pub const DEFAULT_ENDURANCE_CAP: f64 = 86_400.0;

impl Default for ArmParameters {
    /// The paper's worker: 70 kg, 1.70 m, k = 1 min⁻¹ and R = 2.4 min⁻¹ for
    /// every group, Table 5's flexion strengths and the published strengths
    /// of the other groups (`resources/muscle_groups.json`), the mean of the
    /// population.
    fn default() -> Self {
        ArmParameters {
            body_mass: 70.0,
            body_height: 1.70,
            gravity: 9.81,
            tool_offset: 0.02,
            load_source: LoadSource::Arm,
            rates: [Rates::paper(); N_GROUPS],
            populations: default_populations(),
            posture_strength: None,
            strength_z: [0.0; N_GROUPS],
            recovery_mode: RecoveryMode::Paper,
            discomfort: DiscomfortParameters::default(),
            endurance_cap: DEFAULT_ENDURANCE_CAP,
            segments: ArmSegmentParameters::default(),
        }
    }
}

impl ArmParameters {
    /// These parameters with the same z for every group.
    pub fn with_z(self, z: f64) -> Self {
        ArmParameters { strength_z: [z; N_GROUPS], ..self }
    }

    /// Every value in its domain.
    pub fn checked(self) -> Result<Self> {
        positive("body mass", self.body_mass)?;
        positive("body height", self.body_height)?;
        positive("gravity", self.gravity)?;
        non_negative("tool offset", self.tool_offset)?;
        for g in Group::ALL {
            let rates = &self.rates[g as usize];
            for (what, v) in [("fatigue rate k", rates.fatigue), ("recovery rate R", rates.recovery)] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(group_error(g, what, v, "a finite number > 0"));
                }
            }
            let z = self.strength_z[g as usize];
            if check_z("z", z).is_err() {
                return Err(group_error(g, "population position z", z, "|z| <= 4"));
            }
        }
        self.discomfort.checked()?;
        positive("endurance cap", self.endurance_cap)?;
        Ok(self)
    }
}

impl ArmParameters {
    /// The strength model of the two flexion groups (shoulder, elbow): the
    /// posture regression, or their populations.
    pub fn flexion_strength(&self) -> StrengthModel {
        match self.posture_strength {
            Some(c) => StrengthModel::Posture(c),
            None => StrengthModel::Fixed {
                shoulder: self.populations[Group::ShoulderFlexion as usize],
                elbow: self.populations[Group::ElbowFlexion as usize],
            },
        }
    }

    /// Γmax of every group at posture (q1, q4) [rad]: mean + z·SD, the two
    /// flexion groups' from the posture regression if there is one.
    pub fn strengths(&self, q1: f64, q4: f64) -> Result<[f64; N_GROUPS]> {
        let mut out = super::loading::fixed_strengths(self)?;
        super::loading::posture_strengths(self, q1, q4, &mut out)?;
        Ok(out)
    }
}

/// An error naming group `g`'s quantity `what`.
#[cold]
pub(super) fn group_error(g: Group, what: &str, value: f64, expected: &str) -> Error {
    Error::Invalid { name: format!("{} {what}", g.name()), value, expected: expected.to_string() }
}
