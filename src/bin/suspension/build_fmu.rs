//! `suspension build-fmu`: zips the FMU library with its model description
//! and documentation into `fmu/CompressorSuspension.fmu`.

use std::io::Write;
use std::path::{Path, PathBuf};

use compressor_suspension::fmi2::variables::MODEL_IDENTIFIER;
use compressor_suspension::fmi2::MODEL_DESCRIPTION;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::fmu_docs;

/// Options of `suspension build-fmu`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Where to write the FMU.
    #[arg(long, short, default_value = "fmu/CompressorSuspension.fmu")]
    output: PathBuf,
    /// The FMU's shared library; by default the one cargo built next to this program.
    #[arg(long, value_name = "FILE.so")]
    library: Option<PathBuf>,
    /// Also write the model description to this file (the committed copy is
    /// `modelDescription/modelDescription.xml`).
    #[arg(long, value_name = "FILE.xml")]
    write_description: Option<PathBuf>,
}

/// The cdylib that cargo puts next to this binary.
fn default_library() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
    let dir = exe
        .parent()
        .ok_or("cannot locate this program's directory")?;
    Ok(dir.join("libcompressor_suspension.so"))
}

/// Runs `suspension build-fmu`.
pub fn run(args: &Args) -> Result<(), String> {
    let library = match &args.library {
        Some(path) => path.clone(),
        None => default_library()?,
    };
    let binary = std::fs::read(&library).map_err(|e| {
        format!(
            "cannot read the FMU library {}: {e} (build it with `cargo build --release`)",
            library.display()
        )
    })?;
    if let Some(path) = &args.write_description {
        write_file(path, MODEL_DESCRIPTION.as_bytes())?;
    }
    let archive = package(&binary)?;
    write_file(&args.output, &archive)?;
    println!("wrote {} ({} bytes)", args.output.display(), archive.len());
    Ok(())
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The FMU archive: same inputs, same bytes (fixed order and timestamps).
pub fn package(binary: &[u8]) -> Result<Vec<u8>, String> {
    let mut zip = ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let entries: [(String, Vec<u8>); 3] = [
        (
            "modelDescription.xml".to_string(),
            MODEL_DESCRIPTION.as_bytes().to_vec(),
        ),
        (
            format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
            binary.to_vec(),
        ),
        (
            "documentation/index.html".to_string(),
            fmu_docs::index_html().into_bytes(),
        ),
    ];
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("cannot add {name} to the FMU: {e}"))?;
        zip.write_all(&bytes)
            .map_err(|e| format!("cannot add {name} to the FMU: {e}"))?;
    }
    let cursor = zip
        .finish()
        .map_err(|e| format!("cannot finish the FMU archive: {e}"))?;
    Ok(cursor.into_inner())
}
