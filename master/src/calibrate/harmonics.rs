//! The crank harmonics of a steady-state record: the fundamental's
//! frequency estimated from the record itself (the spectrum's peak, then a
//! Gauss-Newton refinement of the least-squares fit), and each axis's
//! complex amplitude at the crank orders by linear least squares with a DC
//! offset, with the noise left over and the amplitudes' standard errors.
//!
//! A fitted axis is `y(t) = c + sum_h Re(A_h e^{i h 2 pi f t})`, t from the
//! record's first sample.

use num_complex::Complex64;
use rustfft::FftPlanner;

/// A record's three sensor accelerations [m/s^2], sampled uniformly.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    /// Samples per second [Hz].
    pub rate: f64,
    /// x, y, z accelerations [m/s^2], equally long.
    pub axes: [Vec<f64>; 3],
}

impl Samples {
    /// Number of samples per axis.
    pub fn len(&self) -> usize {
        self.axes[0].len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Record length [s] (samples times the sample period).
    pub fn duration(&self) -> f64 {
        self.len() as f64 / self.rate
    }
}

/// The harmonics of one record.
#[derive(Clone, Debug, PartialEq)]
pub struct Harmonics {
    /// Crank frequency [Hz].
    pub frequency: f64,
    /// Its standard error [Hz].
    pub frequency_se: f64,
    /// The crank orders fitted, ascending.
    pub orders: Vec<u32>,
    /// Per order, the complex amplitude of each axis [m/s^2].
    pub amplitudes: Vec<[Complex64; 3]>,
    /// Per order and axis, the standard error of the amplitude's real and
    /// of its imaginary part [m/s^2].
    pub amplitude_se: Vec<[f64; 3]>,
    /// The DC offset of each axis [m/s^2].
    pub offsets: [f64; 3],
    /// The standard deviation of what the fit leaves, per axis [m/s^2].
    pub noise: [f64; 3],
}

/// Everything the least-squares fit at one frequency gives.
struct LinearFit {
    /// Per axis: offset, then (cos, sin) coefficients per order.
    coefficients: [Vec<f64>; 3],
    /// Residual sum of squares per axis.
    residual: [f64; 3],
    /// Diagonal of (X^T X)^-1: the coefficients' variance per unit noise.
    variance: Vec<f64>,
    /// (X^T X)^-1, row-major.
    inverse: Vec<f64>,
}

/// `(cos(h w t_n), sin(h w t_n))` for each order `h` and sample `n`,
/// computed in blocks with a rotation recurrence re-anchored every block
/// (so that the error stays at a few ulps over any record length).
fn for_each_sample(
    n: usize,
    omega_dt: f64,
    orders: &[u32],
    mut visit: impl FnMut(usize, &[(f64, f64)]),
) {
    const BLOCK: usize = 256;
    let mut basis = vec![(0.0, 0.0); orders.len()];
    let steps: Vec<(f64, f64)> = orders
        .iter()
        .map(|h| {
            let a = f64::from(*h) * omega_dt;
            (a.cos(), a.sin())
        })
        .collect();
    for k in 0..n {
        if k % BLOCK == 0 {
            for (b, h) in basis.iter_mut().zip(orders) {
                let a = f64::from(*h) * omega_dt * k as f64;
                *b = (a.cos(), a.sin());
            }
        }
        visit(k, &basis);
        for (b, (c, s)) in basis.iter_mut().zip(&steps) {
            *b = (b.0 * c - b.1 * s, b.0 * s + b.1 * c);
        }
    }
}

/// Solves the symmetric positive definite system `a x = b` (Cholesky),
/// and gives `a^-1` (row-major); `None` when `a` is singular.
fn solve_normal(a: &[f64], m: usize, rhs: &[Vec<f64>]) -> Option<(Vec<Vec<f64>>, Vec<f64>)> {
    let matrix = nalgebra::DMatrix::from_row_slice(m, m, a);
    let cholesky = matrix.cholesky()?;
    let solutions = rhs
        .iter()
        .map(|b| {
            cholesky
                .solve(&nalgebra::DVector::from_column_slice(b))
                .as_slice()
                .to_vec()
        })
        .collect();
    let inverse = cholesky.inverse();
    Some((
        solutions,
        (0..m * m).map(|k| inverse[(k / m, k % m)]).collect(),
    ))
}

/// The least-squares fit of the offset and the orders at frequency `f`.
fn linear_fit(samples: &Samples, orders: &[u32], f: f64) -> Option<LinearFit> {
    let m = 1 + 2 * orders.len();
    let dt = 1.0 / samples.rate;
    let mut normal = vec![0.0; m * m];
    let mut projections = [vec![0.0; m], vec![0.0; m], vec![0.0; m]];
    let mut row = vec![0.0; m];
    for_each_sample(
        samples.len(),
        std::f64::consts::TAU * f * dt,
        orders,
        |k, basis| {
            row[0] = 1.0;
            for (j, (c, s)) in basis.iter().enumerate() {
                row[1 + 2 * j] = *c;
                row[2 + 2 * j] = *s;
            }
            for i in 0..m {
                for j in i..m {
                    normal[i * m + j] += row[i] * row[j];
                }
            }
            for (axis, projection) in projections.iter_mut().enumerate() {
                let y = samples.axes[axis][k];
                for (p, x) in projection.iter_mut().zip(&row) {
                    *p += x * y;
                }
            }
        },
    );
    for i in 0..m {
        for j in 0..i {
            normal[i * m + j] = normal[j * m + i];
        }
    }
    let (solutions, inverse) = solve_normal(&normal, m, &projections)?;
    let variance = (0..m).map(|i| inverse[i * m + i]).collect();
    let mut residual = [0.0; 3];
    for axis in 0..3 {
        // |y - X c|^2 = y^T y - c^T X^T y at the least-squares solution.
        let yy: f64 = samples.axes[axis].iter().map(|y| y * y).sum();
        let explained: f64 = solutions[axis]
            .iter()
            .zip(&projections[axis])
            .map(|(c, p)| c * p)
            .sum();
        residual[axis] = (yy - explained).max(0.0);
    }
    let coefficients = [
        solutions[0].clone(),
        solutions[1].clone(),
        solutions[2].clone(),
    ];
    Some(LinearFit {
        coefficients,
        residual,
        variance,
        inverse,
    })
}

/// The spectrum's strongest frequency in `[low, high]` [Hz] (all three
/// axes' power added, their means removed), refined by a parabola through
/// the peak's bins.
fn spectral_peak(samples: &Samples, low: f64, high: f64) -> Option<f64> {
    let n = samples.len();
    let size = (2 * n).next_power_of_two();
    let fft = FftPlanner::new().plan_fft_forward(size);
    let mut power = vec![0.0; size / 2];
    for axis in &samples.axes {
        let mean = axis.iter().sum::<f64>() / n as f64;
        let mut buffer: Vec<Complex64> = axis
            .iter()
            .map(|y| Complex64::new(y - mean, 0.0))
            .chain(std::iter::repeat_n(Complex64::new(0.0, 0.0), size - n))
            .collect();
        fft.process(&mut buffer);
        for (p, c) in power.iter_mut().zip(&buffer) {
            *p += c.norm_sqr();
        }
    }
    let bin = samples.rate / size as f64;
    let first = ((low / bin).ceil() as usize).max(1);
    let last = ((high / bin).floor() as usize).min(power.len() - 2);
    let peak = (first..=last).max_by(|a, b| power[*a].total_cmp(&power[*b]))?;
    let (a, b, c) = (power[peak - 1].ln(), power[peak].ln(), power[peak + 1].ln());
    let denominator = a - 2.0 * b + c;
    let offset = if denominator.abs() > 0.0 {
        (0.5 * (a - c) / denominator).clamp(-0.5, 0.5)
    } else {
        0.0
    };
    Some((peak as f64 + offset) * bin)
}

/// The Gauss-Newton step's terms in the frequency, summed over the axes,
/// for the least-squares problem with the coefficients projected out
/// (variable projection): `(J^T r, J_perp^T J_perp)`, `J` the fitted
/// model's derivative in `f` and `J_perp` its part orthogonal to the
/// regressors (`r` is orthogonal to them already). Without the projection
/// the step ignores that a frequency change is partly a phase change, and
/// converges only linearly.
fn frequency_gradient(samples: &Samples, orders: &[u32], f: f64, fit: &LinearFit) -> (f64, f64) {
    let dt = 1.0 / samples.rate;
    let m = 1 + 2 * orders.len();
    let (mut jr, mut jj) = (0.0, 0.0);
    let mut cross = [vec![0.0; m], vec![0.0; m], vec![0.0; m]];
    for_each_sample(
        samples.len(),
        std::f64::consts::TAU * f * dt,
        orders,
        |k, basis| {
            let t = k as f64 * dt;
            for ((c, samples_of), x) in fit
                .coefficients
                .iter()
                .zip(&samples.axes)
                .zip(cross.iter_mut())
            {
                let mut model = c[0];
                let mut derivative = 0.0;
                for (j, ((cos, sin), h)) in basis.iter().zip(orders).enumerate() {
                    let (a, b) = (c[1 + 2 * j], c[2 + 2 * j]);
                    model += a * cos + b * sin;
                    let rate = std::f64::consts::TAU * f64::from(*h) * t;
                    derivative += rate * (-a * sin + b * cos);
                }
                let residual = samples_of[k] - model;
                jr += derivative * residual;
                jj += derivative * derivative;
                x[0] += derivative;
                for (j, (cos, sin)) in basis.iter().enumerate() {
                    x[1 + 2 * j] += derivative * cos;
                    x[2 + 2 * j] += derivative * sin;
                }
            }
        },
    );
    for x in &cross {
        let mut projected = 0.0;
        for i in 0..m {
            for j in 0..m {
                projected += x[i] * fit.inverse[i * m + j] * x[j];
            }
        }
        jj -= projected;
    }
    (jr, jj)
}

/// The harmonics `orders` of `samples`: the crank frequency from the
/// spectrum within `search` [Hz] (or near `given` when the speed is known,
/// which is then kept), refined to the least-squares optimum.
pub fn analyse(
    samples: &Samples,
    orders: &[u32],
    search: (f64, f64),
    given: Option<f64>,
) -> Result<Harmonics, String> {
    let n = samples.len();
    let parameters = 1 + 2 * orders.len();
    if n <= parameters * 4 {
        return Err(format!(
            "{n} samples are too few to fit {parameters} terms per axis"
        ));
    }
    let mut f = match given {
        Some(f) => f,
        None => {
            let peak = spectral_peak(samples, search.0, search.1).ok_or_else(|| {
                format!(
                    "no spectral peak between {} and {} Hz: the record is too short or too coarse",
                    search.0, search.1
                )
            })?;
            // A fundamental weaker than its second harmonic: take the lower.
            let half = spectral_peak(samples, 0.97 * peak / 2.0, 1.03 * peak / 2.0);
            match half {
                Some(h)
                    if h >= search.0
                        && strength(samples, orders, h)
                            > 0.05 * strength(samples, orders, peak) =>
                {
                    h
                }
                _ => peak,
            }
        }
    };
    let singular = || "the harmonic fit is singular: the record is too short".to_string();
    let mut fit = linear_fit(samples, orders, f).ok_or_else(singular)?;
    let mut curvature = 0.0;
    if given.is_none() {
        for _ in 0..30 {
            let (jr, jj) = frequency_gradient(samples, orders, f, &fit);
            curvature = jj;
            if jj <= 0.0 {
                break;
            }
            let step = jr / jj;
            f += step;
            fit = linear_fit(samples, orders, f).ok_or_else(singular)?;
            if step.abs() <= 1e-12 * f {
                break;
            }
        }
    }
    let dof = (3 * n).saturating_sub(3 * parameters + 1).max(1) as f64;
    let noise = fit
        .residual
        .map(|r| (r / (n.saturating_sub(parameters)).max(1) as f64).sqrt());
    let pooled = fit.residual.iter().sum::<f64>() / dof;
    let frequency_se = if given.is_none() && curvature > 0.0 {
        (pooled / curvature).sqrt()
    } else {
        0.0
    };
    let amplitudes = (0..orders.len())
        .map(|j| {
            std::array::from_fn(|axis| {
                let c = &fit.coefficients[axis];
                // a cos + b sin = Re((a - i b) e^{i theta}).
                Complex64::new(c[1 + 2 * j], -c[2 + 2 * j])
            })
        })
        .collect();
    // A record without noise (a simulation's) still has the analysis's
    // rounding: no standard error below a billionth of the largest amplitude.
    let largest = (0..orders.len())
        .flat_map(|j| (0..3).map(move |axis| (j, axis)))
        .map(|(j, axis)| {
            let c = &fit.coefficients[axis];
            c[1 + 2 * j].hypot(c[2 + 2 * j])
        })
        .fold(0.0, f64::max);
    let floor = 1e-9 * largest.max(f64::MIN_POSITIVE);
    let amplitude_se = (0..orders.len())
        .map(|j| {
            std::array::from_fn(|axis| {
                let variance = 0.5 * (fit.variance[1 + 2 * j] + fit.variance[2 + 2 * j]);
                (noise[axis] * variance.sqrt()).max(floor)
            })
        })
        .collect();
    Ok(Harmonics {
        frequency: f,
        frequency_se,
        orders: orders.to_vec(),
        amplitudes,
        amplitude_se,
        offsets: std::array::from_fn(|axis| fit.coefficients[axis][0]),
        noise,
    })
}

/// The energy the orders explain at frequency `f` (for choosing between a
/// peak and its half).
fn strength(samples: &Samples, orders: &[u32], f: f64) -> f64 {
    linear_fit(samples, &orders[..1], f).map_or(0.0, |fit| {
        fit.coefficients
            .iter()
            .map(|c| c[1] * c[1] + c[2] * c[2])
            .sum()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn synthetic(rate: f64, seconds: f64, f: f64, noise: f64, seed: u64) -> Samples {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let n = (rate * seconds) as usize;
        let truth = [
            [(3.0, 0.4), (0.8, -1.1)],
            [(-1.5, 2.0), (0.2, 0.3)],
            [(0.7, 0.1), (-0.4, 0.9)],
        ];
        let axes = std::array::from_fn(|axis| {
            (0..n)
                .map(|k| {
                    let t = k as f64 / rate;
                    let mut y = 0.3 * axis as f64 - 0.1;
                    for (h, (a, b)) in truth[axis].iter().enumerate() {
                        let theta = std::f64::consts::TAU * (h + 1) as f64 * f * t;
                        y += a * theta.cos() + b * theta.sin();
                    }
                    y + noise * crate::calibrate::gaussian(&mut rng)
                })
                .collect()
        });
        Samples { rate, axes }
    }

    #[test]
    fn a_noisy_ten_second_record_gives_its_frequency_well_under_a_hundredth_of_a_hertz() {
        let samples = synthetic(5000.0, 10.0, 49.731, 0.5, 1);
        let h = analyse(&samples, &[1, 2], (5.0, 500.0), None).unwrap();
        assert!((h.frequency - 49.731).abs() < 1e-4, "{}", h.frequency);
        assert!(
            h.frequency_se > 0.0 && h.frequency_se < 1e-3,
            "{}",
            h.frequency_se
        );
        // x's first order: 3 cos + 0.4 sin = Re((3 - 0.4 i) e^{i theta}).
        let a = h.amplitudes[0][0];
        assert!((a.re - 3.0).abs() < 5.0 * h.amplitude_se[0][0], "{a}");
        assert!((a.im + 0.4).abs() < 5.0 * h.amplitude_se[0][0], "{a}");
        assert!((h.noise[1] - 0.5).abs() < 0.01, "{:?}", h.noise);
        assert!((h.offsets[2] - 0.5).abs() < 0.01, "{:?}", h.offsets);
    }

    #[test]
    fn noiseless_harmonics_are_exact() {
        let samples = synthetic(25600.0, 2.0, 50.0, 0.0, 2);
        let h = analyse(&samples, &[1, 2], (5.0, 500.0), None).unwrap();
        assert!((h.frequency - 50.0).abs() < 1e-9, "{}", h.frequency);
        let a = h.amplitudes[1][2];
        assert!((a - Complex64::new(-0.4, -0.9)).norm() < 1e-9, "{a}");
    }
}
