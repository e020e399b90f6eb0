//! `suspension cosim-study`: the refrigerator system's co-simulation error
//! against the exact coupled solution, per scheme and communication step
//! (the table and plot of docs/cosim.md).

use std::path::PathBuf;

use compressor_physics::model::presets;
use suspension_master::cosim::study::{markdown, reference, study, windows, RECORDED, STEPS};
use suspension_master::cosim::SspPackage;
use suspension_master::experiment::{csv_header, csv_row};

use crate::plot::{charts, Chart, Curve};
use crate::CliResult;

/// Options of `suspension cosim-study`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The refrigerator system package (`suspension build-ssp` writes it).
    #[arg(default_value = "systems/refrigerator.ssp")]
    system: PathBuf,
    /// Plot the errors against the step (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// Instead of the study, write the reference (the exact coupled
    /// solution through the cycle) at the points of `--step` to this CSV,
    /// with the study's columns (shell.cabinet.F*, shell.shellSensor.a*).
    #[arg(long, value_name = "FILE.csv")]
    reference_csv: Option<PathBuf>,
    /// The communication step of `--reference-csv` [s].
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
}

/// Runs `suspension cosim-study`.
pub fn run(args: &Args) -> CliResult<()> {
    let layer = crate::files::outputs(
        &[&args.system],
        &[args.reference_csv.as_deref(), args.plot.as_deref()],
    )?;
    if let Some(path) = &args.reference_csv {
        return write_reference(&layer, path, args.step);
    }
    let package = SspPackage::open(&args.system)?;
    let results = study(&package, &presets::paper())?;
    print!("{}", markdown(&results));
    if let Some(path) = &args.plot {
        let x: Vec<f64> = STEPS.iter().map(|h| (h * 1e3).log2()).collect();
        // Per scheme: its name, the cabinet RMS errors, the shell peak errors.
        let names: Vec<&str> = results.iter().map(|r| r.scheme.name()).collect();
        let cabinet: Vec<Vec<f64>> = results
            .iter()
            .map(|r| r.errors.iter().map(|e| e.0).collect())
            .collect();
        let peak: Vec<Vec<f64>> = results
            .iter()
            .map(|r| r.errors.iter().map(|e| e.1).collect())
            .collect();
        fn panel<'a>(
            title: &str,
            names: &[&str],
            x: &'a [f64],
            errors: &'a [Vec<f64>],
        ) -> Chart<'a> {
            Chart {
                title: title.to_string(),
                x_label: "log2(h / 1 ms)".to_string(),
                y_label: "relative error".to_string(),
                curves: names
                    .iter()
                    .zip(errors)
                    .map(|(name, y)| Curve {
                        label: name.to_string(),
                        x,
                        y,
                    })
                    .collect(),
                log_y: true,
                notes: Vec::new(),
            }
        }
        charts(
            path,
            &[
                panel("cabinet force RMS", &names, &x, &cabinet),
                panel("peak shell acceleration", &names, &x, &peak),
            ],
        )?;
    }
    Ok(())
}

/// The reference at the points of step `h` through the study's stop time, as CSV.
fn write_reference(
    layer: &suspension_master::files::Outputs,
    path: &std::path::Path,
    h: f64,
) -> CliResult<()> {
    let params = presets::paper();
    let windows = windows(&compressor_physics::model::DriveCycle::new(&params));
    // Computed at the study's finest step (its exact fine steps), sampled at h.
    let finest = STEPS[STEPS.len() - 1];
    let every = (h / finest).round();
    if !(every >= 1.0 && (every * finest - h).abs() <= 1e-12 * h) {
        return Err(format!("--step {h}: must be a whole multiple of {finest} s").into());
    }
    let (time, rows) = reference(&params, windows[2].2, finest)?;
    let names: Vec<String> = RECORDED.iter().map(|s| s.to_string()).collect();
    let mut text = csv_header(&names);
    for (t, r) in time.iter().zip(&rows).step_by(every as usize) {
        text += &csv_row(*t, r);
    }
    crate::files::write_text(layer, path, &text)
}
