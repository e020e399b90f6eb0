//! `suspension cosim`: runs an SSP system of FMUs with the master's
//! co-simulation (Jacobi or Gauss–Seidel, optional input extrapolation),
//! streamed as CSV and plotted.

use std::path::PathBuf;

use suspension_master::cosim::{CoSimulation, CosimOptions, CsvObserver, SspPackage};

use crate::plot::{charts, time_panels};
use crate::progress::bar;
use crate::simulate::PLOT_POINTS;
use crate::CliResult;

/// Options of `suspension cosim`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The system: an `.ssp` package or a folder with `SystemStructure.ssd`.
    system: PathBuf,
    /// Start time [s]; default: the system's default experiment, else 0.
    #[arg(long)]
    start: Option<f64>,
    /// Stop time [s]; default: the system's default experiment, else 1.
    #[arg(long)]
    stop: Option<f64>,
    /// Communication step [s]; default: the system's (OSP annotation), else 1e-3.
    #[arg(long)]
    step: Option<f64>,
    /// Stepping order: jacobi or gauss-seidel.
    #[arg(long, default_value = "gauss-seidel")]
    algorithm: String,
    /// Extrapolate the inputs over each step to first order
    /// (fmi2SetRealInputDerivatives, for components that interpolate).
    #[arg(long)]
    extrapolate: bool,
    /// Relative tolerance of the integration of the system's Model Exchange
    /// components (implementation="ModelExchange"), which are integrated
    /// together as one ODE; absolute tolerances are this times each state's
    /// nominal value.
    #[arg(long, default_value_t = suspension_master::cosim::DEFAULT_TOLERANCE)]
    tolerance: f64,
    /// What to record, comma separated `component.variable`; default: every
    /// output connector of the .ssd.
    #[arg(long, value_name = "COMPONENT.NAME,...")]
    record: Option<String>,
    /// Write the results to this CSV file instead of standard output.
    #[arg(short = 'o', long = "output", value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Plot the recorded values over time (.svg or .png; at most 12 panels).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
}

/// Runs `suspension cosim`.
pub fn run(args: &Args) -> CliResult<()> {
    let layer = crate::files::outputs(
        &[&args.system],
        &[args.output.as_deref(), args.plot.as_deref()],
    )?;
    let package = SspPackage::open(&args.system)?;
    let system = &package.system;
    let record: Vec<String> = match &args.record {
        Some(list) => list
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect(),
        None => system
            .components
            .iter()
            .flat_map(|c| {
                c.connectors
                    .iter()
                    .filter(|k| k.kind == suspension_master::cosim::ssd::ConnectorKind::Output)
                    .map(move |k| format!("{}.{}", c.name, k.name))
            })
            .collect(),
    };
    if record.is_empty() {
        return Err("--record: name at least one component.variable"
            .to_string()
            .into());
    }
    let options = CosimOptions {
        start: args.start.or(system.default_experiment.0).unwrap_or(0.0),
        stop: args.stop.or(system.default_experiment.1).unwrap_or(1.0),
        step: args.step.or(system.default_step).unwrap_or(1e-3),
        algorithm: args.algorithm.parse()?,
        extrapolate: args.extrapolate,
        record,
        tolerance: args.tolerance,
    };
    let writer = crate::files::output_writer(&layer, args.output.as_deref())?;
    let mut observer = CsvObserver::new(writer, PLOT_POINTS);
    // A bar for runs of 20000 steps or more, made at the first step the
    // master reports (it knows the number of steps).
    let mut progress = None;
    observer.progress = Some(Box::new(move |done, total| {
        if total < 20_000 {
            return;
        }
        let bar = progress.get_or_insert_with(|| bar(total, crate::progress::STEPS_TEMPLATE));
        bar.set_position(done);
        if done == total {
            bar.finish_and_clear();
        }
    }));
    let mut master = CoSimulation::new(&package)?;
    let outcome = master.run(&options, &mut observer);
    let finished = observer.finish();
    if let Err(e) = outcome {
        if let Some(path) = &args.output {
            // A cut-short file would look like a result.
            layer.discard(path);
        }
        return Err(e.into());
    }
    let (_, series) = finished?;
    if let Some(path) = &args.plot {
        let panels = time_panels(&series, |_| String::new());
        charts(path, &panels)?;
    }
    Ok(())
}
