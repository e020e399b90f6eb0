//! What the three bindings share: the inputs that follow their derivative
//! over a step, the running square integrals behind the `rms.*` outputs, the
//! settings' and inputs' checks, the spring's derived values, the lazy read
//! of an output group, and the bound that makes a step's finiteness check on
//! the state enough.

use std::f64::consts::TAU;

use nalgebra::{Vector3, Vector6};

use crate::fmi2::clock::{Clock, BEFORE_INITIALISATION};
use crate::fmi2::models::rows::Variable;
use crate::fmi2::models::rows::INPUT_LIMIT;
use crate::fmi2::models::sources::{Derived, Setting, Source};
use compressor_physics::model::params::{check_value, Param};
use compressor_physics::model::{Compressor, ModelError, Parameters, StartMode};

/// Largest |rms.startTime| [s], as its declared range.
pub const RMS_START_LIMIT: f64 = 1e9;

/// Largest magnitude a state component may reach in a step that is accepted.
///
/// Every output is a linear map of the state (and of the inputs, each bounded
/// by [`INPUT_LIMIT`], and of the crank force, bounded by the parameters'
/// ranges) with matrices whose entries the parameter ranges bound far below
/// 1e100 (stiffness at most 1e9 N/m per spring over masses and inertias of at
/// least 1e-9). So a state within 1e100 gives finite outputs: a step checks
/// the state, and the outputs need no check of their own when they are read.
pub const STATE_LIMIT: f64 = 1e100;

/// Whether every value is finite and within [`STATE_LIMIT`] (NaN is not).
pub fn bounded<'a>(values: impl IntoIterator<Item = &'a f64>) -> bool {
    values.into_iter().all(|x| x.abs() <= STATE_LIMIT)
}

/// An output group of one instant read lazily: the value `slot` of `model`
/// holds, else `compute`'s, kept there (the bindings compute on a read only
/// the group read and drop every group when a value changes).
pub fn read_once<M, T: Copy, E>(
    model: &mut M,
    slot: fn(&mut M) -> &mut Option<T>,
    compute: impl FnOnce(&mut M) -> Result<T, E>,
) -> Result<T, E> {
    if let Some(value) = *slot(model) {
        return Ok(value);
    }
    let value = compute(model)?;
    Ok(*slot(model).insert(value))
}

/// The compressor's output groups of one instant, each computed alone when
/// first read and kept until a value changes; `S` is the model's state (the
/// compressor's, or both bodies' in the coupled model).
pub struct CompressorReads<S> {
    /// The model's state (`cg.x`, `cg.vx`, ..., the crank angle).
    pub state: Option<S>,
    /// The sensor acceleration.
    pub sensor_acc: Option<Vector3<f64>>,
    /// The CG acceleration.
    pub cg_acc: Option<Vector6<f64>>,
    /// The load on the shell at B.
    pub base: Option<Vector6<f64>>,
}

impl<S> Default for CompressorReads<S> {
    fn default() -> Self {
        CompressorReads {
            state: None,
            sensor_acc: None,
            cg_acc: None,
            base: None,
        }
    }
}

impl<S> CompressorReads<S> {
    /// Drops every group (each field's tag only: cheaper than a new value).
    pub fn clear(&mut self) {
        self.state = None;
        self.sensor_acc = None;
        self.cg_acc = None;
        self.base = None;
    }
}

/// A model's state now: `now`'s once initialised; before, the initial state
/// `initial` makes (it may solve the periodic start), kept in `slot` until a
/// value changes.
pub fn state_now<M, S: Copy, E>(
    model: &mut M,
    clock: &Clock,
    slot: fn(&mut M) -> &mut Option<S>,
    now: impl FnOnce(&M) -> S,
    initial: impl FnOnce(&mut M) -> Result<S, E>,
) -> Result<S, E> {
    if clock.is_initialised() {
        return Ok(now(model));
    }
    read_once(model, slot, initial)
}

/// The value in `slot`, made by `build` when missing. The build runs out of
/// line: an integrator holds kilobytes of matrices, and building one inline
/// would give every hot caller a frame of that size.
pub fn built<T, E>(
    slot: &mut Option<T>,
    build: impl FnOnce() -> Result<T, E>,
) -> Result<&mut T, E> {
    match slot {
        Some(value) => Ok(value),
        None => build_into(slot, build),
    }
}

#[cold]
#[inline(never)]
fn build_into<T, E>(
    slot: &mut Option<T>,
    build: impl FnOnce() -> Result<T, E>,
) -> Result<&mut T, E> {
    Ok(slot.insert(build()?))
}

/// The start mode numbered `value` (as `fmi2SetInteger` passes it).
pub fn start_mode(value: f64) -> Result<StartMode, ModelError> {
    let whole = value as i32;
    if f64::from(whole) != value {
        return Err(StartMode::ENUMERATION.not_a_choice("start.mode", &value.to_string()));
    }
    StartMode::try_from(whole)
        .map_err(|_| StartMode::ENUMERATION.not_a_choice("start.mode", &value.to_string()))
}

/// Checks one value of a settable source on its own, whatever the model:
/// a parameter's range, a setting's choice or range, an input's range
/// (`input_name` names the input, only asked for a refusal).
pub fn validate(
    source: Source,
    value: f64,
    input_name: impl FnOnce() -> String,
) -> Result<(), String> {
    match source {
        Source::Parameter(p) => check_value(p, value).map_err(|e| e.to_string()),
        Source::Setting(Setting::StartMode) => {
            start_mode(value).map(|_| ()).map_err(|e| e.to_string())
        }
        Source::Setting(Setting::RmsStartTime) => {
            if value.is_finite() && value.abs() <= RMS_START_LIMIT {
                Ok(())
            } else {
                Err(format!(
                    "rms.startTime = {value} is out of range: valid is [-1e9, 1e9] s"
                ))
            }
        }
        Source::Input(_) => {
            if value.is_finite() && value.abs() <= INPUT_LIMIT {
                Ok(())
            } else {
                Err(format!(
                    "{} = {value} is out of range: valid is [-1e9, 1e9]",
                    input_name()
                ))
            }
        }
        Source::Time | Source::Derived(_) | Source::Signal(_) => {
            Err("the variable cannot be set".to_string())
        }
    }
}

/// The refusal of a source that is not in the model's table (the layer only
/// passes sources of the table, so this names a programming error).
pub fn not_served(source: Source, model: &str) -> String {
    format!("{source:?} is not a variable of {model}")
}

/// Inputs given at a communication point with their first time derivatives:
/// each follows `value + rate s` over the next step, then holds at the ramp's
/// end until the importer sets it again.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RampedInputs {
    /// Values now.
    pub value: Vec<f64>,
    /// Time derivatives for the next step (zero after it).
    pub rate: Vec<f64>,
}

impl RampedInputs {
    /// `n` inputs at zero, held.
    pub fn zero(n: usize) -> RampedInputs {
        RampedInputs {
            value: vec![0.0; n],
            rate: vec![0.0; n],
        }
    }

    /// Whether every rate is zero (the inputs hold over the step).
    pub fn held(&self) -> bool {
        self.rate.iter().all(|r| *r == 0.0)
    }

    /// Checks that the ramps stay within the declared range over a step of
    /// `h`; `names` gives the inputs' names for the message.
    pub fn check_step(&self, h: f64, names: impl Fn(usize) -> String) -> Result<(), String> {
        if self.rate.iter().all(|rate| *rate == 0.0) {
            // The values hold: each was checked when it was set.
            return Ok(());
        }
        for (k, (value, rate)) in self.value.iter().zip(&self.rate).enumerate() {
            let end = value + rate * h;
            if !(end.is_finite() && end.abs() <= INPUT_LIMIT) {
                return Err(format!(
                    "{} ramps from {value} at {rate} per s to {end}, outside [-1e9, 1e9]",
                    names(k)
                ));
            }
        }
        Ok(())
    }

    /// Whether every value and every rate is zero (for the shell motion: the
    /// rigid shell, which takes the library's path without an input).
    pub fn is_still(&self) -> bool {
        self.value.iter().chain(&self.rate).all(|x| *x == 0.0)
    }

    /// Moves the values to the end of a step of `h` and holds them there.
    pub fn advance(&mut self, h: f64) {
        for (value, rate) in self.value.iter_mut().zip(self.rate.iter_mut()) {
            if *rate != 0.0 {
                *value += *rate * h;
                *rate = 0.0;
            }
        }
    }

    /// Every value finite and in range, the right count: what a restored state must satisfy.
    pub fn check(&self, n: usize) -> Result<(), String> {
        if self.value.len() != n || self.rate.len() != n {
            return Err(format!("the inputs are not {n} values with {n} rates"));
        }
        let fine = |x: &f64| x.is_finite() && x.abs() <= INPUT_LIMIT;
        if !(self.value.iter().all(fine) && self.rate.iter().all(|r| r.is_finite())) {
            return Err("an input or its derivative is not finite or out of range".to_string());
        }
        Ok(())
    }
}

/// Integrals of squared outputs since `max(rms.startTime, startTime)`, each a
/// compensated sum, and the time-average RMS values they give.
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
    /// before any time counted and none before initialisation (`initialised`
    /// false): what a restored state must satisfy.
    pub fn check(&self, n: usize, duration: f64, initialised: bool) -> Result<(), String> {
        if self.integral.len() != n || self.error.len() != n {
            return Err(format!("the RMS integrals are not {n} values"));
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

/// Checks `rms.startTime` from a saved state.
pub fn check_rms_start(rms_start: f64) -> Result<(), String> {
    if rms_start.is_finite() && rms_start.abs() <= RMS_START_LIMIT {
        Ok(())
    } else {
        Err(format!(
            "rms.startTime = {rms_start} is outside [-1e9, 1e9] s"
        ))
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

/// The crank speed over a step: from `speed` [Hz] at `rate` [Hz/s]. Returns
/// the end speed, or an error when the ramp leaves the declared range.
pub fn speed_ramp(speed: f64, rate: f64, h: f64) -> Result<f64, String> {
    let end_speed = speed + rate * h;
    if rate != 0.0 {
        let valid = Param::CrankSpeed.spec().range;
        if !valid.contains(end_speed) {
            return Err(format!(
                "crank.speed ramps from {speed} Hz at {rate} Hz/s to {end_speed} Hz, outside {valid} Hz"
            ));
        }
    }
    Ok(end_speed)
}

/// Crank speed [rad/s] of a speed in Hz.
pub fn omega_of(speed_hz: f64) -> f64 {
    TAU * speed_hz
}

/// Checks a speed derivative from a saved state.
pub fn check_speed_rates(rates: [f64; 2]) -> Result<(), String> {
    for rate in rates {
        if !(rate.is_finite() && rate.abs() <= 1e9) {
            return Err(format!("crank-speed derivative {rate} Hz/s is not finite"));
        }
    }
    Ok(())
}

/// A spring value of `model` (`Derived::NaturalFrequency` is the caller's).
pub fn spring_value(model: &Compressor, which: Derived) -> f64 {
    let spring = &model.spring;
    let design = spring.design;
    match which {
        Derived::AxialRate => spring.axial_rate,
        Derived::LateralRate => spring.lateral_rate,
        Derived::LoadedLength => spring.loaded_length.unwrap_or(0.0),
        Derived::FreeLength => design.map_or(0.0, |d| d.free_length),
        Derived::SpringIndex => design.map_or(0.0, |d| d.index),
        Derived::SafetyFactor => design.map_or(0.0, |d| d.safety_factor),
        Derived::BucklingMargin => design.map_or(0.0, |d| d.buckling_margin),
        Derived::StaticSag => spring.static_sag,
        Derived::NaturalFrequency(_) => 0.0,
    }
}

/// The natural frequency `k` of a list, computed once into `cache`.
pub fn frequency(
    cache: &mut Option<Vec<f64>>,
    k: u8,
    compute: impl FnOnce() -> Result<Vec<f64>, ModelError>,
) -> Result<f64, ModelError> {
    if cache.is_none() {
        *cache = Some(compute()?);
    }
    Ok(cache
        .as_ref()
        .and_then(|f| f.get(k as usize).copied())
        .unwrap_or(0.0))
}

/// Checks that `changes`, applied together to `params`, leave a model that
/// `build` accepts. A change of the crank-speed input alone needs no check.
pub fn check_parameter_changes<T>(
    params: &Parameters,
    changes: &[(Source, f64)],
    build: impl FnOnce(&Parameters) -> Result<T, ModelError>,
) -> Result<(), String> {
    let touches_model = changes
        .iter()
        .any(|(s, _)| matches!(s, Source::Parameter(p) if *p != Param::CrankSpeed));
    if !touches_model {
        return Ok(());
    }
    let mut candidate = params.clone();
    for (source, value) in changes {
        if let Source::Parameter(p) = source {
            candidate.set(*p, *value).map_err(|e| e.to_string())?;
        }
    }
    build(&candidate).map(|_| ()).map_err(|e| e.to_string())
}

/// Writes parameter `p`; true when the model built from the parameters must
/// be rebuilt (a new value of anything but the crank-speed input).
pub fn write_parameter(params: &mut Parameters, p: Param, value: f64) -> Result<bool, String> {
    if params[p] == value {
        return Ok(false);
    }
    params.set(p, value).map_err(|e| e.to_string())?;
    Ok(p != Param::CrankSpeed)
}

/// The name of the variable of `table` that reads `source` (for messages).
pub fn name_of(table: &[Variable], source: Source) -> String {
    table
        .iter()
        .find(|v| v.source == source)
        .map_or_else(|| format!("{source:?}"), |v| v.name.to_string())
}
