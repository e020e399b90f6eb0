//! `suspension build-ssp`: the refrigerator system as an SSP package,
//! `systems/refrigerator.ssp`, from the current FMUs in `fmu/`.

use std::path::PathBuf;

use suspension_master::package::ssp::{REFRIGERATOR, REFRIGERATOR_ME};

use crate::files::{outputs, write_text};
use crate::CliResult;

/// Options of `suspension build-ssp`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Where the FMUs are (`<Model>.fmu`, as `scripts/build` writes them).
    #[arg(long, default_value = "fmu")]
    fmu_dir: PathBuf,
    /// Where to write the package.
    #[arg(long, short, default_value = "systems/refrigerator.ssp")]
    output: PathBuf,
    /// Also write the package's text files (the .ssd and the .ssv files)
    /// under this folder (the committed copy is `systems/refrigerator/`).
    #[arg(long, value_name = "DIR")]
    write_files: Option<PathBuf>,
    /// The strongly coupled variant: every component Model Exchange,
    /// integrated as one ODE (`systems/refrigerator-me.ssp`).
    #[arg(long)]
    model_exchange: bool,
}

/// Runs `suspension build-ssp`.
pub fn run(args: &Args) -> CliResult<()> {
    let layout = if args.model_exchange {
        REFRIGERATOR_ME
    } else {
        REFRIGERATOR
    };
    let files = match &args.write_files {
        Some(dir) => layout
            .files()?
            .into_iter()
            .map(|(path, text)| (dir.join(path), text))
            .collect(),
        None => Vec::new(),
    };
    let mut written: Vec<Option<&std::path::Path>> = vec![Some(args.output.as_path())];
    written.extend(files.iter().map(|(path, _)| Some(path.as_path())));
    let layer = outputs(&[&args.fmu_dir], &written)?;
    let size = layout.build(&args.fmu_dir, &args.output)?;
    for (path, text) in &files {
        write_text(&layer, path, text)?;
    }
    println!("wrote {} ({size} bytes)", args.output.display());
    Ok(())
}
