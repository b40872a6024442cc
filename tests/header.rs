//! `include/arm_fatigue.h` is generated from `src/capi/` by cbindgen with the
//! repository's `cbindgen.toml`; this test fails when the committed header is
//! out of date. Refresh it with `UPDATE_HEADER=1 cargo test --test header`.
//!
//! Only the C API module is parsed (`with_src`), so the FMI functions exported
//! by the same library never appear in this header.

use std::path::Path;

#[test]
fn header_matches_the_c_api() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("read cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(root.join("src/capi/mod.rs"))
        .generate()
        .expect("cbindgen could not generate the header");
    let mut generated = Vec::new();
    bindings.write(&mut generated);

    let path = root.join("include/arm_fatigue.h");
    if std::env::var_os("UPDATE_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("write include/arm_fatigue.h");
        eprintln!("wrote {}", path.display());
        return;
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    if committed != generated {
        let (old, new) = (String::from_utf8_lossy(&committed), String::from_utf8_lossy(&generated));
        let line = old
            .lines()
            .zip(new.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(old.lines().count().min(new.lines().count()));
        panic!(
            "include/arm_fatigue.h is out of date with src/capi/ (first difference at line {}).\n\
             Refresh it with: UPDATE_HEADER=1 cargo test --test header",
            line + 1
        );
    }
}
