//! `suspension simulate`: one run of an FMU, written as CSV and plotted.

use std::path::PathBuf;

use crate::importer::{Fmu, Session};
use crate::plot::{charts, Chart, Curve};
use crate::run::{self, InputSeries, RunSpec};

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

impl RunArgs {
    /// The run these options describe, recording `outputs`.
    pub fn spec(&self, fmu: &Fmu, outputs: Vec<(String, u32)>) -> Result<RunSpec, String> {
        let (start, stop, step) = fmu.info.default_experiment;
        Ok(RunSpec {
            start: self.start.or(start).unwrap_or(0.0),
            stop: self.stop.or(stop).unwrap_or(1.0),
            step: self.step.or(step).unwrap_or(1e-3),
            assignments: run::assignments(fmu, &self.sets)?,
            inputs: self
                .inputs
                .iter()
                .map(|i| InputSeries::parse(fmu, i))
                .collect::<Result<_, _>>()?,
            outputs,
        })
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
    /// Plot the recorded outputs over time (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
}

/// Runs `suspension simulate`.
pub fn run(args: &Args) -> Result<(), String> {
    let fmu = Fmu::open(&args.run.fmu)?;
    let outputs = run::outputs(&fmu, args.outputs.as_deref())?;
    let spec = args.run.spec(&fmu, outputs)?;
    let mut session = Session::new(&fmu, "simulate")?;
    let series = run::run(&mut session, &spec, true)?;
    match &args.output {
        Some(path) => run::write_text(path, &series.to_csv())?,
        None => print!("{}", series.to_csv()),
    }
    if let Some(path) = &args.plot {
        // One panel per output (at most 12), each in its own unit.
        let panels: Vec<Chart> = series
            .names
            .iter()
            .zip(&series.columns)
            .take(12)
            .map(|(n, c)| {
                let unit = fmu
                    .info
                    .variable(n)
                    .and_then(|v| v.unit.clone())
                    .unwrap_or_default();
                Chart {
                    title: n.clone(),
                    x_label: "time [s]".to_string(),
                    y_label: if unit.is_empty() {
                        n.clone()
                    } else {
                        format!("{n} [{unit}]")
                    },
                    curves: vec![Curve {
                        label: n.clone(),
                        x: &series.time,
                        y: c,
                    }],
                    log_y: false,
                    notes: Vec::new(),
                }
            })
            .collect();
        charts(path, &panels)?;
    }
    Ok(())
}
