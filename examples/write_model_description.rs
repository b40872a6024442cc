//! Writes the FMU's `modelDescription.xml`, generated from the variable table
//! in `src/fmu/variables.rs`, to standard output:
//! `cargo run --example write_model_description > modelDescription.xml`.
fn main() {
    print!("{}", armfatigue::fmu::variables::description().to_xml());
}
