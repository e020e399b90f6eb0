//! Simulation runs: a speed history, a start mode and a communication step,
//! sampled into a time series of [`Outputs`].

use std::f64::consts::TAU;

use crate::model::compressor::Compressor;
use crate::model::error::ModelError;
use crate::model::integrate::{Integrator, Outputs, State};

pub use crate::model::choices::StartMode;

/// Crank speed over time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpeedProfile {
    /// A constant speed [Hz].
    Constant(f64),
    /// A linear ramp from `from` to `to` [Hz] between `start` and
    /// `start + duration` [s], constant before and after.
    Ramp {
        /// Speed before the ramp [Hz].
        from: f64,
        /// Speed after the ramp [Hz].
        to: f64,
        /// Ramp start time [s].
        start: f64,
        /// Ramp duration [s].
        duration: f64,
    },
}

impl SpeedProfile {
    /// A run-up from standstill to `speed` [Hz] over `duration` [s] from t = 0.
    pub fn run_up(speed: f64, duration: f64) -> SpeedProfile {
        SpeedProfile::Ramp {
            from: 0.0,
            to: speed,
            start: 0.0,
            duration,
        }
    }

    /// Speed [rad/s] and its rate [rad/s^2] at time `t`, and the next time at
    /// which the rate changes (if any).
    fn segment(&self, t: f64) -> (f64, f64, Option<f64>) {
        match *self {
            SpeedProfile::Constant(f) => (TAU * f, 0.0, None),
            SpeedProfile::Ramp {
                from,
                to,
                start,
                duration,
            } => {
                let end = start + duration;
                if t < start {
                    (TAU * from, 0.0, Some(start))
                } else if t < end {
                    let rate = TAU * (to - from) / duration;
                    (TAU * from + rate * (t - start), rate, Some(end))
                } else {
                    (TAU * to, 0.0, None)
                }
            }
        }
    }

    fn validate(&self) -> Result<(), ModelError> {
        let ok = match *self {
            SpeedProfile::Constant(f) => f.is_finite(),
            SpeedProfile::Ramp {
                from,
                to,
                start,
                duration,
            } => {
                from.is_finite()
                    && to.is_finite()
                    && start.is_finite()
                    && duration > 0.0
                    && duration.is_finite()
            }
        };
        if ok {
            Ok(())
        } else {
            Err(ModelError::InvalidRequest(format!(
                "speed profile {self:?}: speeds and times must be finite and a ramp's duration positive"
            )))
        }
    }
}

/// A time series of outputs, one sample per communication point (t = 0 included).
#[derive(Clone, Debug)]
pub struct Run {
    /// Sample times [s].
    pub time: Vec<f64>,
    /// Outputs at each sample time.
    pub outputs: Vec<Outputs>,
}

/// Simulates `model` from t = 0 to `duration` with communication step `step`.
pub fn simulate(
    model: &Compressor,
    profile: SpeedProfile,
    start: StartMode,
    step: f64,
    duration: f64,
) -> Result<Run, ModelError> {
    profile.validate()?;
    if !(step > 0.0 && step.is_finite() && duration >= 0.0 && duration.is_finite()) {
        return Err(ModelError::InvalidRequest(format!(
            "step = {step} s must be positive and duration = {duration} s non-negative"
        )));
    }
    const MAX_SAMPLES: f64 = 1e8;
    if duration / step > MAX_SAMPLES {
        return Err(ModelError::InvalidRequest(format!(
            "duration / step = {} samples exceeds the limit of {MAX_SAMPLES:e}",
            duration / step
        )));
    }
    let mut integrator = Integrator::new(model)?;
    let (omega0, alpha0, _) = profile.segment(0.0);
    let mut state = match start {
        StartMode::Rest => State::rest(0.0),
        StartMode::Periodic => State::periodic(model, omega0, 0.0)?,
    };
    let steps = (duration / step).round() as usize;
    let mut run = Run {
        time: Vec::with_capacity(steps + 1),
        outputs: Vec::with_capacity(steps + 1),
    };
    run.time.push(0.0);
    run.outputs.push(integrator.outputs(&state, omega0, alpha0));
    for n in 1..=steps {
        let target = n as f64 * step;
        // Split the step where the speed law changes so each piece is linear.
        while state.time < target {
            let (omega, alpha, change) = profile.segment(state.time);
            let end = change
                .filter(|&c| c > state.time && c < target)
                .unwrap_or(target);
            let h = end - state.time;
            if h <= 0.0 {
                break;
            }
            integrator.step(&mut state, h, omega, alpha)?;
            if end == target {
                state.time = target;
            }
        }
        let (omega, alpha, _) = profile.segment(target);
        run.time.push(target);
        run.outputs.push(integrator.outputs(&state, omega, alpha));
    }
    Ok(run)
}

impl Run {
    /// RMS of sensor acceleration per axis over samples with `time >= from`.
    pub fn sensor_rms(&self, from: f64) -> [f64; 3] {
        let mut sum = [0.0; 3];
        let mut count = 0usize;
        for (t, o) in self.time.iter().zip(&self.outputs) {
            if *t >= from {
                for (axis, total) in sum.iter_mut().enumerate() {
                    *total += o.sensor_acc[axis] * o.sensor_acc[axis];
                }
                count += 1;
            }
        }
        sum.map(|s| (s / count.max(1) as f64).sqrt())
    }

    /// Largest displacement of any spring top from equilibrium [m].
    pub fn peak_mount_excursion(&self, model: &Compressor) -> f64 {
        self.outputs
            .iter()
            .map(|o| model.mount_excursion(&o.q))
            .fold(0.0, f64::max)
    }
}
