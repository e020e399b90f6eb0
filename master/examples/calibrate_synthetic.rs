//! Calibration from synthetic bench records, as docs/calibrate.md shows it:
//! records made through the CompressorSuspension FMU at 40, 50 and 60 Hz
//! from the `paper` preset with known changes (body.Ixx +10 %,
//! damping.beta -40 %, unbalance.me +25 %), sensor noise of 0.05 m/s2 and
//! a DC offset, 10 s at 5 kHz each; then `calibrate_files` recovers the
//! changes with their intervals, and a single 50 Hz record shows what one
//! speed cannot determine.
//!
//! `cargo run --release -p suspension-master --example calibrate_synthetic [FMU]`

use compressor_physics::model::params::Param;
use compressor_physics::model::presets;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use suspension_master::calibrate::{self, gaussian, RecordFile};
use suspension_master::experiment::{Outputs, SeriesRecorder};
use suspension_master::importer::session::assignment;
use suspension_master::{package, run, Experiment, Fmu, MasterError, Session};

const RATE: f64 = 5000.0;
const CHANGES: [(Param, f64); 3] = [
    (Param::BodyIxx, 1.1),
    (Param::DampingBeta, 0.6),
    (Param::UnbalanceMoment, 1.25),
];

fn main() -> Result<(), MasterError> {
    let path = package::given_or_built("calibrate-example.fmu")?;
    let fmu = Fmu::open(&path)?;
    let start = presets::load("paper").map_err(|e| MasterError::Experiment(e.to_string()))?;
    let mut truth = start.clone();
    for (param, factor) in CHANGES {
        truth
            .set(param, start[param] * factor)
            .map_err(|e| MasterError::Experiment(e.to_string()))?;
    }
    let dir = tempfile::tempdir().map_err(|e| MasterError::Experiment(e.to_string()))?;
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let mut files = Vec::new();
    for speed in [40.0, 50.0, 60.0] {
        let mut experiment = Experiment::new(0.0, 10.0, 1.0 / RATE);
        let mut sets = vec![assignment(&fmu, "crank.speed", &speed.to_string())?];
        for (param, _) in CHANGES {
            sets.push(assignment(
                &fmu,
                param.name(),
                &format!("{:e}", truth[param]),
            )?);
        }
        experiment.assignments = sets;
        let outputs = Outputs::named(&fmu, &["sensor.ax", "sensor.ay", "sensor.az"])?;
        let mut recorder = SeriesRecorder::new(outputs);
        run(
            &mut Session::new(&fmu, "bench")?,
            &experiment,
            &mut recorder,
        )?;
        let series = recorder.series;
        let mut text = String::from("time,ax [m/s2],ay [m/s2],az [m/s2]\n");
        for k in 0..series.time.len() - 1 {
            text.push_str(&format!("{}", k as f64 / RATE));
            for (axis, offset) in [0.2, -0.1, 0.05].iter().enumerate() {
                let y = series.columns[axis][k] + offset + 0.05 * gaussian(&mut rng);
                text.push_str(&format!(",{y}"));
            }
            text.push('\n');
        }
        let file = dir.path().join(format!("bench-{speed}Hz.csv"));
        std::fs::write(&file, text).map_err(|e| MasterError::Experiment(e.to_string()))?;
        files.push(RecordFile {
            path: file,
            speed: None,
        });
    }
    let fitted: Vec<Param> = CHANGES.iter().map(|c| c.0).collect();
    let outcome = calibrate::calibrate_files(&start, &fitted, &files, None, None)?;
    println!("three records, 40, 50 and 60 Hz:");
    println!("parameter        true           fitted         std. error   95 % interval");
    for (e, (param, _)) in outcome.calibration.estimates.iter().zip(CHANGES) {
        println!(
            "{:<16} {:<14.6e} {:<14.6e} {:<12.3e} [{:.6e}, {:.6e}]",
            e.name, truth[param], e.value, e.standard_error, e.interval.0, e.interval.1
        );
    }
    println!(
        "condition number {:.2}, chi-square per degree of freedom {:.3}, {}",
        outcome.calibration.condition,
        outcome.calibration.reduced_chi_square,
        calibrate::warning(&outcome.calibration).unwrap_or_else(|| "all determined".to_string())
    );
    // One 50 Hz record, and body.Izz added to the fit.
    let one = [files[1].clone()];
    let more: Vec<Param> = fitted.iter().copied().chain([Param::BodyIzz]).collect();
    let single = calibrate::calibrate_files(&start, &more, &one, None, None)?;
    println!(
        "\none record at 50 Hz, body.Izz fitted too: condition number {:.2e}; {}",
        single.calibration.condition,
        calibrate::warning(&single.calibration).unwrap_or_else(|| "all determined".to_string())
    );
    Ok(())
}
