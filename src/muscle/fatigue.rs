//! Fatigue and recovery at joint level (Sec. 3 of the paper).
//!
//! The paper's muscle model, extended to a joint (Sec. 3.3) by reading MVC as
//! the joint strength Γmax, F_cem as the current strength Γcem and F_load as
//! the joint load Γ:
//!
//! * Eq. 2, fatigue:   dΓcem/dt = −k Γcem Γ/Γmax
//! * Eq. 3, recovery:  dΓcem/dt = R (Γmax − Γcem)
//! * Eq. 1, index:     dU/dt = (Γmax/Γcem)(Γ/Γcem)
//!
//! The state is carried as the *capacity fraction* x = Γcem/Γmax (and U).
//! Written in x the equations no longer contain Γmax — dx/dt = −k f x and
//! dx/dt = R (1 − x) with f = Γ/Γmax, dU/dt = f/x² — so a change of Γmax with
//! posture rescales Γcem with it and Γcem can never exceed Γmax (x ≤ 1).
//!
//! With the loads held constant over a step every law above is
//! `x(t) = a + (x₀ − a) e^{−b t}` (an [`ExponentialLaw`]); [`step`] advances
//! the state by that exact solution, so the result does not depend on how a
//! time span is cut into steps.

use serde::{Deserialize, Serialize};

use crate::error::{non_negative, positive, Error, Result};
use crate::math;
use crate::units::per_minute;

/// Fatigue rate k and recovery rate R, both per second.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rates {
    /// k [1/s] (the paper: 1 min⁻¹).
    pub fatigue: f64,
    /// R [1/s] (the paper: 2.4 min⁻¹).
    pub recovery: f64,
}

impl Rates {
    /// Rates per second; both must be finite and > 0.
    pub fn new(fatigue: f64, recovery: f64) -> Result<Self> {
        Ok(Rates { fatigue: positive("fatigue rate k", fatigue)?, recovery: positive("recovery rate R", recovery)? })
    }

    /// Rates as the paper states them, per minute (Table 1).
    pub fn per_minute(fatigue: f64, recovery: f64) -> Result<Self> {
        Rates::new(per_minute(fatigue), per_minute(recovery))
    }

    /// The paper's k = 1 min⁻¹ and R = 2.4 min⁻¹.
    pub fn paper() -> Self {
        Rates { fatigue: per_minute(1.0), recovery: per_minute(2.4) }
    }
}

impl Default for Rates {
    fn default() -> Self {
        Rates::paper()
    }
}

/// When recovery acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum RecoveryMode {
    /// The paper's rule (Sec. 5.1.2): Eq. 2 while working, Eq. 3 only while
    /// the arm rests. Working with zero load neither fatigues nor recovers.
    #[default]
    Paper,
    /// Fatigue and recovery at once: dx/dt = −k f x + R (1 − x).
    /// Resting means f = 0.
    Simultaneous,
}

/// What a joint experiences during a step; held constant over the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exertion {
    /// Load ratio f = Γ/Γmax ≥ 0.
    pub load_ratio: f64,
    /// The arm is at rest: no fatigue, recovery by Eq. 3.
    pub resting: bool,
}

impl Exertion {
    /// A load Γ against a strength Γmax (both N·m); Γmax must be > 0 and
    /// the ratio Γ/Γmax finite (a load that overflows its strength is refused).
    pub fn new(load: f64, strength_max: f64, resting: bool) -> Result<Self> {
        let strength_max = positive("joint strength Γmax", strength_max)?;
        if !(load.is_finite() && load >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "joint load Γ",
                value: load,
                expected: "a finite number >= 0",
            });
        }
        let load_ratio = load / strength_max;
        if !load_ratio.is_finite() {
            return Err(Error::InvalidParameter {
                name: "load ratio Γ/Γmax",
                value: load_ratio,
                expected: "a finite number (the load overflows its strength)",
            });
        }
        Ok(Exertion { load_ratio, resting })
    }

    /// The load ratio that drives fatigue (zero while resting).
    pub fn effective_ratio(&self) -> f64 {
        if self.resting {
            0.0
        } else {
            self.load_ratio
        }
    }
}

/// The state of one joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointState {
    /// x = Γcem/Γmax, in (0, 1].
    pub capacity: f64,
    /// U of Eq. 1 [s].
    pub fatigue_index: f64,
}

impl JointState {
    /// A rested joint: Γcem = Γmax, U = 0.
    pub const FRESH: JointState = JointState { capacity: 1.0, fatigue_index: 0.0 };

    /// Fatigue level ln(Γmax/Γcem) — what Table 6 prints as "U of 30 s".
    pub fn fatigue_level(&self) -> f64 {
        0.0 - math::ln(self.capacity)
    }

    /// Checks that the state is one a joint can be in: capacity in (0, 1],
    /// U finite and ≥ 0.
    pub fn check(&self) -> Result<()> {
        if !(self.capacity > 0.0 && self.capacity <= 1.0) {
            return Err(Error::InvalidParameter {
                name: "capacity Γcem/Γmax",
                value: self.capacity,
                expected: "0 < capacity <= 1",
            });
        }
        non_negative("fatigue index U", self.fatigue_index).map(|_| ())
    }
}

impl Default for JointState {
    fn default() -> Self {
        JointState::FRESH
    }
}

/// `x(t) = target + (x₀ − target) e^{−rate·t}`, the solution of every law of
/// Sec. 3 under constant conditions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExponentialLaw {
    /// Value approached, as a fraction of Γmax.
    pub target: f64,
    /// Rate [1/s]; zero means x stays constant.
    pub rate: f64,
}

impl ExponentialLaw {
    /// The law that holds under `exertion` with `rates` and `mode`.
    pub fn new(rates: &Rates, mode: RecoveryMode, exertion: &Exertion) -> Self {
        let f = exertion.effective_ratio();
        match (mode, exertion.resting) {
            // Eq. 3: recovery towards Γmax.
            (RecoveryMode::Paper, true) => ExponentialLaw { target: 1.0, rate: rates.recovery },
            // Eq. 2: exponential decay towards zero.
            (RecoveryMode::Paper, false) => ExponentialLaw { target: 0.0, rate: rates.fatigue * f },
            (RecoveryMode::Simultaneous, _) => {
                let rate = rates.fatigue * f + rates.recovery;
                ExponentialLaw { target: rates.recovery / rate, rate }
            }
        }
    }

    /// x after `dt` seconds from `x0`.
    pub fn value(&self, x0: f64, dt: f64) -> f64 {
        self.target + (x0 - self.target) * math::exp(-self.rate * dt)
    }

    /// Time for x to go from `x0` down to `level`; `Some(0)` if already there,
    /// `None` if never.
    pub fn time_to_fall_to(&self, x0: f64, level: f64) -> Option<f64> {
        if x0 <= level {
            return Some(0.0);
        }
        if self.rate <= 0.0 || self.target >= level {
            return None;
        }
        Some(math::ln((x0 - self.target) / (level - self.target)) / self.rate)
    }

    /// ∫₀^dt f / x(t)² dt — the growth of U (Eq. 1) over the step, exact.
    pub fn fatigue_index_increment(&self, x0: f64, f: f64, dt: f64) -> f64 {
        if f == 0.0 || dt == 0.0 {
            return 0.0;
        }
        let (a, b) = (self.target, self.rate);
        if b == 0.0 {
            return f * dt / (x0 * x0);
        }
        if a == 0.0 {
            // x = x0 e^{−bt}: ∫ e^{2bt}/x0² dt = expm1(2bt)/(2b x0²).
            return f * math::exp_m1(2.0 * b * dt) / (2.0 * b * x0 * x0);
        }
        // x = a + d e^{−bt}, d = x0 − a. With u = e^{bt}:
        // ∫ dt/x² = [ln(a u + d) + d/(a u + d)] / (b a²) between u = 1 and e^{b dt}.
        // Past b t = 709 (e^{bt} would overflow) x has settled at a to
        // rounding (e^{−709} ≈ 1e-308): the rest adds f/a² per second.
        let settled = dt.min(709.0 / b);
        let e = math::exp_m1(b * settled);
        let d = x0 - a;
        let end = x0 + a * e; // a e^{b t} + d
        let ratio = a * e / x0;
        f * (math::ln_1p(ratio) - d * ratio / end) / (b * a * a) + f * (dt - settled) / (a * a)
    }
}

/// Advances a joint over `dt` seconds under constant `exertion`, exactly.
pub fn step(state: &JointState, rates: &Rates, mode: RecoveryMode, exertion: &Exertion, dt: f64) -> JointState {
    StepMap::new(rates, mode, exertion, dt).apply(state)
}

/// [`step`] from a valid `state` (see [`JointState::check`]) over a finite
/// `dt` ≥ 0, refusing a step whose end the state cannot hold: U beyond the
/// largest double, or the capacity rounded to 0 (a loaded joint far past
/// exhaustion: U = (e^{2kft} − 1)/(2k) from rest overflows once 2kft > 709.78).
pub fn try_step(
    state: &JointState,
    rates: &Rates,
    mode: RecoveryMode,
    exertion: &Exertion,
    dt: f64,
) -> Result<JointState> {
    state.check()?;
    non_negative("time step dt", dt)?;
    let end = step(state, rates, mode, exertion, dt);
    if end.check().is_err() {
        return Err(Error::InvalidParameter {
            name: "time step dt",
            value: dt,
            expected: "a step after which U and Γcem/Γmax are representable (U overflows: the joint is \
                       exhausted long before; take a shorter step)",
        });
    }
    Ok(end)
}

/// The exact step over a fixed `dt` under a fixed exertion, with what depends
/// only on them evaluated once: e^{−b·dt} of the law and, for Eq. 2 (decay to
/// zero), f·expm1(2b·dt) of the U increment. [`step`] is `StepMap::apply`;
/// a caller that repeats the same step (an FMU at a constant posture) keeps
/// the map and evaluates no exponential per step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepMap {
    law: ExponentialLaw,
    /// Effective load ratio f.
    f: f64,
    dt: f64,
    /// e^{−b·dt}.
    decay: f64,
    index: IndexStep,
}

/// How [`StepMap`] grows U.
#[derive(Debug, Clone, Copy, PartialEq)]
enum IndexStep {
    /// f = 0 or dt = 0.
    Zero,
    /// Target 0, rate b ≠ 0: U += numerator / (2b·x0²).
    Decay { numerator: f64, two_b: f64 },
    /// Anything else: [`ExponentialLaw::fatigue_index_increment`] per step.
    General,
}

impl StepMap {
    /// The step that changes nothing (a step of zero length).
    pub const IDENTITY: StepMap =
        StepMap { law: ExponentialLaw { target: 0.0, rate: 0.0 }, f: 0.0, dt: 0.0, decay: 1.0, index: IndexStep::Zero };

    /// The map of one step of `dt` seconds under `exertion`.
    pub fn new(rates: &Rates, mode: RecoveryMode, exertion: &Exertion, dt: f64) -> Self {
        let law = ExponentialLaw::new(rates, mode, exertion);
        let f = exertion.effective_ratio();
        let (a, b) = (law.target, law.rate);
        let index = if f == 0.0 || dt == 0.0 {
            IndexStep::Zero
        } else if b != 0.0 && a == 0.0 {
            IndexStep::Decay { numerator: f * math::exp_m1(2.0 * b * dt), two_b: 2.0 * b }
        } else {
            IndexStep::General
        };
        StepMap { law, f, dt, decay: math::exp(-b * dt), index }
    }

    /// The step's size [s].
    #[inline(always)]
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The step's effective load ratio ([`Exertion::effective_ratio`]).
    #[inline(always)]
    pub fn f(&self) -> f64 {
        self.f
    }

    /// The state after the step.
    #[inline(always)]
    pub fn apply(&self, state: &JointState) -> JointState {
        let x0 = state.capacity;
        let increment = match self.index {
            IndexStep::Zero => 0.0,
            IndexStep::Decay { numerator, two_b } => numerator / (two_b * x0 * x0),
            IndexStep::General => self.law.fatigue_index_increment(x0, self.f, self.dt),
        };
        JointState {
            capacity: (self.law.target + (x0 - self.law.target) * self.decay).min(1.0),
            fatigue_index: state.fatigue_index + increment,
        }
    }
}

/// Time from `state` until Γcem falls to the load Γ (x = f) under constant
/// `exertion`: `Some(0)` when already exhausted, `None` when it never does
/// (resting, unloaded, or — simultaneous mode — when recovery balances the load
/// above Γ).
pub fn time_to_exhaustion(state: &JointState, rates: &Rates, mode: RecoveryMode, exertion: &Exertion) -> Option<f64> {
    if exertion.resting || exertion.load_ratio == 0.0 {
        return None;
    }
    ExponentialLaw::new(rates, mode, exertion).time_to_fall_to(state.capacity, exertion.load_ratio)
}

/// Explicit Euler for the same equations with step `h` — what the paper used
/// for its recovery rows of Table 6 (h = 1 s). For comparison only.
pub fn step_euler(state: &JointState, rates: &Rates, mode: RecoveryMode, exertion: &Exertion, h: f64) -> JointState {
    let law = ExponentialLaw::new(rates, mode, exertion);
    let f = exertion.effective_ratio();
    let x = state.capacity;
    JointState {
        capacity: (x + h * law.rate * (law.target - x)).min(1.0),
        fatigue_index: state.fatigue_index + h * f / (x * x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exertion_rejects_bad_values() {
        assert!(Exertion::new(f64::NAN, 10.0, false).is_err());
        assert!(Exertion::new(-1.0, 10.0, false).is_err());
        assert!(Exertion::new(1.0, 0.0, false).is_err());
        assert!(Rates::new(0.0, 1.0).is_err());
        assert!(Rates::per_minute(1.0, f64::INFINITY).is_err());
        // A load that overflows its strength: the ratio would be infinite.
        let e = Exertion::new(1e308, 1e-300, false).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid load ratio Γ/Γmax = inf: expected a finite number (the load overflows its strength)"
        );
        assert_eq!(Exertion::new(1e300, 1e-8, false).unwrap().load_ratio, 1e300 / 1e-8);
    }

    #[test]
    fn states_are_checked() {
        assert!(JointState::FRESH.check().is_ok());
        assert!(JointState { capacity: 5e-324, fatigue_index: f64::MAX }.check().is_ok());
        for (capacity, fatigue_index) in [(0.0, 0.0), (1.5, 0.0), (f64::NAN, 0.0), (0.5, -1.0), (0.5, f64::INFINITY)] {
            assert!(JointState { capacity, fatigue_index }.check().is_err(), "{capacity} {fatigue_index}");
        }
    }

    /// Eq. 1 integrated from rest, U = (e^{2kft} − 1)/(2k), overflows once
    /// e^{2kft} − 1 > 2k·f64::MAX, i.e. 2kft > ln(2k·MAX) = 706.4 for k = 1/60 s⁻¹:
    /// with f = 0.5, t = 42 000 s is representable and 43 000 s is not.
    #[test]
    fn a_step_that_overflows_u_is_refused() {
        let (r, work) = (Rates::paper(), Exertion { load_ratio: 0.5, resting: false });
        let limit = (2.0 * r.fatigue * f64::MAX).ln() / (2.0 * r.fatigue * 0.5);
        assert!(limit > 42_000.0 && limit < 43_000.0, "{limit}");
        let s = try_step(&JointState::FRESH, &r, RecoveryMode::Paper, &work, 42_000.0).unwrap();
        let u = (2.0 * r.fatigue * 0.5 * 42_000.0f64).exp_m1() / (2.0 * r.fatigue);
        assert!(((s.fatigue_index - u) / u).abs() < 1e-12 && s.capacity > 0.0);
        for dt in [43_000.0, 1e308] {
            let e = try_step(&JointState::FRESH, &r, RecoveryMode::Paper, &work, dt).unwrap_err();
            assert!(e.to_string().contains("U overflows"), "{e}");
            // `step` itself returns what it computed: U infinite.
            assert_eq!(step(&JointState::FRESH, &r, RecoveryMode::Paper, &work, dt).fatigue_index, f64::INFINITY);
        }
        // Resting for 1e308 s is exact: Γcem back to Γmax, U as it was.
        let tired = JointState { capacity: 0.3, fatigue_index: 7.0 };
        let rest = Exertion { load_ratio: 0.5, resting: true };
        assert_eq!(
            try_step(&tired, &r, RecoveryMode::Paper, &rest, 1e308).unwrap(),
            JointState { capacity: 1.0, fatigue_index: 7.0 }
        );
        assert!(try_step(&tired, &r, RecoveryMode::Paper, &rest, f64::INFINITY).is_err());
        assert!(
            try_step(&JointState { capacity: 0.0, fatigue_index: 0.0 }, &r, RecoveryMode::Paper, &rest, 1.0).is_err()
        );
    }

    /// Simultaneous recovery settles at x = a = R/(k f + R), where U grows by
    /// f/a² per second (Eq. 1). A step so long that e^{b·dt} overflows
    /// (b = k f + R, b·dt > 709.78; it gave NaN) adds exactly that beyond a
    /// step that has settled already.
    #[test]
    fn long_simultaneous_steps_keep_u_finite() {
        let (r, f) = (Rates::paper(), 0.5);
        let work = Exertion { load_ratio: f, resting: false };
        let law = ExponentialLaw::new(&r, RecoveryMode::Simultaneous, &work);
        let (a, b) = (law.target, law.rate);
        let settled = |dt| try_step(&JointState::FRESH, &r, RecoveryMode::Simultaneous, &work, dt).unwrap();
        let (before, after) = (settled(1e4), settled(1e5));
        assert!(b * 1e4 < 709.0 && b * 1e5 > 710.0);
        assert!(rel(after.capacity, a) < 1e-15 && rel(before.capacity, a) < 1e-15);
        assert!(rel(after.fatigue_index - before.fatigue_index, 9e4 * f / (a * a)) < 1e-12);
        // Both sides of the switch between the two forms agree: one second
        // apart, U differs by f/a² (the law has settled: e^{−709} ≈ 1e-308).
        let (short, long) = (settled(709.0 / b), settled(709.0 / b + 1.0));
        assert!(rel(long.fatigue_index - short.fatigue_index, f / (a * a)) < 1e-9);
        // Stepping in 10 pieces gives the same U.
        let mut s = JointState::FRESH;
        for _ in 0..10 {
            s = step(&s, &r, RecoveryMode::Simultaneous, &work, 1e4);
        }
        assert!(rel(s.fatigue_index, after.fatigue_index) < 1e-12);
    }

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }
}
