//! Closed forms for continuous work and rest (Sec. 3.2, Sec. 5.1.1, Table 6).
//!
//! All times in seconds, rates per second, ratios dimensionless.

use crate::error::{positive, Error, Result};
use crate::math;

/// Endurance time under a constant load ratio f = Γ/Γmax from a rested joint:
/// Eq. 2 integrated, Γmax e^{−k f t} = Γ, so `t = −ln f / (k f)`.
/// Zero for f ≥ 1, infinite for f = 0.
pub fn endurance_time(load_ratio: f64, fatigue_rate: f64) -> f64 {
    endurance_time_from(1.0, load_ratio, fatigue_rate)
}

/// Endurance time from capacity fraction `capacity` (Γcem/Γmax):
/// `t = ln(x/f) / (k f)`.
pub fn endurance_time_from(capacity: f64, load_ratio: f64, fatigue_rate: f64) -> f64 {
    if load_ratio <= 0.0 {
        f64::INFINITY
    } else if capacity <= load_ratio {
        0.0
    } else {
        math::ln(capacity / load_ratio) / (fatigue_rate * load_ratio)
    }
}

/// Holes completed in continuous work: `floor(ET / hole_time)`, `u64::MAX`
/// for an infinite endurance. (Table 6 prints counts that mix rounding and
/// truncation: 233.98 s → 8, 349.22 s → 11.) An error unless `endurance` ≥ 0
/// (or +∞) and `hole_time` > 0, and when the count does not fit in a `u64`
/// (2⁶⁴ holes or more; the largest double below 2⁶⁴ is 2⁶⁴ − 2048, so a
/// finite count is never read as the `u64::MAX` of an infinite endurance).
pub fn holes(endurance: f64, hole_time: f64) -> Result<u64> {
    if endurance.is_nan() || endurance < 0.0 {
        return Err(Error::InvalidParameter { name: "endurance", value: endurance, expected: "a number >= 0" });
    }
    positive("hole time", hole_time)?;
    if endurance == f64::INFINITY {
        return Ok(u64::MAX);
    }
    let n = (endurance / hole_time).floor();
    if n >= TWO_TO_THE_64 {
        return Err(Error::InvalidParameter {
            name: "hole count endurance/hole time",
            value: n,
            expected: "fewer than 2^64 holes",
        });
    }
    Ok(n as u64)
}

/// 2⁶⁴ as a double, exactly.
const TWO_TO_THE_64: f64 = 18_446_744_073_709_551_616.0;

/// Fatigue level ln(Γmax/Γcem) after `t` seconds of constant load from rest:
/// `k f t` — Table 6's "U of 30 s" (with t = 30 s, k = 1 min⁻¹).
pub fn fatigue_level_after(load_ratio: f64, fatigue_rate: f64, t: f64) -> f64 {
    fatigue_rate * load_ratio * t
}

/// Eq. 1 integrated over `t` seconds of constant load from rest:
/// `U = (e^{2 k f t} − 1) / (2 k)` [s].
pub fn fatigue_index_after(load_ratio: f64, fatigue_rate: f64, t: f64) -> f64 {
    if load_ratio == 0.0 {
        0.0
    } else {
        math::exp_m1(2.0 * fatigue_rate * load_ratio * t) / (2.0 * fatigue_rate)
    }
}

/// Eq. 4: capacity fraction after resting `t` seconds from `capacity`:
/// `x = 1 + (x₀ − 1) e^{−R t}`.
pub fn capacity_after_rest(capacity: f64, recovery_rate: f64, t: f64) -> f64 {
    1.0 + (capacity - 1.0) * math::exp(-recovery_rate * t)
}

/// Eq. 5, with the `ln` the printed equation lacks: the rest needed to go
/// from capacity fraction `capacity` to `p`·Γmax,
/// `t = −(1/R) ln((1 − p) / (1 − x₀))`. Zero when already there.
pub fn recovery_time(capacity: f64, p: f64, recovery_rate: f64) -> f64 {
    if capacity >= p {
        0.0
    } else {
        -math::ln((1.0 - p) / (1.0 - capacity)) / recovery_rate
    }
}

/// Capacity fraction after `t` seconds of constant load from rest, by
/// explicit Euler with step `h` (the paper's integration for Table 6's
/// recovery rows, h = 1 s): `(1 − k f h)^{t/h}`.
pub fn capacity_after_work_euler(load_ratio: f64, fatigue_rate: f64, t: f64, h: f64) -> f64 {
    let n = (t / h).round() as i32;
    (1.0 - fatigue_rate * load_ratio * h).powi(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits() {
        assert_eq!(endurance_time(0.0, 1.0), f64::INFINITY);
        assert_eq!(endurance_time(1.0, 1.0), 0.0);
        assert_eq!(recovery_time(1.0, 0.99, 1.0), 0.0);
        assert_eq!(holes(f64::INFINITY, 30.0), Ok(u64::MAX));
    }

    #[test]
    fn hole_counts_fit_or_are_refused() {
        assert_eq!(holes(233.984, 30.0), Ok(7));
        assert_eq!(TWO_TO_THE_64, 2f64.powi(64));
        // The largest double below 2⁶⁴ is a count; 2⁶⁴ is not.
        let below = f64::from_bits(TWO_TO_THE_64.to_bits() - 1);
        assert_eq!(holes(below, 1.0), Ok(u64::MAX - 2047));
        assert!(holes(TWO_TO_THE_64, 1.0).is_err());
        for (endurance, hole_time) in [(1e300, 1.0), (1.0, 5e-324), (f64::NAN, 30.0), (-1.0, 30.0), (1.0, 0.0)] {
            assert!(holes(endurance, hole_time).is_err(), "{endurance} {hole_time}");
        }
    }
}
