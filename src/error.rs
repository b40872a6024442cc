//! The error value every fallible function of the model returns.

use std::fmt;

/// What went wrong, in words a user can act on.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A parameter or input is outside its documented domain
    /// (`name`, offending value, what is allowed).
    InvalidParameter { name: &'static str, value: f64, expected: &'static str },
    /// A value outside its domain, for a quantity whose name is made at run
    /// time (a muscle group's, say).
    Invalid { name: String, value: f64, expected: String },
    /// A value outside the inclusive range `lo..=hi` the model represents.
    OutOfRange { name: String, value: f64, lo: f64, hi: f64 },
    /// A quantity the model computed is not finite (`name`, what it came from):
    /// the inputs or parameters, although each is within its range, overflow.
    NotFinite { name: String, value: f64, cause: &'static str },
    /// Data (for example a strength coefficient file) could not be read.
    InvalidData(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter { name, value, expected } => {
                write!(f, "invalid {name} = {}: expected {expected}", Brief(*value))
            }
            Error::Invalid { name, value, expected } => {
                write!(f, "invalid {name} = {}: expected {expected}", Brief(*value))
            }
            Error::OutOfRange { name, value, lo, hi } => {
                write!(f, "{name} = {} is outside [{}, {}]", Brief(*value), Brief(*lo), Brief(*hi))
            }
            Error::NotFinite { name, value, cause } => write!(f, "{name} is {} ({cause})", Brief(*value)),
            Error::InvalidData(msg) => write!(f, "invalid data: {msg}"),
        }
    }
}

impl std::error::Error for Error {}

/// A number as a user writes it: the shortest digits that read back to the
/// same value, in exponent form when large or small (`0.6`, `1e308`, `5e-324`,
/// `inf`), never hundreds of digits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Brief(pub f64);

impl fmt::Display for Brief {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Debug of f64 is the shortest round-trip form, with an exponent
        // outside 1e-5..1e16.
        write!(f, "{:?}", self.0)
    }
}

/// Result with the model's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite and strictly positive.
pub fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter { name, value, expected: "a finite number > 0" })
    }
}

/// Checks that `value` is finite and not negative.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter { name, value, expected: "a finite number >= 0" })
    }
}

/// Checks that `value` is finite.
pub fn finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidParameter { name, value, expected: "a finite number" })
    }
}
