//! Packaging an FMU of one of the library's models: the FMU library cargo
//! built (the same file for every model, named after the model's
//! identifier), the model's generated description and documentation, zipped
//! deterministically (fixed order and timestamps: the same inputs give the
//! same bytes).

pub mod cross_check;
mod docs;
pub mod ssp;

use std::io::Write;
use std::path::{Path, PathBuf};

pub use compressor_suspension::export::Version;
use compressor_suspension::export::{self as models, Entry};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::MasterError;

/// File name of the FMU library cargo builds.
pub use compressor_suspension::export::LIBRARY_FILE;

/// The FMU library cargo put next to the running program (or one folder up,
/// for test, bench and example programs under `deps/` and `examples/`).
pub fn default_library() -> Result<PathBuf, MasterError> {
    let exe = std::env::current_exe()
        .map_err(|e| MasterError::Experiment(format!("cannot locate this program: {e}")))?;
    let mut dir = exe.parent();
    while let Some(d) = dir {
        let candidate = d.join(LIBRARY_FILE);
        if candidate.is_file() {
            return Ok(candidate);
        }
        if d.file_name()
            .is_some_and(|n| n != "deps" && n != "examples")
        {
            return Ok(candidate);
        }
        dir = d.parent();
    }
    Err(MasterError::Experiment(
        "cannot locate this program's directory".to_string(),
    ))
}

/// The model every packaging call without a model name builds.
pub const DEFAULT_MODEL: &str = "CompressorSuspension";

/// The registry entry of the model named `identifier`.
pub fn model(identifier: &str) -> Result<&'static Entry, MasterError> {
    models::by_identifier(identifier).map_err(MasterError::Experiment)
}

/// The CompressorSuspension FMU archive around the library `binary`.
pub fn archive(binary: &[u8]) -> Result<Vec<u8>, MasterError> {
    archive_model(model(DEFAULT_MODEL)?, binary)
}

/// The FMI 2.0 FMU archive of `model` around the library `binary`.
pub fn archive_model(model: &Entry, binary: &[u8]) -> Result<Vec<u8>, MasterError> {
    archive_version(model, binary, Version::Fmi2)
}

/// The FMU archive of `model` for `version` around the library `binary`.
/// FMI 3.0's holds the 3.0 description, the binary under its platform
/// tuple (`binaries/x86_64-linux/`) and the terminals
/// (`terminalsAndIcons/terminalsAndIcons.xml`).
pub fn archive_version(
    model: &Entry,
    binary: &[u8],
    version: Version,
) -> Result<Vec<u8>, MasterError> {
    let html = docs::index_html(model, version)?;
    match version {
        Version::Fmi2 => archive_parts(model.identifier, model.description, binary, Some(&html)),
        Version::Fmi3 => {
            let binary_name = format!("binaries/{PLATFORM_TUPLE}/{}.so", model.identifier);
            zip_entries(&[
                ("modelDescription.xml", model.fmi3_description.as_bytes()),
                (&binary_name, binary),
                (
                    "terminalsAndIcons/terminalsAndIcons.xml",
                    model.terminals.as_bytes(),
                ),
                ("documentation/index.html", html.as_bytes()),
            ])
        }
    }
}

/// FMI 3.0's name of this platform's binaries folder.
pub const PLATFORM_TUPLE: &str = if cfg!(target_arch = "aarch64") {
    "aarch64-linux"
} else {
    "x86_64-linux"
};

/// An FMI 2.0 archive of the given parts: `description` as
/// `modelDescription.xml`, `binary` as `binaries/linux64/<identifier>.so`
/// and, when given, `documentation/index.html`.
pub fn archive_parts(
    identifier: &str,
    description: &str,
    binary: &[u8],
    html: Option<&str>,
) -> Result<Vec<u8>, MasterError> {
    let binary_name = format!("binaries/linux64/{identifier}.so");
    let mut entries: Vec<(&str, &[u8])> = vec![
        ("modelDescription.xml", description.as_bytes()),
        (&binary_name, binary),
    ];
    if let Some(html) = html {
        entries.push(("documentation/index.html", html.as_bytes()));
    }
    zip_entries(&entries)
}

/// A deterministic zip of `entries` (name, bytes), in their order.
fn zip_entries(entries: &[(&str, &[u8])]) -> Result<Vec<u8>, MasterError> {
    let fail = |name: &str, e: &dyn std::fmt::Display| {
        MasterError::Experiment(format!("cannot add {name} to the FMU: {e}"))
    };
    let mut zip = ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    for &(name, bytes) in entries {
        zip.start_file(name, options).map_err(|e| fail(name, &e))?;
        zip.write_all(bytes).map_err(|e| fail(name, &e))?;
    }
    let cursor = zip
        .finish()
        .map_err(|e| MasterError::Experiment(format!("cannot finish the FMU archive: {e}")))?;
    Ok(cursor.into_inner())
}

/// The ELF machine number of this platform.
const ELF_MACHINE: u16 = if cfg!(target_arch = "x86_64") {
    62
} else if cfg!(target_arch = "aarch64") {
    183
} else {
    0
};

/// Checks that `binary` (read from `library`) is an FMU library of
/// `version` for this platform: a 64-bit little-endian ELF shared object
/// of this machine that exports every function of that version.
pub fn check_library(library: &Path, binary: &[u8], version: Version) -> Result<(), MasterError> {
    let refuse = |reason: String| MasterError::input(library, reason);
    if binary.len() < 64 || &binary[..4] != b"\x7fELF" {
        return Err(refuse(
            "not an ELF file, so not a shared library for linux64".to_string(),
        ));
    }
    let e_type = u16::from_le_bytes([binary[16], binary[17]]);
    let machine = u16::from_le_bytes([binary[18], binary[19]]);
    if binary[4] != 2 || binary[5] != 1 {
        return Err(refuse("not a 64-bit little-endian ELF file".to_string()));
    }
    if e_type != 3 {
        return Err(refuse(format!(
            "an ELF file of type {e_type}, not a shared object (3)"
        )));
    }
    if machine != ELF_MACHINE {
        return Err(refuse(format!(
            "built for ELF machine {machine}, not this platform's {ELF_MACHINE}"
        )));
    }
    let missing = match version {
        Version::Fmi2 => crate::importer::missing_cs_functions(library),
        Version::Fmi3 => crate::importer::missing_fmi3_functions(library),
    }
    .map_err(|e| refuse(format!("cannot be loaded: {e}")))?;
    if !missing.is_empty() {
        return Err(refuse(format!(
            "does not export {} of the FMI {} functions, among them {}",
            missing.len(),
            version.pick("2.0", "3.0"),
            missing[0]
        )));
    }
    Ok(())
}

/// Reads and checks the library at `library` and writes the
/// CompressorSuspension FMU to `output`; returns its size.
pub fn build_fmu(library: &Path, output: &Path) -> Result<usize, MasterError> {
    build_model_fmu((DEFAULT_MODEL, Version::Fmi2), library, output)
}

/// Reads and checks the library at `library` and writes the FMU of the
/// model `identifier` for `version` to `output`; returns its size.
pub fn build_model_fmu(
    (identifier, version): (&str, Version),
    library: &Path,
    output: &Path,
) -> Result<usize, MasterError> {
    let model = model(identifier)?;
    let binary = crate::files::read_bounded(library, crate::files::DATA_LIMIT).map_err(|e| {
        MasterError::input(
            library,
            format!("{e} (build the FMU library with `cargo build --release`)"),
        )
    })?;
    check_library(library, &binary, version)?;
    let bytes = archive_version(model, &binary, version)?;
    crate::error::write_file(output, &bytes)?;
    Ok(bytes.len())
}

/// The FMU named on the command line (the first argument), or one packaged
/// from the library cargo built into the temporary folder as `file_name`:
/// what the examples run.
pub fn given_or_built(file_name: &str) -> Result<PathBuf, MasterError> {
    if let Some(path) = std::env::args_os().nth(1) {
        return Ok(PathBuf::from(path));
    }
    let path = std::env::temp_dir().join(file_name);
    build_fmu(&default_library()?, &path)?;
    Ok(path)
}
