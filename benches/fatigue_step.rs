//! `cargo bench --bench fatigue_step`: the exact fatigue/recovery step of one
//! joint (`armfatigue::muscle::fatigue::step`, Eq. 1–3 solved exactly over the step),
//! and `ArmModel::step` (both joints, cached inverse dynamics) for 0.1 s.

#[path = "../bench/harness.rs"]
mod harness;

use std::hint::black_box;

use armfatigue::arm_model::{ArmInputs, ArmModel, ArmParameters, Input};
use armfatigue::muscle::fatigue::{self, Exertion, JointState, Rates, RecoveryMode};
use harness::bench;

fn main() {
    let rates = Rates::paper();
    // A joint part-way through a 30 s work phase, at the shoulder's load ratio of the drilling case.
    let state = JointState { capacity: 0.93, fatigue_index: 12.0 };
    let work = Exertion { load_ratio: 0.35, resting: false };
    let rest = Exertion { load_ratio: 0.35, resting: true };

    for (name, mode, exertion) in [
        ("fatigue::step work (paper mode)", RecoveryMode::Paper, work),
        ("fatigue::step rest (paper mode)", RecoveryMode::Paper, rest),
        ("fatigue::step work (simultaneous mode)", RecoveryMode::Simultaneous, work),
    ] {
        bench(name, || {
            black_box(fatigue::step(
                black_box(&state),
                black_box(&rates),
                black_box(mode),
                black_box(&exertion),
                black_box(0.1),
            ));
        });
    }

    // Both joints through the model, 30 s work / 30 s rest in 0.1 s steps; the
    // inputs do not change, so the inverse dynamics stay cached.
    let mut model = ArmModel::new(ArmParameters::default()).unwrap();
    model.set_inputs(ArmInputs::default().with(Input::LoadMass, 3.5)).unwrap();
    let mut i: u64 = 0;
    bench("ArmModel::step 0.1 s, both joints, 30/30 cycle", || {
        let resting = i % 600 >= 300;
        i += 1;
        model.set_resting(resting);
        black_box(model.step(black_box(0.1), false).unwrap());
    });
    black_box(model.state());
}
