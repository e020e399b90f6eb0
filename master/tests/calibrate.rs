//! Calibration to records made through the CompressorSuspension FMU (its
//! Co-Simulation run by the master, not the library's own steady state),
//! with known parameter changes, seeded sensor noise, a DC offset and 10 s
//! per record: coverage of the 95 % intervals over 50 seeds, units, sample
//! rates, and every refusal of `suspension calibrate`.

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use compressor_physics::model::params::{Param, Parameters};
use compressor_physics::model::presets;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use suspension_master::calibrate::{self, gaussian, Harmonics, Samples};
use suspension_master::experiment::{Outputs, SeriesRecorder};
use suspension_master::importer::session::assignment;
use suspension_master::{run, Experiment, Fmu, Session};

/// The parameters the records' compressor differs in, and by what factor.
const CHANGES: [(Param, f64); 3] = [
    (Param::BodyIxx, 1.1),
    (Param::DampingBeta, 0.6),
    (Param::UnbalanceMoment, 1.25),
];
const SPEEDS: [f64; 3] = [40.0, 50.0, 60.0];
/// Sensor noise [m/s^2] (about 1 % of the signal) and the DC offset.
const NOISE: f64 = 0.05;
const OFFSET: [f64; 3] = [0.2, -0.1, 0.05];

fn start() -> Parameters {
    presets::load("paper").unwrap()
}

fn truth() -> Parameters {
    let mut p = start();
    for (param, factor) in CHANGES {
        p.set(param, p[param] * factor).unwrap();
    }
    p
}

/// The sensor accelerations of the FMU run at `speed` for 10 s at `rate`,
/// the changed parameters set, in its periodic steady state.
fn fmu_run(speed: f64, rate: f64) -> [Vec<f64>; 3] {
    let fmu = Fmu::open(common::fmu()).unwrap();
    let truth = truth();
    let mut experiment = Experiment::new(0.0, 10.0, 1.0 / rate);
    let mut sets = vec![("crank.speed".to_string(), speed.to_string())];
    for (param, _) in CHANGES {
        sets.push((param.name().to_string(), format!("{:e}", truth[param])));
    }
    experiment.assignments = sets
        .iter()
        .map(|(n, v)| assignment(&fmu, n, v).unwrap())
        .collect();
    let outputs = Outputs::named(&fmu, &["sensor.ax", "sensor.ay", "sensor.az"]).unwrap();
    let mut recorder = SeriesRecorder::new(outputs);
    let mut session = Session::new(&fmu, "calibrate").unwrap();
    run(&mut session, &experiment, &mut recorder).unwrap();
    let mut columns = recorder.series.columns.into_iter();
    // The last sample is the run's end: one sample fewer keeps whole steps.
    std::array::from_fn(|_| {
        let mut c = columns.next().unwrap();
        c.pop();
        c
    })
}

/// The FMU's clean runs at each speed, made once per sample rate.
fn clean(rate: f64) -> &'static Vec<[Vec<f64>; 3]> {
    use std::sync::OnceLock;
    static AT_5K: OnceLock<Vec<[Vec<f64>; 3]>> = OnceLock::new();
    static AT_25K6: OnceLock<Vec<[Vec<f64>; 3]>> = OnceLock::new();
    let cell = if rate == 5000.0 { &AT_5K } else { &AT_25K6 };
    cell.get_or_init(|| SPEEDS.iter().map(|s| fmu_run(*s, rate)).collect())
}

/// A record: a clean run with the offset and seeded noise.
fn noisy(clean: &[Vec<f64>; 3], rate: f64, rng: &mut ChaCha8Rng) -> Samples {
    let axes = std::array::from_fn(|axis| {
        clean[axis]
            .iter()
            .map(|y| y + OFFSET[axis] + NOISE * gaussian(rng))
            .collect()
    });
    Samples { rate, axes }
}

fn harmonics_of(samples: &Samples) -> Harmonics {
    calibrate::harmonics::analyse(samples, &[1, 2], calibrate::SEARCH, None).unwrap()
}

fn fitted() -> Vec<Param> {
    CHANGES.iter().map(|c| c.0).collect()
}

#[test]
fn over_fifty_seeds_the_95_percent_intervals_cover_the_truth_and_the_unseen_is_flagged() {
    let truth = truth();
    let clean = clean(5000.0);
    // body.Izz besides: the crank force never turns the body about z, so
    // no record of the sensor determines it, and every fit must say so.
    let fitted: Vec<Param> = fitted().into_iter().chain([Param::BodyIzz]).collect();
    let mut covered = [0usize; 3];
    let seeds = 50;
    for seed in 0..seeds {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let records: Vec<Harmonics> = clean
            .iter()
            .map(|c| harmonics_of(&noisy(c, 5000.0, &mut rng)))
            .collect();
        for (h, speed) in records.iter().zip(SPEEDS) {
            assert!(
                (h.frequency - speed).abs() < 1e-3,
                "seed {seed}: {} Hz",
                h.frequency
            );
        }
        let c = calibrate::calibrate(&start(), &fitted, &records).unwrap();
        assert_eq!(c.undetermined.len(), 1, "seed {seed}: {:?}", c.undetermined);
        assert_eq!(
            c.undetermined[0].combination[0].0, "body.Izz",
            "seed {seed}"
        );
        for (k, e) in c.estimates.iter().take(CHANGES.len()).enumerate() {
            let value = truth[CHANGES[k].0];
            if e.interval.0 <= value && value <= e.interval.1 {
                covered[k] += 1;
            }
        }
    }
    for (k, count) in covered.iter().enumerate() {
        assert!(
            *count as f64 >= 0.9 * seeds as f64,
            "{}: the 95 % interval covered the truth in {count} of {seeds} fits",
            CHANGES[k].0.name()
        );
    }
}

#[test]
fn a_record_in_g_gives_the_estimates_of_the_same_record_in_metres_per_second_squared() {
    let dir = tempfile::tempdir().unwrap();
    let clean = clean(5000.0);
    let mut rng = ChaCha8Rng::seed_from_u64(77);
    let mut files = [Vec::new(), Vec::new()];
    for (k, c) in clean.iter().enumerate() {
        let samples = noisy(c, 5000.0, &mut rng);
        for (unit, scale, list) in [("m/s2", 1.0, 0usize), ("g", calibrate::records::G, 1)] {
            let path = dir.path().join(format!("r{k}-{}.csv", list));
            write_record(&path, &samples, unit, scale);
            files[list].push(calibrate::RecordFile { path, speed: None });
        }
    }
    let si = calibrate::calibrate_files(&start(), &fitted(), &files[0], None, None).unwrap();
    let g = calibrate::calibrate_files(&start(), &fitted(), &files[1], None, None).unwrap();
    for (a, b) in si
        .calibration
        .estimates
        .iter()
        .zip(&g.calibration.estimates)
    {
        assert!(
            (a.value - b.value).abs() <= 1e-6 * a.standard_error,
            "{a:?} {b:?}"
        );
        assert!((a.standard_error - b.standard_error).abs() <= 1e-6 * a.standard_error);
    }
}

#[test]
fn records_at_5_and_25_6_khz_give_estimates_within_each_other_s_intervals() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let fits: Vec<_> = [5000.0, 25600.0]
        .iter()
        .map(|rate| {
            let records: Vec<Harmonics> = clean(*rate)
                .iter()
                .map(|c| harmonics_of(&noisy(c, *rate, &mut rng)))
                .collect();
            calibrate::calibrate(&start(), &fitted(), &records).unwrap()
        })
        .collect();
    let truth = truth();
    for (k, (a, b)) in fits[0].estimates.iter().zip(&fits[1].estimates).enumerate() {
        let value = truth[CHANGES[k].0];
        for e in [a, b] {
            assert!(
                e.interval.0 <= value && value <= e.interval.1,
                "{e:?} against {value}"
            );
        }
        // Independent noise: the two agree within three of their joint errors.
        let joint = a.standard_error.hypot(b.standard_error);
        assert!((a.value - b.value).abs() <= 3.0 * joint, "{a:?} {b:?}");
        // More samples, the same noise: a smaller interval.
        assert!(b.standard_error < a.standard_error, "{a:?} {b:?}");
    }
}

/// `samples` as a CSV of time and accelerations in `unit` (values divided
/// by `scale`), declared in the header.
fn write_record(path: &Path, samples: &Samples, unit: &str, scale: f64) {
    let mut text = format!("time,ax [{unit}],ay [{unit}],az [{unit}]\n");
    for k in 0..samples.len() {
        text.push_str(&format!(
            "{},{},{},{}\n",
            k as f64 / samples.rate,
            samples.axes[0][k] / scale,
            samples.axes[1][k] / scale,
            samples.axes[2][k] / scale
        ));
    }
    std::fs::write(path, text).unwrap();
}

fn suspension() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_suspension"))
}

#[test]
fn every_bad_record_is_refused_with_one_line_a_non_zero_exit_and_no_file_written() {
    let dir = tempfile::tempdir().unwrap();
    let short = Samples {
        rate: 5000.0,
        axes: std::array::from_fn(|axis| clean(5000.0)[1][axis][..1500].to_vec()),
    };
    let coarse = Samples {
        rate: 125.0,
        axes: std::array::from_fn(|axis| {
            clean(5000.0)[1][axis].iter().step_by(40).copied().collect()
        }),
    };
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "nonuniform.csv",
            "time,ax [g],ay [g],az [g]\n0,1,2,3\n0.001,1,2,3\n0.0025,1,2,3\n0.003,1,2,3\n".into(),
            "line 4: the sampling is not uniform",
        ),
        (
            "backwards.csv",
            "time,ax [g],ay [g],az [g]\n0,1,2,3\n0.002,1,2,3\n0.001,1,2,3\n".into(),
            "line 4: time 0.001 s is not after the previous 0.002 s",
        ),
        (
            "nan.csv",
            "time,ax [g],ay [g],az [g]\n0,1,2,3\n0.001,NaN,2,3\n".into(),
            "line 3: field 2 (ax) is NaN",
        ),
        (
            "empty.csv",
            "time,ax [g],ay [g],az [g]\n0,1,2,3\n0.001,1,,3\n".into(),
            "line 3: field 3 (ay) is empty",
        ),
        (
            "columns.csv",
            "time,ax [g],ay [g]\n0,1,2\n".into(),
            "line 1: no column 'az'",
        ),
        (
            "undeclared.csv",
            "time,ax,ay,az\n0,1,2,3\n".into(),
            "unit is not declared",
        ),
    ];
    let mut written = Vec::new();
    for (name, text, _) in &cases {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        written.push(path);
    }
    let short_path = dir.path().join("short.csv");
    write_record(&short_path, &short, "m/s2", 1.0);
    let coarse_path = dir.path().join("coarse.csv");
    write_record(&coarse_path, &coarse, "m/s2", 1.0);
    let expectations: Vec<(&PathBuf, &str)> = written
        .iter()
        .zip(cases.iter().map(|c| c.2))
        .chain([
            (&short_path, "crank periods at"),
            (&coarse_path, "below 4 x the highest harmonic"),
        ])
        .collect();
    for (path, expected) in expectations {
        let output = dir.path().join("calibrated.toml");
        let done = Command::new(suspension())
            .arg("calibrate")
            .arg("--measured")
            .arg(path)
            .args(["--fit", "body.Ixx", "-o"])
            .arg(&output)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&done.stderr);
        assert!(!done.status.success(), "{}: accepted", path.display());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(expected), "{expected}: {stderr}");
        assert!(
            stderr.contains(path.file_name().unwrap().to_str().unwrap()),
            "{stderr}"
        );
        assert!(!output.exists(), "{}: a preset was written", path.display());
    }
}

#[test]
fn the_command_writes_a_preset_that_report_accepts_as_it_is() {
    let dir = tempfile::tempdir().unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut args = vec!["calibrate".to_string()];
    for (k, c) in clean(5000.0).iter().enumerate() {
        let path = dir.path().join(format!("rec{k}.csv"));
        write_record(&path, &noisy(c, 5000.0, &mut rng), "m/s2", 1.0);
        args.push("--measured".into());
        args.push(path.display().to_string());
    }
    let preset = dir.path().join("calibrated.toml");
    args.extend([
        "--fit".into(),
        "body.Ixx,damping.beta,unbalance.me".into(),
        "-o".into(),
    ]);
    args.push(preset.display().to_string());
    let done = Command::new(suspension()).args(&args).output().unwrap();
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    let text = std::fs::read_to_string(&preset).unwrap();
    assert!(
        text.contains("# estimates") && text.contains("rec0.csv"),
        "{text}"
    );
    // The comments give the values as the --set arguments of an FMU run.
    let sets = text
        .lines()
        .find_map(|l| l.strip_prefix("# the same values on an FMU run: "))
        .expect("a --set line");
    let mut simulate = Command::new(suspension());
    simulate
        .arg("simulate")
        .arg(common::fmu())
        .args(["--stop", "0.01", "-o", "/dev/null"]);
    simulate.args(sets.split_whitespace());
    let done = simulate.output().unwrap();
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    let report = Command::new(suspension())
        .args(["report", "--json", "--preset"])
        .arg(&preset)
        .output()
        .unwrap();
    assert!(
        report.status.success(),
        "{}",
        String::from_utf8_lossy(&report.stderr)
    );
    let loaded = presets::load(preset.to_str().unwrap()).unwrap();
    for (param, _) in CHANGES {
        let t = truth()[param];
        assert!(
            (loaded[param] - t).abs() < 0.05 * t.abs(),
            "{}: {} vs {t}",
            param.name(),
            loaded[param]
        );
    }
}
