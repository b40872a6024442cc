//! The whole product in one plain value: an arm, its loads, and the fatigue
//! state of its shoulder and elbow flexors. The FMU and the C API are thin
//! shells around [`ArmModel`].
//!
//! Per step: inverse dynamics (Sec. 4.4) gives the joint torques; the flexion
//! loads Γ = max(0, −τ) of joints 1 (shoulder) and 4 (elbow) — or, with
//! [`LoadSource::External`], the flexion moments given as inputs — against the
//! strengths Γmax of Sec. 4.5 drive Eq. 1–3 exactly over the step.
//!
//! What the inputs determine is computed once per change ([`computed`]): an
//! input marks stale what depends on it ([`Input::affects`]), a step brings
//! the stale parts up to date, and a reader between a change and the next
//! step computes what it reads without keeping it. The step's exponentials
//! are kept while the step size and the load ratios stay the same
//! ([`step_cache`]).

mod computed;
mod inputs;
mod step_cache;

use serde::{Deserialize, Serialize};

use crate::arm::dynamics::{ArmDynamics, ExternalLoads};
use crate::arm::kinematics::JointTrig;
use crate::arm::segments::{ArmSegmentParameters, BodySegments};
use crate::arm::torques;
use crate::error::{non_negative, positive, Error, Result};
use crate::muscle::fatigue::{self, Exertion, JointState, Rates, RecoveryMode};
use crate::muscle::strength::{check_z, JointStrengths, StrengthModel};
use crate::posture::discomfort::{stress_index, Discomfort, DiscomfortParameters};
use computed::Computed;
pub use inputs::{ArmInputs, Input, InputKind, Parts, N_INPUTS, PAPER_THRUST};
use step_cache::StepCache;

/// Index of the shoulder and the elbow in per-joint arrays.
pub const SHOULDER: usize = 0;
/// See [`SHOULDER`].
pub const ELBOW: usize = 1;
/// The joints whose flexors fatigue, in index order.
pub const JOINTS: [usize; 2] = [SHOULDER, ELBOW];

/// Where the joint loads Γ that drive the fatigue come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum LoadSource {
    /// The built-in arm: Γ = max(0, −τ) of its inverse dynamics (Sec. 4.4),
    /// joints 1 (shoulder) and 4 (elbow).
    #[default]
    Arm,
    /// Flexion moments given as inputs ([`Input::ShoulderMoment`],
    /// [`Input::ElbowMoment`]), for example by a digital human model:
    /// Γ = max(0, moment). The arm's torques are still computed and reported
    /// but do not drive the fatigue.
    External,
}

/// The flexion load of a flexion moment: an extensor demand (a negative
/// moment) loads the flexors not at all (the paper models flexion only).
#[inline]
pub fn flexion_load(moment: f64) -> f64 {
    moment.max(0.0)
}

/// Everything fixed for a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmParameters {
    /// M [kg].
    pub body_mass: f64,
    /// H [m].
    pub body_height: f64,
    /// g [m/s²].
    pub gravity: f64,
    /// Tool's centre of mass beyond the wrist on the forearm axis [m].
    pub tool_offset: f64,
    /// What drives the fatigue: the built-in arm or external torques.
    pub load_source: LoadSource,
    /// k and R [1/s] of shoulder and elbow, indexed by [`SHOULDER`] and
    /// [`ELBOW`] (the paper: 1 and 2.4 min⁻¹ for both).
    pub rates: [Rates; 2],
    pub strength: StrengthModel,
    /// Population positions z of shoulder and elbow (indexed by [`SHOULDER`]
    /// and [`ELBOW`]): Γmax,j = mean_j + z_j·SD_j.
    pub strength_z: [f64; 2],
    pub recovery_mode: RecoveryMode,
    pub discomfort: DiscomfortParameters,
    /// Value reported as endurance when Γcem never falls to the load [s].
    pub endurance_cap: f64,
    /// The segments' values given by the caller (a human model's own); the
    /// rest follow from the body mass and height (Eq. 7–9).
    #[serde(default)]
    pub segments: ArmSegmentParameters,
}

/// Default endurance cap: 24 hours.
pub const DEFAULT_ENDURANCE_CAP: f64 = 86_400.0;

impl Default for ArmParameters {
    /// The paper's worker: 70 kg, 1.70 m, k = 1 min⁻¹ and R = 2.4 min⁻¹ at
    /// both joints, Table 5's strengths, the mean of the population.
    fn default() -> Self {
        ArmParameters {
            body_mass: 70.0,
            body_height: 1.70,
            gravity: 9.81,
            tool_offset: 0.02,
            load_source: LoadSource::Arm,
            rates: [Rates::paper(); 2],
            strength: StrengthModel::default(),
            strength_z: [0.0; 2],
            recovery_mode: RecoveryMode::Paper,
            discomfort: DiscomfortParameters::default(),
            endurance_cap: DEFAULT_ENDURANCE_CAP,
            segments: ArmSegmentParameters::default(),
        }
    }
}

/// The loads against the strengths: what drives the fatigue at the current
/// inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loading {
    /// Flexion loads Γ ≥ 0 of shoulder and elbow [N·m] (see [`LoadSource`]).
    pub loads: [f64; 2],
    /// Γmax of shoulder and elbow [N·m].
    pub strengths: JointStrengths,
    /// Γ/Γmax of shoulder and elbow.
    pub load_ratios: [f64; 2],
    /// Eq. 11.
    pub stress_index: f64,
}

impl Loading {
    /// The loading of `loads` against `strengths`; a load ratio that is not
    /// finite (a load beyond what the model represents) is an error.
    fn new(loads: [f64; 2], strengths: JointStrengths) -> Result<Loading> {
        let load_ratios = [loads[SHOULDER] / strengths.shoulder, loads[ELBOW] / strengths.elbow];
        for (j, f) in load_ratios.iter().enumerate() {
            if !f.is_finite() {
                return Err(not_finite(j, "load ratio", *f));
            }
        }
        Ok(Loading { loads, strengths, load_ratios, stress_index: stress_index(&load_ratios) })
    }

    /// Γmax of joint `j` ([`SHOULDER`] or [`ELBOW`]).
    pub fn strength(&self, j: usize) -> f64 {
        strength_of(&self.strengths, j)
    }

    /// Γ/Γmax of joint `j`.
    pub fn load_ratio(&self, j: usize) -> f64 {
        self.load_ratios[j]
    }
}

/// Γmax of joint `j` ([`SHOULDER`] or [`ELBOW`]) in `s`.
fn strength_of(s: &JointStrengths, j: usize) -> f64 {
    if j == SHOULDER {
        s.shoulder
    } else {
        s.elbow
    }
}

#[cold]
fn not_finite(j: usize, what: &str, value: f64) -> Error {
    Error::NotFinite {
        name: format!("the {} {what}", ["shoulder", "elbow"][j]),
        value,
        cause: "the inputs overflow the model",
    }
}

/// Everything that depends on the inputs alone, at once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Actuator torques of the built-in arm [N·m], robotics sign convention
    /// (computed whatever the [`LoadSource`]).
    pub tau: [f64; 5],
    /// Flexion loads Γ ≥ 0 of shoulder and elbow [N·m] that drive the
    /// fatigue: from `tau` or from the external torques (see [`LoadSource`]).
    pub loads: [f64; 2],
    /// Γmax of shoulder and elbow [N·m].
    pub strengths: JointStrengths,
    /// Eq. 11.
    pub stress_index: f64,
    /// Eq. 12, shoulder plus elbow.
    pub discomfort: f64,
    /// Eq. 12 of shoulder and elbow.
    pub joint_discomfort: [f64; 2],
    /// Wrist position, base frame [m].
    pub hand: [f64; 3],
}

impl Evaluation {
    /// Γmax of joint `j` ([`SHOULDER`] or [`ELBOW`]).
    pub fn strength(&self, j: usize) -> f64 {
        strength_of(&self.strengths, j)
    }

    /// Γ/Γmax of joint `j`.
    pub fn load_ratio(&self, j: usize) -> f64 {
        self.loads[j] / self.strength(j)
    }
}

/// One joint's outputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointOutputs {
    /// Γ [N·m].
    pub load: f64,
    /// Γmax [N·m].
    pub strength_max: f64,
    /// Γcem [N·m].
    pub strength: f64,
    /// U, Eq. 1 [s].
    pub fatigue_index: f64,
    /// ln(Γmax/Γcem).
    pub fatigue_level: f64,
    /// Γ/Γmax.
    pub load_ratio: f64,
    /// Time left at this load until Γcem = Γ [s], capped.
    pub endurance: f64,
    /// Γcem ≤ Γ.
    pub exhausted: bool,
    /// Eq. 12 of this joint.
    pub discomfort: f64,
    /// dΓcem/dt [N·m/s].
    pub strength_rate: f64,
    /// dU/dt [1].
    pub fatigue_index_rate: f64,
}

/// How a step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The whole step was taken.
    Completed,
    /// A joint reached exhaustion `elapsed` seconds into the step; the state
    /// is that at the exhaustion time.
    Exhausted { elapsed: f64, joint: usize },
}

/// The arm model: parameters, inputs, fatigue state.
#[derive(Debug, Clone)]
pub struct ArmModel {
    params: ArmParameters,
    dynamics: ArmDynamics,
    inputs: ArmInputs,
    state: [JointState; 2],
    /// Γmax when it does not depend on the posture (fixed mode), computed once.
    fixed_strengths: Option<JointStrengths>,
    /// The torques and the loading of the inputs, with what is stale.
    computed: Computed,
    steps: StepCache,
}

impl ArmModel {
    /// Validates the parameters and starts from rested joints with the default
    /// inputs.
    pub fn new(params: ArmParameters) -> Result<Self> {
        let params = check_parameters(params)?;
        let segments = BodySegments::from_parameters(params.body_mass, params.body_height, &params.segments)?;
        let dynamics = ArmDynamics::new(segments, params.gravity)?;
        let fixed_strengths = match params.strength {
            StrengthModel::Fixed { .. } => Some(params.strength.strengths(0.0, 0.0, params.strength_z)?),
            StrengthModel::Posture(_) => None,
        };
        let inputs = ArmInputs::default();
        let mut model = ArmModel {
            params,
            dynamics,
            inputs,
            state: [JointState::FRESH; 2],
            fixed_strengths,
            computed: Computed::stale(&inputs.q()),
            steps: StepCache::default(),
        };
        model.refresh()?;
        Ok(model)
    }

    pub fn parameters(&self) -> &ArmParameters {
        &self.params
    }

    pub fn dynamics(&self) -> &ArmDynamics {
        &self.dynamics
    }

    pub fn inputs(&self) -> &ArmInputs {
        &self.inputs
    }

    /// Replaces the inputs; on error (an input outside its range, or a
    /// posture outside the strength regression's domain) nothing changes.
    pub fn set_inputs(&mut self, inputs: ArmInputs) -> Result<()> {
        let inputs = inputs.checked()?;
        self.strengths_at(&inputs)?;
        if inputs != self.inputs {
            self.inputs = inputs;
            self.computed.mark_stale(Parts { torques: true, drivers: true });
        }
        Ok(())
    }

    /// The value of one Real input.
    #[inline]
    pub fn input(&self, input: Input) -> f64 {
        self.inputs.get(input)
    }

    /// Whether `value` is acceptable for `input` now: within its range
    /// ([`Input::check`]) and, for q1 and q4 in posture mode, a posture whose
    /// strengths are positive ([`ArmModel::check_posture`]). Nothing changes.
    pub fn check_input(&self, input: Input, value: f64) -> Result<()> {
        input.check(value)?;
        if self.fixed_strengths.is_none() && input.sets_strength() {
            self.strengths_at(&self.inputs.with(input, value))?;
        }
        Ok(())
    }

    /// [`ArmModel::check_input`] as a yes or no (an importer's hot path; the
    /// reason of a no is `check_input`'s error).
    #[inline(always)]
    pub fn accepts(&self, input: Input, value: f64) -> bool {
        input.accepts(value) && self.accepts_posture(input, value)
    }

    /// The part of [`ArmModel::accepts`] beyond the input's range: in posture
    /// mode, q1 and q4 must give positive strengths.
    #[inline(always)]
    pub fn accepts_posture(&self, input: Input, value: f64) -> bool {
        self.fixed_strengths.is_some()
            || !input.sets_strength()
            || self.strengths_at(&self.inputs.with(input, value)).is_ok()
    }

    /// Sets one Real input (an importer setting the inputs one value at a
    /// time): checked as [`ArmModel::check_input`] says; if the value changed,
    /// what depends on it is marked stale. On error nothing changes.
    #[inline(always)]
    pub fn set_input(&mut self, input: Input, value: f64) -> Result<()> {
        if !self.accepts(input, value) {
            return self.check_input(input, value);
        }
        let slot = &mut self.inputs.values[input.index()];
        if slot.to_bits() != value.to_bits() {
            *slot = value;
            self.computed.mark_stale(input.stale_after_change(self.params.load_source == LoadSource::Arm));
        }
        Ok(())
    }

    /// Sets `resting`, which changes the fatigue law, not what the inputs
    /// determine.
    #[inline]
    pub fn set_resting(&mut self, resting: bool) {
        self.inputs.resting = resting;
    }

    /// The joints' fatigue states (shoulder, elbow).
    pub fn state(&self) -> [JointState; 2] {
        self.state
    }

    /// The fatigue state of joint `j`.
    #[inline]
    pub fn joint_state(&self, j: usize) -> &JointState {
        &self.state[j]
    }

    /// Restores fatigue states; capacities must lie in (0, 1], U finite and ≥ 0.
    pub fn set_state(&mut self, state: [JointState; 2]) -> Result<()> {
        for (j, s) in state.iter().enumerate() {
            check_state(j, s)?;
        }
        self.state = state;
        Ok(())
    }

    /// Torques, loads, strengths, stress, discomfort and hand position for the
    /// current inputs, all of them.
    pub fn instant(&self) -> Result<Evaluation> {
        let loading = self.loading()?;
        let discomfort = self.discomfort();
        Ok(Evaluation {
            tau: self.tau(),
            loads: loading.loads,
            strengths: loading.strengths,
            stress_index: loading.stress_index,
            discomfort: discomfort.total,
            joint_discomfort: [discomfort.shoulder, discomfort.elbow],
            hand: self.hand(),
        })
    }

    /// The loads against the strengths at the current inputs. An error when
    /// the posture is outside the strength regression's domain or a load
    /// ratio overflows.
    #[inline]
    pub fn loading(&self) -> Result<Loading> {
        match self.computed.loading() {
            Some(loading) => Ok(*loading),
            None => self.evaluate_loading(&self.tau()),
        }
    }

    /// The arm's actuator torques [N·m] (computed whatever the [`LoadSource`]).
    #[inline]
    pub fn tau(&self) -> [f64; 5] {
        match self.computed.torques() {
            Some(tau) => *tau,
            None => self.evaluate_torques(&self.computed.trig_at(&self.inputs.q())),
        }
    }

    /// τ of joint `k` (index 0…4) [N·m]: [`ArmModel::tau`]`()[k]`.
    #[inline]
    pub fn torque(&self, k: usize) -> f64 {
        match self.computed.torques() {
            Some(tau) => tau[k],
            None => self.tau()[k],
        }
    }

    /// The wrist position, base frame [m].
    pub fn hand(&self) -> [f64; 3] {
        let h = self.dynamics.chain().hand_of(&self.computed.trig_at(&self.inputs.q()));
        [h.x, h.y, h.z]
    }

    /// Eq. 12 of shoulder and elbow and their sum.
    pub fn discomfort(&self) -> Discomfort {
        let q = &self.inputs.values;
        self.params.discomfort.evaluate(-q[Input::Q1.index()], -q[Input::Q4.index()])
    }

    /// The loading, the stale parts brought up to date with the inputs first.
    #[inline(always)]
    fn refreshed(&mut self) -> Result<&Loading> {
        if self.computed.loading().is_none() {
            self.refresh()?;
        }
        self.computed.loading().ok_or_else(|| unreachable!("refreshed"))
    }

    /// Brings the stale parts up to date with the inputs.
    #[cold]
    fn refresh(&mut self) -> Result<()> {
        if self.computed.torques().is_none() {
            let trig = self.computed.trig_mut(self.inputs.q());
            let tau = evaluate_torques(&self.dynamics, &self.params, &self.inputs, trig);
            self.computed.keep_torques(tau);
        }
        if self.computed.loading().is_none() {
            let loading = self.evaluate_loading(self.computed.kept_torques())?;
            self.computed.keep_loading(loading);
        }
        Ok(())
    }

    /// Inverse dynamics at the current inputs, with `trig` of their posture.
    fn evaluate_torques(&self, trig: &JointTrig) -> [f64; 5] {
        evaluate_torques(&self.dynamics, &self.params, &self.inputs, trig)
    }

    /// The loading at the current inputs, the arm's torques being `tau`.
    fn evaluate_loading(&self, tau: &[f64; 5]) -> Result<Loading> {
        let loads = match self.params.load_source {
            // Flexion is negative q in this chain, so the flexion moment is −τ.
            LoadSource::Arm => [flexion_load(-tau[0]), flexion_load(-tau[3])],
            LoadSource::External => self.inputs.moments().map(flexion_load),
        };
        for (j, load) in loads.iter().enumerate() {
            if !load.is_finite() {
                return Err(not_finite(j, "load", *load));
            }
        }
        Loading::new(loads, self.strengths_at(&self.inputs)?)
    }

    /// Γmax of shoulder and elbow for `inputs` (their posture, in posture mode).
    fn strengths_at(&self, inputs: &ArmInputs) -> Result<JointStrengths> {
        match self.fixed_strengths {
            Some(s) => Ok(s),
            None => {
                self.params.strength.strengths(inputs.get(Input::Q1), inputs.get(Input::Q4), self.params.strength_z)
            }
        }
    }

    /// Advances both joints by `dt` seconds (finite, > 0), exactly. With
    /// `stop_at_exhaustion`, stops at the first instant a joint's Γcem reaches
    /// its load, if that falls inside the step. On error (a step size out of
    /// its domain, inputs that overflow, a state that would overflow: a joint
    /// driven far past exhaustion) nothing changes.
    #[inline(always)]
    pub fn step(&mut self, dt: f64, stop_at_exhaustion: bool) -> Result<StepOutcome> {
        // The common step: a valid size (false for 0, negative, NaN, +∞) and
        // no stop to look for.
        if !stop_at_exhaustion && dt > 0.0 && dt <= f64::MAX {
            let ratios = self.refreshed()?.load_ratios;
            self.advance(ratios, dt, None)?;
            return Ok(StepOutcome::Completed);
        }
        self.step_in_full(dt, stop_at_exhaustion)
    }

    /// [`ArmModel::step`], every case.
    fn step_in_full(&mut self, dt: f64, stop_at_exhaustion: bool) -> Result<StepOutcome> {
        if !(dt > 0.0 && dt <= f64::MAX) {
            return Err(Error::InvalidParameter { name: "step size", value: dt, expected: "a finite number > 0" });
        }
        self.refresh()?;
        let ratios = self.computed.loading().map_or([0.0; 2], |l| l.load_ratios);
        let resting = self.inputs.resting;
        let (mut h, mut outcome) = (dt, StepOutcome::Completed);
        if stop_at_exhaustion {
            let (rates, mode) = (&self.params.rates, self.params.recovery_mode);
            for j in JOINTS {
                let exertion = Exertion { load_ratio: ratios[j], resting };
                // A step that starts exhausted (t = 0) or ends exactly at
                // exhaustion (t = h) stops too.
                if let Some(t) = fatigue::time_to_exhaustion(&self.state[j], &rates[j], mode, &exertion) {
                    if t <= h {
                        (h, outcome) = (t, StepOutcome::Exhausted { elapsed: t, joint: j });
                    }
                }
            }
        }
        if h > 0.0 {
            let exhausted = match outcome {
                StepOutcome::Exhausted { joint, .. } => Some(joint),
                StepOutcome::Completed => None,
            };
            self.advance(ratios, h, exhausted)?;
        }
        Ok(outcome)
    }

    /// Both joints by `h` under `ratios` (the joint `exhausted`, if any,
    /// landing exactly on its load, free of rounding in the exponential); a
    /// state that would leave the model's domain changes nothing.
    #[inline(always)]
    fn advance(&mut self, ratios: [f64; 2], h: f64, exhausted: Option<usize>) -> Result<()> {
        let maps = self.steps.maps(&self.params.rates, self.params.recovery_mode, ratios, self.inputs.resting, h);
        let mut next = [maps[SHOULDER].apply(&self.state[SHOULDER]), maps[ELBOW].apply(&self.state[ELBOW])];
        if let Some(j) = exhausted {
            next[j].capacity = ratios[j];
        }
        // A step keeps the capacity ≤ 1 and U growing; what it can do is
        // underflow the capacity or overflow U (false for NaN too).
        let within = |s: &JointState| s.capacity > 0.0 && s.fatigue_index <= f64::MAX;
        if !(within(&next[SHOULDER]) && within(&next[ELBOW])) {
            return self.refuse_step(&next);
        }
        self.state = next;
        Ok(())
    }

    /// All outputs of one joint.
    pub fn joint_outputs(&self, j: usize) -> Result<JointOutputs> {
        self.with_joint(j, |o| o.outputs())
    }

    /// `read` of joint `j`'s outputs, each computed only when read (an
    /// importer's `fmi2GetReal` asks for a few of them). An error when the
    /// loading cannot be computed (see [`ArmModel::loading`]).
    #[inline]
    pub fn with_joint<T>(&self, j: usize, read: impl FnOnce(&JointView) -> T) -> Result<T> {
        match self.computed.loading() {
            Some(loading) => Ok(read(&JointView { model: self, loading, j })),
            None => self.with_joint_computed(j, read),
        }
    }

    /// [`ArmModel::with_joint`] between an input change and the next step.
    #[cold]
    fn with_joint_computed<T>(&self, j: usize, read: impl FnOnce(&JointView) -> T) -> Result<T> {
        let loading = self.evaluate_loading(&self.tau())?;
        Ok(read(&JointView { model: self, loading: &loading, j }))
    }
}

/// The arm's torques for `inputs`, `trig` being their posture's trigonometry.
fn evaluate_torques(dynamics: &ArmDynamics, params: &ArmParameters, inputs: &ArmInputs, trig: &JointTrig) -> [f64; 5] {
    let loads = ExternalLoads {
        tool_mass: inputs.get(Input::LoadMass),
        tool_offset: params.tool_offset,
        thrust: inputs.get(Input::Thrust),
        hand_force: (*inputs.hand_force()).into(),
    };
    torques::joint_torques(dynamics, trig, inputs.qd(), inputs.qdd(), &loads, &inputs.base())
}

impl ArmModel {
    /// The error of a step that would leave `next`.
    #[cold]
    fn refuse_step(&self, next: &[JointState; 2]) -> Result<()> {
        for (j, s) in next.iter().enumerate() {
            check_state(j, s)?;
        }
        Ok(())
    }
}

/// A fatigue state the model represents: capacity in (0, 1], U finite ≥ 0.
/// A step that would leave another (a joint driven so far past exhaustion
/// that its capacity underflows or U overflows) is refused.
#[inline]
fn check_state(j: usize, s: &JointState) -> Result<()> {
    if s.capacity > 0.0 && s.capacity <= 1.0 && s.fatigue_index >= 0.0 && s.fatigue_index <= f64::MAX {
        Ok(())
    } else {
        Err(bad_state(j, s))
    }
}

#[cold]
fn bad_state(j: usize, s: &JointState) -> Error {
    let name = ["shoulder", "elbow"][j];
    if !(s.capacity > 0.0 && s.capacity <= 1.0) {
        Error::OutOfRange {
            name: format!("the {name} capacity Γcem/Γmax"),
            value: s.capacity,
            lo: f64::MIN_POSITIVE,
            hi: 1.0,
        }
    } else {
        Error::OutOfRange { name: format!("the {name} fatigue index U"), value: s.fatigue_index, lo: 0.0, hi: f64::MAX }
    }
}

/// The outputs of joint `j` of an [`ArmModel`], computed on demand; see
/// [`JointOutputs`] for their meaning.
#[derive(Debug, Clone, Copy)]
pub struct JointView<'a> {
    model: &'a ArmModel,
    loading: &'a Loading,
    j: usize,
}

impl JointView<'_> {
    fn state(&self) -> JointState {
        self.model.state[self.j]
    }
    fn exertion(&self) -> Exertion {
        Exertion { load_ratio: self.load_ratio(), resting: self.model.inputs.resting }
    }
    pub fn load(&self) -> f64 {
        self.loading.loads[self.j]
    }
    pub fn strength_max(&self) -> f64 {
        self.loading.strength(self.j)
    }
    pub fn strength(&self) -> f64 {
        self.state().capacity * self.strength_max()
    }
    pub fn fatigue_index(&self) -> f64 {
        self.state().fatigue_index
    }
    pub fn fatigue_level(&self) -> f64 {
        self.state().fatigue_level()
    }
    pub fn load_ratio(&self) -> f64 {
        self.loading.load_ratios[self.j]
    }
    /// The stress index of the whole arm (Eq. 11).
    pub fn stress_index(&self) -> f64 {
        self.loading.stress_index
    }
    pub fn endurance(&self) -> f64 {
        // No exhaustion while resting or unloaded: the cap.
        let p = &self.model.params;
        fatigue::time_to_exhaustion(&self.state(), &p.rates[self.j], p.recovery_mode, &self.exertion())
            .map_or(p.endurance_cap, |t| t.min(p.endurance_cap))
    }
    pub fn exhausted(&self) -> bool {
        let (s, f) = (self.state(), self.load_ratio());
        s.capacity <= f && f > 0.0 && !self.model.inputs.resting
    }
    pub fn discomfort(&self) -> f64 {
        let d = self.model.discomfort();
        if self.j == SHOULDER {
            d.shoulder
        } else {
            d.elbow
        }
    }
    pub fn strength_rate(&self) -> f64 {
        let p = &self.model.params;
        let law = fatigue::ExponentialLaw::new(&p.rates[self.j], p.recovery_mode, &self.exertion());
        self.strength_max() * law.rate * (law.target - self.state().capacity)
    }
    pub fn fatigue_index_rate(&self) -> f64 {
        let s = self.state();
        self.exertion().effective_ratio() / (s.capacity * s.capacity)
    }

    /// All of them.
    pub fn outputs(&self) -> JointOutputs {
        JointOutputs {
            load: self.load(),
            strength_max: self.strength_max(),
            strength: self.strength(),
            fatigue_index: self.fatigue_index(),
            fatigue_level: self.fatigue_level(),
            load_ratio: self.load_ratio(),
            endurance: self.endurance(),
            exhausted: self.exhausted(),
            discomfort: self.discomfort(),
            strength_rate: self.strength_rate(),
            fatigue_index_rate: self.fatigue_index_rate(),
        }
    }
}

fn check_parameters(p: ArmParameters) -> Result<ArmParameters> {
    positive("body mass", p.body_mass)?;
    positive("body height", p.body_height)?;
    positive("gravity", p.gravity)?;
    non_negative("tool offset", p.tool_offset)?;
    const RATES: [[&str; 2]; 2] =
        [["shoulder fatigue rate k", "shoulder recovery rate R"], ["elbow fatigue rate k", "elbow recovery rate R"]];
    for j in JOINTS {
        positive(RATES[j][0], p.rates[j].fatigue)?;
        positive(RATES[j][1], p.rates[j].recovery)?;
    }
    check_z("shoulder population position z", p.strength_z[SHOULDER])?;
    check_z("elbow population position z", p.strength_z[ELBOW])?;
    p.discomfort.checked()?;
    positive("endurance cap", p.endurance_cap)?;
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(a: JointState, b: JointState) -> bool {
        a.capacity.to_bits() == b.capacity.to_bits() && a.fatigue_index.to_bits() == b.fatigue_index.to_bits()
    }

    /// `ArmModel::step` over a 30 s / 30 s cycle with an input change in the
    /// middle equals stepping `fatigue::step` by hand.
    #[test]
    fn model_steps_match_fatigue_step() {
        let mut model = ArmModel::new(ArmParameters::default()).unwrap();
        model.set_inputs(ArmInputs::default().with(Input::LoadMass, 3.5)).unwrap();
        let p = *model.parameters();
        let mut state = [JointState::FRESH; 2];
        for i in 0..3000u32 {
            if i == 1500 {
                model.set_input(Input::LoadMass, 1.0).unwrap();
            }
            model.set_resting(i % 600 >= 300);
            let dt = if i % 7 == 3 { 0.25 } else { 0.1 };
            let instant = model.instant().unwrap();
            for j in JOINTS {
                let e = Exertion { load_ratio: instant.load_ratio(j), resting: model.inputs().resting };
                state[j] = fatigue::step(&state[j], &p.rates[j], p.recovery_mode, &e, dt);
            }
            model.step(dt, false).unwrap();
            for j in JOINTS {
                assert!(same(model.state()[j], state[j]), "step {i}, joint {j}");
            }
        }
    }

    /// A reader between an input change and the next step sees the new
    /// inputs' values, computed without being kept; the step keeps them.
    #[test]
    fn readers_see_changed_inputs_before_the_step() {
        let mut model = ArmModel::new(ArmParameters::default()).unwrap();
        let before = model.tau();
        model.set_input(Input::LoadMass, 3.5).unwrap();
        let fresh = ArmModel::new(ArmParameters::default()).and_then(|mut m| {
            m.set_inputs(ArmInputs::default().with(Input::LoadMass, 3.5))?;
            Ok(m)
        });
        let expected = fresh.unwrap().tau();
        assert_ne!(before, expected);
        assert_eq!(model.tau(), expected);
        assert!(model.computed.torques().is_none(), "a reader keeps nothing");
        model.step(0.1, false).unwrap();
        assert_eq!(model.computed.torques(), Some(&expected));
    }

    /// An input outside its range, or a state a step would overflow, is
    /// refused and changes nothing.
    #[test]
    fn overflow_is_refused() {
        let mut model = ArmModel::new(ArmParameters::default()).unwrap();
        let inputs = *model.inputs();
        assert!(matches!(model.set_input(Input::Qd2, 1e200), Err(Error::OutOfRange { .. })));
        assert_eq!(*model.inputs(), inputs);
        // 60 N·m external on a 3-sigma-weak shoulder for a day: U overflows.
        let params = ArmParameters { load_source: LoadSource::External, strength_z: [-4.0, 0.0], ..Default::default() };
        let mut model = ArmModel::new(params).unwrap();
        model.set_input(Input::ShoulderMoment, 60.0).unwrap();
        let state = model.state();
        let err = model.step(86_400.0, false).unwrap_err();
        assert!(err.to_string().contains("shoulder"), "{err}");
        assert_eq!(model.state(), state);
    }
}

#[cfg(test)]
mod overflow_tests {
    use super::*;

    /// A finite input or parameter that would overflow the dynamics is
    /// refused, never read as a zero load (max(0, NaN) = 0), and changes
    /// nothing.
    #[test]
    fn overflowing_inputs_and_parameters_are_errors() {
        let mut model = ArmModel::new(ArmParameters::default()).unwrap();
        let (inputs, state) = (*model.inputs(), model.state());
        for (input, value) in [(Input::Qd2, 1e200), (Input::LoadMass, 1e308), (Input::Thrust, 1e308)] {
            assert!(model.set_input(input, value).is_err(), "{input:?} = {value}");
        }
        assert_eq!(*model.inputs(), inputs);
        assert_eq!(model.state(), state);
        for params in [
            ArmParameters { gravity: 1e308, ..ArmParameters::default() },
            ArmParameters { tool_offset: 1e308, ..ArmParameters::default() },
        ] {
            assert!(ArmModel::new(params).is_err());
        }
        let params = ArmParameters { load_source: LoadSource::External, ..ArmParameters::default() };
        let mut model = ArmModel::new(params).unwrap();
        assert!(model.set_input(Input::ShoulderMoment, 1e160).is_err());
        assert!(model.set_input(Input::ElbowMoment, f64::NAN).is_err());
        assert_eq!(model.loading().unwrap().loads, [0.0, 0.0]);
    }
}
