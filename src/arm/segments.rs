//! Arm segments as uniform solid cylinders (paper Sec. 4.3, Eq. 7–9).
//!
//! The arm is two segments: the upper arm and the forearm with the hand.
//! Masses (Eq. 7) and dimensions (Eq. 8) are fractions of the body mass `M`
//! and height `H`, after Chaffin's occupational biomechanics. Eq. (9), lost to
//! a field error in the printed paper, is restored as the inertia of a solid
//! cylinder about its centre of mass, the paper's "cylinder … uniform
//! distribution of density" (docs/sources.md).
//!
//! Assumption (the paper is silent): each centre of mass is at the middle of
//! its segment, as for a uniform cylinder.

use crate::error::{finite, positive, Error, Result};
use nalgebra::Matrix3;

/// Largest body mass accepted by [`BodySegments::from_body`], kg.
pub const MAX_BODY_MASS: f64 = 500.0;
/// Largest body height accepted by [`BodySegments::from_body`], m.
pub const MAX_BODY_HEIGHT: f64 = 3.0;

/// One rigid segment, modelled as a uniform solid cylinder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Mass `m`, kg.
    pub mass: f64,
    /// Length `h`, m.
    pub length: f64,
    /// Cylinder radius `r`, m.
    pub radius: f64,
    /// Distance of the centre of mass from the proximal joint, along the segment, m.
    pub com: f64,
    /// Inertia tensor about the centre of mass, kg·m², z along the segment (Eq. 9).
    pub inertia: Matrix3<f64>,
}

impl Segment {
    /// A uniform solid cylinder: centre of mass at `length / 2` and
    /// Eq. (9) `I_G = diag(m(3r² + h²)/12, m(3r² + h²)/12, m r²/2)`.
    pub fn cylinder(mass: f64, length: f64, radius: f64) -> Result<Segment> {
        let m = positive("segment mass", mass)?;
        let h = positive("segment length", length)?;
        let r = positive("segment radius", radius)?;
        let transverse = m * (3.0 * r * r + h * h) / 12.0;
        Ok(Segment {
            mass: m,
            length: h,
            radius: r,
            com: h / 2.0,
            inertia: Matrix3::from_diagonal(&nalgebra::Vector3::new(transverse, transverse, m * r * r / 2.0)),
        })
    }

    /// Checks that every field is usable: positive mass, length and radius,
    /// a finite centre of mass and a finite inertia tensor.
    pub fn validate(&self) -> Result<()> {
        positive("segment mass", self.mass)?;
        positive("segment length", self.length)?;
        positive("segment radius", self.radius)?;
        finite("segment centre of mass", self.com)?;
        match self.inertia.iter().find(|v| !v.is_finite()) {
            Some(&value) => Err(Error::InvalidParameter { name: "segment inertia", value, expected: "finite entries" }),
            None => Ok(()),
        }
    }
}

/// The two segments of the arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySegments {
    /// Upper arm, shoulder to elbow.
    pub upper_arm: Segment,
    /// Forearm with the hand, elbow to the hand end.
    pub forearm: Segment,
}

impl BodySegments {
    /// The segments of a person of mass `body_mass` (kg, in (0, 500]) and
    /// height `body_height` (m, in (0, 3]):
    ///
    /// - Eq. (7): `m_f = 0.451 · 0.051 M`, `m_u = 0.549 · 0.051 M`;
    /// - Eq. (8): `h_f = 0.146 H`, `r_f = 0.125 h_f`, `h_u = 0.186 H`, `r_u = 0.125 h_u`.
    pub fn from_body(body_mass: f64, body_height: f64) -> Result<BodySegments> {
        let mass = positive("body mass", body_mass)?;
        let height = positive("body height", body_height)?;
        if mass > MAX_BODY_MASS {
            return Err(Error::InvalidParameter { name: "body mass", value: mass, expected: "at most 500 kg" });
        }
        if height > MAX_BODY_HEIGHT {
            return Err(Error::InvalidParameter { name: "body height", value: height, expected: "at most 3 m" });
        }
        let arm_mass = 0.051 * mass;
        let (h_f, h_u) = (0.146 * height, 0.186 * height);
        Ok(BodySegments {
            upper_arm: Segment::cylinder(0.549 * arm_mass, h_u, 0.125 * h_u)?,
            forearm: Segment::cylinder(0.451 * arm_mass, h_f, 0.125 * h_f)?,
        })
    }

    /// Checks both segments (see [`Segment::validate`]).
    pub fn validate(&self) -> Result<()> {
        self.upper_arm.validate()?;
        self.forearm.validate()
    }
}
