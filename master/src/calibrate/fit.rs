//! The fit: named parameters of a preset and one phase per record chosen so
//! that the model's steady-state harmonics match the records', by
//! Levenberg-Marquardt (the `levenberg-marquardt` crate) on residuals
//! weighted by the measured amplitudes' standard errors, with the
//! parameters kept inside their ranges by a logistic map. Then the
//! statistics at the optimum: standard errors and 95 % intervals from the
//! weighted Jacobian, the correlations, the condition number, and what the
//! data cannot determine.
//!
//! A record of crank frequency `f_r`, started at an unknown crank angle,
//! gives at order `h` the amplitude `B_h = A_h(p; f_r) e^{i h phi_r}`; the
//! residuals are the real and imaginary parts of `(A_h e^{i h phi_r} - B_h)
//! / se` per axis.

use compressor_physics::model::params::{Param, Parameters};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::DMatrix;
use nalgebra034::{storage::Owned, Dyn};
use num_complex::Complex64;

use super::harmonics::Harmonics;
use super::model::{response, Response};

/// The nalgebra version the `levenberg-marquardt` crate is written against.
type LmVector = nalgebra034::DVector<f64>;
type LmMatrix = nalgebra034::DMatrix<f64>;

/// One parameter's estimate.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Estimate {
    /// The parameter's name.
    pub name: &'static str,
    /// Its value in the preset the fit started from.
    pub initial: f64,
    /// The fitted value.
    pub value: f64,
    /// Its standard error.
    pub standard_error: f64,
    /// The 95 % interval (value +- 1.96 standard errors, within the range).
    pub interval: (f64, f64),
}

/// Parameters, or a combination of them, that the records do not determine.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Undetermined {
    /// The parameters and their weights in the combination (largest first).
    pub combination: Vec<(&'static str, f64)>,
    /// Its relative singular value (1 for the best determined direction).
    pub strength: f64,
}

/// The outcome of a calibration.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Calibration {
    /// The estimates, in the order asked.
    pub estimates: Vec<Estimate>,
    /// Their correlation matrix.
    pub correlation: Vec<Vec<f64>>,
    /// The condition number of the weighted Jacobian, columns scaled to
    /// unit length.
    pub condition: f64,
    /// What the records cannot determine (empty when all is determined).
    pub undetermined: Vec<Undetermined>,
    /// Chi-square per degree of freedom at the optimum (about 1 when the
    /// model explains the records to their noise).
    pub reduced_chi_square: f64,
    /// The fitted phase of each record [rad].
    pub phases: Vec<f64>,
    /// The fitted parameters.
    pub parameters: Parameters,
}

/// The problem the Levenberg-Marquardt crate solves.
struct Problem<'a> {
    start: &'a Parameters,
    fitted: &'a [Param],
    records: &'a [Harmonics],
    /// Logistic coordinates of the parameters, then the phases.
    x: Vec<f64>,
}

/// `lo + (hi - lo) / (1 + e^-u)` and its derivative in `u`.
fn logistic(param: Param, u: f64) -> (f64, f64) {
    let range = param.spec().range;
    let s = 1.0 / (1.0 + (-u).exp());
    (
        range.min + (range.max - range.min) * s,
        (range.max - range.min) * s * (1.0 - s),
    )
}

/// The logistic coordinate of `value`, kept a hair inside the range.
fn inverse_logistic(param: Param, value: f64) -> f64 {
    let range = param.spec().range;
    let s = ((value - range.min) / (range.max - range.min)).clamp(1e-12, 1.0 - 1e-12);
    (s / (1.0 - s)).ln()
}

impl Problem<'_> {
    fn parameters(&self) -> Option<(Parameters, Vec<f64>)> {
        let mut p = self.start.clone();
        let mut slopes = Vec::with_capacity(self.fitted.len());
        for (param, u) in self.fitted.iter().zip(&self.x) {
            let (value, slope) = logistic(*param, *u);
            p.set(*param, value).ok()?;
            slopes.push(slope);
        }
        Some((p, slopes))
    }

    /// The model at every record, with sensitivities when `with` is set.
    fn responses(&self, p: &Parameters, with: bool) -> Option<Vec<Response>> {
        let fitted: &[Param] = if with { self.fitted } else { &[] };
        self.records
            .iter()
            .map(|r| response(p, r.frequency, fitted).ok())
            .collect()
    }
}

/// Rows of one record: for each order the model has and the record fitted,
/// each axis's real and imaginary part.
fn rows<'a>(
    record: &'a Harmonics,
    model: &'a Response,
) -> impl Iterator<Item = (usize, usize, u32, usize)> + 'a {
    record
        .orders
        .iter()
        .enumerate()
        .filter_map(move |(k, order)| {
            model
                .orders
                .iter()
                .position(|o| o == order)
                .map(|m| (k, m, *order))
        })
        .flat_map(|(k, m, order)| (0..3).map(move |axis| (k, m, order, axis)))
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &LmVector) {
        self.x.copy_from_slice(x.as_slice());
    }

    fn params(&self) -> LmVector {
        LmVector::from_column_slice(&self.x)
    }

    fn residuals(&self) -> Option<LmVector> {
        let (p, _) = self.parameters()?;
        let responses = self.responses(&p, false)?;
        let phases = &self.x[self.fitted.len()..];
        let mut r = Vec::new();
        for ((record, model), phi) in self.records.iter().zip(&responses).zip(phases) {
            for (k, m, order, axis) in rows(record, model) {
                let rotation = Complex64::from_polar(1.0, f64::from(order) * phi);
                let d = model.amplitudes[m][axis] * rotation - record.amplitudes[k][axis];
                let se = record.amplitude_se[k][axis];
                r.push(d.re / se);
                r.push(d.im / se);
            }
        }
        Some(LmVector::from_vec(r))
    }

    fn jacobian(&self) -> Option<LmMatrix> {
        let (p, slopes) = self.parameters()?;
        let j = weighted_jacobian(self, &p, Some(&slopes))?;
        Some(LmMatrix::from_row_slice(
            j.nrows(),
            j.ncols(),
            &row_major(&j),
        ))
    }
}

fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
        .collect()
}

/// The weighted Jacobian of the residuals: in the parameters themselves
/// (`slopes` None) or in their logistic coordinates; phases last.
fn weighted_jacobian(
    problem: &Problem,
    p: &Parameters,
    slopes: Option<&[f64]>,
) -> Option<DMatrix<f64>> {
    let responses = problem.responses(p, true)?;
    let k = problem.fitted.len();
    let phases = &problem.x[k..];
    let columns = k + problem.records.len();
    let mut rows_out: Vec<Vec<f64>> = Vec::new();
    for (r, ((record, model), phi)) in problem
        .records
        .iter()
        .zip(&responses)
        .zip(phases)
        .enumerate()
    {
        for (kk, m, order, axis) in rows(record, model) {
            let h = f64::from(order);
            let rotation = Complex64::from_polar(1.0, h * phi);
            let se = record.amplitude_se[kk][axis];
            let (mut re, mut im) = (vec![0.0; columns], vec![0.0; columns]);
            for j in 0..k {
                let slope = slopes.map_or(1.0, |s| s[j]);
                let d = model.sensitivities[j][m][axis] * rotation * slope / se;
                re[j] = d.re;
                im[j] = d.im;
            }
            let d = model.amplitudes[m][axis] * rotation * Complex64::new(0.0, h) / se;
            re[k + r] = d.re;
            im[k + r] = d.im;
            rows_out.push(re);
            rows_out.push(im);
        }
    }
    let n = rows_out.len();
    Some(DMatrix::from_fn(n, columns, |i, j| rows_out[i][j]))
}

/// The phase of each record that best aligns the start model with it (the
/// fundamental's, per axis weighted by amplitude).
fn initial_phases(start: &Parameters, records: &[Harmonics]) -> Result<Vec<f64>, String> {
    records
        .iter()
        .map(|record| {
            let model = response(start, record.frequency, &[]).map_err(|e| e.to_string())?;
            let k = record
                .orders
                .iter()
                .position(|o| *o == 1)
                .ok_or("the fundamental was not fitted")?;
            let m = model
                .orders
                .iter()
                .position(|o| *o == 1)
                .ok_or("the model has no fundamental")?;
            let mut sum = Complex64::new(0.0, 0.0);
            for axis in 0..3 {
                sum += record.amplitudes[k][axis] * model.amplitudes[m][axis].conj();
            }
            Ok(sum.arg())
        })
        .collect()
}

/// Fits `fitted` of `start` to `records`.
pub fn calibrate(
    start: &Parameters,
    fitted: &[Param],
    records: &[Harmonics],
) -> Result<Calibration, String> {
    if records.is_empty() {
        return Err("no record to fit".to_string());
    }
    for param in fitted {
        let range = param.spec().range;
        if !(range.min.is_finite() && range.max.is_finite()) {
            return Err(format!(
                "{} has no finite range to fit within",
                param.name()
            ));
        }
    }
    let mut x: Vec<f64> = fitted
        .iter()
        .map(|p| inverse_logistic(*p, start[*p]))
        .collect();
    x.extend(initial_phases(start, records)?);
    let problem = Problem {
        start,
        fitted,
        records,
        x,
    };
    let rows = problem
        .residuals()
        .ok_or("the model cannot be evaluated at the start values")?
        .len();
    let unknowns = problem.x.len();
    if rows < unknowns {
        return Err(format!(
            "the records give {rows} values for {unknowns} unknowns ({} parameters and one phase \
             per record): fit fewer parameters or add records at other crank speeds",
            fitted.len()
        ));
    }
    let (problem, report) = LevenbergMarquardt::new()
        .with_xtol(1e-12)
        .with_ftol(1e-14)
        .minimize(problem);
    if !report.objective_function.is_finite() {
        return Err(format!("the fit failed: {:?}", report.termination));
    }
    let (p, _) = problem
        .parameters()
        .ok_or("the fit left the parameters' ranges")?;
    let residuals = problem
        .residuals()
        .ok_or("the model failed at the optimum")?;
    let chi_square: f64 = residuals.iter().map(|r| r * r).sum();
    let j = weighted_jacobian(&problem, &p, None).ok_or("the model failed at the optimum")?;
    let dof = (j.nrows() as f64 - j.ncols() as f64).max(1.0);
    let reduced = chi_square / dof;
    statistics(&problem, p, &j, reduced)
}

fn statistics(
    problem: &Problem,
    p: Parameters,
    j: &DMatrix<f64>,
    reduced: f64,
) -> Result<Calibration, String> {
    let k = problem.fitted.len();
    // Columns scaled to unit length: the condition number and the
    // undetermined directions do not depend on the parameters' units.
    let norms: Vec<f64> = (0..j.ncols())
        .map(|c| j.column(c).norm().max(f64::MIN_POSITIVE))
        .collect();
    let scaled = DMatrix::from_fn(j.nrows(), j.ncols(), |r, c| j[(r, c)] / norms[c]);
    let svd = scaled.clone().svd(false, true);
    let singular = &svd.singular_values;
    let largest = singular.max();
    let smallest = singular.min();
    let condition = if smallest > 0.0 {
        largest / smallest
    } else {
        f64::INFINITY
    };
    // Covariance of the scaled problem (pseudo-inverse, so that an
    // undetermined direction gives infinite errors instead of noise).
    let v_t = svd.v_t.as_ref().ok_or("no singular vectors")?;
    let n = j.ncols();
    let mut covariance = DMatrix::<f64>::zeros(n, n);
    for (i, s) in singular.iter().enumerate() {
        let w = if *s > 1e-10 * largest {
            1.0 / (s * s)
        } else {
            f64::INFINITY
        };
        for a in 0..n {
            for b in 0..n {
                // An undetermined direction makes the variance infinite
                // along itself only, not for parameters it barely touches.
                let term = v_t[(i, a)] * v_t[(i, b)];
                if term.abs() > 1e-12 {
                    covariance[(a, b)] += w * term;
                }
            }
        }
    }
    let inflation = reduced.max(1.0);
    let covariance = DMatrix::<f64>::from_fn(n, n, |a, b| {
        covariance[(a, b)] * inflation / (norms[a] * norms[b])
    });
    let estimates = problem
        .fitted
        .iter()
        .enumerate()
        .map(|(i, param)| {
            let value = p[*param];
            let se = covariance[(i, i)].max(0.0).sqrt();
            let range = param.spec().range;
            Estimate {
                name: param.name(),
                initial: problem.start[*param],
                value,
                standard_error: se,
                interval: (
                    (value - 1.96 * se).max(range.min),
                    (value + 1.96 * se).min(range.max),
                ),
            }
        })
        .collect::<Vec<_>>();
    let correlation = (0..k)
        .map(|a| {
            (0..k)
                .map(|b| covariance[(a, b)] / (covariance[(a, a)] * covariance[(b, b)]).sqrt())
                .collect()
        })
        .collect();
    // Undetermined: a direction of the parameters (not the phases) whose
    // relative singular value is below 1e-4, or a parameter known to no
    // better than its own size.
    let mut undetermined = Vec::new();
    for (i, s) in singular.iter().enumerate() {
        let strength = s / largest;
        if strength >= 1e-4 {
            continue;
        }
        let mut combination: Vec<(&'static str, f64)> = (0..k)
            .map(|a| (problem.fitted[a].name(), v_t[(i, a)]))
            .filter(|(_, w)| w.abs() >= 0.2)
            .collect();
        combination.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        if !combination.is_empty() {
            undetermined.push(Undetermined {
                combination,
                strength,
            });
        }
    }
    for e in &estimates {
        let poorly = !e.standard_error.is_finite() || e.standard_error > e.value.abs();
        let named = undetermined
            .iter()
            .any(|u| u.combination.iter().any(|(n, _)| *n == e.name));
        if poorly && !named {
            undetermined.push(Undetermined {
                combination: vec![(e.name, 1.0)],
                strength: 0.0,
            });
        }
    }
    Ok(Calibration {
        estimates,
        correlation,
        condition,
        undetermined,
        reduced_chi_square: reduced,
        phases: problem.x[k..].to_vec(),
        parameters: p,
    })
}

/// The plain-language warning of what the records cannot determine, or
/// None when everything fitted is determined.
pub fn warning(calibration: &Calibration) -> Option<String> {
    if calibration.undetermined.is_empty() {
        return None;
    }
    let parts: Vec<String> = calibration
        .undetermined
        .iter()
        .map(|u| {
            if u.combination.len() == 1 {
                u.combination[0].0.to_string()
            } else {
                let terms: Vec<String> = u
                    .combination
                    .iter()
                    .map(|(name, w)| format!("{w:+.2} {name}"))
                    .collect();
                format!("the combination {}", terms.join(" "))
            }
        })
        .collect();
    Some(format!(
        "the records do not determine {}: fix what you know, or add records at other crank speeds",
        parts.join("; ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calibrate::harmonics::{analyse, Samples};
    use compressor_physics::model::presets;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A steady-state record of `params` at `speed` made from the model's
    /// harmonics, with a DC offset, white noise `noise` and a random start angle.
    fn record(params: &Parameters, speed: f64, noise: f64, rng: &mut ChaCha8Rng) -> Samples {
        let r = response(params, speed, &[]).unwrap();
        let rate = 5000.0;
        let n = (10.0 * rate) as usize;
        let phase: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let axes = std::array::from_fn(|axis| {
            (0..n)
                .map(|k| {
                    let t = k as f64 / rate;
                    let mut y = 0.05;
                    for (order, a) in r.orders.iter().zip(&r.amplitudes) {
                        let theta = f64::from(*order) * (std::f64::consts::TAU * speed * t + phase);
                        y += (a[axis] * Complex64::from_polar(1.0, theta)).re;
                    }
                    y + noise * crate::calibrate::gaussian(rng)
                })
                .collect()
        });
        Samples { rate, axes }
    }

    #[test]
    fn three_speeds_recover_known_changes_within_their_intervals() {
        let start = presets::load("paper").unwrap();
        let mut truth = start.clone();
        let changes = [
            (Param::BodyIxx, 1.1),
            (Param::DampingBeta, 0.8),
            (Param::UnbalanceMoment, 1.2),
        ];
        for (param, factor) in changes {
            truth.set(param, start[param] * factor).unwrap();
        }
        let fitted: Vec<Param> = changes.iter().map(|c| c.0).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let records: Vec<Harmonics> = [40.0, 50.0, 60.0]
            .iter()
            .map(|speed| {
                let samples = record(&truth, *speed, 0.05, &mut rng);
                analyse(&samples, &[1, 2], (5.0, 500.0), None).unwrap()
            })
            .collect();
        let c = calibrate(&start, &fitted, &records).unwrap();
        for (e, (param, _)) in c.estimates.iter().zip(changes) {
            let true_value = truth[param];
            assert!(
                (e.value - true_value).abs() <= 4.0 * e.standard_error,
                "{}: {} +- {} against {true_value}",
                e.name,
                e.value,
                e.standard_error
            );
            assert!(
                e.standard_error < 0.05 * true_value.abs(),
                "{}: {}",
                e.name,
                e.standard_error
            );
        }
        assert!(c.undetermined.is_empty(), "{:?}", c.undetermined);
        assert!(
            (0.5..2.0).contains(&c.reduced_chi_square),
            "{}",
            c.reduced_chi_square
        );
    }

    #[test]
    fn a_parameter_the_force_does_not_reach_is_named_and_the_rest_is_determined() {
        // The crank force acts in the x-z plane through the axis: it does
        // not turn the body about z, so body.Izz leaves the sensor unmoved.
        let start = presets::load("paper").unwrap();
        let fitted = [
            Param::BodyIxx,
            Param::BodyIyy,
            Param::BodyIzz,
            Param::DampingBeta,
            Param::UnbalanceMoment,
        ];
        let mut rng = ChaCha8Rng::seed_from_u64(6);
        let samples = record(&start, 50.0, 0.05, &mut rng);
        let records = [analyse(&samples, &[1, 2], (5.0, 500.0), None).unwrap()];
        let c = calibrate(&start, &fitted, &records).unwrap();
        let message = warning(&c).expect("a warning");
        assert!(message.contains("do not determine body.Izz"), "{message}");
        assert!(c.condition.is_infinite(), "{}", c.condition);
        for e in c.estimates.iter().filter(|e| e.name != "body.Izz") {
            assert!(
                e.standard_error.is_finite() && e.standard_error < 0.2 * e.value.abs(),
                "{e:?}"
            );
        }
    }
}
