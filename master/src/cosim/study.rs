//! The refrigerator system's co-simulation error against the exact coupled
//! solution (docs/cosim.md): the master's schemes at several communication
//! steps, the error of the cabinet force RMS and of the peak shell
//! acceleration over a start, a steady phase and a coast-down, and the
//! observed order of convergence.

use compressor_physics::model::cycle::coupled_through_cycle;
use compressor_physics::model::{DriveCycle, Parameters};

use crate::cosim::engine::{Algorithm, CoSimulation, CosimOptions, DEFAULT_TOLERANCE};
use crate::cosim::observe::SeriesObserver;
use crate::cosim::package::SspPackage;
use crate::experiment::Series;
use crate::MasterError;

/// What the study records, as `component.variable`: the cabinet force and
/// the shell sensor acceleration.
pub const RECORDED: [&str; 6] = [
    "housing.cabinet.Fx",
    "housing.cabinet.Fy",
    "housing.cabinet.Fz",
    "housing.shellSensor.ax",
    "housing.shellSensor.ay",
    "housing.shellSensor.az",
];

/// The communication steps of the study [s].
pub const STEPS: [f64; 5] = [2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4];

/// A master scheme: the stepping order and whether inputs are extrapolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scheme {
    /// Jacobi or Gauss–Seidel.
    pub algorithm: Algorithm,
    /// First-order input extrapolation.
    pub extrapolate: bool,
}

impl Scheme {
    /// The four schemes of the study.
    pub const ALL: [Scheme; 4] = [
        Scheme {
            algorithm: Algorithm::Jacobi,
            extrapolate: false,
        },
        Scheme {
            algorithm: Algorithm::Jacobi,
            extrapolate: true,
        },
        Scheme {
            algorithm: Algorithm::GaussSeidel,
            extrapolate: false,
        },
        Scheme {
            algorithm: Algorithm::GaussSeidel,
            extrapolate: true,
        },
    ];

    /// The scheme's name in tables.
    pub fn name(&self) -> &'static str {
        match (self.algorithm, self.extrapolate) {
            (Algorithm::Jacobi, false) => "Jacobi",
            (Algorithm::Jacobi, true) => "Jacobi + extrapolation",
            (Algorithm::GaussSeidel, false) => "Gauss-Seidel",
            (Algorithm::GaussSeidel, true) => "Gauss-Seidel + extrapolation",
        }
    }
}

/// The three phases of the cycle the metrics are taken over: `(name, from, to)` [s].
pub fn windows(cycle: &DriveCycle) -> [(&'static str, f64, f64); 3] {
    let off = cycle.on_time;
    [
        ("start", 0.0, 1.0_f64.min(off)),
        ("steady", (off - 2.0).max(0.0), off),
        ("coast-down", off, off + 1.5_f64.min(cycle.off_time)),
    ]
}

/// The metrics of one run: per window, the RMS of the cabinet force
/// `|F_cab|` [N] and the peak of the shell sensor acceleration `|a_S|`
/// [m/s^2], over the communication points in the window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// Cabinet force RMS per window.
    pub cabinet_rms: [f64; 3],
    /// Peak shell acceleration per window.
    pub shell_peak: [f64; 3],
}

impl Metrics {
    /// The metrics of `time` with `rows[k] = [Fx, Fy, Fz, ax, ay, az]`.
    pub fn of(time: &[f64], rows: &[[f64; 6]], windows: &[(&str, f64, f64); 3]) -> Metrics {
        let mut cabinet_rms = [0.0; 3];
        let mut shell_peak = [0.0; 3];
        for (w, (_, from, to)) in windows.iter().enumerate() {
            let (mut sum, mut count, mut peak) = (0.0, 0usize, 0.0f64);
            for (t, r) in time.iter().zip(rows) {
                // A small slack so that the window's ends are the same points at every step.
                if *t >= from - 1e-9 && *t < to - 1e-9 {
                    sum += r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                    count += 1;
                    peak = peak.max((r[3] * r[3] + r[4] * r[4] + r[5] * r[5]).sqrt());
                }
            }
            cabinet_rms[w] = (sum / count.max(1) as f64).sqrt();
            shell_peak[w] = peak;
        }
        Metrics {
            cabinet_rms,
            shell_peak,
        }
    }

    /// From a recorded series of [`RECORDED`].
    pub fn of_series(
        series: &Series,
        windows: &[(&str, f64, f64); 3],
    ) -> Result<Metrics, MasterError> {
        let columns = RECORDED
            .iter()
            .map(|n| {
                series
                    .column(n)
                    .ok_or_else(|| MasterError::Experiment(format!("the run did not record {n}")))
            })
            .collect::<Result<Vec<&[f64]>, MasterError>>()?;
        let rows: Vec<[f64; 6]> = (0..series.time.len())
            .map(|i| std::array::from_fn(|k| columns[k][i]))
            .collect();
        Ok(Metrics::of(&series.time, &rows, windows))
    }

    /// The largest relative errors against `reference`: (cabinet RMS, shell peak).
    pub fn errors(&self, reference: &Metrics) -> (f64, f64) {
        let worst = |a: &[f64; 3], b: &[f64; 3]| {
            a.iter()
                .zip(b)
                .map(|(x, r)| ((x - r) / r).abs())
                // A NaN (a failed metric or a zero reference) stays visible.
                .fold(0.0, |m: f64, e| {
                    if m.is_nan() || e.is_nan() {
                        f64::NAN
                    } else {
                        m.max(e)
                    }
                })
        };
        (
            worst(&self.cabinet_rms, &reference.cabinet_rms),
            worst(&self.shell_peak, &reference.shell_peak),
        )
    }
}

/// Fine exact steps per reference sample at the finest communication step.
const REFERENCE_FINE: usize = 8;

/// The reference metrics: the coupled library model through the cycle,
/// sampled every `sample_step` (a divisor of every step of [`STEPS`]).
pub fn reference(
    params: &Parameters,
    stop: f64,
    sample_step: f64,
) -> Result<(Vec<f64>, Vec<[f64; 6]>), MasterError> {
    let samples = (stop / sample_step).round() as usize;
    let run = coupled_through_cycle(params, sample_step, samples, REFERENCE_FINE)?;
    let time = run.iter().map(|(t, _)| *t).collect();
    let rows = run
        .iter()
        .map(|(_, o)| {
            let (f, a) = (o.shell.cabinet, o.shell.sensor_acc);
            [f[0], f[1], f[2], a[0], a[1], a[2]]
        })
        .collect();
    Ok((time, rows))
}

/// The reference metrics at the communication points of step `h`.
pub fn reference_at(
    reference: &(Vec<f64>, Vec<[f64; 6]>),
    sample_step: f64,
    h: f64,
    windows: &[(&str, f64, f64); 3],
) -> Metrics {
    let every = (h / sample_step).round().max(1.0) as usize;
    let (time, rows): (Vec<f64>, Vec<[f64; 6]>) = reference
        .0
        .iter()
        .zip(&reference.1)
        .step_by(every)
        .map(|(t, r)| (*t, *r))
        .unzip();
    Metrics::of(&time, &rows, windows)
}

/// Runs `package` with `scheme` at step `h` to `stop` and returns its metrics.
pub fn run_scheme(
    package: &SspPackage,
    scheme: Scheme,
    h: f64,
    stop: f64,
    windows: &[(&str, f64, f64); 3],
) -> Result<Metrics, MasterError> {
    let options = CosimOptions {
        start: 0.0,
        stop,
        step: h,
        algorithm: scheme.algorithm,
        extrapolate: scheme.extrapolate,
        record: RECORDED.iter().map(|s| s.to_string()).collect(),
        tolerance: DEFAULT_TOLERANCE,
    };
    let mut observer = SeriesObserver::default();
    CoSimulation::new(package)?.run(&options, &mut observer)?;
    Metrics::of_series(&observer.series, windows)
}

/// One scheme's errors at every step of [`STEPS`]: (cabinet RMS, shell peak).
#[derive(Clone, Debug, PartialEq)]
pub struct SchemeErrors {
    /// The scheme.
    pub scheme: Scheme,
    /// Its errors, in the order of [`STEPS`].
    pub errors: Vec<(f64, f64)>,
}

/// The observed order between consecutive steps (halved): `log2(e(h) / e(h/2))`.
pub fn orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// The whole study: every scheme at every step, against the reference.
pub fn study(package: &SspPackage, params: &Parameters) -> Result<Vec<SchemeErrors>, MasterError> {
    let cycle = DriveCycle::new(params);
    let windows = windows(&cycle);
    let stop = windows[2].2;
    let finest = STEPS[STEPS.len() - 1];
    let reference = reference(params, stop, finest)?;
    Scheme::ALL
        .iter()
        .map(|scheme| {
            let errors = STEPS
                .iter()
                .map(|h| {
                    let exact = reference_at(&reference, finest, *h, &windows);
                    Ok(run_scheme(package, *scheme, *h, stop, &windows)?.errors(&exact))
                })
                .collect::<Result<Vec<_>, MasterError>>()?;
            Ok(SchemeErrors {
                scheme: *scheme,
                errors,
            })
        })
        .collect()
}

/// The study as a Markdown table: per scheme and step the two errors, and
/// the observed orders.
pub fn markdown(results: &[SchemeErrors]) -> String {
    let mut text = String::from("| h [ms] |");
    for r in results {
        text += &format!(" {} |", r.scheme.name());
    }
    text += "\n|---|";
    for _ in results {
        text += "---|";
    }
    text += "\n";
    for (i, h) in STEPS.iter().enumerate() {
        text += &format!("| {} |", h * 1e3);
        for r in results {
            let (f, a) = r.errors[i];
            text += &format!(" {f:.2e} / {a:.2e} |");
        }
        text += "\n";
    }
    text += "| observed order |";
    for r in results {
        let f: Vec<f64> = r.errors.iter().map(|e| e.0).collect();
        let a: Vec<f64> = r.errors.iter().map(|e| e.1).collect();
        let show = |o: Vec<f64>| {
            o.iter()
                .map(|x| format!("{x:.2}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        text += &format!(" {} / {} |", show(orders(&f)), show(orders(&a)));
    }
    text.push('\n');
    text
}
