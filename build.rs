//! Build script: turns each model's variable table
//! (`src/fmi2/models/*_variables.rs`) into `<Model>.xml` and `<Model>.guid`
//! in OUT_DIR, and restricts the cdylib's exports to the `fmi2*` functions.
//!
//! The table, the parameter table and the presets are compiled here from the
//! same files the library uses, so there is one source of truth.

// The included files also serve the library: not all they define is used here.
#![allow(dead_code, unused_imports)]

#[path = "src/fmi2/models/compressor_variables.rs"]
mod fmi2_compressor_variables;
#[path = "src/fmi2/models/coupled_variables.rs"]
mod fmi2_coupled_variables;
#[path = "src/fmi2/description.rs"]
mod fmi2_description;
#[path = "src/fmi2/models/drive_variables.rs"]
mod fmi2_drive_variables;
#[path = "src/fmi2/fingerprint.rs"]
mod fmi2_fingerprint;
#[path = "src/fmi2/models/rows.rs"]
mod fmi2_rows;
#[path = "src/fmi2/models/shell_variables.rs"]
mod fmi2_shell_variables;
#[path = "src/fmi2/models/sources.rs"]
mod fmi2_sources;
#[path = "src/fmi2/table.rs"]
mod fmi2_table;

mod fmi2 {
    pub(crate) use crate::fmi2_description as description;
    pub(crate) use crate::fmi2_fingerprint as fingerprint;
    pub(crate) use crate::fmi2_table as table;
    pub(crate) mod models {
        pub(crate) use crate::fmi2_rows as rows;
        pub(crate) use crate::fmi2_sources as sources;
    }
}

use std::path::PathBuf;

fn main() {
    for path in [
        "src/fmi2/description.rs",
        "src/fmi2/fingerprint.rs",
        "src/fmi2/table.rs",
        "src/fmi2/models/compressor_variables.rs",
        "src/fmi2/models/coupled_variables.rs",
        "src/fmi2/models/drive_variables.rs",
        "src/fmi2/models/rows.rs",
        "src/fmi2/models/shell_variables.rs",
        "src/fmi2/models/sources.rs",
    ] {
        println!("cargo:rerun-if-changed={path}");
    }
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    // One description per model; `src/fmi2/models/mod.rs` includes them.
    let written = [
        fmi2_compressor_variables::interface(),
        fmi2_shell_variables::interface(),
        fmi2_coupled_variables::interface(),
        fmi2_drive_variables::interface(),
    ]
    .map(|interface| {
        let (xml, guid) = fmi2::description::model_description(&interface)
            .expect("model description is writable");
        (interface.identifier, xml, guid)
    });
    for (identifier, xml, guid) in written {
        std::fs::write(out.join(format!("{identifier}.xml")), xml).expect("OUT_DIR is writable");
        std::fs::write(out.join(format!("{identifier}.guid")), guid).expect("OUT_DIR is writable");
    }

    // Export only the FMI functions, and stay mapped after dlclose so that
    // thread-local destructors registered by the library never dangle.
    let script = out.join("exports.map");
    std::fs::write(
        &script,
        "{\n  global: fmi2*;\n  local: callback_log; *;\n};\n",
    )
    .expect("OUT_DIR is writable");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!(
            "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
            script.display()
        );
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
}
