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

use nalgebra::{SMatrix, SVector, Vector6};

use crate::model::coupled::{Coupled, COUPLED_DOF};
use crate::model::error::ModelError;
use crate::model::integrate::Outputs;
use crate::model::linear::{second_order_system, side_by_side, LinearCore, LinearSystem};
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
        let (x, v) = self.coordinates();
        pack(&x, &v)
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
}

impl CoupledIntegrator {
    /// Prepares the first-order form `x' = A x + B_F F` of `coupled`.
    pub fn new(coupled: &Coupled) -> Result<CoupledIntegrator, ModelError> {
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
        output_state
            .fixed_rows_mut::<6>(3)
            .copy_from(&side_by_side::<6, 12, 24>(
                &coupled.cabinet_stiffness,
                &coupled.cabinet_damping,
            ));
        let mut output_force = SMatrix::<f64, SQUARED, 2>::zeros();
        output_force
            .fixed_rows_mut::<3>(0)
            .copy_from(&(coupled.sensor_map * minv_force));
        let core = LinearCore::new(LinearSystem {
            system,
            force_input,
            input: SMatrix::zeros(),
            excitation: Some(coupled.compressor.excitation),
            highest_natural,
            output_state,
            output_force,
            output_input: SMatrix::zeros(),
        })?;
        Ok(CoupledIntegrator {
            coupled: coupled.clone(),
            core,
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
        self.core.step(
            &mut x,
            &mut state.angle,
            h,
            omega,
            alpha,
            None,
            integral,
            None,
        )?;
        state.unpack(&x);
        state.time += h;
        Ok(())
    }

    /// Outputs of `state` with the crank at speed `omega`, acceleration `alpha`.
    pub fn outputs(&self, state: &CoupledState, omega: f64, alpha: f64) -> CoupledOutputs {
        let c = &self.coupled;
        let (sin, cos) = self.core.sin_cos(state.angle);
        let force = c.compressor.excitation.force_trig(sin, cos, omega, alpha);
        let (x, v) = state.coordinates();
        let acc = &self.minv_force * force - &self.minv_stiffness * x - &self.minv_damping * v;
        let cg_acc = acc.fixed_rows::<6>(0).into_owned();
        let shell_acc = acc.fixed_rows::<6>(6).into_owned();
        let model = &c.compressor;
        CoupledOutputs {
            compressor: Outputs {
                sensor_acc: &model.sensor_map * cg_acc,
                cg_acc,
                q: state.q,
                v: state.v,
                base: model.shell_load(&state.q, &state.v, &state.shell_q, &state.shell_v),
            },
            shell: ShellOutputs {
                q: state.shell_q,
                v: state.shell_v,
                sensor_acc: &c.shell.sensor_map * shell_acc,
                cabinet: c.shell.cabinet_load(&state.shell_q, &state.shell_v),
            },
        }
    }

    /// Total mechanical energy `x'^T M_c x' / 2 + x^T K_c x / 2` [J].
    pub fn energy(&self, state: &CoupledState) -> f64 {
        let (x, v) = state.coordinates();
        0.5 * v.dot(&(&self.coupled.mass * v)) + 0.5 * x.dot(&(&self.coupled.stiffness * x))
    }
}

fn pack(x: &Vector12, v: &Vector12) -> Vector24 {
    let mut out = Vector24::zeros();
    out.fixed_rows_mut::<12>(0).copy_from(x);
    out.fixed_rows_mut::<12>(12).copy_from(v);
    out
}
