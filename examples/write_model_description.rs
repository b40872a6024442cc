//! Writes the FMU's model descriptions, derived from the variable
//! declarations in `src/fmu/variables.rs`: FMI 2.0 to `modelDescription.xml`
//! and FMI 3.0 to `modelDescription-fmi3.xml`, in the directory given
//! (default the current one): `cargo run --example write_model_description -- DIR`.
//! Each file is written beside its destination and renamed into place, so a
//! failure leaves the old file whole.
use std::io::Write;
use std::path::{Path, PathBuf};

fn write_atomically(path: &Path, text: &str) -> std::io::Result<()> {
    let aside = path.with_extension("xml.partial");
    let written = std::fs::File::create(&aside)
        .and_then(|mut f| f.write_all(text.as_bytes()).and_then(|()| f.sync_all()))
        .and_then(|()| std::fs::rename(&aside, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&aside);
    }
    written
}

fn main() {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| ".".into()));
    let d = armfatigue::fmu::model_description();
    for (name, xml) in [("modelDescription.xml", d.to_xml()), ("modelDescription-fmi3.xml", d.to_xml_fmi3())] {
        let path = dir.join(name);
        if let Err(e) = write_atomically(&path, &xml) {
            eprintln!("write_model_description: cannot write {}: {e}", path.display());
            std::process::exit(1);
        }
    }
}
