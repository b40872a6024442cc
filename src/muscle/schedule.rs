//! Work–rest cycles (Sec. 5.1.2, Fig. 10–11).
//!
//! A cycle is `work` seconds under a constant load ratio f followed by `rest`
//! seconds at rest. Every phase is an exact exponential law (see
//! [`crate::muscle::fatigue`]), so the capacity at the end of a cycle is an affine
//! function of the capacity at its start, x' = α x + β; its fixed point is the
//! steady state the schedule settles to. Phases are monotone, so the lowest
//! capacity of a cycle is at a phase boundary: at the end of the work phase.
//!
//! [`run_shift`] runs a schedule on the whole arm ([`ArmModel`]) over a shift,
//! one exact step per phase, as an FMU importer stepping phase by phase does.

use crate::arm_model::{ArmModel, StepOutcome, ELBOW, SHOULDER};
use crate::error::{non_negative, positive, Error, Result};
use crate::math;
use crate::muscle::fatigue::{step, Exertion, ExponentialLaw, JointState, Rates, RecoveryMode};

/// Seconds in the paper's 8-hour shift.
pub const SHIFT: f64 = 8.0 * 3600.0;

/// A repeated work–rest cycle, in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    pub work: f64,
    pub rest: f64,
}

impl Schedule {
    /// Work must be > 0, rest ≥ 0.
    pub fn new(work: f64, rest: f64) -> Result<Self> {
        Ok(Schedule { work: positive("work time", work)?, rest: non_negative("rest time", rest)? })
    }

    /// Cycle length.
    pub fn period(&self) -> f64 {
        self.work + self.rest
    }
}

/// A joint working the schedule: load ratio, rates and recovery rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleModel {
    pub schedule: Schedule,
    pub load_ratio: f64,
    pub rates: Rates,
    pub mode: RecoveryMode,
}

/// The capacity at the end of a phase, x' = α x + β.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Affine {
    alpha: f64,
    beta: f64,
}

impl Affine {
    fn of(law: ExponentialLaw, dt: f64) -> Affine {
        let alpha = math::exp(-law.rate * dt);
        Affine { alpha, beta: law.target * (1.0 - alpha) }
    }
    fn then(self, next: Affine) -> Affine {
        Affine { alpha: next.alpha * self.alpha, beta: next.alpha * self.beta + next.beta }
    }
    fn apply(self, x: f64) -> f64 {
        self.alpha * x + self.beta
    }
}

/// The state of a joint at the end of each phase of one cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleEnd {
    /// After the work phase (the cycle's lowest capacity).
    pub after_work: JointState,
    /// After the rest phase.
    pub after_rest: JointState,
}

impl CycleModel {
    /// Checks the load ratio (finite, ≥ 0).
    pub fn new(schedule: Schedule, load_ratio: f64, rates: Rates, mode: RecoveryMode) -> Result<Self> {
        non_negative("load ratio", load_ratio)?;
        Ok(CycleModel { schedule, load_ratio, rates, mode })
    }

    fn work(&self) -> Exertion {
        Exertion { load_ratio: self.load_ratio, resting: false }
    }
    fn rest(&self) -> Exertion {
        Exertion { load_ratio: self.load_ratio, resting: true }
    }
    fn work_map(&self) -> Affine {
        Affine::of(ExponentialLaw::new(&self.rates, self.mode, &self.work()), self.schedule.work)
    }
    fn cycle_map(&self) -> Affine {
        let rest = Affine::of(ExponentialLaw::new(&self.rates, self.mode, &self.rest()), self.schedule.rest);
        self.work_map().then(rest)
    }

    /// One cycle from `state`, exactly.
    pub fn cycle(&self, state: &JointState) -> CycleEnd {
        let after_work = step(state, &self.rates, self.mode, &self.work(), self.schedule.work);
        let after_rest = step(&after_work, &self.rates, self.mode, &self.rest(), self.schedule.rest);
        CycleEnd { after_work, after_rest }
    }

    /// The capacity at the start of every cycle once the schedule has settled
    /// (fixed point of the cycle map), and the lowest capacity in that cycle.
    pub fn steady_state(&self) -> SteadyState {
        let m = self.cycle_map();
        let start = if m.alpha < 1.0 { m.beta / (1.0 - m.alpha) } else { 1.0 };
        let start = start.min(1.0);
        SteadyState { cycle_start: start, lowest: self.work_map().apply(start) }
    }

    /// Holes (work phases) completed, from a rested joint, before Γcem falls
    /// to the load; `None` when that does not happen within `horizon` seconds.
    pub fn holes_before_exhaustion(&self, horizon: f64) -> Option<u64> {
        let work = self.work_map();
        let cycle = self.cycle_map();
        let cycles = (horizon / self.schedule.period()).floor() as u64;
        let mut x = 1.0;
        for n in 0..cycles {
            if work.apply(x) <= self.load_ratio {
                return Some(n);
            }
            x = cycle.apply(x);
        }
        None
    }

    /// Whether Γcem stays above the load over `cycles` cycles from rest
    /// (`None` = forever).
    pub fn sustainable(&self, cycles: Option<u64>) -> bool {
        match cycles {
            None => self.steady_state().lowest > self.load_ratio && self.work_map().apply(1.0) > self.load_ratio,
            Some(n) => {
                let (work, cycle) = (self.work_map(), self.cycle_map());
                let mut x = 1.0;
                for _ in 0..n {
                    if work.apply(x) <= self.load_ratio {
                        return false;
                    }
                    x = cycle.apply(x);
                }
                true
            }
        }
    }
}

/// Where a schedule settles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyState {
    /// Capacity fraction at the start of a work phase.
    pub cycle_start: f64,
    /// Capacity fraction at the end of a work phase (the lowest).
    pub lowest: f64,
}

/// The shortest rest per work phase for which Γcem never falls to the load:
/// over a shift of `horizon` seconds (cycles that start within it), or in the
/// long run (`horizon = None`). An error when one work phase alone exhausts
/// the joint (no rest helps).
///
/// In the paper's mode the long-run answer has a closed form: with
/// E = e^{−k f w}, the steady lowest capacity E(1 − e^{−R r})/(1 − E e^{−R r})
/// exceeds f when r > −ln((E − f)/(E (1 − f)))/R. Otherwise bisection on r
/// (the lowest capacity grows with r), to 1e-9 s.
pub fn shortest_rest(
    work: f64,
    load_ratio: f64,
    rates: Rates,
    mode: RecoveryMode,
    horizon: Option<f64>,
) -> Result<f64> {
    let schedule = Schedule::new(work, 0.0)?;
    let model = |rest: f64| CycleModel { schedule: Schedule { rest, ..schedule }, load_ratio, rates, mode };
    let ok = |rest: f64| {
        let m = model(rest);
        let cycles = horizon.map(|h| (h / m.schedule.period()).ceil() as u64);
        m.sustainable(cycles)
    };
    if load_ratio <= 0.0 || ok(0.0) {
        return Ok(0.0);
    }
    let first = math::exp(-rates.fatigue * load_ratio * work);
    if mode == RecoveryMode::Paper && first <= load_ratio || !ok(1e9) {
        return Err(Error::InvalidParameter {
            name: "work time",
            value: work,
            expected: "a work phase that alone does not exhaust the joint",
        });
    }
    if mode == RecoveryMode::Paper && horizon.is_none() {
        let e = first;
        return Ok(-math::ln((e - load_ratio) / (e * (1.0 - load_ratio))) / rates.recovery);
    }
    let (mut lo, mut hi) = (0.0, work.max(1.0));
    while !ok(hi) {
        lo = hi;
        hi *= 2.0;
    }
    while hi - lo > 1e-9 * hi.max(1.0) {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi)
}

/// Work phases (holes) of `schedule` whose work fits in a shift of
/// `duration` seconds: hole i spans [i·period, i·period + work], so
/// n = ⌊(duration − work)/period⌋ + 1, and 0 when `duration` < work. (The
/// floor has 10⁻¹² added, so that a hole ending exactly at the end of the
/// shift counts despite rounding.)
pub fn holes_in_shift(schedule: &Schedule, duration: f64) -> u64 {
    if duration.is_nan() || duration < schedule.work {
        return 0;
    }
    ((duration - schedule.work) / schedule.period() + 1e-12).floor() as u64 + 1
}

/// How a shift ended (see [`run_shift`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShiftOutcome {
    /// Holes in the shift, [`holes_in_shift`].
    pub holes_planned: u64,
    /// Holes drilled to the end before exhaustion (all of them when the shift
    /// was completed).
    pub holes_completed: u64,
    /// `None` when no joint was exhausted in the shift.
    pub exhaustion: Option<ShiftExhaustion>,
}

/// When and where a shift stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShiftExhaustion {
    /// Time from the start of the shift [s].
    pub time: f64,
    /// The joints exhausted at that instant, indexed by [`SHOULDER`] and
    /// [`ELBOW`] (both only when they give out at the same instant).
    pub joints: [bool; 2],
}

impl ShiftOutcome {
    pub fn completed(&self) -> bool {
        self.exhaustion.is_none()
    }
}

/// Runs `schedule` on `model` over a shift of `duration` seconds (≥ 0) from
/// the model's current fatigue state, under its current inputs: for each of
/// the [`holes_in_shift`] holes, `resting` off and one exact step of `work`
/// seconds that stops at exhaustion; then, except after the last hole and
/// when the rest is 0, `resting` on and one step of `rest` seconds. Stops at
/// the first exhaustion (a load at or above the strength stops at time 0).
///
/// Phase times are summed in order from 0 (t += work, t += rest), so the
/// exhaustion time is the one an FMU importer stepping the same phases
/// reports as its last successful time. On return the model holds the state
/// at the end of the shift or at exhaustion and its `resting` input as it
/// was on entry. On error (a bad schedule or duration) nothing changes.
pub fn run_shift(model: &mut ArmModel, schedule: &Schedule, duration: f64) -> Result<ShiftOutcome> {
    let schedule = Schedule::new(schedule.work, schedule.rest)?;
    non_negative("shift duration", duration)?;
    model.loading()?;
    let resting = model.inputs().resting;
    let holes_planned = holes_in_shift(&schedule, duration);
    let mut outcome = ShiftOutcome { holes_planned, holes_completed: 0, exhaustion: None };
    let mut t = 0.0;
    for hole in 0..holes_planned {
        model.set_resting(false);
        if let StepOutcome::Exhausted { elapsed, .. } = model.step(schedule.work, true)? {
            let exhausted = |j| model.with_group(j, |o| o.exhausted());
            let joints = [exhausted(SHOULDER)?, exhausted(ELBOW)?];
            outcome.exhaustion = Some(ShiftExhaustion { time: t + elapsed, joints });
            break;
        }
        t += schedule.work;
        outcome.holes_completed = hole + 1;
        if hole + 1 < holes_planned && schedule.rest > 0.0 {
            model.set_resting(true);
            model.step(schedule.rest, true)?;
            t += schedule.rest;
        }
    }
    model.set_resting(resting);
    Ok(outcome)
}
