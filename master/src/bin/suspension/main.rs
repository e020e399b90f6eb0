//! `suspension`: the master program, a thin command line over the master
//! library (`suspension_master`) and the model library. Each module turns one
//! command's arguments into the libraries' structs, calls them, and prints,
//! writes or plots; none steps an FMU or spawns a thread itself.

mod build_fmu;
mod build_ssp;
mod calibrate;
mod cosim;
mod cosim_study;
mod cross_check;
mod files;
mod inspect;
mod modes;
mod optimize;
mod paper;
mod paper_system;
mod plot;
mod progress;
mod report;
mod settings;
mod simulate;
mod spectrum;
mod sweep;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

const EXAMPLES: &str = r"EXAMPLES:
  suspension paper                                   reproduce the paper's tables
  suspension report --preset paper-design --json     the library's report
  suspension inspect fmu/CompressorSuspension.fmu    variables and capabilities
  suspension simulate fmu/CompressorSuspension.fmu --set spring.d=1.8e-3 --stop 2 -o run.csv --plot run.svg
  suspension simulate fmu/CompressorSuspension.fmu --set start.mode=rest --input crank.speed=runup.csv --stop 5
  suspension sweep fmu/CompressorSuspension.fmu --set spring.mode=design \
      --grid spring.D=8e-3:20e-3:13 --grid spring.Na=3:15:13 --plot map.svg
  suspension sweep fmu/CompressorSuspension.fmu --lhs 1000 --seed 7 --range spring.K=2000:9000 \
      --chunk 0/4 -o part0.csv            (one slice per batch job; then:)
  suspension merge part*.csv -o all.csv
  suspension spectrum fmu/CompressorSuspension.fmu --stop 10 --plot spectrum.svg";

/// A hermetic compressor on four helical springs: model report, FMU and master.
#[derive(Parser)]
#[command(
    name = "suspension",
    version,
    about,
    long_about = "A hermetic refrigerator compressor on four helical springs, as a 6-DoF model, \
FMUs of it in FMI 2.0 and 3.0 (fmu/CompressorSuspension.fmu, fmu/fmi3/...) and this master, \
which drives any FMI 2.0 Co-Simulation FMU through the fmi crate.\n\n\
A bad value or file ends a command with one readable error line and a non-zero exit; a \
mistake in the command-line syntax itself (an unknown option, a missing argument, an invalid \
choice) shows clap's usage hint instead. No command writes over a file it reads. Results are \
deterministic: the same inputs and seed give the same bytes.",
    after_long_help = EXAMPLES
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Modes, steady-state RMS, transmitted force, spring values and a run-up
    /// for one parameter set.
    Report(report::Args),
    /// Build a model's FMU (FMI 2.0 or 3.0) from the FMU library cargo built.
    BuildFmu(build_fmu::Args),
    /// Build systems/refrigerator.ssp, the SSP package of drive, compressor and shell.
    BuildSsp(build_ssp::Args),
    /// Fit parameters to bench records, with intervals and what the records cannot determine.
    Calibrate(calibrate::Args),
    /// Co-simulate an SSP system of FMUs (Jacobi or Gauss-Seidel) and write CSV.
    Cosim(cosim::Args),
    /// The refrigerator system's co-simulation error against the exact solution, per scheme and step.
    CosimStudy(cosim_study::Args),
    /// Write the FMI Cross-Check folders of every model, FMI version and interface.
    CrossCheck(cross_check::Args),
    /// Model info, capabilities and the variables of an FMI 2.0 FMU.
    Inspect(inspect::Args),
    /// Simulate an FMI 2.0 Co-Simulation FMU and write its outputs as CSV.
    Simulate(simulate::Args),
    /// Run many designs through an FMU on all cores: grids, Latin hypercubes or a CSV of designs.
    Sweep(sweep::Args),
    /// Join the chunk results of a sweep split with --chunk.
    Merge(sweep::MergeArgs),
    /// Power spectra of FMU outputs with their peaks (the paper's Fig. 5 and 11).
    Spectrum(spectrum::Args),
    /// Natural frequencies and mode labels of a parameter set.
    Modes(modes::Args),
    /// Reproduce the paper's tables through the FMU and write out/paper/report.md.
    Paper(paper::Args),
    /// Optimise the springs with a mixed-integer genetic algorithm under spring constraints.
    Optimize(optimize::Args),
}

/// A command's failure: one line for the user.
#[derive(Debug)]
pub struct Failure(String);

/// What every command returns.
pub type CliResult<T> = Result<T, Failure>;

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Failure(message)
    }
}

impl From<&str> for Failure {
    fn from(message: &str) -> Self {
        Failure(message.to_string())
    }
}

impl From<suspension_master::MasterError> for Failure {
    fn from(e: suspension_master::MasterError) -> Self {
        Failure(e.to_string())
    }
}

impl From<compressor_physics::model::ModelError> for Failure {
    fn from(e: compressor_physics::model::ModelError) -> Self {
        Failure(e.to_string())
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Report(args) => report::run(&args),
        Command::BuildFmu(args) => build_fmu::run(&args),
        Command::BuildSsp(args) => build_ssp::run(&args),
        Command::Calibrate(args) => calibrate::run(&args),
        Command::Cosim(args) => cosim::run(&args),
        Command::CosimStudy(args) => cosim_study::run(&args),
        Command::CrossCheck(args) => cross_check::run(&args),
        Command::Inspect(args) => inspect::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Sweep(args) => sweep::run(&args),
        Command::Merge(args) => sweep::merge(&args),
        Command::Spectrum(args) => spectrum::run(&args),
        Command::Modes(args) => modes::run(&args),
        Command::Paper(args) => paper::run(&args),
        Command::Optimize(args) => optimize::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            // One printable line, whatever text from a file the message holds.
            eprintln!("error: {}", suspension_master::files::printable(&message.0));
            ExitCode::FAILURE
        }
    }
}
