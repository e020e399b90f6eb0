//! `suspension simulate`: one run of an FMU, streamed as CSV and plotted.

use std::path::{Path, PathBuf};

use suspension_master::experiment::{CsvRecorder, Outputs};
use suspension_master::importer::session::assignment;
use suspension_master::{run as run_experiment, Experiment, Fmu, InputSeries, Session};

use crate::plot::{charts, time_panels};
use crate::progress::Progress;
use crate::CliResult;

/// Points per output a plot keeps (a longer run is thinned evenly).
pub const PLOT_POINTS: usize = 20_000;

/// What every command that runs an FMU takes.
#[derive(clap::Args, Debug, Clone)]
pub struct RunArgs {
    /// The FMU file.
    pub fmu: PathBuf,
    /// Set a parameter or input before the run, e.g. `--set spring.d=1.8e-3`
    /// or `--set spring.material=chromeSilicon` (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub sets: Vec<String>,
    /// Drive a real input from a CSV time series (header, then `time,value`
    /// rows; linear between samples, held beyond), e.g. a crank-speed run-up.
    #[arg(long = "input", value_name = "NAME=FILE.csv")]
    pub inputs: Vec<String>,
    /// Start time [s]; default: the FMU's default experiment, else 0.
    #[arg(long)]
    pub start: Option<f64>,
    /// Stop time [s]; default: the FMU's default experiment, else 1.
    #[arg(long)]
    pub stop: Option<f64>,
    /// Communication step [s]; default: the FMU's default experiment, else 1e-3.
    #[arg(long)]
    pub step: Option<f64>,
}

/// `NAME=VALUE` items of `--set` as assignments.
pub fn assignments(fmu: &Fmu, sets: &[String]) -> CliResult<Vec<suspension_master::Assignment>> {
    sets.iter()
        .map(|item| {
            let (name, value) = item
                .split_once('=')
                .ok_or_else(|| format!("--set {item}: expected NAME=VALUE"))?;
            Ok(assignment(fmu, name, value)?)
        })
        .collect()
}

impl RunArgs {
    /// The experiment these options describe.
    pub fn experiment(&self, fmu: &Fmu) -> CliResult<Experiment> {
        let default = Experiment::default_for(fmu);
        let mut e = Experiment::new(
            self.start.unwrap_or(default.start),
            self.stop.unwrap_or(default.stop),
            self.step.unwrap_or(default.step),
        );
        e.steps().map_err(|err| {
            format!(
                "--start {} --stop {} --step {}: {err}",
                e.start, e.stop, e.step
            )
        })?;
        e.assignments = assignments(fmu, &self.sets)?;
        e.inputs = self
            .inputs
            .iter()
            .map(|item| {
                let (name, file) = item
                    .split_once('=')
                    .ok_or_else(|| format!("--input {item}: expected NAME=FILE.csv"))?;
                Ok(InputSeries::from_csv(fmu, name, file.as_ref())?)
            })
            .collect::<CliResult<_>>()?;
        Ok(e)
    }

    /// The files of the `--input` series.
    pub fn input_files(&self) -> Vec<&Path> {
        self.inputs
            .iter()
            .filter_map(|item| item.split_once('=').map(|(_, file)| Path::new(file)))
            .collect()
    }
}

/// The outputs named in `selection` (comma separated), or all outputs.
pub fn outputs(fmu: &Fmu, selection: Option<&str>, option: &str) -> CliResult<Outputs> {
    match selection {
        Some(list) => {
            let names: Vec<&str> = list
                .split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .collect();
            if names.is_empty() {
                return Err(format!("{option} '{list}': name at least one output").into());
            }
            Ok(Outputs::named(fmu, &names)?)
        }
        None => Ok(Outputs::all(fmu)?),
    }
}

/// Options of `suspension simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    run: RunArgs,
    /// Outputs to record, comma separated; default: every output.
    #[arg(long, value_name = "NAME,NAME,...")]
    outputs: Option<String>,
    /// Write the results to this CSV file instead of standard output.
    #[arg(short = 'o', long = "output", value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Plot the recorded outputs over time (.svg or .png); a long run is
    /// thinned evenly to 20000 points per output.
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
}

/// Runs `suspension simulate`.
pub fn run(args: &Args) -> CliResult<()> {
    let fmu = Fmu::open(&args.run.fmu)?;
    let outputs = outputs(&fmu, args.outputs.as_deref(), "--outputs")?;
    let experiment = args.run.experiment(&fmu)?;
    let series_files = args.run.input_files();
    let mut inputs: Vec<&Path> = vec![&args.run.fmu];
    inputs.extend(series_files.iter().copied());
    let layer = crate::files::outputs(&inputs, &[args.output.as_deref(), args.plot.as_deref()])?;
    let keep = args.plot.as_ref().map(|_| PLOT_POINTS);
    let writer = crate::files::output_writer(&layer, args.output.as_deref())?;
    let mut recorder = CsvRecorder::new(outputs, writer, keep);
    let mut session = Session::new(&fmu, "simulate")?;
    let outcome = run_experiment(&mut session, &experiment, &mut Progress::new(&mut recorder));
    let finished = recorder.finish();
    if let Err(e) = outcome {
        if let Some(path) = &args.output {
            // A cut-short file would look like a result.
            layer.discard(path);
        }
        return Err(e.into());
    }
    let (_, series) = finished.map_err(|e| format!("cannot write the results: {e}"))?;
    if let Some(path) = &args.plot {
        // One panel per output (at most 12), each in its own unit.
        let panels = time_panels(&series, |n| {
            fmu.info
                .variable(n)
                .and_then(|v| v.unit.clone())
                .unwrap_or_default()
        });
        charts(path, &panels)?;
    }
    Ok(())
}
