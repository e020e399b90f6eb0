//! Time integration of the compressor on its springs,
//! `M q'' + C q' + K q = T_F^T F(angle, w, alpha) + K_cs q_s + C_cs q_s'`
//! (docs/model.md §8.3, §11.2), for any step and any speed history, with the
//! shell motion `q_s` at B either zero (the rigid shell) or given over each
//! step as a polynomial of degree one in time (value and derivative).
//!
//! The state `x = [q; q']` is advanced exactly by the shared core
//! [`crate::model::linear`] (its header gives the methods and their error
//! bounds): at constant speed with the transition matrix, the exact periodic
//! solution and the shell input's exact response; with a varying speed by
//! Gauss-Legendre quadrature of the crank force over substeps of bounded
//! phase, the shell input's response again exact.
//!
//! [`Integrator::step_with_square_integral`] also returns the integral of the
//! squared sensor acceleration over the step (for time-average RMS), in closed
//! form at constant speed (the periodic, transient and shell-input parts and
//! their cross terms), by the same quadrature otherwise.
//!
//! With the shell at rest (no motion given, or [`ShellMotion::is_zero`]) the
//! steps take exactly the arithmetic of the rigid-shell model: the results are
//! bit for bit the same.

// Matrix products take their matrices by reference on purpose: a product by
// value copies the whole matrix into nalgebra's out-of-line multiplication
// (the coupled step ran twice as slow that way).
#![allow(clippy::op_ref)]

use std::f64::consts::TAU;

use nalgebra::{SMatrix, SVector, Vector3, Vector6};

use crate::model::compressor::Compressor;
use crate::model::error::ModelError;
use crate::model::linear::{
    harmonic_column, harmonic_rotation, mat_vec, second_order_system, InputRamp, LinearCore,
    LinearSystem, PeriodicCoefficients, SpeedLaw,
};
use crate::model::modes::modes;
use crate::model::steady::PeriodicSolution;

type Matrix12 = SMatrix<f64, 12, 12>;
type Vector12 = SVector<f64, 12>;

/// The body's motion and the crank's angle at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Generalised displacement `[X, Y, Z, phi, theta, psi]` [m, rad].
    pub q: Vector6<f64>,
    /// Generalised velocity [m/s, rad/s].
    pub v: Vector6<f64>,
    /// Crank angle, kept in [0, 2 pi) [rad].
    pub angle: f64,
    /// Time [s].
    pub time: f64,
}

impl State {
    /// At rest in static equilibrium, crank angle 0.
    pub fn rest(time: f64) -> State {
        State {
            q: Vector6::zeros(),
            v: Vector6::zeros(),
            angle: 0.0,
            time,
        }
    }

    /// On the periodic steady state at speed `omega` [rad/s], crank angle 0.
    pub fn periodic(model: &Compressor, omega: f64, time: f64) -> Result<State, ModelError> {
        let (q, v) = PeriodicSolution::solve(model, omega)?.state_at(0.0);
        Ok(State {
            q,
            v,
            angle: 0.0,
            time,
        })
    }

    fn packed(&self) -> Vector12 {
        let mut x = Vector12::zeros();
        x.fixed_rows_mut::<6>(0).copy_from(&self.q);
        x.fixed_rows_mut::<6>(6).copy_from(&self.v);
        x
    }

    fn unpack(&mut self, x: &Vector12) {
        self.q = x.fixed_rows::<6>(0).into_owned();
        self.v = x.fixed_rows::<6>(6).into_owned();
    }
}

/// The shell's motion at B over one step: `q_s(s) = q + dq s`,
/// `q_s'(s) = v + dv s` (s the time since the step's start; docs/model.md §11.1).
///
/// `v` need not be the derivative of `q`: both come from the importer as
/// separate inputs, each with its own time derivative.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShellMotion {
    /// Displacement `[X_s, Y_s, Z_s, phi_s, theta_s, psi_s]` [m, rad].
    pub q: Vector6<f64>,
    /// Velocity [m/s, rad/s].
    pub v: Vector6<f64>,
    /// Time derivative of `q` over the step [m/s, rad/s].
    pub dq: Vector6<f64>,
    /// Time derivative of `v` over the step [m/s^2, rad/s^2].
    pub dv: Vector6<f64>,
}

impl ShellMotion {
    /// The shell at rest at B.
    pub fn at_rest() -> ShellMotion {
        ShellMotion {
            q: Vector6::zeros(),
            v: Vector6::zeros(),
            dq: Vector6::zeros(),
            dv: Vector6::zeros(),
        }
    }

    /// Whether every value and derivative is zero (the rigid shell).
    pub fn is_zero(&self) -> bool {
        [self.q, self.v, self.dq, self.dv]
            .iter()
            .all(|x| x.iter().all(|c| *c == 0.0))
    }

    /// The motion `s` [s] later (values moved along the derivatives).
    pub fn after(&self, s: f64) -> ShellMotion {
        ShellMotion {
            q: self.q + self.dq * s,
            v: self.v + self.dv * s,
            ..*self
        }
    }

    /// As the core's input: the mount dampers are `C_cs = beta K_cs`, so the
    /// springs see `u = q_s + beta q_s'` (`K_cs q_s + C_cs q_s' = K_cs u`).
    fn ramp(&self, beta: f64) -> InputRamp<6> {
        InputRamp {
            value: self.q + self.v * beta,
            rate: self.dq + self.dv * beta,
        }
    }
}

/// Everything the model outputs at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// Sensor-point acceleration `T(r_P) q''` [m/s^2].
    pub sensor_acc: Vector3<f64>,
    /// CG linear [m/s^2] and angular [rad/s^2] acceleration `q''`.
    pub cg_acc: Vector6<f64>,
    /// Generalised displacement [m, rad].
    pub q: Vector6<f64>,
    /// Generalised velocity [m/s, rad/s].
    pub v: Vector6<f64>,
    /// Force [N] and moment about the base centre [N m] on the shell, `f_B`.
    pub base: Vector6<f64>,
}

/// Advances a [`State`] of one model; caches transition matrices per step length.
#[derive(Clone, Debug)]
pub struct Integrator {
    model: Compressor,
    core: LinearCore<12, 6, 3>,
    minv_stiffness: SMatrix<f64, 6, 6>,
    minv_damping: SMatrix<f64, 6, 6>,
    minv_force: SMatrix<f64, 6, 2>,
    /// `M^-1 K_cs` and `M^-1 C_cs`: CG acceleration per unit shell motion.
    minv_coupling: [SMatrix<f64, 6, 6>; 2],
}

/// The compressor's state-space form `x' = A x + B_F F + B_s u`, `x = [q; q']`,
/// `u = q_s + beta q_s'` (the shell motion the springs see), with the sensor
/// acceleration as the square-integrated output, and the matrices its
/// accelerations are made of.
#[derive(Clone, Debug)]
pub struct CompressorStateSpace {
    /// The linear system.
    pub system: LinearSystem<12, 6, 3>,
    /// `M^-1 K`.
    pub minv_stiffness: SMatrix<f64, 6, 6>,
    /// `M^-1 C`.
    pub minv_damping: SMatrix<f64, 6, 6>,
    /// `M^-1 T_F^T` (the F_x, F_y columns).
    pub minv_force: SMatrix<f64, 6, 2>,
    /// `M^-1 K_cs` and `M^-1 C_cs`: CG acceleration per unit shell motion.
    pub minv_coupling: [SMatrix<f64, 6, 6>; 2],
}

/// The state-space form of `model`; refuses a singular mass matrix and
/// dampers between body and shell that are not `C_cs = beta K_cs`.
pub fn state_space(model: &Compressor) -> Result<CompressorStateSpace, ModelError> {
    let minv = model
        .mass
        .try_inverse()
        .ok_or_else(|| ModelError::Inconsistent("the mass matrix is singular".to_string()))?;
    let minv_stiffness = minv * model.stiffness;
    let minv_damping = minv * model.damping;
    let minv_force = minv * model.force_map;
    let minv_coupling = [
        minv * model.coupling_stiffness,
        minv * model.coupling_damping,
    ];
    let system: Matrix12 = second_order_system(&minv_stiffness, &minv_damping);
    let mut force_input = SMatrix::<f64, 12, 2>::zeros();
    force_input
        .fixed_view_mut::<6, 2>(6, 0)
        .copy_from(&minv_force);
    if model.coupling_damping != model.coupling_stiffness * model.beta {
        return Err(ModelError::Inconsistent(
            "the integrator needs mount dampers C_cs = beta K_cs between body and shell"
                .to_string(),
        ));
    }
    let mut input = SMatrix::<f64, 12, 6>::zeros();
    input
        .fixed_view_mut::<6, 6>(6, 0)
        .copy_from(&minv_coupling[0]);
    let highest_natural = modes(model).last().map_or(0.0, |m| m.frequency * TAU);
    let output_state = model.sensor_map * system.fixed_rows::<6>(6);
    let output_force = model.sensor_map * minv_force;
    let output_input = model.sensor_map * input.fixed_rows::<6>(6);
    Ok(CompressorStateSpace {
        system: LinearSystem {
            system,
            force_input,
            input,
            excitation: Some(model.excitation),
            highest_natural,
            output_state,
            output_force,
            output_input,
        },
        minv_stiffness,
        minv_damping,
        minv_force,
        minv_coupling,
    })
}

impl Integrator {
    /// Prepares the state-space form `x' = A x + B_F F + B_s (q_s + beta q_s')` of `model`.
    pub fn new(model: &Compressor) -> Result<Integrator, ModelError> {
        let CompressorStateSpace {
            system,
            minv_stiffness,
            minv_damping,
            minv_force,
            minv_coupling,
        } = state_space(model)?;
        Ok(Integrator {
            model: model.clone(),
            core: LinearCore::new(system)?,
            minv_stiffness,
            minv_damping,
            minv_force,
            minv_coupling,
        })
    }

    /// The model being integrated.
    pub fn model(&self) -> &Compressor {
        &self.model
    }

    /// Advances `state` by `h` [s] with the crank speed `omega + alpha s`
    /// (s the time since the step's start) [rad/s, rad/s^2], the shell at rest.
    pub fn step(
        &mut self,
        state: &mut State,
        h: f64,
        omega: f64,
        alpha: f64,
    ) -> Result<(), ModelError> {
        self.step_into(state, h, omega, alpha, None, None)
    }

    /// [`Integrator::step`], returning the integral over the step of the
    /// squared sensor acceleration per axis [m^2/s^3].
    pub fn step_with_square_integral(
        &mut self,
        state: &mut State,
        h: f64,
        omega: f64,
        alpha: f64,
    ) -> Result<[f64; 3], ModelError> {
        let mut integral = [0.0; 3];
        self.step_into(state, h, omega, alpha, None, Some(&mut integral))?;
        Ok(integral)
    }

    /// [`Integrator::step`] with the shell moving as `shell` over the step
    /// (its values at the step's start and their derivatives).
    pub fn step_with_shell(
        &mut self,
        state: &mut State,
        h: f64,
        omega: f64,
        alpha: f64,
        shell: &ShellMotion,
    ) -> Result<(), ModelError> {
        self.step_into(state, h, omega, alpha, Some(shell), None)
    }

    /// [`Integrator::step_with_shell`], returning the integral over the step of
    /// the squared sensor acceleration per axis [m^2/s^3].
    pub fn step_with_shell_and_square_integral(
        &mut self,
        state: &mut State,
        h: f64,
        omega: f64,
        alpha: f64,
        shell: &ShellMotion,
    ) -> Result<[f64; 3], ModelError> {
        let mut integral = [0.0; 3];
        self.step_into(state, h, omega, alpha, Some(shell), Some(&mut integral))?;
        Ok(integral)
    }

    /// The step all the others are: the shell moving as `shell` (`None`: at
    /// rest), the square integrals written into `integral` in place when
    /// given (a hot caller's own array: no result copied back).
    pub fn step_into(
        &mut self,
        state: &mut State,
        h: f64,
        omega: f64,
        alpha: f64,
        shell: Option<&ShellMotion>,
        integral: Option<&mut [f64; 3]>,
    ) -> Result<(), ModelError> {
        let beta = self.model.beta;
        let ramp = shell.filter(|s| !s.is_zero()).map(|s| s.ramp(beta));
        let model = &self.model;
        let solver = |omega: f64| periodic_coefficients(model, omega);
        let mut x = state.packed();
        self.core.step(
            &mut x,
            &mut state.angle,
            h,
            SpeedLaw::ramp(omega, alpha),
            ramp.as_ref(),
            integral,
            Some(&solver),
        )?;
        state.unpack(&x);
        state.time += h;
        Ok(())
    }

    /// Outputs of `state` with the crank at speed `omega`, acceleration `alpha`
    /// and the shell at rest. Each field is also available alone, with the
    /// same arithmetic and so the same bits: [`Integrator::cg_acceleration`],
    /// [`Integrator::sensor_acceleration`], [`Integrator::base_load`].
    pub fn outputs(&self, state: &State, omega: f64, alpha: f64) -> Outputs {
        let cg_acc = self.cg_acceleration(state, omega, alpha);
        Outputs {
            sensor_acc: self.sensor_of(&cg_acc),
            cg_acc,
            q: state.q,
            v: state.v,
            base: self.base_load(state),
        }
    }

    /// CG linear [m/s^2] and angular [rad/s^2] acceleration `q''` of `state`,
    /// the shell at rest ([`Outputs::cg_acc`]).
    pub fn cg_acceleration(&self, state: &State, omega: f64, alpha: f64) -> Vector6<f64> {
        let (sin, cos) = self.core.sin_cos(state.angle);
        let force = self.model.excitation.force_trig(sin, cos, omega, alpha);
        mat_vec(&self.minv_force, &force)
            - mat_vec(&self.minv_stiffness, &state.q)
            - mat_vec(&self.minv_damping, &state.v)
    }

    /// Sensor-point acceleration [m/s^2] of `state`, the shell at rest
    /// ([`Outputs::sensor_acc`], without the base load's products).
    pub fn sensor_acceleration(&self, state: &State, omega: f64, alpha: f64) -> Vector3<f64> {
        self.sensor_of(&self.cg_acceleration(state, omega, alpha))
    }

    /// Force [N] and moment about the base centre [N m] on the rigid shell,
    /// `f_B` ([`Outputs::base`]).
    pub fn base_load(&self, state: &State) -> Vector6<f64> {
        mat_vec(
            &self.model.base_stiffness,
            &(state.q + state.v * self.model.beta),
        )
    }

    /// Outputs of `state` with the shell at B moving as `shell` at the same
    /// instant (its values `q`, `v`; the derivatives do not enter): the
    /// spring deflections `T(r_i) q - T(rho_i) q_s` set the accelerations and
    /// the load on the shell `f_B` (docs/model.md §11.2). Each field is also
    /// available alone with the same bits: [`Integrator::cg_acceleration_with_shell`],
    /// [`Integrator::sensor_acceleration_with_shell`], [`Integrator::base_load_with_shell`].
    pub fn outputs_with_shell(
        &self,
        state: &State,
        omega: f64,
        alpha: f64,
        shell: &ShellMotion,
    ) -> Outputs {
        let cg_acc = self.cg_acceleration_with_shell(state, omega, alpha, shell);
        Outputs {
            sensor_acc: self.sensor_of(&cg_acc),
            cg_acc,
            q: state.q,
            v: state.v,
            base: self.base_load_with_shell(state, shell),
        }
    }

    /// [`Integrator::cg_acceleration`] with the shell moving as `shell`.
    pub fn cg_acceleration_with_shell(
        &self,
        state: &State,
        omega: f64,
        alpha: f64,
        shell: &ShellMotion,
    ) -> Vector6<f64> {
        let cg_acc = self.cg_acceleration(state, omega, alpha);
        if shell_at_rest(shell) {
            return cg_acc;
        }
        cg_acc
            + (mat_vec(&self.minv_coupling[0], &shell.q)
                + mat_vec(&self.minv_coupling[1], &shell.v))
    }

    /// [`Integrator::sensor_acceleration`] with the shell moving as `shell`.
    pub fn sensor_acceleration_with_shell(
        &self,
        state: &State,
        omega: f64,
        alpha: f64,
        shell: &ShellMotion,
    ) -> Vector3<f64> {
        self.sensor_of(&self.cg_acceleration_with_shell(state, omega, alpha, shell))
    }

    /// [`Integrator::base_load`] with the shell moving as `shell`: the load of
    /// the springs and dampers on it, `f_B`.
    pub fn base_load_with_shell(&self, state: &State, shell: &ShellMotion) -> Vector6<f64> {
        let base = self.base_load(state);
        if shell_at_rest(shell) {
            return base;
        }
        base - (mat_vec(&self.model.shell_stiffness, &shell.q)
            + mat_vec(&self.model.shell_damping, &shell.v))
    }

    /// Sensor-point acceleration from the CG acceleration.
    fn sensor_of(&self, cg_acc: &Vector6<f64>) -> Vector3<f64> {
        mat_vec(&self.model.sensor_map, cg_acc)
    }

    /// Total mechanical energy `q'^T M q' / 2 + q^T K q / 2` [J].
    pub fn energy(&self, state: &State) -> f64 {
        0.5 * state.v.dot(&(self.model.mass * state.v))
            + 0.5 * state.q.dot(&(self.model.stiffness * state.q))
    }
}

/// Whether the shell's displacement and velocity are zero (its derivatives do
/// not enter the outputs).
fn shell_at_rest(shell: &ShellMotion) -> bool {
    shell.q.iter().chain(shell.v.iter()).all(|c| *c == 0.0)
}

/// The compressor's periodic state and sensor acceleration at `omega` from its
/// harmonic balance ([`PeriodicSolution`]).
fn periodic_coefficients(
    model: &Compressor,
    omega: f64,
) -> Result<PeriodicCoefficients<12, 3>, ModelError> {
    let solution = PeriodicSolution::solve(model, omega)?;
    let mut coefficients = SMatrix::<f64, 12, 4>::zeros();
    for (harmonic, c) in solution.harmonics.iter().zip(solution.state_coefficients()) {
        let column = harmonic_column(harmonic.order)?;
        coefficients.fixed_columns_mut::<2>(column).copy_from(&c);
    }
    let rotation = harmonic_rotation(omega);
    let output = model.sensor_map * coefficients.fixed_rows::<6>(6) * rotation;
    Ok(PeriodicCoefficients {
        state: coefficients,
        output,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets;

    /// The square integral by composite Simpson over `n` tiny steps.
    fn simpson(
        model: &Compressor,
        start: State,
        h: f64,
        omega: f64,
        alpha: f64,
        n: usize,
    ) -> [f64; 3] {
        let mut integrator = Integrator::new(model).unwrap();
        let mut state = start;
        let dt = h / n as f64;
        let acc = |i: &Integrator, s: &State, k: usize| {
            i.outputs(s, omega + alpha * k as f64 * dt, alpha)
                .sensor_acc
        };
        let mut sum = acc(&integrator, &state, 0).map(|a| a * a);
        for k in 1..=n {
            let w = omega + alpha * (k - 1) as f64 * dt;
            integrator.step(&mut state, dt, w, alpha).unwrap();
            let weight = if k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            sum += acc(&integrator, &state, k).map(|a| a * a) * weight;
        }
        (sum * (dt / 3.0)).into()
    }

    #[test]
    fn outputs_alone_have_the_bits_of_outputs() {
        // The FMU computes only what is read: each per-output method must
        // return exactly what `outputs` does (bit for bit, no tolerance).
        let model = Compressor::new(&presets::paper()).unwrap();
        let mut integrator = Integrator::new(&model).unwrap();
        let mut state = State::rest(0.0);
        state.angle = 0.7;
        let shell = ShellMotion {
            q: Vector6::repeat(2e-6),
            v: Vector6::repeat(-1e-4),
            ..ShellMotion::at_rest()
        };
        for n in 0..50 {
            let (omega, alpha) = (model.omega + f64::from(n), 30.0 * f64::from(n % 2));
            integrator.step(&mut state, 1e-3, omega, alpha).unwrap();
            let out = integrator.outputs(&state, omega, alpha);
            assert_eq!(out.cg_acc, integrator.cg_acceleration(&state, omega, alpha));
            assert_eq!(
                out.sensor_acc,
                integrator.sensor_acceleration(&state, omega, alpha)
            );
            assert_eq!(out.base, integrator.base_load(&state));
            let moving = integrator.outputs_with_shell(&state, omega, alpha, &shell);
            assert_ne!(moving.base, out.base);
            let sensor = integrator.sensor_acceleration_with_shell(&state, omega, alpha, &shell);
            assert_eq!(moving.sensor_acc, sensor);
            assert_eq!(moving.base, integrator.base_load_with_shell(&state, &shell));
        }
    }

    #[test]
    fn square_integral_matches_fine_quadrature_with_a_transient() {
        let model = Compressor::new(&presets::paper()).unwrap();
        let omega = model.omega;
        // From rest at a crank angle of 1.1 rad: transient, periodic part and
        // cross terms (both phases of both harmonics) all matter.
        let mut start = State::rest(0.0);
        start.angle = 1.1;
        for (h, alpha) in [(0.2, 0.0), (0.013, 0.0), (0.05, TAU * 100.0)] {
            let mut integrator = Integrator::new(&model).unwrap();
            let mut state = start;
            let got = integrator
                .step_with_square_integral(&mut state, h, omega, alpha)
                .unwrap();
            let want = simpson(&model, start, h, omega, alpha, 20_000);
            for axis in 0..3 {
                let relative = (got[axis] - want[axis]).abs() / want[axis];
                assert!(relative < 1e-9, "h {h} alpha {alpha}: {got:?} vs {want:?}");
            }
        }
    }
}
