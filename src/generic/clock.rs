//! The time bookkeeping every model shares: the phase, the experiment's
//! start and stop, the FMU's time as a compensated sum of the steps, and the
//! tolerance with which a master's communication point must match it.

use crate::generic::machine::{Kind, Phase, Version};

/// The longest communication step any model takes [s] (about 32 years):
/// longer ones are refused before any arithmetic, which for a step of 1e35 s
/// would never end (the matrix exponential) and for 1e308 s overflow the time.
pub const MAX_STEP: f64 = 1e9;

/// The refusal of a saved state from before initialisation that holds a run
/// (time moved, or a model's integrals or motion not at their start).
pub const BEFORE_INITIALISATION: &str = "a state before initialisation holds a run";

/// The part of an instance's state that is not the model's: what
/// `fmi2Reset` restores and an FMU state saves besides the model's values.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Clock {
    /// The interface the instance serves.
    pub kind: Kind,
    /// The FMI version whose functions it serves.
    pub version: Version,
    /// Where the instance is.
    pub phase: Phase,
    /// From `fmi2SetupExperiment`.
    pub start_time: f64,
    /// From `fmi2SetupExperiment`, if defined.
    pub stop_time: Option<f64>,
    /// Current time [s], a compensated sum of the steps.
    pub time: f64,
    /// Kahan compensation of `time`.
    pub time_error: f64,
    /// Sum of |t| over the ends of the steps taken [s]: bounds the rounding
    /// error of a master that sums its time step by step.
    pub time_magnitude_sum: f64,
    /// End time of the last successful step.
    pub last_successful_time: f64,
    /// Whether the FMU asks the master to end the run (`fmi2Terminated`);
    /// no model of this library does.
    pub terminated: bool,
}

impl Clock {
    /// The clock of a freshly instantiated instance of `kind` and `version`.
    pub fn fresh(kind: Kind, version: Version) -> Clock {
        Clock {
            kind,
            version,
            phase: Phase::Instantiated,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            time_error: 0.0,
            time_magnitude_sum: 0.0,
            last_successful_time: 0.0,
            terminated: false,
        }
    }

    /// Whether initialisation is done (the model runs on its own state).
    pub fn is_initialised(&self) -> bool {
        !matches!(self.phase, Phase::Instantiated | Phase::InitializationMode)
    }

    /// Model Exchange: the importer's time `t` (`fmi2SetTime`), checked
    /// finite and not before the start.
    pub fn set_time(&mut self, function: &str, t: f64) -> Result<(), String> {
        let floor = self.start_time - self.tolerance(t);
        if !(t.is_finite() && t >= floor) {
            return Err(format!(
                "{function}: time = {t} s must be finite and not before startTime = {} s",
                self.start_time
            ));
        }
        self.time = t;
        self.last_successful_time = t;
        Ok(())
    }

    /// Puts the time back to `start` with no steps taken.
    pub fn restart(&mut self, start: f64) {
        self.start_time = start;
        self.time = start;
        self.time_error = 0.0;
        self.time_magnitude_sum = 0.0;
        self.last_successful_time = start;
    }

    /// The largest |t - t_fmu| that `fmi2DoStep` accepts as rounding [s].
    ///
    /// A master that sums `t += h` rounds each sum by at most half an ulp,
    /// `eps/2 |t_k|`, so after the steps so far its time is off by at most
    /// `eps/2` times the sum of |t_k| over the step ends, which the clock
    /// keeps. Twice that, plus 16 ulps of the largest time involved (for
    /// masters that compute `t0 + k h` and for the start time), is the
    /// tolerance.
    pub fn tolerance(&self, t: f64) -> f64 {
        let scale = self.start_time.abs().max(self.time.abs()).max(t.abs());
        f64::EPSILON * (16.0 * scale + self.time_magnitude_sum)
    }

    /// Checks a step from `t` over `h` against the clock; the message names
    /// the values and what is valid.
    #[inline]
    pub fn check_step(&self, function: &str, t: f64, h: f64) -> Result<(), String> {
        let ends_in_time = match self.stop_time {
            Some(stop) => self.time + h <= stop + 1e3 * f64::EPSILON * stop.abs().max(1.0),
            None => true,
        };
        if h > 0.0
            && h <= MAX_STEP
            && t.is_finite()
            && (t - self.time).abs() <= self.tolerance(t)
            && ends_in_time
        {
            return Ok(());
        }
        Err(self.step_refusal(function, t, h))
    }

    /// Why a step from `t` over `h` is refused.
    #[cold]
    #[inline(never)]
    fn step_refusal(&self, function: &str, t: f64, h: f64) -> String {
        if !(h > 0.0 && h <= MAX_STEP) {
            return format!(
                "{function}: communicationStepSize = {h} must be positive and at most {MAX_STEP:e} s"
            );
        }
        let now = self.time;
        let tolerance = self.tolerance(t);
        if !(t.is_finite() && (t - now).abs() <= tolerance) {
            return format!(
                "{function}: currentCommunicationPoint = {t} s does not match the FMU's time {now} s \
                 (the rounding of a master's time allows {tolerance:e} s)"
            );
        }
        let stop = self.stop_time.unwrap_or(f64::INFINITY);
        format!("{function}: a step from {now} by {h} ends past stopTime = {stop}")
    }

    /// Advances the time by `h` with compensated summation, so that start +
    /// sum of h stays exact to rounding over any number of steps.
    pub fn advance(&mut self, h: f64) {
        let now = self.time;
        let y = h - self.time_error;
        let sum = now + y;
        self.time_error = (sum - now) - y;
        self.time = sum;
        self.time_magnitude_sum += sum.abs();
        self.last_successful_time = sum;
    }

    /// Every value finite and consistent: what a restored state must satisfy.
    pub fn check(&self) -> Result<(), String> {
        let times = [
            ("startTime", self.start_time),
            ("time", self.time),
            ("last successful time", self.last_successful_time),
            ("stopTime", self.stop_time.unwrap_or(self.start_time)),
        ];
        for (name, value) in times {
            if !value.is_finite() {
                return Err(format!("{name} = {value} is not finite"));
            }
        }
        if self.stop_time.is_some_and(|stop| stop < self.start_time) {
            return Err("stopTime is before startTime".to_string());
        }
        let before_start = match self.kind {
            Kind::CoSimulation => self.time < self.start_time,
            Kind::ModelExchange => self.time < self.start_time - self.tolerance(self.time),
        };
        if before_start || self.last_successful_time != self.time {
            return Err(format!(
                "time = {} is not a step end after startTime = {}",
                self.time, self.start_time
            ));
        }
        if self.time_error.is_nan()
            || self.time_error.abs() > 4.0 * f64::EPSILON * self.time.abs().max(f64::MIN_POSITIVE)
        {
            return Err(format!(
                "the time compensation {} exceeds the rounding of time = {}",
                self.time_error, self.time
            ));
        }
        if !(self.time_magnitude_sum.is_finite() && self.time_magnitude_sum >= 0.0) {
            return Err(format!(
                "the time magnitude sum {} is not a sum of step ends",
                self.time_magnitude_sum
            ));
        }
        let lacking =
            self.version == Version::Fmi3 && matches!(self.phase, Phase::Error | Phase::StepFailed);
        if self.terminated
            || self.phase == Phase::Fatal
            || lacking
            || !self.phase.belongs_to(self.kind)
        {
            return Err(format!(
                "phase {} of a {} instance cannot be restored",
                self.phase.name(self.version),
                self.kind.name()
            ));
        }
        if !self.is_initialised() && self.time != self.start_time {
            return Err(BEFORE_INITIALISATION.to_string());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_million_steps_of_a_millisecond_do_not_drift() {
        let mut clock = Clock::fresh(Kind::CoSimulation, Version::Fmi2);
        for _ in 0..10_000_000 {
            clock.advance(1e-3);
        }
        // Compensated: within a few ulps of 1e4 s (naive summation is off by ~1e-9 s).
        assert!(
            (clock.time - 1e4).abs() <= 4.0 * f64::EPSILON * 1e4,
            "{}",
            clock.time
        );
        assert!(clock.check_step("fmi2DoStep", 1e4, 1e-3).is_ok());
    }

    #[test]
    fn an_endless_step_and_an_infinite_communication_point_are_refused() {
        let clock = Clock::fresh(Kind::CoSimulation, Version::Fmi3);
        for h in [1e35, 1e50, 1e308, f64::INFINITY] {
            let err = clock.check_step("fmi3DoStep", 0.0, h).unwrap_err();
            assert!(err.contains("at most 1e9 s"), "{err}");
        }
        for t in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            let err = clock.check_step("fmi3DoStep", t, 1e-3).unwrap_err();
            assert!(err.contains("does not match the FMU's time"), "{err}");
        }
        assert!(clock.check_step("fmi3DoStep", 0.0, MAX_STEP).is_ok());
    }

    #[test]
    fn a_step_past_stop_time_by_more_than_rounding_is_refused() {
        let mut clock = Clock::fresh(Kind::CoSimulation, Version::Fmi2);
        clock.stop_time = Some(3.0);
        clock.restart(0.0);
        clock.advance(3.0 - 1e-3);
        // fmi-sim ends at 3.0000000000000004: accepted.
        assert!(clock.check_step("f", clock.time, 1e-3 + 4.4e-16).is_ok());
        let err = clock.check_step("f", clock.time, 2e-3).unwrap_err();
        assert!(err.contains("past stopTime = 3"), "{err}");
    }
}
