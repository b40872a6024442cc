//! Unit conversions at the edge. The paper states its rates per minute
//! (k = 1 min⁻¹, R = 2.4 min⁻¹, Table 1); inside, everything is per second.

/// Seconds in a minute.
pub const SECONDS_PER_MINUTE: f64 = 60.0;

/// A rate given per minute, as a rate per second.
pub fn per_minute(rate_per_minute: f64) -> f64 {
    rate_per_minute / SECONDS_PER_MINUTE
}

/// A rate per second, as a rate per minute.
pub fn to_per_minute(rate_per_second: f64) -> f64 {
    rate_per_second * SECONDS_PER_MINUTE
}

/// Degrees to radians.
pub fn deg(degrees: f64) -> f64 {
    degrees.to_radians()
}
