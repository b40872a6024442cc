//! The working-distance study of Sec. 5.1.3 (Fig. 12–14): for each distance
//! from the shoulder to the hole, the posture that reaches it, its stress
//! index (Eq. 11), its discomfort (Eq. 12) and the combined objective (Eq. 10);
//! the optimum is the distance that minimises Eq. 10.
//!
//! The paper says only that the right shoulder and the hole lie on one
//! horizontal line in the sagittal plane. Assumed here (docs/model.md): the
//! drill is held along the forearm axis (the thrust acts along it, as in
//! Table 5), its tip `tool_length` beyond the wrist touches the hole, the hole
//! is `hole_height` above the shoulder (0 = the paper's horizontal line), the
//! arm moves in the sagittal plane (q2 = q3 = q5 = 0), elbow flexion ≥ 0.

use crate::math;
use serde::{Deserialize, Serialize};

use crate::arm::dynamics::{ArmDynamics, ExternalLoads};
use crate::error::{finite, positive, Error, Result};
use crate::muscle::strength::StrengthModel;
use crate::posture::discomfort::{combined_objective, stress_index, Discomfort, DiscomfortParameters};

/// Where the hole is and how far the drill reaches.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HoleGeometry {
    /// Hole height above the shoulder [m].
    pub hole_height: f64,
    /// Drill tip beyond the wrist along the forearm axis [m].
    pub tool_length: f64,
}

impl Default for HoleGeometry {
    fn default() -> Self {
        HoleGeometry { hole_height: 0.0, tool_length: 0.30 }
    }
}

/// Shoulder and elbow flexion angles [rad, flexion positive].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlanarPosture {
    pub shoulder: f64,
    pub elbow: f64,
}

impl PlanarPosture {
    /// The chain's joint vector (q1 = −shoulder, q4 = −elbow).
    pub fn q(&self) -> [f64; 5] {
        [-self.shoulder, 0.0, 0.0, -self.elbow, 0.0]
    }
}

/// Two-link inverse kinematics in the sagittal plane: the posture whose drill
/// tip is at `distance` forward of the shoulder and `geometry.hole_height`
/// above it. An error where it cannot be reached.
pub fn posture_at(upper_arm: f64, forearm: f64, geometry: &HoleGeometry, distance: f64) -> Result<PlanarPosture> {
    finite("working distance", distance)?;
    let l1 = upper_arm;
    let l2 = forearm + geometry.tool_length;
    let (x, z) = (distance, geometry.hole_height);
    let c = (x * x + z * z - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    if !(-1.0..=1.0).contains(&c) {
        return Err(Error::InvalidParameter {
            name: "working distance",
            value: distance,
            expected: "a hole the arm can reach",
        });
    }
    let elbow = math::acos(c);
    // Segment directions are (sin φ, −cos φ) with φ measured from hanging down.
    let to_target = math::atan2(x, -z);
    let shoulder = to_target - math::atan2(l2 * math::sin(elbow), l1 + l2 * math::cos(elbow));
    Ok(PlanarPosture { shoulder, elbow })
}

/// The study's inputs.
#[derive(Debug, Clone, Copy)]
pub struct PostureStudy<'a> {
    pub dynamics: &'a ArmDynamics,
    pub loads: ExternalLoads,
    pub strength: &'a StrengthModel,
    /// Population positions z of shoulder and elbow.
    pub strength_z: [f64; 2],
    pub discomfort: DiscomfortParameters,
    pub geometry: HoleGeometry,
}

/// One distance of the sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    pub distance: f64,
    pub posture: PlanarPosture,
    /// Flexion loads Γ of shoulder and elbow [N·m].
    pub loads: [f64; 2],
    /// Eq. 11.
    pub stress: f64,
    /// Eq. 12.
    pub discomfort: Discomfort,
    /// Eq. 10 (filled in by [`PostureStudy::sweep`]).
    pub objective: f64,
}

/// The sweep and its optimum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    pub points: Vec<SweepPoint>,
    /// Index of the optimum in `points`.
    pub optimum: usize,
}

impl PostureStudy<'_> {
    /// The posture, loads, stress and discomfort at one distance.
    pub fn evaluate(&self, distance: f64) -> Result<SweepPoint> {
        let chain = self.dynamics.chain();
        let posture = posture_at(chain.upper_arm_length, chain.forearm_length, &self.geometry, distance)?;
        let q = posture.q();
        let tau = self.dynamics.joint_torques(
            &q,
            &[0.0; 5],
            &[0.0; 5],
            &self.loads,
            &crate::arm::base::BaseMotion::default(),
        );
        let loads = [(-tau[0]).max(0.0), (-tau[3]).max(0.0)];
        let s = self.strength.strengths(q[0], q[3], self.strength_z)?;
        Ok(SweepPoint {
            distance,
            posture,
            loads,
            stress: stress_index(&[loads[0] / s.shoulder, loads[1] / s.elbow]),
            discomfort: self.discomfort.evaluate(posture.shoulder, posture.elbow),
            objective: f64::NAN,
        })
    }

    /// Evaluates `n ≥ 2` distances evenly from `from` to `to`, normalises by
    /// the maxima over the sweep and weighs by w1, w2 (Eq. 10).
    pub fn sweep(&self, from: f64, to: f64, n: usize, w1: f64, w2: f64) -> Result<Sweep> {
        positive("sweep length", to - from)?;
        if n < 2 {
            return Err(Error::InvalidParameter { name: "sweep points", value: n as f64, expected: "at least 2" });
        }
        let mut points = (0..n)
            .map(|i| self.evaluate(from + (to - from) * i as f64 / (n - 1) as f64))
            .collect::<Result<Vec<_>>>()?;
        let max_stress = points.iter().map(|p| p.stress).fold(0.0, f64::max);
        let max_discomfort = points.iter().map(|p| p.discomfort.total).fold(0.0, f64::max);
        for p in &mut points {
            p.objective = combined_objective(w1, p.stress, max_stress, w2, p.discomfort.total, max_discomfort);
        }
        let optimum = (0..n).min_by(|&a, &b| points[a].objective.total_cmp(&points[b].objective)).unwrap_or(0);
        Ok(Sweep { points, optimum })
    }
}
