//! The CompressorSuspension model's values that `fmi2Reset` restores and an
//! FMU state saves (the clock is the generic layer's).

use nalgebra::Vector6;

use crate::fmi2::clock::Clock;
use crate::fmi2::models::common::{self, RampedInputs, RunningSquares};
use compressor_physics::model::{Parameters, ShellMotion, StartMode, State};

/// Number of shell-motion inputs: displacement and velocity at B.
pub const SHELL_INPUTS: usize = 12;

/// The model's part of an instance: parameters, settings, inputs, motion, RMS.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CompressorState {
    /// Model parameters and the crank-speed input.
    pub params: Parameters,
    /// `start.mode` (serialised as its FMI number).
    pub start_mode: StartMode,
    /// `rms.startTime` [s].
    pub rms_start: f64,
    /// Crank-speed derivative for the next step [Hz/s] (reset after it).
    pub speed_rate: f64,
    /// Crank-speed derivative now, for the outputs [Hz/s]: the one the last
    /// step ramped with, or the one set for the coming step.
    pub speed_rate_now: f64,
    /// The shell motion at B (`shell.x` to `shell.omegaZ`) and its derivatives.
    pub shell: RampedInputs,
    /// Body motion and crank angle.
    pub motion: MotionState,
    /// Integral of the squared sensor acceleration per axis since
    /// `max(rms.startTime, startTime)` [m^2/s^3].
    pub rms: RunningSquares,
}

/// The serialisable part of a [`State`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MotionState {
    /// Generalised displacement [m, rad].
    pub q: [f64; 6],
    /// Generalised velocity [m/s, rad/s].
    pub v: [f64; 6],
    /// Crank angle in [0, 2 pi) [rad].
    pub angle: f64,
}

impl From<&State> for MotionState {
    fn from(s: &State) -> Self {
        MotionState {
            q: s.q.into(),
            v: s.v.into(),
            angle: s.angle,
        }
    }
}

impl MotionState {
    /// The library's state at `time`.
    pub fn state(&self, time: f64) -> State {
        State {
            q: self.q.into(),
            v: self.v.into(),
            angle: self.angle,
            time,
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(&self.v).all(|x| x.is_finite()) && self.angle.is_finite()
    }
}

impl CompressorState {
    /// The values of a freshly instantiated instance.
    pub fn fresh() -> CompressorState {
        CompressorState {
            params: Parameters::default(),
            start_mode: StartMode::Periodic,
            rms_start: 0.0,
            speed_rate: 0.0,
            speed_rate_now: 0.0,
            shell: RampedInputs::zero(SHELL_INPUTS),
            motion: MotionState::from(&State::rest(0.0)),
            rms: RunningSquares::zero(3),
        }
    }

    /// Time covered by the running RMS so far [s].
    pub fn rms_duration(&self, clock: &Clock) -> f64 {
        common::rms_duration(self.rms_start, clock)
    }

    /// Running RMS of the sensor acceleration along `axis` [m/s^2].
    pub fn rms(&self, clock: &Clock, axis: usize) -> f64 {
        self.rms.rms(axis, self.rms_duration(clock))
    }

    /// The shell motion over the next step: values now and their derivatives.
    pub fn shell_motion(&self) -> ShellMotion {
        let part =
            |values: &[f64], from: usize| Vector6::from_column_slice(&values[from..from + 6]);
        ShellMotion {
            q: part(&self.shell.value, 0),
            v: part(&self.shell.value, 6),
            dq: part(&self.shell.rate, 0),
            dv: part(&self.shell.rate, 6),
        }
    }

    /// The shell motion now, held (for the outputs at this instant).
    pub fn shell_now(&self) -> ShellMotion {
        ShellMotion {
            dq: Vector6::zeros(),
            dv: Vector6::zeros(),
            ..self.shell_motion()
        }
    }
}
