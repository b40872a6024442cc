//! The torso's motion, where the arm's Newton–Euler recursion starts.
//!
//! The base frame of Table 3 is the torso's: origin at the shoulder's
//! centre, x forward, y to the left, z up (along the trunk). The paper holds
//! it still and upright; a human model moves it. Its orientation to gravity
//! is `R = Ry(pitch) · Rx(roll)`, the base axes as columns in a frame whose z
//! points up against gravity (so `R` takes base coordinates to that frame):
//!
//! - `pitch > 0` leans the torso **forward**: the base x axis, `R e_x =
//!   (cos p, 0, −sin p)`, points below the horizon;
//! - `roll > 0` leans it to its **right** (toward the right arm): the trunk
//!   axis, `R e_z = (cos r sin p, −sin r, cos r cos p)`, tips toward −y.
//!
//! Gravity `(0, 0, −g)` in base coordinates is
//! `g_b = Rᵀ (0, 0, −g) = g (sin p, −cos p sin r, −cos p cos r)`.
//!
//! Newton–Euler starts from the base link's motion (Khalil & Dombre,
//! *Modeling, Identification and Control of Robots*, 2002, Ch. 9, the
//! Newton–Euler formulation, where a still base has `ω₀ = ω̇₀ = 0` and
//! gravity enters as `v̇₀ = −g`); for a moving torso, all in base coordinates:
//!
//! - (B1) `ω₀` = the torso's angular velocity;
//! - (B2) `ω̇₀` = its angular acceleration;
//! - (B3) `v̇₀ = a − g_b = a + g (−sin p, cos p sin r, cos p cos r)`, with `a`
//!   the acceleration of the shoulder's centre.
//!
//! All zero ([`BaseMotion::default`]) is the paper's still, upright torso:
//! `ω₀ = ω̇₀ = 0`, `v̇₀ = (0, 0, g)`.

use crate::error::{finite, Result};
use crate::math;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The torso's motion in the base frame of Table 3 (x forward, y to the
/// left, z up). Plain data, eleven consecutive `f64` (`repr(C)`, in the
/// order of the fields); [`Default`] is still and upright.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[repr(C)]
pub struct BaseMotion {
    /// Lean to gravity about the base y axis, rad; `> 0` leans forward.
    pub pitch: f64,
    /// Lean to gravity about the base x axis, rad (applied first:
    /// `R = Ry(pitch) · Rx(roll)`); `> 0` leans to the right.
    pub roll: f64,
    /// Linear acceleration of the shoulder's centre (the base origin), in
    /// base coordinates, m/s²; gravity not included.
    pub acceleration: [f64; 3],
    /// Angular velocity of the torso, base coordinates, rad/s.
    pub angular_velocity: [f64; 3],
    /// Angular acceleration of the torso, base coordinates, rad/s².
    pub angular_acceleration: [f64; 3],
}

impl Default for BaseMotion {
    /// Still and upright: every value 0.
    fn default() -> Self {
        BaseMotion {
            pitch: 0.0,
            roll: 0.0,
            acceleration: [0.0; 3],
            angular_velocity: [0.0; 3],
            angular_acceleration: [0.0; 3],
        }
    }
}

/// Whether every value is ±0 (a NaN is not), by the bits: one `or` per
/// value and one test, where `v == 0.0` takes a compare and two branches.
#[inline(always)]
pub(crate) fn all_zero<'a>(values: impl IntoIterator<Item = &'a f64>) -> bool {
    values.into_iter().fold(0u64, |bits, v| bits | v.to_bits()) << 1 == 0
}

impl BaseMotion {
    /// Checks that every value is finite.
    pub fn validate(&self) -> Result<()> {
        finite("base pitch", self.pitch)?;
        finite("base roll", self.roll)?;
        for (name, v) in [
            ("base acceleration", self.acceleration),
            ("base angular velocity", self.angular_velocity),
            ("base angular acceleration", self.angular_acceleration),
        ] {
            for x in v {
                finite(name, x)?;
            }
        }
        Ok(())
    }

    /// Still and upright: every value ±0 (then (B1)–(B3) are the paper's).
    #[inline(always)]
    pub fn is_at_rest(&self) -> bool {
        let ([a0, a1, a2], [w0, w1, w2], [d0, d1, d2]) =
            (self.acceleration, self.angular_velocity, self.angular_acceleration);
        all_zero(&[self.pitch, self.roll, a0, a1, a2, w0, w1, w2, d0, d1, d2])
    }

    /// The torso turns: `ω₀` or `ω̇₀` is not zero.
    #[inline(always)]
    pub fn rotates(&self) -> bool {
        let ([w0, w1, w2], [d0, d1, d2]) = (self.angular_velocity, self.angular_acceleration);
        !all_zero(&[w0, w1, w2, d0, d1, d2])
    }

    /// Gravity in base coordinates, `g_b = Rᵀ (0, 0, −g)`, m/s².
    pub fn gravity_in_base(&self, gravity: f64) -> Vector3<f64> {
        let ((sp, cp), (sr, cr)) = self.lean();
        gravity * Vector3::new(sp, -(cp * sr), -(cp * cr))
    }

    /// (B3): `v̇₀ = a − g_b` for gravity `g` (m/s²), base coordinates. The
    /// same function starts both recursions ([`crate::arm::dynamics`] and
    /// [`crate::arm::torques`]), so they start from the same bits. Upright
    /// and still it is `(0, 0, g)` exactly.
    #[inline]
    pub fn linear_acceleration(&self, gravity: f64) -> Vector3<f64> {
        let ((sp, cp), (sr, cr)) = self.lean();
        Vector3::from(self.acceleration) + gravity * Vector3::new(-sp, cp * sr, cp * cr)
    }

    /// `((sin p, cos p), (sin r, cos r))`; an angle of 0 gives `(0, 1)`
    /// without a call (what `sin_cos(0)` gives, up to the sign of the zero).
    #[inline(always)]
    fn lean(&self) -> ((f64, f64), (f64, f64)) {
        let sc = |x: f64| if x == 0.0 { (0.0, 1.0) } else { math::sin_cos(x) };
        (sc(self.pitch), sc(self.roll))
    }
}
