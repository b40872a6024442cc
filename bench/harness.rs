//! A small timing harness shared by the `cargo bench` targets in `benches/`
//! (included with `#[path = "../bench/harness.rs"] mod harness;`; no
//! dependencies). Each benchmark is timed as `SAMPLES` samples of `iters`
//! calls each (after a warm-up), with `std::time::Instant`; the report is the
//! median time per call with the interquartile range and min–max of the
//! samples, which is robust on a shared, noisy machine.
//!
//! `BENCH_SAMPLES` and `BENCH_TARGET_MS` (time per sample, default 20 ms)
//! in the environment override the defaults; a positional argument filters
//! benchmarks by substring (as `cargo bench -- NAME`).

#![allow(dead_code)]

use std::time::{Duration, Instant};

/// Summary of one benchmark, in nanoseconds per call.
#[derive(Debug, Clone, Copy)]
pub struct Summary {
    pub median: f64,
    pub q1: f64,
    pub q3: f64,
    pub min: f64,
    pub max: f64,
    pub samples: usize,
    pub iters: u64,
}

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// The benchmark-name filter: the first argument that is not a flag
/// (cargo passes `--bench`).
fn filter() -> Option<String> {
    std::env::args().skip(1).find(|a| !a.starts_with('-'))
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
}

/// Times `f` (one call = one iteration) and prints a line; `None` when the
/// filter excludes it.
pub fn bench<F: FnMut()>(name: &str, mut f: F) -> Option<Summary> {
    if let Some(pattern) = filter() {
        if !name.contains(&pattern) {
            return None;
        }
    }
    let samples: usize = env_or("BENCH_SAMPLES", 51);
    let target = Duration::from_secs_f64(env_or("BENCH_TARGET_MS", 20.0) / 1e3);

    // Warm-up and calibration: double the count until one batch takes ≥ 1/4 of the target.
    let mut iters: u64 = 1;
    loop {
        let t = Instant::now();
        for _ in 0..iters {
            f();
        }
        let e = t.elapsed();
        if e * 4 >= target || iters >= 1 << 40 {
            let per = e.as_secs_f64() / iters as f64;
            iters = ((target.as_secs_f64() / per.max(1e-12)) as u64).max(1);
            break;
        }
        iters *= 2;
    }

    let mut per_call: Vec<f64> = (0..samples)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..iters {
                f();
            }
            t.elapsed().as_secs_f64() * 1e9 / iters as f64
        })
        .collect();
    per_call.sort_by(|a, b| a.total_cmp(b));
    let s = Summary {
        median: quantile(&per_call, 0.5),
        q1: quantile(&per_call, 0.25),
        q3: quantile(&per_call, 0.75),
        min: per_call[0],
        max: per_call[per_call.len() - 1],
        samples,
        iters,
    };
    println!(
        "{name:<48} median {:>9.1} ns   IQR [{:.1}, {:.1}]   min {:.1}  max {:.1}   ({} samples x {} iters)",
        s.median, s.q1, s.q3, s.min, s.max, s.samples, s.iters
    );
    Some(s)
}

// ---------- reading modelDescription.xml (no XML dependency) ----------

/// The crate's committed `modelDescription.xml`.
/// The 10 outputs an importer step reads in the benchmarks and tests of the
/// step (`bench/drive.c` reads the same, by value reference).
pub const IMPORTER_OUTPUTS: [&str; 10] = [
    "tau1",
    "tau4",
    "shoulder.strength",
    "elbow.strength",
    "shoulder.U",
    "elbow.U",
    "shoulder.fatigue_level",
    "elbow.fatigue_level",
    "shoulder.endurance",
    "stress_index",
];

pub fn model_description() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml");
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Value of attribute `attr` in the text `element` (the part of a tag after its name).
fn attribute<'a>(element: &'a str, attr: &str) -> Option<&'a str> {
    let key = format!(" {attr}=\"");
    let start = element.find(&key)? + key.len();
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

/// The model's GUID.
pub fn guid(xml: &str) -> String {
    let start = xml.find("<fmiModelDescription").expect("no <fmiModelDescription>");
    let tag = &xml[start..start + xml[start..].find('>').expect("unterminated tag")];
    attribute(tag, "guid").expect("no guid").to_string()
}

/// Value reference and type element (`Real`, `Boolean`, …) of the variable `name`.
pub fn variable(xml: &str, name: &str) -> (u32, String) {
    let key = format!("<ScalarVariable name=\"{name}\"");
    let start = xml.find(&key).unwrap_or_else(|| panic!("no variable {name}"));
    let rest = &xml[start..];
    let element = &rest[..rest.find("</ScalarVariable>").expect("unterminated ScalarVariable")];
    let vr = attribute(element, "valueReference").expect("no valueReference").parse().expect("bad valueReference");
    let child = &element[element.find('>').expect("tag") + 1..];
    let child = &child[child.find('<').expect("no type element") + 1..];
    let ty: String = child.chars().take_while(|c| c.is_ascii_alphabetic()).collect();
    (vr, ty)
}

/// Value reference of a Real variable (panics if it is not Real).
pub fn real_vr(xml: &str, name: &str) -> u32 {
    let (vr, ty) = variable(xml, name);
    assert_eq!(ty, "Real", "{name} is {ty}, not Real");
    vr
}

/// Value reference of a Boolean variable (panics if it is not Boolean).
pub fn boolean_vr(xml: &str, name: &str) -> u32 {
    let (vr, ty) = variable(xml, name);
    assert_eq!(ty, "Boolean", "{name} is {ty}, not Boolean");
    vr
}
