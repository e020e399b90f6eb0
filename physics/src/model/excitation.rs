//! The forces that shake the body (docs/model.md §6): slider-crank piston inertia
//! plus the rotating unbalance, or the paper's quadrature verification force.
//! Both act in the XY plane at the force point `(0, 0, l_z)`.

use nalgebra::{SMatrix, Vector2};
use num_complex::Complex64;

/// A force law in terms of the crank angle, speed and angular acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Excitation {
    /// Piston and unbalance forces of a single-cylinder crank drive.
    Crank {
        /// Reciprocating mass m_p [kg].
        piston_mass: f64,
        /// Crank radius r [m].
        radius: f64,
        /// Crank-to-rod ratio lambda = r / l.
        lambda: f64,
        /// Unbalance m_u epsilon [kg m], the counterweight at angle + pi.
        unbalance: f64,
    },
    /// `F_x = A cos(angle)`, `F_y = A sin(angle)` (the paper's Table 2 test).
    Quadrature {
        /// Amplitude A of each component [N].
        amplitude: f64,
    },
}

/// One harmonic of a periodic force: `F(t) = Re(amplitude e^{i order angle})`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceHarmonic {
    /// Multiple of the crank frequency.
    pub order: u32,
    /// Complex amplitudes of F_x and F_y [N].
    pub amplitude: Vector2<Complex64>,
}

/// Most force harmonics of any excitation (the crank's orders 1 and 2).
pub const MAX_HARMONICS: usize = 2;

/// The force harmonics of an excitation at one speed, held in place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HarmonicSet {
    items: [ForceHarmonic; MAX_HARMONICS],
    len: usize,
}

impl HarmonicSet {
    /// The harmonics, by ascending order.
    pub fn as_slice(&self) -> &[ForceHarmonic] {
        &self.items[..self.len]
    }
}

impl Excitation {
    /// Force `(F_x, F_y)` [N] at crank angle `angle` [rad], speed `omega`
    /// [rad/s] and angular acceleration `alpha` [rad/s^2].
    ///
    /// Piston acceleration (first order in lambda):
    /// `x_p'' = -r w^2 (cos + lambda cos 2) - r alpha (sin + lambda/2 sin 2)`,
    /// `F_x = -m_p x_p'' - m_u e (w^2 cos + alpha sin)`,
    /// `F_y = -m_u e (w^2 sin - alpha cos)`.
    pub fn force(&self, angle: f64, omega: f64, alpha: f64) -> Vector2<f64> {
        let (sin, cos) = angle.sin_cos();
        self.force_trig(sin, cos, omega, alpha)
    }

    /// [`Excitation::force`] with the angle given by its sine and cosine.
    #[inline]
    pub fn force_trig(&self, s1: f64, c1: f64, omega: f64, alpha: f64) -> Vector2<f64> {
        match *self {
            Excitation::Crank {
                piston_mass,
                radius,
                lambda,
                unbalance,
            } => {
                let (s2, c2) = (2.0 * s1 * c1, c1 * c1 - s1 * s1);
                let w2 = omega * omega;
                let piston_acc =
                    -radius * w2 * (c1 + lambda * c2) - radius * alpha * (s1 + 0.5 * lambda * s2);
                Vector2::new(
                    -piston_mass * piston_acc - unbalance * (w2 * c1 + alpha * s1),
                    -unbalance * (w2 * s1 - alpha * c1),
                )
            }
            Excitation::Quadrature { amplitude } => Vector2::new(amplitude * c1, amplitude * s1),
        }
    }

    /// The force's derivatives `[dF/d angle, dF/d omega, dF/d alpha]` (rows
    /// F_x, F_y) at the angle given by its sine and cosine, speed `omega`
    /// [rad/s] and angular acceleration `alpha` [rad/s^2]: what the exact
    /// directional derivatives of the models need.
    pub fn force_jacobian(&self, s1: f64, c1: f64, omega: f64, alpha: f64) -> SMatrix<f64, 2, 3> {
        match *self {
            Excitation::Crank {
                piston_mass,
                radius,
                lambda,
                unbalance,
            } => {
                let (s2, c2) = (2.0 * s1 * c1, c1 * c1 - s1 * s1);
                let (mp_r, w2) = (piston_mass * radius, omega * omega);
                SMatrix::<f64, 2, 3>::new(
                    mp_r * w2 * (-s1 - 2.0 * lambda * s2) + mp_r * alpha * (c1 + lambda * c2)
                        - unbalance * (-w2 * s1 + alpha * c1),
                    2.0 * omega * (mp_r * (c1 + lambda * c2) - unbalance * c1),
                    mp_r * (s1 + 0.5 * lambda * s2) - unbalance * s1,
                    -unbalance * (w2 * c1 + alpha * s1),
                    -2.0 * omega * unbalance * s1,
                    unbalance * c1,
                )
            }
            Excitation::Quadrature { amplitude } => {
                SMatrix::<f64, 2, 3>::new(-amplitude * s1, 0.0, 0.0, amplitude * c1, 0.0, 0.0)
            }
        }
    }

    /// Harmonics at constant speed `omega` with the crank angle `omega t`:
    /// for the crank, `F_x = (A - B) cos wt + lambda A cos 2wt`, `F_y = -B sin wt`
    /// with `A = m_p r w^2`, `B = m_u e w^2`.
    pub fn harmonics(&self, omega: f64) -> Vec<ForceHarmonic> {
        self.harmonic_set(omega).as_slice().to_vec()
    }

    /// [`Excitation::harmonics`] without a heap allocation (the steady state
    /// of every design of an optimisation asks for them).
    pub fn harmonic_set(&self, omega: f64) -> HarmonicSet {
        let w2 = omega * omega;
        match *self {
            Excitation::Crank {
                piston_mass,
                radius,
                lambda,
                unbalance,
            } => {
                let a = piston_mass * radius * w2;
                let b = unbalance * w2;
                HarmonicSet {
                    items: [
                        // -B sin(wt) = Re(i B e^{iwt})
                        ForceHarmonic {
                            order: 1,
                            amplitude: Vector2::new(
                                Complex64::new(a - b, 0.0),
                                Complex64::new(0.0, b),
                            ),
                        },
                        ForceHarmonic {
                            order: 2,
                            amplitude: Vector2::new(
                                Complex64::new(lambda * a, 0.0),
                                Complex64::new(0.0, 0.0),
                            ),
                        },
                    ],
                    len: 2,
                }
            }
            // A sin(wt) = Re(-i A e^{iwt})
            Excitation::Quadrature { amplitude } => {
                let first = ForceHarmonic {
                    order: 1,
                    amplitude: Vector2::new(
                        Complex64::new(amplitude, 0.0),
                        Complex64::new(0.0, -amplitude),
                    ),
                };
                HarmonicSet {
                    items: [first; MAX_HARMONICS],
                    len: 1,
                }
            }
        }
    }

    /// Highest harmonic order of the force at constant speed.
    pub fn highest_order(&self) -> u32 {
        match self {
            Excitation::Crank { .. } => 2,
            Excitation::Quadrature { .. } => 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CRANK: Excitation = Excitation::Crank {
        piston_mass: 0.02258,
        radius: 0.01,
        lambda: 0.25,
        unbalance: 154e-6,
    };

    #[test]
    fn harmonics_reproduce_the_force_law_at_constant_speed() {
        let omega = 2.0 * std::f64::consts::PI * 50.0;
        for excitation in [CRANK, Excitation::Quadrature { amplitude: 20.0 }] {
            let harmonics = excitation.harmonics(omega);
            for k in 0..50 {
                let angle = 0.37 * k as f64;
                let direct = excitation.force(angle, omega, 0.0);
                let mut sum = Vector2::zeros();
                for h in &harmonics {
                    let phasor = Complex64::from_polar(1.0, f64::from(h.order) * angle);
                    sum += h.amplitude.map(|a| (a * phasor).re);
                }
                assert!((direct - sum).norm() < 1e-12 * direct.norm().max(1.0));
            }
        }
    }

    #[test]
    fn force_jacobian_is_the_derivative_of_the_force() {
        let (angle, omega, alpha): (f64, f64, f64) = (0.83, 290.0, -1700.0);
        for excitation in [CRANK, Excitation::Quadrature { amplitude: 20.0 }] {
            let (s, c) = angle.sin_cos();
            let jacobian = excitation.force_jacobian(s, c, omega, alpha);
            // The force scale per unit of angle, speed and acceleration.
            let force = excitation.force(angle, omega, 0.0).norm().max(1.0);
            let scales = [force, force / omega, force / (omega * omega)];
            let steps = [1e-5, 1e-3, 1e-1];
            for k in 0..3 {
                let (mut plus, mut minus) = ([angle, omega, alpha], [angle, omega, alpha]);
                plus[k] += steps[k];
                minus[k] -= steps[k];
                let numeric = (excitation.force(plus[0], plus[1], plus[2])
                    - excitation.force(minus[0], minus[1], minus[2]))
                    / (2.0 * steps[k]);
                // Central differences err by h^2/6 times the third derivative
                // (about 1e-10 of the scale here) plus rounding.
                for row in 0..2 {
                    let error = (numeric[row] - jacobian[(row, k)]).abs();
                    assert!(
                        error < 1e-7 * scales[k],
                        "{excitation:?} d F{row} / d {k}: {} vs {}",
                        numeric[row],
                        jacobian[(row, k)]
                    );
                }
            }
        }
    }

    #[test]
    fn counterweight_opposes_the_piston_in_x() {
        // At angle 0, piston inertia force is +A(1 + lambda), unbalance -B.
        let omega = 100.0;
        let f = CRANK.force(0.0, omega, 0.0);
        let a = 0.02258 * 0.01 * omega * omega;
        let b = 154e-6 * omega * omega;
        assert!((f.x - (a * 1.25 - b)).abs() < 1e-12);
        assert!(f.y.abs() < 1e-12);
    }

    #[test]
    fn angular_acceleration_terms_are_the_derivative_of_the_position_law() {
        // Piston force = -m_p d2/dt2 x_p with x_p = r (cos + lambda/4 cos 2) (+ const);
        // check the alpha terms by differentiating numerically along a run-up.
        let excitation = Excitation::Crank {
            piston_mass: 1.0,
            radius: 0.01,
            lambda: 0.25,
            unbalance: 0.0,
        };
        let alpha = 300.0;
        let position = |t: f64| {
            let angle = 0.5 * alpha * t * t;
            0.01 * (angle.cos() + 0.25 / 4.0 * (2.0 * angle).cos())
        };
        let t = 0.3;
        let dt = 1e-4;
        let acc = (position(t + dt) - 2.0 * position(t) + position(t - dt)) / (dt * dt);
        let f = excitation.force(0.5 * alpha * t * t, alpha * t, alpha);
        assert!(
            (f.x + acc).abs() < 1e-5 * acc.abs().max(1.0),
            "{} {}",
            f.x,
            -acc
        );
    }
}
