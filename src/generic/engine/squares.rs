//! The running square integrals behind the `rms.*` outputs: compensated
//! sums over Co-Simulation steps, or Model Exchange's continuous states, from
//! `max(rms.startTime, startTime)` on; and the time-average RMS they give.

use super::{bounded, STATE_LIMIT};
use crate::generic::clock::{Clock, BEFORE_INITIALISATION};

/// Integrals of squared outputs since the RMS start, each a compensated sum.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunningSquares {
    /// Integral of each square [unit^2 s].
    pub integral: Vec<f64>,
    /// Kahan compensation of each integral.
    pub error: Vec<f64>,
}

impl RunningSquares {
    /// `n` integrals at zero.
    pub fn zero(n: usize) -> RunningSquares {
        RunningSquares {
            integral: vec![0.0; n],
            error: vec![0.0; n],
        }
    }

    /// Whether any square has been integrated.
    pub fn is_zero(&self) -> bool {
        self.integral.iter().all(|x| *x == 0.0)
    }

    /// Adds one step's integrals, compensated.
    pub fn add(&mut self, step: &[f64]) {
        let totals = self.integral.iter_mut().zip(self.error.iter_mut());
        for ((total, error), value) in totals.zip(step) {
            let y = value - *error;
            let sum = *total + y;
            *error = (sum - *total) - y;
            *total = sum;
        }
    }

    /// Sets the integrals (Model Exchange's states), uncompensated.
    pub fn set(&mut self, values: &[f64]) {
        self.integral.copy_from_slice(values);
        self.error.iter_mut().for_each(|e| *e = 0.0);
    }

    /// Time-average RMS of output `k` over `duration` [s] (0 before any time).
    pub fn rms(&self, k: usize, duration: f64) -> f64 {
        if duration > 0.0 {
            (self.integral[k].max(0.0) / duration).sqrt()
        } else {
            0.0
        }
    }

    /// Root of the sum of the squared RMS values of outputs `range`.
    pub fn combined(&self, range: std::ops::Range<usize>, duration: f64) -> f64 {
        range
            .map(|k| self.rms(k, duration).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    /// Every integral finite, non-negative and within its rounding, none
    /// before any time counted and none before initialisation: what a
    /// restored state must satisfy.
    /// In Model Exchange the integrals are continuous states that the
    /// importer's solver sets (`solver_set`): any bounded values, as
    /// `fmi2SetContinuousStates` takes them, with no compensation.
    pub fn check(
        &self,
        n: usize,
        duration: f64,
        initialised: bool,
        solver_set: bool,
    ) -> Result<(), String> {
        if self.integral.len() != n || self.error.len() != n {
            return Err(format!("the RMS integrals are not {n} values"));
        }
        if solver_set {
            if !(bounded(self.integral.iter()) && self.error.iter().all(|e| *e == 0.0)) {
                return Err(format!(
                    "an RMS integral is not finite or exceeds {STATE_LIMIT:e}, or carries a compensation"
                ));
            }
            if !initialised && !self.is_zero() {
                return Err(BEFORE_INITIALISATION.to_string());
            }
            return Ok(());
        }
        for (integral, error) in self.integral.iter().zip(&self.error) {
            if !(integral.is_finite() && *integral >= 0.0 && error.is_finite()) {
                return Err(format!(
                    "the RMS integral {integral} is not finite and non-negative"
                ));
            }
            if error.abs() > 4.0 * f64::EPSILON * integral.max(f64::MIN_POSITIVE) {
                return Err(format!(
                    "the RMS compensation {error} exceeds the rounding of {integral}"
                ));
            }
            if duration == 0.0 && *integral != 0.0 {
                return Err("an RMS integral before rms.startTime".to_string());
            }
        }
        if !initialised && !self.is_zero() {
            return Err(BEFORE_INITIALISATION.to_string());
        }
        Ok(())
    }
}

/// When the running RMS values start counting [s].
pub fn rms_begin(rms_start: f64, clock: &Clock) -> f64 {
    rms_start.max(clock.start_time)
}

/// Time covered by the running RMS values so far [s].
pub fn rms_duration(rms_start: f64, clock: &Clock) -> f64 {
    (clock.time - rms_begin(rms_start, clock)).max(0.0)
}

/// The part of a step from `clock.time` by `h` before the RMS values count [s].
pub fn uncounted(rms_start: f64, clock: &Clock, h: f64) -> f64 {
    (rms_begin(rms_start, clock) - clock.time).clamp(0.0, h)
}
