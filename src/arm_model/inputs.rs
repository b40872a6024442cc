//! What the arm does now: the inputs of [`ArmModel`](crate::arm_model::ArmModel)
//! (posture, its velocities and accelerations, the tool, the thrust, a hand
//! force, the external joint moments, resting), held constant over a step, and
//! [`ArmInput`], one Real input addressed by its position among them.

use serde::{Deserialize, Serialize};

use crate::error::{finite, non_negative, Result};

/// The paper's thrust for one arm: 5 kg × 9.81 m/s² / 2, the value that
/// reproduces Table 5's torques (docs/sources.md).
pub const PAPER_THRUST: f64 = 24.525;
/// What the arm does now; held constant over a step. `repr(C)`: the Real
/// inputs are consecutive (see [`ArmInput`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[repr(C)]
pub struct ArmInputs {
    /// Joint variables [rad] (modified DH; 0 = arm hanging, flexion negative).
    pub q: [f64; 5],
    /// Joint velocities [rad/s].
    pub qd: [f64; 5],
    /// Joint accelerations [rad/s²].
    pub qdd: [f64; 5],
    /// Tool mass held in the hand [kg].
    pub load_mass: f64,
    /// Thrust along the forearm axis, pushing the hand toward the elbow [N].
    pub thrust: f64,
    /// Extra force on the hand, base frame (x forward, z up) [N].
    pub hand_force: [f64; 3],
    /// Flexion moments of shoulder and elbow from outside [N·m], positive =
    /// flexion (as OpenSim's inverse dynamics reports them), indexed by
    /// [`SHOULDER`](crate::arm_model::SHOULDER) and [`ELBOW`](crate::arm_model::ELBOW);
    /// the loads with [`LoadSource::External`](crate::arm_model::LoadSource::External),
    /// ignored otherwise.
    pub external_torque: [f64; 2],
    /// The arm rests: no fatigue, recovery by Eq. 3.
    pub resting: bool,
}

impl Default for ArmInputs {
    /// The paper's drilling case (Table 5): Δq1 = −30°, Δq4 = −90°, 2.5 kg,
    /// 24.525 N thrust, static.
    fn default() -> Self {
        ArmInputs {
            q: [(-30f64).to_radians(), 0.0, 0.0, (-90f64).to_radians(), 0.0],
            qd: [0.0; 5],
            qdd: [0.0; 5],
            load_mass: 2.5,
            thrust: PAPER_THRUST,
            hand_force: [0.0; 3],
            external_torque: [0.0; 2],
            resting: false,
        }
    }
}

impl ArmInputs {
    /// Every value finite; load mass ≥ 0.
    pub fn checked(self) -> Result<Self> {
        for v in self.q.iter().chain(&self.qd).chain(&self.qdd).chain(&self.hand_force) {
            finite("joint or force input", *v)?;
        }
        for v in self.external_torque {
            finite("external joint torque", v)?;
        }
        non_negative("load mass", self.load_mass)?;
        finite("thrust", self.thrust)?;
        Ok(self)
    }
}

/// One Real input of the arm, to set or read alone ([`ArmModel::set_input`](crate::arm_model::ArmModel::set_input)):
/// its position among the Real fields of [`ArmInputs`] (`q`, `qd`, `qdd`,
/// `load_mass`, `thrust`, `hand_force`, `external_torque`, in that order,
/// contiguous in the `repr(C)` struct), so that finding it is one address
/// computation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ArmInput(Position);

/// A position `0..N_REAL_INPUTS`, as an enum so that the compiler knows its
/// range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
#[rustfmt::skip]
enum Position {
    P0, P1, P2, P3, P4, P5, P6, P7, P8, P9, P10,
    P11, P12, P13, P14, P15, P16, P17, P18, P19, P20, P21,
}

impl Position {
    const ALL: [Position; N_REAL_INPUTS] = {
        use Position::*;
        [P0, P1, P2, P3, P4, P5, P6, P7, P8, P9, P10, P11, P12, P13, P14, P15, P16, P17, P18, P19, P20, P21]
    };
}

impl ArmInput {
    /// `load_mass`.
    pub const LOAD_MASS: ArmInput = ArmInput(Position::P15);
    /// `thrust`.
    pub const THRUST: ArmInput = ArmInput(Position::P16);

    /// The input at `offset + k` for `k < n`.
    const fn at(offset: u8, k: u8, n: u8) -> ArmInput {
        assert!(k < n, "input index out of range");
        ArmInput(Position::ALL[(offset + k) as usize])
    }
    /// `q[k]` (k < 5).
    pub const fn q(k: u8) -> ArmInput {
        ArmInput::at(0, k, 5)
    }
    /// `qd[k]` (k < 5).
    pub const fn qd(k: u8) -> ArmInput {
        ArmInput::at(5, k, 5)
    }
    /// `qdd[k]` (k < 5).
    pub const fn qdd(k: u8) -> ArmInput {
        ArmInput::at(10, k, 5)
    }
    /// `hand_force[k]` (k < 3).
    pub const fn hand_force(k: u8) -> ArmInput {
        ArmInput::at(17, k, 3)
    }
    /// `external_torque[j]` ([`SHOULDER`](crate::arm_model::SHOULDER) or [`ELBOW`](crate::arm_model::ELBOW)).
    pub const fn external_torque(j: u8) -> ArmInput {
        ArmInput::at(20, j, 2)
    }

    /// The position, `0..N_REAL_INPUTS`.
    #[inline(always)]
    pub(crate) fn position(self) -> usize {
        self.0 as usize
    }
}

/// How many Real inputs [`ArmInputs`] has.
const N_REAL_INPUTS: usize = 22;

// The layout `ArmInputs::field` relies on: the Real inputs first, as
// consecutive `f64`s without padding.
const _: () = {
    use std::mem::offset_of;
    assert!(offset_of!(ArmInputs, q) == 0);
    assert!(offset_of!(ArmInputs, qd) == 5 * 8);
    assert!(offset_of!(ArmInputs, qdd) == 10 * 8);
    assert!(offset_of!(ArmInputs, load_mass) == 15 * 8);
    assert!(offset_of!(ArmInputs, thrust) == 16 * 8);
    assert!(offset_of!(ArmInputs, hand_force) == 17 * 8);
    assert!(offset_of!(ArmInputs, external_torque) == 20 * 8);
    assert!(offset_of!(ArmInputs, resting) == N_REAL_INPUTS * 8);
};

impl ArmInputs {
    /// The value of `input`: the `f64` at its position (one address
    /// computation instead of a match over the fields).
    #[inline(always)]
    pub(crate) fn field(&self, input: ArmInput) -> f64 {
        let k = input.position().min(N_REAL_INPUTS - 1);
        // SAFETY: `ArmInputs` is `repr(C)` and begins with N_REAL_INPUTS
        // `f64`s without padding (asserted above), so for k < N_REAL_INPUTS
        // the k-th `f64` from its start lies inside one of its fields, and
        // the pointer comes from `&self`, which covers them all.
        unsafe { *(self as *const ArmInputs).cast::<f64>().add(k) }
    }

    /// [`ArmInputs::field`], to write.
    #[inline(always)]
    pub(crate) fn field_mut(&mut self, input: ArmInput) -> &mut f64 {
        let k = input.position().min(N_REAL_INPUTS - 1);
        // SAFETY: as in `field`, from `&mut self`.
        unsafe { &mut *(self as *mut ArmInputs).cast::<f64>().add(k) }
    }
}
