//! The CompressorSuspension model's values that `fmi2Reset` restores and an
//! FMU state saves (the clock is the generic layer's).

use crate::fmi2::clock::Clock;
use crate::model::{Parameters, StartMode, State};

/// The model's part of an instance: parameters, settings, motion, RMS.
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
    /// Body motion and crank angle.
    pub motion: MotionState,
    /// Integral of the squared sensor acceleration per axis since
    /// `max(rms.startTime, startTime)` [m^2/s^3], a compensated sum.
    pub rms_integral: [f64; 3],
    /// Kahan compensation of `rms_integral`.
    pub rms_error: [f64; 3],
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
            motion: MotionState::from(&State::rest(0.0)),
            rms_integral: [0.0; 3],
            rms_error: [0.0; 3],
        }
    }

    /// When the running RMS starts counting [s].
    pub fn rms_begin(&self, clock: &Clock) -> f64 {
        self.rms_start.max(clock.start_time)
    }

    /// Time covered by the running RMS so far [s].
    pub fn rms_duration(&self, clock: &Clock) -> f64 {
        (clock.time - self.rms_begin(clock)).max(0.0)
    }

    /// Adds `integral` (per axis) to the running integral, compensated.
    pub fn add_rms_integral(&mut self, integral: &[f64; 3]) {
        let totals = self.rms_integral.iter_mut().zip(&mut self.rms_error);
        for ((total, error), value) in totals.zip(integral) {
            let y = value - *error;
            let sum = *total + y;
            *error = (sum - *total) - y;
            *total = sum;
        }
    }

    /// Running RMS of the sensor acceleration along `axis` [m/s^2]: the time
    /// average of its square since [`CompressorState::rms_begin`].
    pub fn rms(&self, clock: &Clock, axis: usize) -> f64 {
        let duration = self.rms_duration(clock);
        if duration > 0.0 {
            (self.rms_integral[axis].max(0.0) / duration).sqrt()
        } else {
            0.0
        }
    }
}
