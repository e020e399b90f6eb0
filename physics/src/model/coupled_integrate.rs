//! Time integration of the compressor in its shell on grommets, the coupled
//! 12-DoF system `M_c x'' + C_c x' + K_c x = F_map F(angle, w, alpha)` with
//! `x = [q; q_s]` (docs/model.md §11.4), for any step and any speed history.
//!
//! The shared exact core ([`crate::model::linear`]) advances the 24 states
//! `[q; q_s; q'; q_s']`: at constant speed with the transition matrix and the
//! exact periodic solution (its own harmonic balance of the first-order form),
//! with a varying speed by Gauss-Legendre quadrature of the crank force over
//! substeps of bounded phase. It integrates the squared compressor sensor
//! acceleration and the squared cabinet force and moment over each step, in
//! closed form at constant speed.

// Matrix products take their matrices by reference on purpose: a product by
// value copies the whole matrix into nalgebra's out-of-line multiplication
// (the coupled step ran twice as slow that way).
#![allow(clippy::op_ref)]

use nalgebra::{SMatrix, SVector, Vector3, Vector6};

use crate::model::coupled::{Coupled, COUPLED_DOF};
use crate::model::error::ModelError;
use crate::model::integrate::Outputs;
use crate::model::linear::{
    harmonic_column, harmonic_rotation, mat_vec, second_order_system, side_by_side, LinearCore,
    LinearSystem, PeriodicCoefficients, SpeedLaw,
};
use crate::model::modes::modes;
use crate::model::shell_integrate::ShellOutputs;
use crate::model::steady::PeriodicSolution;

type Matrix12 = SMatrix<f64, COUPLED_DOF, COUPLED_DOF>;
type Vector12 = SVector<f64, COUPLED_DOF>;
type Vector24 = SVector<f64, 24>;

/// Square-integrated outputs: compressor sensor acceleration (3), then the
/// cabinet force and moment (6).
const SQUARED: usize = 9;

/// Both bodies' motion and the crank's angle at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoupledState {
    /// Compressor displacement `q` at its CG [m, rad].
    pub q: Vector6<f64>,
    /// Compressor velocity [m/s, rad/s].
    pub v: Vector6<f64>,
    /// Shell displacement `q_s` at B [m, rad].
    pub shell_q: Vector6<f64>,
    /// Shell velocity [m/s, rad/s].
    pub shell_v: Vector6<f64>,
    /// Crank angle, kept in [0, 2 pi) [rad].
    pub angle: f64,
    /// Time [s].
    pub time: f64,
}

impl CoupledState {
    /// Both bodies at rest in static equilibrium, crank angle 0.
    pub fn rest(time: f64) -> CoupledState {
        CoupledState {
            q: Vector6::zeros(),
            v: Vector6::zeros(),
            shell_q: Vector6::zeros(),
            shell_v: Vector6::zeros(),
            angle: 0.0,
            time,
        }
    }

    /// On the coupled periodic steady state at speed `omega` [rad/s], crank angle 0.
    pub fn periodic(coupled: &Coupled, omega: f64, time: f64) -> Result<CoupledState, ModelError> {
        let (x, v) = PeriodicSolution::solve(coupled, omega)?.state_at(0.0);
        let mut state = CoupledState {
            angle: 0.0,
            time,
            ..CoupledState::rest(time)
        };
        state.unpack(&pack(&x, &v));
        Ok(state)
    }

    /// The coordinates `x = [q; q_s]` and their velocities.
    pub fn coordinates(&self) -> (Vector12, Vector12) {
        let mut x = Vector12::zeros();
        let mut v = Vector12::zeros();
        x.fixed_rows_mut::<6>(0).copy_from(&self.q);
        x.fixed_rows_mut::<6>(6).copy_from(&self.shell_q);
        v.fixed_rows_mut::<6>(0).copy_from(&self.v);
        v.fixed_rows_mut::<6>(6).copy_from(&self.shell_v);
        (x, v)
    }

    fn packed(&self) -> Vector24 {
        let mut out = Vector24::zeros();
        for (k, part) in [&self.q, &self.shell_q, &self.v, &self.shell_v]
            .into_iter()
            .enumerate()
        {
            out.fixed_rows_mut::<6>(6 * k).copy_from(part);
        }
        out
    }

    fn unpack(&mut self, x: &Vector24) {
        self.q = x.fixed_rows::<6>(0).into_owned();
        self.shell_q = x.fixed_rows::<6>(6).into_owned();
        self.v = x.fixed_rows::<6>(12).into_owned();
        self.shell_v = x.fixed_rows::<6>(18).into_owned();
    }
}

/// Square integrals over one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoupledSquares {
    /// Of the compressor sensor acceleration per axis [m^2/s^3].
    pub sensor: [f64; 3],
    /// Of the cabinet force [N^2 s] and moment [N^2 m^2 s] per component.
    pub cabinet: [f64; 6],
}

/// What the coupled system outputs at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoupledOutputs {
    /// The compressor's outputs; `base` is the spring load on the moving shell, `f_B`.
    pub compressor: Outputs,
    /// The shell's motion, sensor acceleration and cabinet load.
    pub shell: ShellOutputs,
}

/// Advances a [`CoupledState`]; caches transition matrices per step length.
#[derive(Clone, Debug)]
pub struct CoupledIntegrator {
    coupled: Coupled,
    core: LinearCore<24, 0, SQUARED>,
    minv_stiffness: Matrix12,
    minv_damping: Matrix12,
    minv_force: SMatrix<f64, COUPLED_DOF, 2>,
    /// `[K_g, C_g]` on the state: the cabinet load.
    cabinet_rows: SMatrix<f64, 6, 24>,
    /// Those maps' rows per body (compressor, shell), for one body's acceleration alone.
    body_rows: [BodyRows; 2],
}

/// Rows `6 b..6 b + 6` of `M^-1 F_map`, `M^-1 K`, `M^-1 C` for body `b`.
#[derive(Clone, Debug)]
struct BodyRows {
    force: SMatrix<f64, 6, 2>,
    stiffness: SMatrix<f64, 6, COUPLED_DOF>,
    damping: SMatrix<f64, 6, COUPLED_DOF>,
}

/// The coupled system's first-order form `x' = A x + B_F F`, `x = [q; q_s;
/// q'; q_s']`, with the compressor sensor acceleration (3) and the cabinet
/// force and moment (6) as the square-integrated outputs, and the matrices
/// its accelerations and cabinet load are made of.
#[derive(Clone, Debug)]
pub struct CoupledStateSpace {
    /// The linear system.
    pub system: LinearSystem<24, 0, SQUARED>,
    /// `M_c^-1 K_c`.
    pub minv_stiffness: Matrix12,
    /// `M_c^-1 C_c`.
    pub minv_damping: Matrix12,
    /// `M_c^-1 F_map`.
    pub minv_force: SMatrix<f64, COUPLED_DOF, 2>,
    /// `[K_g, C_g]` on the state: the cabinet load.
    pub cabinet_rows: SMatrix<f64, 6, 24>,
}

/// The first-order form of `coupled`; refuses a singular mass matrix.
pub fn state_space(coupled: &Coupled) -> Result<CoupledStateSpace, ModelError> {
    let minv = coupled.mass.try_inverse().ok_or_else(|| {
        ModelError::Inconsistent("the coupled mass matrix is singular".to_string())
    })?;
    let minv_stiffness = minv * coupled.stiffness;
    let minv_damping = minv * coupled.damping;
    let minv_force = minv * coupled.force_map;
    let system: SMatrix<f64, 24, 24> = second_order_system(&minv_stiffness, &minv_damping);
    let mut force_input = SMatrix::<f64, 24, 2>::zeros();
    force_input.fixed_rows_mut::<12>(12).copy_from(&minv_force);
    let highest_natural = modes(coupled)
        .last()
        .map_or(0.0, |m| m.frequency * std::f64::consts::TAU);
    let mut output_state = SMatrix::<f64, SQUARED, 24>::zeros();
    output_state
        .fixed_rows_mut::<3>(0)
        .copy_from(&(coupled.sensor_map * system.fixed_rows::<12>(12)));
    let cabinet_rows =
        side_by_side::<6, 12, 24>(&coupled.cabinet_stiffness, &coupled.cabinet_damping);
    output_state.fixed_rows_mut::<6>(3).copy_from(&cabinet_rows);
    let mut output_force = SMatrix::<f64, SQUARED, 2>::zeros();
    output_force
        .fixed_rows_mut::<3>(0)
        .copy_from(&(coupled.sensor_map * minv_force));
    Ok(CoupledStateSpace {
        system: LinearSystem {
            system,
            force_input,
            input: SMatrix::zeros(),
            excitation: Some(coupled.compressor.excitation),
            highest_natural,
            output_state,
            output_force,
            output_input: SMatrix::zeros(),
        },
        minv_stiffness,
        minv_damping,
        minv_force,
        cabinet_rows,
    })
}

impl CoupledIntegrator {
    /// Prepares the first-order form `x' = A x + B_F F` of `coupled`.
    pub fn new(coupled: &Coupled) -> Result<CoupledIntegrator, ModelError> {
        let CoupledStateSpace {
            system,
            minv_stiffness,
            minv_damping,
            minv_force,
            cabinet_rows,
        } = state_space(coupled)?;
        let core = LinearCore::new(system)?;
        let body_rows = [0, 6].map(|first| BodyRows {
            force: minv_force.fixed_rows::<6>(first).into_owned(),
            stiffness: minv_stiffness.fixed_rows::<6>(first).into_owned(),
            damping: minv_damping.fixed_rows::<6>(first).into_owned(),
        });
        Ok(CoupledIntegrator {
            coupled: coupled.clone(),
            core,
            cabinet_rows,
            body_rows,
            minv_stiffness,
            minv_damping,
            minv_force,
        })
    }

    /// The system being integrated.
    pub fn coupled(&self) -> &Coupled {
        &self.coupled
    }

    /// Advances `state` by `h` [s] with the crank speed `omega + alpha s`
    /// (s the time since the step's start) [rad/s, rad/s^2].
    pub fn step(
        &mut self,
        state: &mut CoupledState,
        h: f64,
        omega: f64,
        alpha: f64,
    ) -> Result<(), ModelError> {
        self.advance(state, h, omega, alpha, None)
    }

    /// [`CoupledIntegrator::step`], returning the integrals over the step of
    /// the squared compressor sensor acceleration and cabinet load.
    pub fn step_with_square_integral(
        &mut self,
        state: &mut CoupledState,
        h: f64,
        omega: f64,
        alpha: f64,
    ) -> Result<CoupledSquares, ModelError> {
        let mut integral = [0.0; SQUARED];
        self.advance(state, h, omega, alpha, Some(&mut integral))?;
        let [a, b, c, fx, fy, fz, mx, my, mz] = integral;
        Ok(CoupledSquares {
            sensor: [a, b, c],
            cabinet: [fx, fy, fz, mx, my, mz],
        })
    }

    fn advance(
        &mut self,
        state: &mut CoupledState,
        h: f64,
        omega: f64,
        alpha: f64,
        integral: Option<&mut [f64; SQUARED]>,
    ) -> Result<(), ModelError> {
        let mut x = state.packed();
        let (coupled, cabinet) = (&self.coupled, &self.cabinet_rows);
        let solver = |omega: f64| periodic_coefficients(coupled, cabinet, omega);
        self.core.step(
            &mut x,
            &mut state.angle,
            h,
            SpeedLaw::ramp(omega, alpha),
            None,
            integral,
            Some(&solver),
        )?;
        state.unpack(&x);
        state.time += h;
        Ok(())
    }

    /// Outputs of `state` with the crank at speed `omega`, acceleration `alpha`.
    /// Each field is also available alone: [`CoupledIntegrator::accelerations`],
    /// [`CoupledIntegrator::sensor_acceleration`],
    /// [`CoupledIntegrator::shell_sensor_acceleration`],
    /// [`CoupledIntegrator::base_load`], [`CoupledIntegrator::cabinet_load`].
    pub fn outputs(&self, state: &CoupledState, omega: f64, alpha: f64) -> CoupledOutputs {
        let c = &self.coupled;
        let (cg_acc, shell_acc) = self.accelerations(state, omega, alpha);
        CoupledOutputs {
            compressor: Outputs {
                sensor_acc: &c.compressor.sensor_map * cg_acc,
                cg_acc,
                q: state.q,
                v: state.v,
                base: self.base_load(state),
            },
            shell: ShellOutputs {
                q: state.shell_q,
                v: state.shell_v,
                sensor_acc: &c.shell.sensor_map * shell_acc,
                cabinet: self.cabinet_load(state),
            },
        }
    }

    /// The compressor's CG acceleration `q''` and the shell's at B, `q_s''`
    /// [m/s^2, rad/s^2].
    pub fn accelerations(
        &self,
        state: &CoupledState,
        omega: f64,
        alpha: f64,
    ) -> (Vector6<f64>, Vector6<f64>) {
        let c = &self.coupled;
        let (sin, cos) = self.core.sin_cos(state.angle);
        let force = c.compressor.excitation.force_trig(sin, cos, omega, alpha);
        let (x, v) = state.coordinates();
        let acc = &self.minv_force * force - &self.minv_stiffness * x - &self.minv_damping * v;
        (
            acc.fixed_rows::<6>(0).into_owned(),
            acc.fixed_rows::<6>(6).into_owned(),
        )
    }

    /// One body's acceleration (`first` 0: the compressor, 6: the shell), the rows `first..first + 6` of
    /// [`CoupledIntegrator::accelerations`] with the same bits (each row's
    /// products run in the same order) at half the products.
    fn body_acceleration(
        &self,
        state: &CoupledState,
        omega: f64,
        alpha: f64,
        first: usize,
    ) -> Vector6<f64> {
        let c = &self.coupled;
        let (sin, cos) = self.core.sin_cos(state.angle);
        let force = c.compressor.excitation.force_trig(sin, cos, omega, alpha);
        let (x, v) = state.coordinates();
        let body = &self.body_rows[first / 6];
        mat_vec(&body.force, &force) - mat_vec(&body.stiffness, &x) - mat_vec(&body.damping, &v)
    }

    /// The compressor's sensor acceleration [m/s^2]
    /// ([`Outputs::sensor_acc`] of [`CoupledOutputs::compressor`]).
    pub fn sensor_acceleration(
        &self,
        state: &CoupledState,
        omega: f64,
        alpha: f64,
    ) -> Vector3<f64> {
        mat_vec(
            &self.coupled.compressor.sensor_map,
            &self.body_acceleration(state, omega, alpha, 0),
        )
    }

    /// The shell's sensor acceleration [m/s^2] ([`ShellOutputs::sensor_acc`]).
    pub fn shell_sensor_acceleration(
        &self,
        state: &CoupledState,
        omega: f64,
        alpha: f64,
    ) -> Vector3<f64> {
        mat_vec(
            &self.coupled.shell.sensor_map,
            &self.body_acceleration(state, omega, alpha, 6),
        )
    }

    /// The springs' load on the moving shell at B, `f_B` [N, N m] ([`Outputs::base`]).
    pub fn base_load(&self, state: &CoupledState) -> Vector6<f64> {
        self.coupled
            .compressor
            .shell_load(&state.q, &state.v, &state.shell_q, &state.shell_v)
    }

    /// Force [N] and moment [N m] into the cabinet ([`ShellOutputs::cabinet`]).
    pub fn cabinet_load(&self, state: &CoupledState) -> Vector6<f64> {
        self.coupled
            .shell
            .cabinet_load(&state.shell_q, &state.shell_v)
    }

    /// Total mechanical energy `x'^T M_c x' / 2 + x^T K_c x / 2` [J].
    pub fn energy(&self, state: &CoupledState) -> f64 {
        let (x, v) = state.coordinates();
        0.5 * v.dot(&(&self.coupled.mass * v)) + 0.5 * x.dot(&(&self.coupled.stiffness * x))
    }
}

/// The coupled periodic state and square-integrated outputs at `omega` from
/// the same harmonic balance as [`CoupledState::periodic`] ([`PeriodicSolution`]):
/// a state started there stays exactly on the core's periodic solution, its
/// transient exactly zero (so the square integrals skip the transient terms).
fn periodic_coefficients(
    coupled: &Coupled,
    cabinet_rows: &SMatrix<f64, 6, 24>,
    omega: f64,
) -> Result<PeriodicCoefficients<24, SQUARED>, ModelError> {
    let solution = PeriodicSolution::solve(coupled, omega)?;
    let mut state = SMatrix::<f64, 24, 4>::zeros();
    for (harmonic, (position, velocity)) in solution.harmonics.iter().zip(solution.coefficients()) {
        let column = harmonic_column(harmonic.order)?;
        state
            .fixed_view_mut::<COUPLED_DOF, 2>(0, column)
            .copy_from(&position);
        state
            .fixed_view_mut::<COUPLED_DOF, 2>(COUPLED_DOF, column)
            .copy_from(&velocity);
    }
    let mut output = SMatrix::<f64, SQUARED, 4>::zeros();
    output.fixed_rows_mut::<3>(0).copy_from(
        &(coupled.sensor_map
            * state.fixed_rows::<COUPLED_DOF>(COUPLED_DOF)
            * harmonic_rotation(omega)),
    );
    output
        .fixed_rows_mut::<6>(3)
        .copy_from(&(cabinet_rows * state));
    Ok(PeriodicCoefficients { state, output })
}

fn pack(x: &Vector12, v: &Vector12) -> Vector24 {
    let mut out = Vector24::zeros();
    out.fixed_rows_mut::<12>(0).copy_from(x);
    out.fixed_rows_mut::<12>(12).copy_from(v);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets;

    #[test]
    fn outputs_alone_have_the_bits_of_outputs() {
        // One body's rows of the accelerations alone sum in the same order as
        // the whole product: the per-output methods equal `outputs` bit for bit.
        let coupled = Coupled::new(&presets::load("paper").unwrap()).unwrap();
        let mut integrator = CoupledIntegrator::new(&coupled).unwrap();
        let mut state = CoupledState::rest(0.0);
        state.angle = 0.7;
        let omega = coupled.omega();
        for n in 0..50 {
            let alpha = 30.0 * f64::from(n % 2);
            integrator.step(&mut state, 1e-3, omega, alpha).unwrap();
            let out = integrator.outputs(&state, omega, alpha);
            let sensor = integrator.sensor_acceleration(&state, omega, alpha);
            assert_eq!(out.compressor.sensor_acc, sensor);
            let shell_sensor = integrator.shell_sensor_acceleration(&state, omega, alpha);
            assert_eq!(out.shell.sensor_acc, shell_sensor);
            assert_eq!(out.compressor.base, integrator.base_load(&state));
            assert_eq!(out.shell.cabinet, integrator.cabinet_load(&state));
        }
    }
}
