//! Time integration of the shell on its grommets alone,
//! `M_s q_s'' + C_g q_s' + K_g q_s = f_B(t)` (docs/model.md §11.3), with the
//! load `f_B` at B (force and moment from the compressor's springs) given over
//! each step as a polynomial of degree one in time.
//!
//! The shared exact core ([`crate::model::linear`]) advances `x = [q_s; q_s']`
//! with the transition matrix and the load's exact response, and integrates
//! the squared cabinet force and moment `K_g q_s + C_g q_s'` over each step in
//! closed form.

// Matrix products take their matrices by reference on purpose: a product by
// value copies the whole matrix into nalgebra's out-of-line multiplication.
#![allow(clippy::op_ref)]

use nalgebra::{Matrix6, SMatrix, SVector, Vector3, Vector6};

use crate::model::error::ModelError;
use crate::model::linear::{
    second_order_system, side_by_side, InputRamp, LinearCore, LinearSystem, SpeedLaw,
};
use crate::model::shell::Shell;

type Vector12 = SVector<f64, 12>;

/// The shell's motion at B at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShellState {
    /// Displacement `q_s = [X_s, Y_s, Z_s, phi_s, theta_s, psi_s]` [m, rad].
    pub q: Vector6<f64>,
    /// Velocity [m/s, rad/s].
    pub v: Vector6<f64>,
    /// Time [s].
    pub time: f64,
}

impl ShellState {
    /// At rest in static equilibrium.
    pub fn rest(time: f64) -> ShellState {
        ShellState {
            q: Vector6::zeros(),
            v: Vector6::zeros(),
            time,
        }
    }
}

/// The load on the shell at B over one step: `f_B(s) = value + rate s`
/// (s the time since the step's start).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShellLoad {
    /// Force [N] and moment about B [N m] at the step's start.
    pub value: Vector6<f64>,
    /// Their time derivative over the step [N/s, N m/s].
    pub rate: Vector6<f64>,
}

impl ShellLoad {
    /// A load held constant over the step.
    pub fn constant(value: Vector6<f64>) -> ShellLoad {
        ShellLoad {
            value,
            rate: Vector6::zeros(),
        }
    }
}

/// What the shell outputs at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShellOutputs {
    /// Displacement at B [m, rad].
    pub q: Vector6<f64>,
    /// Velocity at B [m/s, rad/s].
    pub v: Vector6<f64>,
    /// Shell sensor-point acceleration `T(r_S) q_s''` [m/s^2].
    pub sensor_acc: Vector3<f64>,
    /// Force [N] and moment about B's rest position [N m] into the cabinet.
    pub cabinet: Vector6<f64>,
}

/// Advances a [`ShellState`]; caches transition matrices per step length.
#[derive(Clone, Debug)]
pub struct ShellIntegrator {
    shell: Shell,
    core: LinearCore<12, 6, 6>,
    /// `M_s^-1`, `M_s^-1 K_g`, `M_s^-1 C_g`.
    minv: [Matrix6<f64>; 3],
}

/// The shell's state-space form `x' = A x + B f_B`, `x = [q_s; q_s']`, with
/// the cabinet load as the square-integrated output, and `M_s^-1`,
/// `M_s^-1 K_g`, `M_s^-1 C_g`.
#[derive(Clone, Debug)]
pub struct ShellStateSpace {
    /// The linear system.
    pub system: LinearSystem<12, 6, 6>,
    /// `M_s^-1`, `M_s^-1 K_g`, `M_s^-1 C_g`.
    pub minv: [Matrix6<f64>; 3],
}

/// The state-space form of `shell`; refuses a singular mass matrix.
pub fn state_space(shell: &Shell) -> Result<ShellStateSpace, ModelError> {
    let minv = shell
        .mass
        .try_inverse()
        .ok_or_else(|| ModelError::Inconsistent("the shell mass matrix is singular".to_string()))?;
    let minv = [minv, minv * shell.stiffness, minv * shell.damping];
    let system = second_order_system(&minv[1], &minv[2]);
    let mut input = SMatrix::<f64, 12, 6>::zeros();
    input.fixed_rows_mut::<6>(6).copy_from(&minv[0]);
    Ok(ShellStateSpace {
        system: LinearSystem {
            system,
            force_input: SMatrix::zeros(),
            input,
            excitation: None,
            highest_natural: 0.0,
            output_state: side_by_side(&shell.stiffness, &shell.damping),
            output_force: SMatrix::zeros(),
            output_input: SMatrix::zeros(),
        },
        minv,
    })
}

impl ShellIntegrator {
    /// Prepares `x' = A x + B f_B` of `shell`, with the cabinet load as the
    /// square-integrated output.
    pub fn new(shell: &Shell) -> Result<ShellIntegrator, ModelError> {
        let ShellStateSpace { system, minv } = state_space(shell)?;
        Ok(ShellIntegrator {
            shell: shell.clone(),
            core: LinearCore::new(system)?,
            minv,
        })
    }

    /// The shell being integrated.
    pub fn shell(&self) -> &Shell {
        &self.shell
    }

    /// Advances `state` by `h` [s] under the load `load`.
    pub fn step(
        &mut self,
        state: &mut ShellState,
        h: f64,
        load: &ShellLoad,
    ) -> Result<(), ModelError> {
        self.advance(state, h, load, None)
    }

    /// [`ShellIntegrator::step`], returning the integral over the step of the
    /// squared cabinet force [N^2 s] and moment [N^2 m^2 s] per component.
    pub fn step_with_square_integral(
        &mut self,
        state: &mut ShellState,
        h: f64,
        load: &ShellLoad,
    ) -> Result<[f64; 6], ModelError> {
        let mut integral = [0.0; 6];
        self.advance(state, h, load, Some(&mut integral))?;
        Ok(integral)
    }

    fn advance(
        &mut self,
        state: &mut ShellState,
        h: f64,
        load: &ShellLoad,
        integral: Option<&mut [f64; 6]>,
    ) -> Result<(), ModelError> {
        let ramp = InputRamp {
            value: load.value,
            rate: load.rate,
        };
        let mut x = pack(&state.q, &state.v);
        // No crank drives the shell: angle and speed stay zero.
        let mut angle = 0.0;
        self.core.step(
            &mut x,
            &mut angle,
            h,
            SpeedLaw::ramp(0.0, 0.0),
            Some(&ramp),
            integral,
            None,
        )?;
        state.q = x.fixed_rows::<6>(0).into_owned();
        state.v = x.fixed_rows::<6>(6).into_owned();
        state.time += h;
        Ok(())
    }

    /// Outputs of `state` under the load `load` [N, N m] at the same instant;
    /// the fields alone: [`ShellIntegrator::sensor_acceleration`],
    /// [`ShellIntegrator::cabinet_load`].
    pub fn outputs(&self, state: &ShellState, load: &Vector6<f64>) -> ShellOutputs {
        ShellOutputs {
            q: state.q,
            v: state.v,
            sensor_acc: self.sensor_acceleration(state, load),
            cabinet: self.cabinet_load(state),
        }
    }

    /// Shell sensor-point acceleration [m/s^2] under the load `load` [N, N m].
    pub fn sensor_acceleration(&self, state: &ShellState, load: &Vector6<f64>) -> Vector3<f64> {
        let [minv, minv_stiffness, minv_damping] = &self.minv;
        let acc = minv * load - minv_stiffness * state.q - minv_damping * state.v;
        &self.shell.sensor_map * acc
    }

    /// Force [N] and moment about B's rest position [N m] into the cabinet.
    pub fn cabinet_load(&self, state: &ShellState) -> Vector6<f64> {
        self.shell.cabinet_load(&state.q, &state.v)
    }

    /// Mechanical energy `q_s'^T M_s q_s' / 2 + q_s^T K_g q_s / 2` [J].
    pub fn energy(&self, state: &ShellState) -> f64 {
        0.5 * state.v.dot(&(self.shell.mass * state.v))
            + 0.5 * state.q.dot(&(self.shell.stiffness * state.q))
    }
}

fn pack(q: &Vector6<f64>, v: &Vector6<f64>) -> Vector12 {
    let mut x = Vector12::zeros();
    x.fixed_rows_mut::<6>(0).copy_from(q);
    x.fixed_rows_mut::<6>(6).copy_from(v);
    x
}
