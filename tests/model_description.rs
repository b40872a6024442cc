//! The committed `modelDescription.xml` is the one generated from the variable
//! table, and the table is valid FMI 2.0.

#[test]
fn committed_model_description_is_current() {
    let generated = armfatigue::fmu::model_description().to_xml();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "modelDescription.xml is stale: run `make model-description` (cargo run --release --example write_model_description -- modelDescription.xml)"
    );
}

#[test]
fn description_is_valid() {
    let d = armfatigue::fmu::model_description();
    d.validate().expect("valid model description");
    // The four continuous states have der() variables.
    assert_eq!(d.derivatives().len(), 4);
}
