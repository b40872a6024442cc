//! The `decay` example FMU: `cargo build -p fmi2 --example decay` gives the
//! shared library `libdecay.so` (model identifier `decay`); `cargo run -p fmi2
//! --example decay_xml` prints its `modelDescription.xml`.

pub mod model;

fmi2::export_fmi2!(model::Decay);
