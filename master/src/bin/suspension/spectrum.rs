//! `suspension spectrum`: power spectra of FMU outputs (the paper's Fig. 5
//! and Fig. 11), peaks located between bins and labelled.

use std::path::PathBuf;

use compressor_physics::model::spectrum::{power_spectrum, Peak, Spectrum, Window};

use suspension_master::experiment::SeriesRecorder;
use suspension_master::{run as run_experiment, Fmu, Series, Session};

use crate::files::write_text;
use crate::plot::{charts, Chart, Curve, Note};
use crate::progress::Progress;
use crate::simulate::{outputs, RunArgs};
use crate::CliResult;

/// Options of `suspension spectrum`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    run: RunArgs,
    /// Outputs to analyse, comma separated.
    #[arg(long, default_value = "sensor.ax,sensor.ay,sensor.az")]
    signals: String,
    /// Analyse the samples from this time on [s]; default: the start.
    #[arg(long, value_name = "SECONDS")]
    from: Option<f64>,
    /// `hann` (for peaks) or `rectangular` (exact Parseval; a bin-centred tone shows A^2/2 in both).
    #[arg(long, default_value = "hann")]
    window: String,
    /// Peaks listed per signal, strongest first.
    #[arg(long, default_value_t = 5)]
    peaks: usize,
    /// Ignore peaks weaker than this fraction of the strongest.
    #[arg(long, default_value_t = 1e-12)]
    threshold: f64,
    /// Spectra as CSV (frequency and one power column per signal).
    #[arg(short = 'o', long = "output", value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Plot (.svg or .png), logarithmic power.
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
}

/// Spectra of the named columns of a run from `from` on.
pub fn spectra(
    series: &Series,
    names: &[String],
    from: f64,
    window: Window,
) -> Result<Vec<Spectrum>, String> {
    let first = series.time.partition_point(|t| *t < from);
    let dt = match series.time.get(first..first + 2) {
        Some([a, b]) => b - a,
        _ => return Err(format!("fewer than two samples after {from} s")),
    };
    names
        .iter()
        .map(|n| {
            let column = series
                .column(n)
                .ok_or_else(|| format!("{n} was not recorded"))?;
            power_spectrum(&column[first..], dt, window).map_err(|e| e.to_string())
        })
        .collect()
}

/// The spectra as CSV.
pub fn spectra_csv(names: &[String], spectra: &[Spectrum]) -> String {
    let mut out = format!("frequency_hz,{}\n", names.join(","));
    let bins = spectra.first().map_or(0, |s| s.power.len());
    for k in 0..bins {
        out += &spectra[0].frequency(k).to_string();
        for s in spectra {
            out += &format!(",{}", s.power[k]);
        }
        out.push('\n');
    }
    out
}

/// One log-power panel per signal with its peaks labelled.
pub fn plot_spectra(
    path: &std::path::Path,
    title: &str,
    names: &[String],
    spectra: &[Spectrum],
    peaks: &[Vec<Peak>],
    max_hz: f64,
) -> Result<(), String> {
    let freqs: Vec<Vec<f64>> = spectra
        .iter()
        .map(|s| {
            (0..s.power.len())
                .map(|k| s.frequency(k))
                .take_while(|f| *f <= max_hz)
                .collect()
        })
        .collect();
    let panels: Vec<Chart> = names
        .iter()
        .enumerate()
        .map(|(i, n)| Chart {
            title: format!("{title}: {n}"),
            x_label: "frequency [Hz]".to_string(),
            y_label: "power".to_string(),
            curves: vec![Curve {
                label: n.clone(),
                x: &freqs[i],
                y: &spectra[i].power[..freqs[i].len()],
            }],
            log_y: true,
            notes: peaks[i]
                .iter()
                .filter(|p| p.frequency <= max_hz)
                .map(|p| Note {
                    x: p.frequency,
                    y: p.power,
                    text: format!("{:.3} Hz", p.frequency),
                })
                .collect(),
        })
        .collect();
    charts(path, &panels)
}

/// Parses the window name.
pub fn window(name: &str) -> Result<Window, String> {
    match name {
        "hann" => Ok(Window::Hann),
        "rectangular" => Ok(Window::Rectangular),
        other => Err(format!("--window {other}: one of hann, rectangular")),
    }
}

/// Runs `suspension spectrum`.
pub fn run(args: &Args) -> CliResult<()> {
    let window = window(&args.window)?;
    if !(args.threshold >= 0.0 && args.threshold < 1.0) {
        return Err(format!("--threshold {}: must be in [0, 1)", args.threshold).into());
    }
    let mut inputs = vec![args.run.fmu.as_path()];
    inputs.extend(args.run.input_files());
    let layer = crate::files::outputs(&inputs, &[args.output.as_deref(), args.plot.as_deref()])?;
    let fmu = Fmu::open(&args.run.fmu)?;
    let outputs = outputs(&fmu, Some(&args.signals), "--signals")?;
    let names = outputs.names.clone();
    let spec = args.run.experiment(&fmu)?;
    if let Some(from) = args.from {
        if !from.is_finite() {
            return Err(format!("--from {from}: must be a finite time").into());
        }
    }
    let mut recorder = SeriesRecorder::new(outputs);
    let mut session = Session::new(&fmu, "spectrum")?;
    run_experiment(&mut session, &spec, &mut Progress::new(&mut recorder))?;
    let series = recorder.series;
    let from = args.from.unwrap_or(spec.start);
    let spectra = spectra(&series, &names, from, window)?;
    let peaks: Vec<Vec<Peak>> = spectra
        .iter()
        .map(|s| {
            s.peaks(args.threshold)
                .into_iter()
                .take(args.peaks)
                .collect()
        })
        .collect();
    for (n, ps) in names.iter().zip(&peaks) {
        println!("{n}");
        for p in ps {
            println!("  {:10.4} Hz  power {:.6e}", p.frequency, p.power);
        }
    }
    if let Some(path) = &args.output {
        write_text(&layer, path, &spectra_csv(&names, &spectra))?;
    }
    if let Some(path) = &args.plot {
        let nyquist = 0.5 / spec.step;
        plot_spectra(
            path,
            &fmu.info.model_name,
            &names,
            &spectra,
            &peaks,
            nyquist.min(250.0),
        )?;
    }
    Ok(())
}
