//! The whole product in one plain value: an arm, its loads, and the fatigue
//! state of its shoulder and elbow flexors. The FMU and the C API are thin
//! shells around [`ArmModel`].
//!
//! Per step: inverse dynamics (Sec. 4.4) gives the joint torques; the flexion
//! loads Γ = max(0, −τ) of joints 1 (shoulder) and 4 (elbow) — or, with
//! [`LoadSource::External`], the flexion moments given as inputs — against the
//! strengths Γmax of Sec. 4.5 drive Eq. 1–3 exactly over the step. What
//! depends only on the inputs (torques, strengths, stress, discomfort, hand
//! position) is computed part by part when first asked for after a change of
//! what it depends on (see [`ArmModel::drivers`]): a step computes only the
//! fatigue's drivers (the two flexion loads and strengths), and the torques the
//! external load source does not need, the hand position and the discomfort
//! wait until someone reads them. The step's exponentials are kept while the
//! step size and the exertions stay the same, one set working and one resting.

use std::cell::{OnceCell, RefCell};

use serde::{Deserialize, Serialize};

mod inputs;

pub use inputs::{ArmInput, ArmInputs, PAPER_THRUST};
use crate::arm::torques;
use crate::posture::discomfort::{stress_index, Discomfort, DiscomfortParameters};
use crate::arm::dynamics::{ArmDynamics, ExternalLoads};
use crate::error::{non_negative, positive, Error, Result};
use crate::muscle::fatigue::{self, Exertion, JointState, Rates, RecoveryMode};
use crate::arm::kinematics::JointTrig;
use crate::arm::segments::BodySegments;
use crate::muscle::strength::{check_z, JointStrengths, StrengthModel};

/// Index of the shoulder and the elbow in per-joint arrays.
pub const SHOULDER: usize = 0;
/// See [`SHOULDER`].
pub const ELBOW: usize = 1;

/// Where the joint loads Γ that drive the fatigue come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum LoadSource {
    /// The built-in arm: Γ = max(0, −τ) of its inverse dynamics (Sec. 4.4),
    /// joints 1 (shoulder) and 4 (elbow).
    #[default]
    Arm,
    /// Flexion moments given as inputs ([`ArmInputs::external_torque`]), for
    /// example by a digital human model: Γ = max(0, torque). The arm's torques
    /// are still computed and reported but do not drive the fatigue.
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
        }
    }
}

/// What depends on the inputs alone.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Instant {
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

impl Instant {
    /// Γmax of joint `j` ([`SHOULDER`] or [`ELBOW`]).
    pub fn strength(&self, j: usize) -> f64 {
        if j == SHOULDER {
            self.strengths.shoulder
        } else {
            self.strengths.elbow
        }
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

/// What drives the fatigue at the current inputs: the flexion loads against
/// the strengths, and what follows from them alone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drivers {
    /// Flexion loads Γ ≥ 0 of shoulder and elbow [N·m] (see [`LoadSource`]).
    pub loads: [f64; 2],
    /// Γmax of shoulder and elbow [N·m].
    pub strengths: JointStrengths,
    /// Γ/Γmax of shoulder and elbow.
    pub load_ratios: [f64; 2],
    /// Eq. 11.
    pub stress_index: f64,
}

impl Drivers {
    fn new(loads: [f64; 2], strengths: JointStrengths) -> Drivers {
        let load_ratios = [loads[SHOULDER] / strengths.shoulder, loads[ELBOW] / strengths.elbow];
        Drivers { loads, strengths, load_ratios, stress_index: stress_index(&load_ratios) }
    }
}

/// What depends on the inputs alone, part by part: each part is computed when
/// first asked for and kept until an input it depends on changes
/// ([`ArmModel::set_input`] forgets only those).
#[derive(Debug, Clone)]
struct Parts {
    /// The joint angles' trigonometry of the last evaluation, brought up to
    /// date joint by joint (only a changed angle costs a `sin_cos`).
    trig: RefCell<JointTrig>,
    /// [`TAU`]: the arm's torques (posture, velocities, accelerations, tool,
    /// forces).
    tau: OnceCell<[f64; 5]>,
    /// [`DRIVERS`]: loads and strengths (the torques or the external torques;
    /// in posture mode, q1 and q4). Not kept when the strengths are invalid.
    drivers: OnceCell<Drivers>,
    /// [`HAND`]: the hand position (the posture).
    hand: OnceCell<[f64; 3]>,
    /// [`DISCOMFORT`]: the discomfort (q1 and q4).
    discomfort: OnceCell<Discomfort>,
}

/// The parts, as bits for [`Parts::forget`].
const TAU: u8 = 1;
/// See [`TAU`].
const DRIVERS: u8 = 2;
/// See [`TAU`].
const HAND: u8 = 4;
/// See [`TAU`].
const DISCOMFORT: u8 = 8;

impl Parts {
    fn new(q: &[f64; 5]) -> Parts {
        Parts {
            trig: RefCell::new(JointTrig::new(q)),
            tau: OnceCell::new(),
            drivers: OnceCell::new(),
            hand: OnceCell::new(),
            discomfort: OnceCell::new(),
        }
    }

    /// Forgets the parts whose bits are set in `parts`.
    #[inline(always)]
    fn forget(&mut self, parts: u8) {
        if parts & TAU != 0 {
            self.tau = OnceCell::new();
        }
        if parts & DRIVERS != 0 {
            self.drivers = OnceCell::new();
        }
        if parts & HAND != 0 {
            self.hand = OnceCell::new();
        }
        if parts & DISCOMFORT != 0 {
            self.discomfort = OnceCell::new();
        }
    }
}

/// Stores `value` in the empty `cell` and gives it back by reference.
#[inline(always)]
fn keep<T>(cell: &OnceCell<T>, value: T) -> &T {
    cell.get_or_init(|| value)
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
    parts: Parts,
    /// The exponentials of the last step working (index 0) and resting
    /// (index 1), for the next one of the same size under the same exertions
    /// (see [`StepFactors`]).
    step_cache: [Option<StepFactors>; 2],
}

impl ArmModel {
    /// Validates the parameters and starts from rested joints with the default
    /// inputs.
    pub fn new(params: ArmParameters) -> Result<Self> {
        let params = check_parameters(params)?;
        let segments = BodySegments::from_body(params.body_mass, params.body_height)?;
        let dynamics = ArmDynamics::new(segments, params.gravity)?;
        let fixed_strengths = match params.strength {
            StrengthModel::Fixed { .. } => Some(params.strength.strengths(0.0, 0.0, params.strength_z)?),
            StrengthModel::Posture(_) => None,
        };
        let inputs = ArmInputs::default();
        let model = ArmModel {
            params,
            dynamics,
            inputs,
            state: [JointState::FRESH; 2],
            fixed_strengths,
            parts: Parts::new(&inputs.q),
            step_cache: [None; 2],
        };
        model.drivers()?;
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

    /// Replaces the inputs; on error (an invalid input, or a posture outside
    /// the strength regression's domain) nothing changes.
    pub fn set_inputs(&mut self, inputs: ArmInputs) -> Result<()> {
        let inputs = inputs.checked()?;
        if inputs != self.inputs {
            let old = std::mem::replace(&mut self.inputs, inputs);
            self.parts.forget(!0);
            if let Err(e) = self.drivers() {
                self.inputs = old;
                self.parts.forget(!0);
                return Err(e);
            }
        }
        Ok(())
    }

    /// The value of one Real input.
    #[inline(always)]
    pub fn input(&self, input: ArmInput) -> f64 {
        self.inputs.field(input)
    }

    /// Sets one Real input in place: the hot path of an importer setting the
    /// inputs one value at a time. If the value changed, the parts that
    /// depend on it are dropped. The caller keeps it valid (see
    /// [`ArmInputs::checked`]; the FMU's wrapper rejects non-finite values).
    #[inline(always)]
    pub fn set_input(&mut self, input: ArmInput, value: f64) {
        let slot = self.inputs.field_mut(input);
        let changed = *slot != value;
        *slot = value;
        if changed {
            self.forget(input);
        }
    }

    /// Forgets the parts that a change of `input` makes stale (not inlined:
    /// an unchanged input forgets nothing).
    #[inline(never)]
    fn forget(&mut self, input: ArmInput) {
        let arm_loads = self.params.load_source == LoadSource::Arm;
        let stale = match input.position() {
            0..=4 => TAU | DRIVERS | HAND | DISCOMFORT,
            20.. if arm_loads => 0,
            20.. => DRIVERS,
            _ if arm_loads => TAU | DRIVERS,
            _ => TAU,
        };
        self.parts.forget(stale);
    }

    /// Sets `resting`, which changes the fatigue law, not the inputs' parts.
    #[inline]
    pub fn set_resting(&mut self, resting: bool) {
        self.inputs.resting = resting;
    }

    /// The joints' fatigue states (shoulder, elbow).
    pub fn state(&self) -> [JointState; 2] {
        self.state
    }

    /// Restores fatigue states; capacities must lie in (0, 1], U ≥ 0.
    pub fn set_state(&mut self, state: [JointState; 2]) -> Result<()> {
        for s in &state {
            if !(s.capacity > 0.0 && s.capacity <= 1.0) {
                return Err(Error::InvalidParameter {
                    name: "capacity Γcem/Γmax",
                    value: s.capacity,
                    expected: "0 < x <= 1",
                });
            }
            non_negative("fatigue index U", s.fatigue_index)?;
        }
        self.state = state;
        Ok(())
    }

    /// Torques, loads, strengths, stress, discomfort and hand position for the
    /// current inputs, all of them.
    pub fn instant(&self) -> Result<Instant> {
        let d = *self.drivers()?;
        let discomfort = *self.discomfort();
        Ok(Instant {
            tau: *self.tau(),
            loads: d.loads,
            strengths: d.strengths,
            stress_index: d.stress_index,
            discomfort: discomfort.total,
            joint_discomfort: [discomfort.shoulder, discomfort.elbow],
            hand: *self.hand(),
        })
    }

    /// The loads and strengths that drive the fatigue (computed on the first
    /// call after a change of what they depend on). An error when the posture
    /// is outside the strength regression's domain.
    #[inline(always)]
    pub fn drivers(&self) -> Result<&Drivers> {
        match self.parts.drivers.get() {
            Some(d) => Ok(d),
            None => self.evaluate_drivers(),
        }
    }

    /// [`ArmModel::drivers`] when they are not known.
    #[cold]
    #[inline(never)]
    fn evaluate_drivers(&self) -> Result<&Drivers> {
        let inputs = &self.inputs;
        // `moments` adds up every torque the loads come from: it is finite
        // iff each of them is.
        let (loads, moments) = match self.params.load_source {
            // Flexion is negative q in this chain, so the flexion moment is −τ.
            LoadSource::Arm => {
                let tau = self.tau();
                ([flexion_load(-tau[0]), flexion_load(-tau[3])], tau.iter().sum::<f64>())
            }
            LoadSource::External => {
                let m = inputs.external_torque;
                (m.map(flexion_load), m[SHOULDER] + m[ELBOW])
            }
        };
        let strengths = match self.fixed_strengths {
            Some(s) => s,
            None => self.params.strength.strengths(inputs.q[0], inputs.q[3], self.params.strength_z)?,
        };
        let drivers = Drivers::new(loads, strengths);
        // A NaN or infinite torque is an error, never a zero load (max(0, NaN)
        // is 0), and so is a load ratio that overflows: one test for both (the
        // stress index is finite iff both ratios are).
        if !(moments + drivers.stress_index).is_finite() {
            let [shoulder, elbow] = drivers.load_ratios; // copied on this path only
            return Err(self.not_finite([shoulder, elbow, drivers.stress_index]));
        }
        Ok(keep(&self.parts.drivers, drivers))
    }

    /// The error of [`ArmModel::evaluate_drivers`]: the first torque, load
    /// ratio or stress index that is not finite (the largest torque if only
    /// their sum overflowed).
    #[cold]
    #[inline(never)]
    fn not_finite(&self, ratios: [f64; 3]) -> Error {
        let (names, moments): (&[&'static str], &[f64]) = match self.params.load_source {
            LoadSource::Arm => (&["torque τ1", "torque τ2", "torque τ3", "torque τ4", "torque τ5"], self.tau()),
            LoadSource::External => {
                (&["external shoulder torque", "external elbow torque"], &self.inputs.external_torque)
            }
        };
        let named = names
            .iter()
            .zip(moments)
            .chain(["shoulder load ratio", "elbow load ratio", "stress index"].iter().zip(&ratios));
        let (name, &value) = (named.clone().find(|(_, v)| !v.is_finite()))
            .unwrap_or_else(|| named.max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).unwrap_or((&"torque", &0.0)));
        Error::InvalidParameter {
            name,
            value,
            expected: "a finite number (the inputs and parameters overflow the model)",
        }
    }

    /// The arm's actuator torques [N·m] (computed whatever the [`LoadSource`],
    /// when first asked for after a change).
    #[inline(always)]
    pub fn tau(&self) -> &[f64; 5] {
        match self.parts.tau.get() {
            Some(t) => t,
            None => self.evaluate_tau(),
        }
    }

    #[cold]
    #[inline(never)]
    fn evaluate_tau(&self) -> &[f64; 5] {
        let inputs = &self.inputs;
        let loads = ExternalLoads {
            tool_mass: inputs.load_mass,
            tool_offset: self.params.tool_offset,
            thrust: inputs.thrust,
            hand_force: inputs.hand_force.into(),
        };
        let tau = torques::joint_torques(&self.dynamics, &self.trig(), &inputs.qd, &inputs.qdd, &loads);
        keep(&self.parts.tau, tau)
    }

    /// The trigonometry of the current posture, brought up to date.
    fn trig(&self) -> std::cell::Ref<'_, JointTrig> {
        self.parts.trig.borrow_mut().update(&self.inputs.q);
        self.parts.trig.borrow()
    }

    /// The wrist position, base frame [m].
    #[inline(always)]
    pub fn hand(&self) -> &[f64; 3] {
        match self.parts.hand.get() {
            Some(h) => h,
            None => self.evaluate_hand(),
        }
    }

    #[cold]
    #[inline(never)]
    fn evaluate_hand(&self) -> &[f64; 3] {
        let h = self.dynamics.chain().hand_of(&self.trig());
        keep(&self.parts.hand, [h.x, h.y, h.z])
    }

    /// Eq. 12 of shoulder and elbow and their sum.
    #[inline(always)]
    pub fn discomfort(&self) -> &Discomfort {
        match self.parts.discomfort.get() {
            Some(d) => d,
            None => self.evaluate_discomfort(),
        }
    }

    #[cold]
    #[inline(never)]
    fn evaluate_discomfort(&self) -> &Discomfort {
        let d = self.params.discomfort.evaluate(-self.inputs.q[0], -self.inputs.q[3]);
        keep(&self.parts.discomfort, d)
    }

    /// Advances both joints by `dt` seconds (> 0), exactly. With
    /// `stop_at_exhaustion`, stops at the first instant a joint's Γcem reaches
    /// its load, if that falls inside the step.
    #[inline(always)]
    pub fn step(&mut self, dt: f64, stop_at_exhaustion: bool) -> Result<StepOutcome> {
        // The common step, inlined: a valid size (two comparisons, false for
        // 0, negative, NaN and +∞) and no stop to look for.
        if !stop_at_exhaustion && dt > 0.0 && dt <= f64::MAX {
            let ratios = self.drivers()?.load_ratios;
            let resting = self.inputs.resting;
            self.advance(ratios, resting, dt);
            return Ok(StepOutcome::Completed);
        }
        self.step_in_full(dt, stop_at_exhaustion)
    }

    /// [`ArmModel::step`], all cases.
    #[inline(never)]
    fn step_in_full(&mut self, dt: f64, stop_at_exhaustion: bool) -> Result<StepOutcome> {
        if !(dt > 0.0 && dt <= f64::MAX) {
            return Err(Error::InvalidParameter { name: "step size", value: dt, expected: "a finite number > 0" });
        }
        let ratios = self.drivers()?.load_ratios;
        let resting = self.inputs.resting;
        let exertions = ratios.map(|load_ratio| Exertion { load_ratio, resting });
        let mut outcome = StepOutcome::Completed;
        let mut h = dt;
        if stop_at_exhaustion {
            let (rates, mode) = (self.params.rates, self.params.recovery_mode);
            for j in [SHOULDER, ELBOW] {
                // A step that starts exhausted (t = 0) or ends exactly at
                // exhaustion (t = h) stops too.
                if let Some(t) = fatigue::time_to_exhaustion(&self.state[j], &rates[j], mode, &exertions[j]) {
                    if t <= h {
                        h = t;
                        outcome = StepOutcome::Exhausted { elapsed: t, joint: j };
                    }
                }
            }
        }
        if h > 0.0 {
            self.advance(ratios, resting, h);
            if let StepOutcome::Exhausted { joint, .. } = outcome {
                // Land exactly on the load, free of rounding in the exponential.
                self.state[joint].capacity = exertions[joint].load_ratio;
            }
        }
        Ok(outcome)
    }

    /// Both joints by `h` under `exertions`: [`fatigue::step`] bit for bit,
    /// with the step's exponentials reused while `h` and the effective load
    /// ratios stay the same (an importer's fixed communication step at a
    /// constant posture evaluates none, and while resting none either: the
    /// rest law does not depend on the load).
    #[inline(always)]
    fn advance(&mut self, ratios: [f64; 2], resting: bool, h: f64) {
        let slot = &mut self.step_cache[resting as usize];
        // Resting, the effective ratios are 0 whatever the load; working,
        // they are the load ratios.
        let factors = match slot {
            Some(c) if c.dt == h && (resting || c.ratios == ratios) => c,
            _ => slot.insert(StepFactors::new(&self.params.rates, self.params.recovery_mode, ratios, resting, h)),
        };
        for j in [SHOULDER, ELBOW] {
            self.state[j] = factors.joints[j].apply(&self.state[j]);
        }
    }

    /// All outputs of one joint.
    pub fn joint_outputs(&self, j: usize) -> Result<JointOutputs> {
        self.joint(j).map(|o| o.outputs())
    }

    /// One joint's outputs one at a time, each computing only what it needs
    /// (an importer's `fmi2GetReal` asks for a few of them).
    #[inline(always)]
    pub fn joint(&self, j: usize) -> Result<JointView<'_>> {
        Ok(JointView { model: self, drivers: self.drivers()?, j })
    }

    /// [`ArmModel::joint`] if the drivers are known already (`None`: ask
    /// `joint`, which computes them).
    #[inline(always)]
    pub fn joint_if_known(&self, j: usize) -> Option<JointView<'_>> {
        self.parts.drivers.get().map(|drivers| JointView { model: self, drivers, j })
    }

    /// [`ArmModel::tau`] if known already.
    #[inline(always)]
    pub fn tau_if_known(&self) -> Option<&[f64; 5]> {
        self.parts.tau.get()
    }

    /// [`ArmModel::drivers`] if they are known already.
    #[inline(always)]
    pub fn drivers_if_known(&self) -> Option<&Drivers> {
        self.parts.drivers.get()
    }
}

/// The outputs of joint `j` of an [`ArmModel`], computed on demand; see
/// [`JointOutputs`] for their meaning.
#[derive(Debug, Clone, Copy)]
pub struct JointView<'a> {
    model: &'a ArmModel,
    drivers: &'a Drivers,
    j: usize,
}

impl JointView<'_> {
    #[inline(always)]
    fn state(&self) -> JointState {
        self.model.state[self.j]
    }
    #[inline(always)]
    fn exertion(&self) -> Exertion {
        Exertion { load_ratio: self.load_ratio(), resting: self.model.inputs.resting }
    }
    #[inline(always)]
    pub fn load(&self) -> f64 {
        self.drivers.loads[self.j]
    }
    #[inline(always)]
    pub fn strength_max(&self) -> f64 {
        if self.j == SHOULDER {
            self.drivers.strengths.shoulder
        } else {
            self.drivers.strengths.elbow
        }
    }
    #[inline(always)]
    pub fn strength(&self) -> f64 {
        self.state().capacity * self.strength_max()
    }
    #[inline(always)]
    pub fn fatigue_index(&self) -> f64 {
        self.state().fatigue_index
    }
    #[inline(always)]
    pub fn fatigue_level(&self) -> f64 {
        self.state().fatigue_level()
    }
    #[inline(always)]
    pub fn load_ratio(&self) -> f64 {
        self.drivers.load_ratios[self.j]
    }
    pub fn endurance(&self) -> f64 {
        // No exhaustion while resting or unloaded: the cap.
        let p = &self.model.params;
        fatigue::time_to_exhaustion(&self.state(), &p.rates[self.j], p.recovery_mode, &self.exertion())
            .map_or(p.endurance_cap, |t| t.min(p.endurance_cap))
    }
    #[inline]
    pub fn exhausted(&self) -> bool {
        let (s, f) = (self.state(), self.load_ratio());
        s.capacity <= f && f > 0.0 && !self.model.inputs.resting
    }
    #[inline]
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
    #[inline]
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

/// The step maps of both joints, kept while the step size and the effective
/// load ratios ([`Exertion::effective_ratio`], 0 while resting) stay the same:
/// with `resting`, they are all a [`fatigue::StepMap`] depends on (the rates
/// and recovery mode are fixed for the model's life).
#[derive(Debug, Clone, Copy)]
struct StepFactors {
    dt: f64,
    ratios: [f64; 2],
    joints: [fatigue::StepMap; 2],
}

impl StepFactors {
    #[cold]
    #[inline(never)]
    fn new(rates: &[Rates; 2], mode: RecoveryMode, ratios: [f64; 2], resting: bool, dt: f64) -> Self {
        let exertions = ratios.map(|load_ratio| Exertion { load_ratio, resting });
        StepFactors {
            dt,
            ratios: exertions.map(|e| e.effective_ratio()),
            joints: [
                fatigue::StepMap::new(&rates[SHOULDER], mode, &exertions[SHOULDER], dt),
                fatigue::StepMap::new(&rates[ELBOW], mode, &exertions[ELBOW], dt),
            ],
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
    for j in [SHOULDER, ELBOW] {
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
mod step_factor_tests {
    use super::*;

    fn same(a: JointState, b: JointState) -> bool {
        a.capacity.to_bits() == b.capacity.to_bits() && a.fatigue_index.to_bits() == b.fatigue_index.to_bits()
    }

    /// `ArmModel::step` over a 30 s / 30 s cycle with an input change in the
    /// middle equals stepping `fatigue::step` by hand.
    #[test]
    fn model_steps_match_fatigue_step() {
        let mut model = ArmModel::new(ArmParameters::default()).unwrap();
        model.set_inputs(ArmInputs { load_mass: 3.5, ..ArmInputs::default() }).unwrap();
        let p = *model.parameters();
        let mut state = [JointState::FRESH; 2];
        for i in 0..3000u32 {
            if i == 1500 {
                model.set_input(ArmInput::LOAD_MASS, 1.0);
            }
            model.set_resting(i % 600 >= 300);
            let dt = if i % 7 == 3 { 0.25 } else { 0.1 };
            let instant = model.instant().unwrap();
            for j in [SHOULDER, ELBOW] {
                let e = Exertion { load_ratio: instant.load_ratio(j), resting: model.inputs().resting };
                state[j] = fatigue::step(&state[j], &p.rates[j], p.recovery_mode, &e, dt);
            }
            model.step(dt, false).unwrap();
            for j in [SHOULDER, ELBOW] {
                assert!(same(model.state()[j], state[j]), "step {i}, joint {j}");
            }
        }
    }
}

#[cfg(test)]
mod overflow_tests {
    use super::*;

    fn message(e: Error) -> String {
        e.to_string()
    }

    /// A finite input or parameter that overflows the dynamics is refused with
    /// the quantity named, never read as a zero load (max(0, NaN) = 0), and
    /// changes nothing.
    #[test]
    fn non_finite_torques_and_ratios_are_errors() {
        let mut model = ArmModel::new(ArmParameters::default()).unwrap();
        let before = *model.inputs();
        let mut qd = before.qd;
        qd[1] = 1e200; // ω² overflows: every torque is NaN
        let e = model.set_inputs(ArmInputs { qd, ..before }).unwrap_err();
        assert!(message(e).starts_with("invalid torque τ1 = NaN: expected a finite number"));
        assert_eq!(*model.inputs(), before);
        assert_eq!(
            model.drivers().unwrap().loads,
            ArmModel::new(ArmParameters::default()).unwrap().drivers().unwrap().loads
        );

        // The same through the importer's path: one input set in place, then a step.
        model.set_input(ArmInput::LOAD_MASS, 1e308);
        let e = model.step(600.0, false).unwrap_err();
        assert!(message(e).contains("torque τ"));
        assert_eq!(model.state(), [JointState::FRESH; 2]);

        for params in [
            ArmParameters { gravity: 1e308, ..ArmParameters::default() },
            ArmParameters { tool_offset: 1e308, ..ArmParameters::default() },
        ] {
            assert!(message(ArmModel::new(params).unwrap_err()).contains("torque τ"));
        }

        // External moments: a load that overflows its strength (ratio² = inf).
        let params = ArmParameters { load_source: LoadSource::External, ..ArmParameters::default() };
        let mut model = ArmModel::new(params).unwrap();
        let e = model.set_inputs(ArmInputs { external_torque: [1e160, 0.0], ..ArmInputs::default() }).unwrap_err();
        assert!(message(e).starts_with("invalid stress index = inf"));
        assert_eq!(model.drivers().unwrap().loads, [0.0, 0.0]);
        model.set_input(ArmInput::external_torque(ELBOW as u8), f64::NAN);
        assert!(message(model.step(1.0, false).unwrap_err()).starts_with("invalid external elbow torque = NaN"));
    }
}
