//! Calibration of the compressor model to bench records: named parameters
//! of a preset fitted so that the model's exact steady-state sensor
//! harmonics match those of one or more steady-state records at their own
//! crank speeds, with standard errors, 95 % intervals, correlations, the
//! condition number and a plain report of what the records cannot
//! determine (docs/calibrate.md).
//!
//! * [`records`]: the CSV of time and three accelerations, checked;
//! * [`harmonics`]: the crank frequency from the record and the complex
//!   amplitudes at the crank orders, by least squares;
//! * [`model`]: the model's amplitudes and their sensitivities from the
//!   linear model;
//! * [`fit`]: Levenberg-Marquardt and the statistics.

pub mod fit;
pub mod harmonics;
pub mod model;
pub mod records;

use std::path::Path;

use compressor_physics::model::params::{Param, Parameters};

pub use fit::{calibrate, warning, Calibration, Estimate, Undetermined};
pub use harmonics::{Harmonics, Samples};
pub use records::Unit;

use crate::MasterError;

/// A standard normal deviate (Box-Muller): the noise of the tests' and the
/// worked examples' synthetic records.
pub fn gaussian(rng: &mut impl rand::Rng) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random_range(1e-12..1.0), rng.random());
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// The fewest crank periods a record may hold.
pub const MIN_PERIODS: f64 = 20.0;
/// A record's sample rate must be at least this many times the highest
/// harmonic fitted.
pub const MIN_SAMPLES_PER_PERIOD: f64 = 4.0;
/// Where the crank frequency is looked for when not given [Hz].
pub const SEARCH: (f64, f64) = (5.0, 500.0);

/// The crank orders the model's force has at `params` (the harmonics a
/// record is fitted at).
pub fn orders(params: &Parameters) -> Result<Vec<u32>, MasterError> {
    let speed = params[Param::CrankSpeed];
    let response =
        model::response(params, speed, &[]).map_err(|e| MasterError::Experiment(e.to_string()))?;
    Ok(response.orders)
}

/// The harmonics `orders` of the record at `path` (read with `unit` over
/// `window`), its crank speed estimated unless `speed` gives it; refused
/// when it holds fewer than [`MIN_PERIODS`] crank periods or its sample
/// rate is below [`MIN_SAMPLES_PER_PERIOD`] times the highest order.
pub fn analyse_record(
    path: &Path,
    unit: Option<Unit>,
    window: Option<(f64, f64)>,
    orders: &[u32],
    speed: Option<f64>,
) -> Result<Harmonics, MasterError> {
    let samples = records::read(path, unit, window)?;
    let refuse = |why: String| MasterError::input(path, why);
    let highest = f64::from(*orders.iter().max().unwrap_or(&1));
    let harmonics = harmonics::analyse(&samples, orders, SEARCH, speed).map_err(refuse)?;
    let f = harmonics.frequency;
    let periods = samples.duration() * f;
    if periods < MIN_PERIODS {
        return Err(refuse(format!(
            "{:.4} s holds {periods:.1} crank periods at {f:.3} Hz; at least {MIN_PERIODS} are needed",
            samples.duration()
        )));
    }
    if samples.rate < MIN_SAMPLES_PER_PERIOD * highest * f {
        return Err(refuse(format!(
            "a sample rate of {} Hz is below {MIN_SAMPLES_PER_PERIOD} x the highest harmonic fitted ({} x {f:.3} Hz = {:.1} Hz)",
            samples.rate,
            highest,
            highest * f
        )));
    }
    Ok(harmonics)
}

/// The parameters named in `names`, each one the model has and can fit (a
/// real parameter with a finite range).
pub fn fitted(names: &[&str]) -> Result<Vec<Param>, MasterError> {
    let mut params = Vec::new();
    for name in names {
        let param = Param::from_name(name).ok_or_else(|| {
            MasterError::Variable(compressor_physics::model::ModelError::unknown(name).to_string())
        })?;
        if params.contains(&param) {
            return Err(MasterError::Variable(format!("{name} is named twice")));
        }
        params.push(param);
    }
    if params.is_empty() {
        return Err(MasterError::Variable(
            "name at least one parameter to fit".to_string(),
        ));
    }
    Ok(params)
}

/// One record to calibrate to: its file and, when known, its crank speed [Hz].
#[derive(Clone, Debug)]
pub struct RecordFile {
    /// The CSV file.
    pub path: std::path::PathBuf,
    /// The crank speed, if known (else estimated from the record).
    pub speed: Option<f64>,
}

/// A calibration with the records it used.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Each record with its harmonics.
    pub records: Vec<(RecordFile, Harmonics)>,
    /// The fit.
    pub calibration: Calibration,
}

/// Fits `fitted` of `start` to the records `files` (accelerations in
/// `unit` unless their headers declare it, each cut to `window`).
pub fn calibrate_files(
    start: &Parameters,
    fitted: &[Param],
    files: &[RecordFile],
    unit: Option<Unit>,
    window: Option<(f64, f64)>,
) -> Result<Outcome, MasterError> {
    let orders = orders(start)?;
    let mut records = Vec::with_capacity(files.len());
    for file in files {
        let harmonics = analyse_record(&file.path, unit, window, &orders, file.speed)?;
        records.push((file.clone(), harmonics));
    }
    let harmonics: Vec<Harmonics> = records.iter().map(|(_, h)| h.clone()).collect();
    let calibration = calibrate(start, fitted, &harmonics).map_err(MasterError::Experiment)?;
    Ok(Outcome {
        records,
        calibration,
    })
}

/// The model's amplitudes at each record's speed and orders with the
/// fitted parameters and phases (what the plot overlays on the records).
pub fn fitted_amplitudes(outcome: &Outcome) -> Result<Vec<Vec<model::Amplitude>>, MasterError> {
    let c = &outcome.calibration;
    outcome
        .records
        .iter()
        .zip(&c.phases)
        .map(|((_, h), phi)| {
            let r = model::response(&c.parameters, h.frequency, &[])
                .map_err(|e| MasterError::Experiment(e.to_string()))?;
            Ok(h.orders
                .iter()
                .map(|order| {
                    let m = r.orders.iter().position(|o| o == order);
                    let rotation = num_complex::Complex64::from_polar(1.0, f64::from(*order) * phi);
                    m.map_or([num_complex::Complex64::new(0.0, 0.0); 3], |m| {
                        r.amplitudes[m].map(|a| a * rotation)
                    })
                })
                .collect())
        })
        .collect()
}

/// The calibrated preset: every parameter, with comments giving each
/// estimate, its interval and the records used.
pub fn preset_toml(outcome: &Outcome) -> String {
    let c = &outcome.calibration;
    let mut comment = String::from("calibrated by `suspension calibrate` to");
    for (file, h) in &outcome.records {
        comment.push_str(&format!(
            "\n#   {} ({:.4} Hz +- {:.1e})",
            file.path.display(),
            h.frequency,
            h.frequency_se
        ));
    }
    comment.push_str("\n# estimates (value +- standard error, 95 % interval):");
    for e in &c.estimates {
        comment.push_str(&format!(
            "\n#   {} = {:e} +- {:.2e}  [{:e}, {:e}]  (was {:e})",
            e.name, e.value, e.standard_error, e.interval.0, e.interval.1, e.initial
        ));
    }
    if let Some(w) = warning(c) {
        comment.push_str(&format!("\n# warning: {w}"));
    }
    let sets: Vec<String> = c
        .estimates
        .iter()
        .map(|e| format!("--set {}={:e}", e.name, e.value))
        .collect();
    comment.push_str(&format!(
        "\n# the same values on an FMU run: {}",
        sets.join(" ")
    ));
    compressor_physics::model::presets::to_toml(&c.parameters, &comment)
}
