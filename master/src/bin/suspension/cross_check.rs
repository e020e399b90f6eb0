//! `suspension cross-check OUTDIR`: the exporter's side of the FMI
//! Cross-Check for every model, FMI version and interface
//! (`suspension_master::package::cross_check`).

use std::path::PathBuf;

use suspension_master::package::{self, cross_check};

use crate::CliResult;

/// Options of `suspension cross-check`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The repository folder to write `fmus/<2.0|3.0>/<cs|me>/linux64/compressor-suspension/<version>/<Model>/` into.
    outdir: PathBuf,
    /// The FMU's shared library; by default the one cargo built next to this program.
    #[arg(long, value_name = "FILE.so")]
    library: Option<PathBuf>,
}

/// Runs `suspension cross-check`.
pub fn run(args: &Args) -> CliResult<()> {
    let library = match &args.library {
        Some(path) => path.clone(),
        None => package::default_library()?,
    };
    if args.outdir.exists() && !args.outdir.is_dir() {
        return Err(format!("{}: not a folder", args.outdir.display()).into());
    }
    let folders = cross_check::write_fmus(&library, &args.outdir)?;
    for folder in &folders {
        println!("{}", folder.display());
    }
    println!(
        "wrote {} cross-check folders under {}; run an importer over them (scripts/cross-check runs FMPy)",
        folders.len(),
        args.outdir.display()
    );
    Ok(())
}
