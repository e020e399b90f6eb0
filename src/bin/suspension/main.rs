//! `suspension`: the master program. It reports on the model, builds the FMU
//! and drives FMUs. Nothing in this directory is linked into the FMU library.

mod build_fmu;
mod fmu_docs;
mod report;
mod settings;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// A hermetic compressor on four helical springs: model report, FMU and master.
#[derive(Parser)]
#[command(name = "suspension", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Modes, steady-state RMS, transmitted force, spring values and a run-up
    /// for one parameter set.
    Report(report::Args),
    /// Build fmu/CompressorSuspension.fmu from the FMU library cargo built.
    BuildFmu(build_fmu::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Report(args) => report::run(&args),
        Command::BuildFmu(args) => build_fmu::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
