//! Calibration benchmark: `cargo bench -p suspension-master --bench calibrate`.
//!
//! One calibration of four parameters (body.Ixx, damping.beta,
//! unbalance.me, sensor.z) from three 10 s records at 25.6 kHz (40, 50 and
//! 60 Hz; made from the model's steady state with noise and an offset),
//! best of 5: from the samples in memory (the harmonic analysis of the
//! three records and the fit), and from the CSV files (the same plus
//! reading 768,000 rows). Target: under 1 s.

use std::time::Instant;

use compressor_physics::model::params::Param;
use compressor_physics::model::presets;
use num_complex::Complex64;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use suspension_master::calibrate::{self, gaussian, model, RecordFile, Samples};

const RATE: f64 = 25600.0;
const FITTED: [Param; 4] = [
    Param::BodyIxx,
    Param::DampingBeta,
    Param::UnbalanceMoment,
    Param::SensorZ,
];

fn record(speed: f64, rng: &mut ChaCha8Rng) -> Samples {
    let mut truth = presets::load("paper").unwrap();
    truth
        .set(Param::BodyIxx, 1.1 * truth[Param::BodyIxx])
        .unwrap();
    let r = model::response(&truth, speed, &[]).unwrap();
    let n = (10.0 * RATE) as usize;
    let axes = std::array::from_fn(|axis| {
        (0..n)
            .map(|k| {
                let theta = std::f64::consts::TAU * speed * k as f64 / RATE + 0.3;
                let mut y = 0.1;
                for (order, a) in r.orders.iter().zip(&r.amplitudes) {
                    y += (a[axis] * Complex64::from_polar(1.0, f64::from(*order) * theta)).re;
                }
                y + 0.05 * gaussian(rng)
            })
            .collect()
    });
    Samples { rate: RATE, axes }
}

fn main() {
    let start = presets::load("paper").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let records: Vec<Samples> = [40.0, 50.0, 60.0]
        .iter()
        .map(|s| record(*s, &mut rng))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let files: Vec<RecordFile> = records
        .iter()
        .enumerate()
        .map(|(k, samples)| {
            let path = dir.path().join(format!("rec{k}.csv"));
            let mut text = String::from("time,ax [m/s2],ay [m/s2],az [m/s2]\n");
            for i in 0..samples.len() {
                text.push_str(&format!(
                    "{},{},{},{}\n",
                    i as f64 / RATE,
                    samples.axes[0][i],
                    samples.axes[1][i],
                    samples.axes[2][i]
                ));
            }
            std::fs::write(&path, text).unwrap();
            RecordFile { path, speed: None }
        })
        .collect();
    let orders = calibrate::orders(&start).unwrap();
    let mut in_memory = f64::INFINITY;
    let mut from_files = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        let harmonics: Vec<_> = records
            .iter()
            .map(|s| calibrate::harmonics::analyse(s, &orders, calibrate::SEARCH, None).unwrap())
            .collect();
        let c = calibrate::calibrate(&start, &FITTED, &harmonics).unwrap();
        in_memory = in_memory.min(t.elapsed().as_secs_f64());
        std::hint::black_box(c);
        let t = Instant::now();
        let outcome = calibrate::calibrate_files(&start, &FITTED, &files, None, None).unwrap();
        from_files = from_files.min(t.elapsed().as_secs_f64());
        std::hint::black_box(outcome);
    }
    println!(
        "calibration, 4 parameters, three 10 s records at 25.6 kHz: {in_memory:.3} s from the samples, \
         {from_files:.3} s from the CSV files (best of 5; target < 1 s)"
    );
}
