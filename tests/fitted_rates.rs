//! The fatigue rates k fitted to Frey-Law & Avin 2010's power models
//! (Ergonomics 53(1), ET = b0·f^b1 in seconds), the numbers README and
//! docs/model.md print: computed here from b0 and b1 typed again, by the
//! closed-form least squares in ln ET, and compared with the product's
//! `RateFit` on its data file, on the three grids docs/model.md tabulates.

use armfatigue::evidence::endurance_models::EnduranceModels;
use armfatigue::evidence::rate_fit::{FitRange, RateFit};

/// (id in the data file, b0 [s], b1, the printed k [1/min] on 0.20–0.80,
/// on 0.01–0.99 (the power models state no bounds), on 0.15–0.80).
const FREY_LAW: [(&str, f64, f64, [f64; 3]); 3] = [
    ("frey_law_2010_shoulder", 14.86, -1.83, [1.419, 1.025, 1.434]),
    ("frey_law_2010_elbow", 17.98, -2.21, [0.877, 0.584, 0.861]),
    ("frey_law_2010_general", 21.92, -1.98, [0.858, 0.600, 0.857]),
];

/// k [1/min] from ln k = mean over the loads of ln(−ln f / f) − ln(b0 f^b1).
fn closed_form(b0: f64, b1: f64, from: u32, to: u32) -> f64 {
    let loads: Vec<f64> = (from..=to).map(|i| i as f64 / 100.0).collect();
    let s: f64 = loads.iter().map(|&f| (-f.ln() / f).ln() - (b0 * f.powf(b1)).ln()).sum();
    60.0 * (s / loads.len() as f64).exp()
}

#[test]
fn the_fitted_rates_are_the_printed_ones_on_each_grid() {
    let models = EnduranceModels::builtin().unwrap();
    let grids = [(20, 80, FitRange::MA_2011), (1, 99, FitRange::VALIDITY), (15, 80, FitRange::FROM_15)];
    for (id, b0, b1, printed) in FREY_LAW {
        for ((from, to, range), printed) in grids.iter().zip(printed) {
            let k = closed_form(b0, b1, *from, *to);
            assert!((k - printed).abs() < 5e-4, "{id} on {from}-{to} %: {k} /min, printed {printed}");
            let fit = RateFit::of(models.model(id).unwrap(), range).unwrap();
            assert!((fit.per_minute() / k - 1.0).abs() < 1e-9, "{id}: product {} vs {k}", fit.per_minute());
        }
    }
}
