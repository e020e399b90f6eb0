//! `suspension build-fmu`: zips the FMU library with a model's description
//! and documentation into `fmu/<Model>.fmu` (FMI 2.0) or
//! `fmu/fmi3/<Model>.fmu` (FMI 3.0, with the model's terminals).

use std::path::PathBuf;

use suspension_master::package;

use crate::files::{outputs, write_text};
use crate::CliResult;

/// Options of `suspension build-fmu`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The model to package: CompressorSuspension (the compressor with the
    /// shell motion as an input), CompressorShell (the shell on its grommets)
    /// or CompressorInShell (the coupled system); the library serves all three.
    #[arg(long, default_value = package::DEFAULT_MODEL)]
    model: String,
    /// The FMI version of the archive: 2 (FMI 2.0) or 3 (FMI 3.0); the
    /// library serves both.
    #[arg(long, value_name = "2|3", default_value_t = 2,
          value_parser = clap::value_parser!(u8).range(2..=3))]
    fmi_version: u8,
    /// Where to write the FMU [default: fmu/<MODEL>.fmu, fmu/fmi3/<MODEL>.fmu for FMI 3.0].
    #[arg(long, short)]
    output: Option<PathBuf>,
    /// The FMU's shared library; by default the one cargo built next to this program.
    #[arg(long, value_name = "FILE.so")]
    library: Option<PathBuf>,
    /// Also write the model description to this file (the committed copy is
    /// `modelDescription/<MODEL>.xml`).
    #[arg(long, value_name = "FILE.xml")]
    write_description: Option<PathBuf>,
    /// Also write the model's FMI 3.0 description (the same variables) to
    /// this file, and its terminals to `<FILE>.terminals.xml` beside it (the
    /// committed copies are in `modelDescription/fmi3/`).
    #[arg(long, value_name = "FILE.xml")]
    write_fmi3_description: Option<PathBuf>,
}

/// Runs `suspension build-fmu`.
pub fn run(args: &Args) -> CliResult<()> {
    let library = match &args.library {
        Some(path) => path.clone(),
        None => package::default_library()?,
    };
    let model = package::model(&args.model)?;
    let version = if args.fmi_version == 3 {
        package::Version::Fmi3
    } else {
        package::Version::Fmi2
    };
    let output = args.output.clone().unwrap_or_else(|| {
        let folder = version.pick("fmu", "fmu/fmi3");
        PathBuf::from(format!("{folder}/{}.fmu", model.identifier))
    });
    let terminals = args
        .write_fmi3_description
        .as_ref()
        .map(|path| path.with_extension("terminals.xml"));
    let layer = outputs(
        &[&library],
        &[
            Some(output.as_path()),
            args.write_description.as_deref(),
            args.write_fmi3_description.as_deref(),
            terminals.as_deref(),
        ],
    )?;
    let size = package::build_model_fmu((model.identifier, version), &library, &output)?;
    if let Some(path) = &args.write_description {
        write_text(&layer, path, model.description)?;
    }
    if let (Some(path), Some(terminals)) = (&args.write_fmi3_description, &terminals) {
        write_text(&layer, path, model.fmi3_description)?;
        write_text(&layer, terminals, model.terminals)?;
    }
    println!("wrote {} ({size} bytes)", output.display());
    Ok(())
}
