//! Writes the FMU's `modelDescription.xml`, derived from the variable
//! declarations in `src/fmu/variables.rs`, to the file given (default
//! `modelDescription.xml`): `cargo run --example write_model_description -- FILE`.
//! The file is written beside its destination and renamed into place, so a
//! failure leaves the old file whole.
use std::io::Write;
use std::path::PathBuf;

fn main() {
    let path = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "modelDescription.xml".into()));
    let xml = armfatigue::fmu::model_description().to_xml();
    let aside = path.with_extension("xml.partial");
    let written = std::fs::File::create(&aside)
        .and_then(|mut f| f.write_all(xml.as_bytes()).and_then(|()| f.sync_all()))
        .and_then(|()| std::fs::rename(&aside, &path));
    if let Err(e) = written {
        let _ = std::fs::remove_file(&aside);
        eprintln!("write_model_description: cannot write {}: {e}", path.display());
        std::process::exit(1);
    }
}
