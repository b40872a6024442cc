//! The arm's two segments: the upper arm and the forearm with the hand
//! (paper Sec. 4.3, Eq. 7–9), or a human model's own.
//!
//! A segment is its mass, its length from joint to joint (shoulder → elbow,
//! elbow → wrist), the distance of its centre of mass from the proximal
//! joint along the segment, and its principal moments of inertia about the
//! centre of mass, axes those of its link frame: z along the segment
//! (pointing to the proximal joint), and, with the arm hanging (q = 0), x
//! forward and y to the left (frames 3 and 5 are then parallel to the base
//! frame, see [`crate::arm::kinematics`]). An OpenSim body (y along the
//! segment, x forward, z to the right) gives `(I_xx, I_zz, I_yy)` in this order.
//!
//! The defaults are the paper's, fractions of the body mass `M` and height
//! `H` after Chaffin's occupational biomechanics: Eq. (7) the masses, Eq. (8)
//! lengths and radii, and Eq. (9), lost to a field error in the printed
//! paper, restored as the inertia of a uniform solid cylinder about its
//! centre, the paper's "cylinder … uniform distribution of density"
//! (docs/sources.md). Assumption (the paper is silent): each centre of mass at the
//! middle of its segment, as for a uniform cylinder.
//! [`BodySegments::from_parameters`] takes any of the four values of either
//! segment from the caller; what is not given follows from what is
//! (centre at mid-length, the cylinder of Eq. 9 of the segment's own mass
//! and length).

use crate::error::{Error, Result};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Largest body mass accepted by [`BodySegments::from_body`], kg; also the
/// largest segment mass.
pub const MAX_BODY_MASS: f64 = 500.0;
/// Largest body height accepted by [`BodySegments::from_body`], m; also the
/// largest segment length.
pub const MAX_BODY_HEIGHT: f64 = 3.0;

/// Eq. (8): a segment's radius is this fraction of its length.
pub const RADIUS_FRACTION: f64 = 0.125;

/// One rigid segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Mass `m`, kg.
    pub mass: f64,
    /// Length `h`, joint to joint, m.
    pub length: f64,
    /// Distance of the centre of mass from the proximal joint, along the segment, m.
    pub com: f64,
    /// Principal moments of inertia about the centre of mass
    /// `(I_xx, I_yy, I_zz)`, kg·m², link axes, z along the segment.
    pub inertia: Vector3<f64>,
}

/// The names a segment's values go by in error messages.
struct Names {
    mass: &'static str,
    length: &'static str,
    com: &'static str,
    inertia: [&'static str; 3],
}

const SEGMENT: Names = Names {
    mass: "segment mass",
    length: "segment length",
    com: "segment centre of mass",
    inertia: ["segment inertia I_xx", "segment inertia I_yy", "segment inertia I_zz"],
};
const UPPER_ARM: Names = Names {
    mass: "upper arm mass",
    length: "upper arm length",
    com: "upper arm centre of mass",
    inertia: ["upper arm inertia I_xx", "upper arm inertia I_yy", "upper arm inertia I_zz"],
};
const FOREARM: Names = Names {
    mass: "forearm mass",
    length: "forearm length",
    com: "forearm centre of mass",
    inertia: ["forearm inertia I_xx", "forearm inertia I_yy", "forearm inertia I_zz"],
};

fn invalid(name: &'static str, value: f64, expected: &'static str) -> Error {
    Error::InvalidParameter { name, value, expected }
}

/// Eq. (9): `(m(3r² + h²)/12, m(3r² + h²)/12, m r²/2)`.
fn cylinder_inertia(m: f64, h: f64, r: f64) -> Vector3<f64> {
    let transverse = m * (3.0 * r * r + h * h) / 12.0;
    Vector3::new(transverse, transverse, m * r * r / 2.0)
}

impl Segment {
    /// A segment with the given mass (kg), length (m), centre of mass (m
    /// from the proximal joint) and principal moments `(I_xx, I_yy, I_zz)`
    /// (kg·m²), checked as [`Segment::validate`] says.
    pub fn new(mass: f64, length: f64, com: f64, inertia: [f64; 3]) -> Result<Segment> {
        let s = Segment { mass, length, com, inertia: inertia.into() };
        s.validate()?;
        Ok(s)
    }

    /// A uniform solid cylinder of radius `radius` (m): centre of mass at
    /// `length / 2` and Eq. (9) `I = diag(m(3r² + h²)/12, m(3r² + h²)/12, m r²/2)`.
    pub fn cylinder(mass: f64, length: f64, radius: f64) -> Result<Segment> {
        if !(radius.is_finite() && radius > 0.0) {
            return Err(invalid("segment radius", radius, "a finite number > 0"));
        }
        let s = Segment { mass, length, com: length / 2.0, inertia: cylinder_inertia(mass, length, radius) };
        s.validate()?;
        Ok(s)
    }

    /// Checks that the segment is a body an arm can have:
    /// - mass in (0, 500] kg and length in (0, 3] m;
    /// - the centre of mass within the segment, `0 ≤ com ≤ length`;
    /// - each principal moment `> 0`, at most the sum of the other two (the
    ///   triangle inequality every rigid body's principal moments obey) and
    ///   at most `m h²` (a radius of gyration within the segment's length).
    pub fn validate(&self) -> Result<()> {
        self.check(&SEGMENT)
    }

    fn check(&self, names: &Names) -> Result<()> {
        let (m, h) = (self.mass, self.length);
        if !(m.is_finite() && m > 0.0 && m <= MAX_BODY_MASS) {
            return Err(invalid(names.mass, m, "a number in (0, 500] kg"));
        }
        if !(h.is_finite() && h > 0.0 && h <= MAX_BODY_HEIGHT) {
            return Err(invalid(names.length, h, "a number in (0, 3] m"));
        }
        if !(self.com >= 0.0 && self.com <= h) {
            return Err(invalid(
                names.com,
                self.com,
                "within the segment: 0 <= com <= length (m from the proximal joint)",
            ));
        }
        let i = &self.inertia;
        for k in 0..3 {
            if !(i[k].is_finite() && i[k] > 0.0) {
                return Err(invalid(names.inertia[k], i[k], "a finite number > 0 (kg m^2)"));
            }
        }
        for k in 0..3 {
            let others = i[(k + 1) % 3] + i[(k + 2) % 3];
            if i[k] > others {
                return Err(invalid(
                    names.inertia[k],
                    i[k],
                    "at most the sum of the other two principal moments (triangle inequality)",
                ));
            }
            if i[k] > m * h * h {
                return Err(invalid(
                    names.inertia[k],
                    i[k],
                    "at most mass * length^2 (a radius of gyration within the segment)",
                ));
            }
        }
        Ok(())
    }
}

/// What a caller gives of one segment; `None` takes the default.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SegmentParameters {
    /// Mass, kg (default Eq. 7).
    pub mass: Option<f64>,
    /// Length joint to joint, m (default Eq. 8).
    pub length: Option<f64>,
    /// Centre of mass from the proximal joint, m (default: the segment's
    /// middle, `length / 2`).
    pub com: Option<f64>,
    /// Principal moments about the centre of mass `(I_xx, I_yy, I_zz)`,
    /// kg·m², z along the segment (default Eq. 9: the solid cylinder of the
    /// segment's mass and length with radius `0.125 · length`, Eq. 8).
    pub inertia: Option<[f64; 3]>,
}

impl SegmentParameters {
    /// The segment these parameters give, defaults `mass` and `length`.
    fn segment(&self, names: &Names, mass: f64, length: f64) -> Result<Segment> {
        let m = self.mass.unwrap_or(mass);
        let h = self.length.unwrap_or(length);
        let s = Segment {
            mass: m,
            length: h,
            com: self.com.unwrap_or(h / 2.0),
            inertia: match self.inertia {
                Some(i) => i.into(),
                None => cylinder_inertia(m, h, RADIUS_FRACTION * h),
            },
        };
        s.check(names)?;
        Ok(s)
    }
}

/// The caller's values for both segments; `Default` takes the paper's.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ArmSegmentParameters {
    /// The upper arm, shoulder to elbow.
    pub upper_arm: SegmentParameters,
    /// The forearm with the hand, elbow to wrist.
    pub forearm: SegmentParameters,
}

/// The two segments of the arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySegments {
    /// Upper arm, shoulder to elbow.
    pub upper_arm: Segment,
    /// Forearm with the hand, elbow to the wrist (the hand point).
    pub forearm: Segment,
}

impl BodySegments {
    /// The segments of a person of mass `body_mass` (kg, in (0, 500]) and
    /// height `body_height` (m, in (0, 3]):
    ///
    /// - Eq. (7): `m_f = 0.451 · 0.051 M`, `m_u = 0.549 · 0.051 M`;
    /// - Eq. (8): `h_f = 0.146 H`, `r_f = 0.125 h_f`, `h_u = 0.186 H`, `r_u = 0.125 h_u`;
    /// - Eq. (9) and the centres of mass at mid-length (see [`Segment::cylinder`]).
    pub fn from_body(body_mass: f64, body_height: f64) -> Result<BodySegments> {
        Self::from_parameters(body_mass, body_height, &ArmSegmentParameters::default())
    }

    /// The segments of `given`, with what it leaves out from the body mass
    /// (kg, in (0, 500]) and height (m, in (0, 3]) as in
    /// [`BodySegments::from_body`]: a mass or length not given is Eq. 7's or
    /// 8's, a centre of mass not given is at the segment's middle, an inertia
    /// not given is Eq. 9's cylinder of the segment's mass and length. Each
    /// segment is checked as [`Segment::validate`] says, the error naming it.
    pub fn from_parameters(body_mass: f64, body_height: f64, given: &ArmSegmentParameters) -> Result<BodySegments> {
        if !(body_mass.is_finite() && body_mass > 0.0) {
            return Err(invalid("body mass", body_mass, "a finite number > 0"));
        }
        if !(body_height.is_finite() && body_height > 0.0) {
            return Err(invalid("body height", body_height, "a finite number > 0"));
        }
        if body_mass > MAX_BODY_MASS {
            return Err(invalid("body mass", body_mass, "at most 500 kg"));
        }
        if body_height > MAX_BODY_HEIGHT {
            return Err(invalid("body height", body_height, "at most 3 m"));
        }
        let arm_mass = 0.051 * body_mass;
        let (h_f, h_u) = (0.146 * body_height, 0.186 * body_height);
        Ok(BodySegments {
            upper_arm: given.upper_arm.segment(&UPPER_ARM, 0.549 * arm_mass, h_u)?,
            forearm: given.forearm.segment(&FOREARM, 0.451 * arm_mass, h_f)?,
        })
    }

    /// Checks both segments (see [`Segment::validate`]), the error naming the segment.
    pub fn validate(&self) -> Result<()> {
        self.upper_arm.check(&UPPER_ARM)?;
        self.forearm.check(&FOREARM)
    }
}
