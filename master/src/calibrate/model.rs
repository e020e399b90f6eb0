//! The model side of a calibration: the compressor's exact steady-state
//! sensor acceleration at each crank order (docs/model.md §8.2,
//! `A_h = -(h w)^2 T_P Z_h^-1 F_map F_h` with `Z_h = K - (h w)^2 M + i h w C`),
//! and its sensitivities to named parameters from the linear model: the
//! assembled matrices' derivatives (a central difference of the matrices,
//! exact to rounding for the many parameters they depend on linearly)
//! carried through the harmonic balance analytically,
//! `dQ_h = Z_h^-1 (dG_h - dZ_h Q_h)`, never a difference of the response.

use compressor_physics::model::compressor::Compressor;
use compressor_physics::model::params::{Param, Parameters};
use compressor_physics::model::ModelError;
use nalgebra::{SMatrix, SVector};
use num_complex::Complex64;

type Complex6 = SMatrix<Complex64, 6, 6>;
type Vector6c = SVector<Complex64, 6>;

/// The sensor acceleration's complex amplitude per axis at one crank order.
pub type Amplitude = [Complex64; 3];

/// The model's response at one crank speed.
#[derive(Clone, Debug, PartialEq)]
pub struct Response {
    /// Crank orders, ascending (those the force has).
    pub orders: Vec<u32>,
    /// Per order, the sensor acceleration amplitudes [m/s^2].
    pub amplitudes: Vec<Amplitude>,
    /// Per fitted parameter, per order, the amplitudes' derivatives.
    pub sensitivities: Vec<Vec<Amplitude>>,
}

/// What one assembly gives the harmonic balance at speed `omega`.
struct Assembly {
    mass: SMatrix<f64, 6, 6>,
    stiffness: SMatrix<f64, 6, 6>,
    damping: SMatrix<f64, 6, 6>,
    sensor: SMatrix<f64, 3, 6>,
    /// Per order: the order and the generalised force `F_map F_h`.
    forces: Vec<(u32, Vector6c)>,
}

impl Assembly {
    fn of(params: &Parameters, omega: f64) -> Result<Assembly, ModelError> {
        let model = Compressor::new(params)?;
        let forces = model
            .excitation
            .harmonic_set(omega)
            .as_slice()
            .iter()
            .map(|f| {
                let map = model.force_map.map(|x| Complex64::new(x, 0.0));
                (f.order, map * f.amplitude)
            })
            .collect();
        Ok(Assembly {
            mass: model.mass,
            stiffness: model.stiffness,
            damping: model.damping,
            sensor: model.sensor_map,
            forces,
        })
    }

    /// `Z_h = K - w_h^2 M + i w_h C`.
    fn impedance(&self, w: f64) -> Complex6 {
        Complex6::from_fn(|i, j| {
            Complex64::new(
                self.stiffness[(i, j)] - w * w * self.mass[(i, j)],
                w * self.damping[(i, j)],
            )
        })
    }
}

/// `params` with the crank speed set to `speed` [Hz].
fn at_speed(params: &Parameters, speed: f64) -> Result<Parameters, ModelError> {
    let mut p = params.clone();
    p.set(Param::CrankSpeed, speed)?;
    Ok(p)
}

/// The difference step for `param` at `value`: a millionth of its size (or
/// of its range's when it is 0), inside its range.
fn step(param: Param, value: f64) -> (f64, f64) {
    let range = param.spec().range;
    let scale = if value != 0.0 {
        value.abs()
    } else {
        (range.max - range.min).abs().min(1.0)
    };
    let h = 1e-6 * scale;
    let low = if value - h >= range.min {
        value - h
    } else {
        value
    };
    let high = if value + h <= range.max {
        value + h
    } else {
        value
    };
    (low, high)
}

/// The response of `params` at crank speed `speed` [Hz], with its
/// sensitivities to each of `fitted`.
pub fn response(params: &Parameters, speed: f64, fitted: &[Param]) -> Result<Response, ModelError> {
    let omega = std::f64::consts::TAU * speed;
    let base = at_speed(params, speed)?;
    let assembly = Assembly::of(&base, omega)?;
    let sensor = assembly.sensor.map(|x| Complex64::new(x, 0.0));
    let mut orders = Vec::new();
    let mut amplitudes = Vec::new();
    let mut solutions = Vec::new();
    for (order, force) in &assembly.forces {
        let w = f64::from(*order) * omega;
        let lu = assembly.impedance(w).lu();
        let q = lu.solve(force).ok_or_else(|| {
            ModelError::InvalidRequest(format!(
                "undamped resonance: order {order} of crank.speed = {speed} Hz meets a natural frequency"
            ))
        })?;
        let a = sensor * q * Complex64::new(-w * w, 0.0);
        orders.push(*order);
        amplitudes.push([a[0], a[1], a[2]]);
        solutions.push((lu, q, w));
    }
    let mut sensitivities = Vec::with_capacity(fitted.len());
    for param in fitted {
        let value = base[*param];
        let (low, high) = step(*param, value);
        let assembled = |v: f64| -> Result<Assembly, ModelError> {
            let mut p = base.clone();
            p.set(*param, v)?;
            Assembly::of(&p, omega)
        };
        let (minus, plus) = (assembled(low)?, assembled(high)?);
        let span = high - low;
        let d = |a: &SMatrix<f64, 6, 6>, b: &SMatrix<f64, 6, 6>| (a - b) / span;
        let (dm, dk, dc) = (
            d(&plus.mass, &minus.mass),
            d(&plus.stiffness, &minus.stiffness),
            d(&plus.damping, &minus.damping),
        );
        let dt = ((plus.sensor - minus.sensor) / span).map(|x| Complex64::new(x, 0.0));
        let per_order = solutions
            .iter()
            .zip(plus.forces.iter().zip(&minus.forces))
            .map(|((lu, q, w), ((_, fp), (_, fm)))| {
                let dz = Complex6::from_fn(|i, j| {
                    Complex64::new(dk[(i, j)] - w * w * dm[(i, j)], w * dc[(i, j)])
                });
                let dg = (fp - fm) / Complex64::new(span, 0.0);
                let dq = lu.solve(&(dg - dz * q)).unwrap_or_else(Vector6c::zeros);
                let da = (dt * q + sensor * dq) * Complex64::new(-w * w, 0.0);
                [da[0], da[1], da[2]]
            })
            .collect();
        sensitivities.push(per_order);
    }
    Ok(Response {
        orders,
        amplitudes,
        sensitivities,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use compressor_physics::model::presets;

    #[test]
    fn the_amplitudes_give_the_library_s_steady_rms() {
        let params = presets::load("paper").unwrap();
        let speed = params[Param::CrankSpeed];
        let r = response(&params, speed, &[]).unwrap();
        let model = Compressor::new(&params).unwrap();
        let rms = compressor_physics::model::steady::steady_rms(&model).unwrap();
        for axis in 0..3 {
            let square: f64 = r.amplitudes.iter().map(|a| a[axis].norm_sqr() / 2.0).sum();
            let ours = square.sqrt();
            assert!(
                (ours - rms.sensor[axis]).abs() <= 1e-12 * rms.sensor[axis],
                "{axis}: {ours} {}",
                rms.sensor[axis]
            );
        }
    }

    #[test]
    fn the_sensitivities_match_a_fine_difference_of_the_response() {
        let params = presets::load("paper").unwrap();
        let fitted = [
            Param::BodyIxx,
            Param::DampingBeta,
            Param::UnbalanceMoment,
            Param::SensorZ,
        ];
        let r = response(&params, 50.0, &fitted).unwrap();
        for (j, param) in fitted.iter().enumerate() {
            let value = params[*param];
            let h = 1e-5 * value.abs();
            let at = |v: f64| {
                let mut p = params.clone();
                p.set(*param, v).unwrap();
                response(&p, 50.0, &[]).unwrap()
            };
            let (plus, minus) = (at(value + h), at(value - h));
            for (k, order) in r.orders.iter().enumerate() {
                for axis in 0..3 {
                    let numeric =
                        (plus.amplitudes[k][axis] - minus.amplitudes[k][axis]) / (2.0 * h);
                    let ours = r.sensitivities[j][k][axis];
                    let scale = numeric
                        .norm()
                        .max(1e-9 * r.amplitudes[k][axis].norm() / value.abs());
                    assert!(
                        (ours - numeric).norm() <= 1e-5 * scale,
                        "{} order {order} axis {axis}: {ours} {numeric}",
                        param.name()
                    );
                }
            }
        }
    }
}
