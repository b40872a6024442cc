//! The fatigue rate k that makes the model's endurance time fit a published
//! MET model, after Ma et al. (Int. J. Industrial Ergonomics 41, 2011).
//!
//! From rest under a constant load fraction f the model holds for
//! ET(f) = −ln f / (k f) (Eq. 2 integrated; [`endurance_time`]). For a MET model
//! ET_m, k minimises Σᵢ (ln ET(fᵢ) − ln ET_m(fᵢ))² over a grid of loads. Since
//! ln ET(f) = ln(−ln f / f) − ln k, the minimiser is closed-form:
//!
//! ln k = meanᵢ [ln(−ln fᵢ / fᵢ) − ln ET_m(fᵢ)]
//!
//! (ET in seconds, so k in 1/s). The agreement of the fitted curve with the
//! model on the same grid is ICC(A,1) ([`crate::evidence::agreement`]), on ln ET (the
//! scale of the fit; [`RateFit::icc_ln_et`]) and on ET itself
//! ([`RateFit::icc_et`]): see
//! docs/model.md for why ln ET is the primary one.
//!
//! The default grid f = 0.20, 0.21, …, 0.80 ([`FitRange::MA_2011`]) is the one
//! attributed to Ma et al. (unconfirmed: their methods were not read); other
//! ranges are offered: each model's own validity range inside (0, 1)
//! ([`FitRange::VALIDITY`]) and 0.15–0.80 ([`FitRange::FROM_15`]).

use crate::evidence::agreement::icc_a1;
use crate::muscle::endurance::endurance_time;
use crate::evidence::endurance_models::MetModel;
use crate::error::{Error, Result};
use crate::math;
use crate::units::to_per_minute;

/// Loads f = from, from + step, …, to (to within rounding).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

impl Grid {
    /// The grid points; 0 < from ≤ to < 1 and step > 0 are required (at f = 1
    /// the model's ET is zero and has no logarithm).
    pub fn points(&self) -> Result<Vec<f64>> {
        let ok = self.from > 0.0 && self.from <= self.to && self.to < 1.0 && self.step > 0.0;
        if !(ok && self.step.is_finite()) {
            return Err(Error::InvalidData(format!(
                "a fit grid needs 0 < from <= to < 1 and step > 0 (got {} to {} step {})",
                self.from, self.to, self.step
            )));
        }
        let n = ((self.to - self.from) / self.step + 1e-9).floor() as usize;
        // Rounded to 1e-12 so that 0.10 + 11·0.01 is 0.21, not 0.21000000000000002.
        Ok((0..=n).map(|i| ((self.from + i as f64 * self.step) * 1e12).round() / 1e12).collect())
    }
}

/// Where a model is fitted: a grid, optionally restricted to the model's own
/// validity range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitRange {
    pub grid: Grid,
    /// Keep only the grid points inside the model's stated validity.
    pub within_validity: bool,
}

impl FitRange {
    /// f = 0.20 … 0.80, step 0.01 (61 points), every model: the grid attributed
    /// to Ma et al. 2011 (unconfirmed, docs/sources.md).
    pub const MA_2011: FitRange = FitRange { grid: Grid { from: 0.20, to: 0.80, step: 0.01 }, within_validity: false };
    /// Each model's validity range inside (0, 1): f = 0.01 … 0.99 where valid.
    pub const VALIDITY: FitRange = FitRange { grid: Grid { from: 0.01, to: 0.99, step: 0.01 }, within_validity: true };
    /// f = 0.15 … 0.80, step 0.01 (66 points), every model.
    pub const FROM_15: FitRange = FitRange { grid: Grid { from: 0.15, to: 0.80, step: 0.01 }, within_validity: false };

    /// A short name, e.g. "0.20-0.80" or "validity (0.01-0.99)".
    pub fn label(&self) -> String {
        let g = format!("{:.2}-{:.2}", self.grid.from, self.grid.to);
        if self.within_validity {
            format!("validity ({g})")
        } else {
            g
        }
    }
}

/// The closed-form least-squares k [1/s] for samples (f, ET [s]), 0 < f < 1,
/// ET finite and > 0: ln k = mean of ln(−ln f / f) − ln ET.
pub fn fitted_rate(samples: &[(f64, f64)]) -> Result<f64> {
    if samples.is_empty() {
        return Err(Error::InvalidData("no samples to fit k to".into()));
    }
    let mut sum = 0.0;
    for &(f, et) in samples {
        if !(f > 0.0 && f < 1.0 && et.is_finite() && et > 0.0) {
            return Err(Error::InvalidData(format!("cannot fit k to ET = {et} s at f = {f}")));
        }
        sum += math::ln(endurance_time(f, 1.0)) - math::ln(et);
    }
    Ok(math::exp(sum / samples.len() as f64))
}

/// A model fitted on a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateFit {
    /// k [1/s].
    pub fatigue_rate: f64,
    /// Grid points used.
    pub points: usize,
    /// Grid points left out because the model's ET is not finite and > 0 there
    /// (e.g. at or below an asymptote).
    pub skipped: usize,
    /// Lowest and highest f used.
    pub f_min: f64,
    pub f_max: f64,
    /// ICC(A,1) of ln ET, fitted against model (the primary measure).
    pub icc_ln_et: f64,
    /// ICC(A,1) of ET [s], fitted against model.
    pub icc_et: f64,
    /// Root mean square of ln ET_fit − ln ET_model.
    pub rms_ln: f64,
}

impl RateFit {
    /// k [1/min].
    pub fn per_minute(&self) -> f64 {
        to_per_minute(self.fatigue_rate)
    }

    /// Fits `model` on `range`.
    pub fn of(model: &MetModel, range: &FitRange) -> Result<RateFit> {
        let mut samples = Vec::new();
        let mut skipped = 0;
        for f in range.grid.points()? {
            if range.within_validity && !model.validity.contains(f) {
                continue;
            }
            match model.endurance_time(f) {
                Ok(et) if et.is_finite() && et > 0.0 => samples.push((f, et)),
                _ => skipped += 1,
            }
        }
        if samples.len() < 2 {
            return Err(Error::InvalidData(format!(
                "MET model {}: fewer than 2 usable points in the range {}",
                model.id,
                range.label()
            )));
        }
        let k = fitted_rate(&samples)?;
        let fitted: Vec<f64> = samples.iter().map(|&(f, _)| endurance_time(f, k)).collect();
        let published: Vec<f64> = samples.iter().map(|&(_, et)| et).collect();
        let ln_fitted: Vec<f64> = fitted.iter().map(|&t| math::ln(t)).collect();
        let ln_published: Vec<f64> = published.iter().map(|&t| math::ln(t)).collect();
        let n = samples.len();
        let rms_ln = (ln_fitted.iter().zip(&ln_published).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / n as f64).sqrt();
        Ok(RateFit {
            fatigue_rate: k,
            points: n,
            skipped,
            f_min: samples[0].0,
            f_max: samples[n - 1].0,
            icc_ln_et: icc_a1(&[&ln_fitted, &ln_published])?,
            icc_et: icc_a1(&[&fitted, &published])?,
            rms_ln,
        })
    }
}

/// Mean and sample standard deviation (n − 1) of fitted rates; the SD is NaN
/// for a single value.
pub fn mean_and_sd(values: &[f64]) -> Option<(f64, f64)> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let sd = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    Some((mean, sd))
}
