//! `suspension calibrate`: fits named parameters of a preset to bench
//! records (`suspension_master::calibrate`) and prints the estimates with
//! their intervals, correlations, condition number and what the records
//! cannot determine; writes the calibrated preset and the fit's plot.

use std::path::{Path, PathBuf};

use suspension_master::calibrate::{self, Outcome, RecordFile, Unit};

use crate::files::{outputs, write_text};
use crate::plot::{charts, Chart, Curve};
use crate::settings::ParameterArgs;
use crate::CliResult;

/// Options of `suspension calibrate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    params: ParameterArgs,
    /// A steady-state record: CSV of time [s] and ax, ay, az (repeatable;
    /// records at several crank speeds determine more parameters).
    #[arg(long = "measured", value_name = "REC.csv", required = true)]
    measured: Vec<PathBuf>,
    /// The parameters to fit, comma separated, e.g.
    /// `body.Ixx,damping.beta,unbalance.me`.
    #[arg(long, value_name = "NAME,NAME,...", required = true)]
    fit: String,
    /// Use only the samples from T0 to T1 [s] of each record.
    #[arg(long, value_name = "T0:T1")]
    window: Option<String>,
    /// The accelerations' unit when the header does not declare it.
    #[arg(long, value_name = "m/s2|g")]
    unit: Option<String>,
    /// The crank speed of each record [Hz], in the order of --measured,
    /// when known (else estimated from the record).
    #[arg(long = "speed", value_name = "HZ")]
    speeds: Vec<f64>,
    /// Write the calibrated preset here.
    #[arg(short = 'o', long = "output", value_name = "FILE.toml")]
    output: Option<PathBuf>,
    /// Plot the measured and fitted harmonics per axis, with residuals.
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

fn window(text: &str) -> CliResult<(f64, f64)> {
    let (a, b) = text
        .split_once(':')
        .ok_or_else(|| format!("--window {text}: expected T0:T1"))?;
    let parse = |s: &str| -> CliResult<f64> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("--window {text}: '{s}' is not a finite time").into())
    };
    let (a, b) = (parse(a)?, parse(b)?);
    if b <= a {
        return Err(format!("--window {text}: T1 must be after T0").into());
    }
    Ok((a, b))
}

/// Runs `suspension calibrate`.
pub fn run(args: &Args) -> CliResult<()> {
    let start = args.params.parameters()?;
    let names: Vec<&str> = args
        .fit
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let fitted = calibrate::fitted(&names)?;
    let unit = match &args.unit {
        Some(text) => {
            Some(Unit::parse(text).ok_or_else(|| format!("--unit {text}: expected m/s2 or g"))?)
        }
        None => None,
    };
    let window = args.window.as_deref().map(window).transpose()?;
    if !args.speeds.is_empty() && args.speeds.len() != args.measured.len() {
        return Err(format!(
            "--speed is given {} times for {} records: give one per record, or none",
            args.speeds.len(),
            args.measured.len()
        )
        .into());
    }
    if let Some(bad) = args.speeds.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
        return Err(format!("--speed {bad}: must be a positive frequency in Hz").into());
    }
    let mut inputs: Vec<&Path> = args.measured.iter().map(PathBuf::as_path).collect();
    if let Some(file) = args.params.preset_file() {
        inputs.push(file);
    }
    let layer = outputs(&inputs, &[args.output.as_deref(), args.plot.as_deref()])?;
    let files: Vec<RecordFile> = args
        .measured
        .iter()
        .enumerate()
        .map(|(k, path)| RecordFile {
            path: path.clone(),
            speed: args.speeds.get(k).copied(),
        })
        .collect();
    let outcome = calibrate::calibrate_files(&start, &fitted, &files, unit, window)?;
    if args.json {
        let json = serde_json::json!({
            "records": outcome.records.iter().map(|(f, h)| serde_json::json!({
                "file": f.path.display().to_string(),
                "frequency_hz": h.frequency,
                "frequency_se_hz": h.frequency_se,
                "noise": h.noise,
            })).collect::<Vec<_>>(),
            "estimates": outcome.calibration.estimates,
            "correlation": outcome.calibration.correlation,
            "condition": outcome.calibration.condition,
            "reduced_chi_square": outcome.calibration.reduced_chi_square,
            "undetermined": outcome.calibration.undetermined,
            "warning": calibrate::warning(&outcome.calibration),
        });
        println!("{json:#}");
    } else {
        print!("{}", report(&outcome));
    }
    if let Some(path) = &args.output {
        write_text(&layer, path, &calibrate::preset_toml(&outcome))?;
    }
    if let Some(path) = &args.plot {
        plot(&outcome, path)?;
    }
    Ok(())
}

/// The text report.
fn report(outcome: &Outcome) -> String {
    let c = &outcome.calibration;
    let mut out = String::from("records:\n");
    for (file, h) in &outcome.records {
        out.push_str(&format!(
            "  {}: crank {:.5} Hz (+- {:.1e}), noise {:.3e} {:.3e} {:.3e} m/s2\n",
            file.path.display(),
            h.frequency,
            h.frequency_se,
            h.noise[0],
            h.noise[1],
            h.noise[2]
        ));
    }
    out.push_str(
        "\nparameter            initial        fitted         std. error   95 % interval\n",
    );
    for e in &c.estimates {
        out.push_str(&format!(
            "{:<20} {:<14.6e} {:<14.6e} {:<12.3e} [{:.6e}, {:.6e}]\n",
            e.name, e.initial, e.value, e.standard_error, e.interval.0, e.interval.1
        ));
    }
    out.push_str("\ncorrelation:\n");
    for (e, row) in c.estimates.iter().zip(&c.correlation) {
        let cells: Vec<String> = row.iter().map(|r| format!("{r:+.3}")).collect();
        out.push_str(&format!("  {:<20} {}\n", e.name, cells.join(" ")));
    }
    out.push_str(&format!(
        "\ncondition number {:.3e}; chi-square per degree of freedom {:.3}\n",
        c.condition, c.reduced_chi_square
    ));
    match calibrate::warning(c) {
        Some(w) => out.push_str(&format!("warning: {w}\n")),
        None => out.push_str("every fitted parameter is determined by the records\n"),
    }
    out
}

/// One chart per axis: the measured and fitted harmonic amplitudes against
/// frequency (every record's orders), and the residual.
fn plot(outcome: &Outcome, path: &Path) -> CliResult<()> {
    let fitted = calibrate::fitted_amplitudes(outcome)?;
    let mut points: Vec<(f64, [[f64; 3]; 3])> = Vec::new();
    for ((_, h), model) in outcome.records.iter().zip(&fitted) {
        for (k, order) in h.orders.iter().enumerate() {
            let f = f64::from(*order) * h.frequency;
            let values = std::array::from_fn(|axis| {
                let measured = h.amplitudes[k][axis];
                let fit = model[k][axis];
                [measured.norm(), fit.norm(), (fit - measured).norm()]
            });
            points.push((f, values));
        }
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let x: Vec<f64> = points.iter().map(|p| p.0).collect();
    let series: Vec<[Vec<f64>; 3]> = (0..3)
        .map(|axis| {
            std::array::from_fn(|kind| points.iter().map(|p| p.1[axis][kind].max(1e-12)).collect())
        })
        .collect();
    let axis_names = ["x", "y", "z"];
    let panels: Vec<Chart> = series
        .iter()
        .zip(axis_names)
        .map(|(s, name)| Chart {
            title: format!("sensor a{name}: harmonic amplitudes"),
            x_label: "frequency [Hz]".to_string(),
            y_label: "amplitude [m/s2]".to_string(),
            curves: ["measured", "fitted", "residual"]
                .iter()
                .zip(s.iter())
                .map(|(label, y)| Curve {
                    label: label.to_string(),
                    x: &x,
                    y,
                })
                .collect(),
            log_y: true,
            notes: Vec::new(),
        })
        .collect();
    charts(path, &panels).map_err(Into::into)
}
