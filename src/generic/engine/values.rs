//! What every engine keeps of the importer's values: the parameters (the
//! crank speed among them), the settings, the crank-speed rate and the
//! block's raw inputs, with the first derivatives Co-Simulation gives them
//! over the next step; their checks, one per role.

use std::f64::consts::TAU;

use compressor_physics::blocks::rows::{INPUT_LIMIT, RMS_START_LIMIT};
use compressor_physics::blocks::{Role, Setting};
use compressor_physics::model::linear::SpeedLaw;
use compressor_physics::model::params::{check_value, Param};
use compressor_physics::model::{ModelError, Parameters, StartMode};

/// The start mode numbered `value` (as `fmi2SetInteger` passes it).
pub fn start_mode(value: f64) -> Result<StartMode, ModelError> {
    let whole = value as i32;
    if f64::from(whole) != value {
        return Err(StartMode::ENUMERATION.not_a_choice("start.mode", &value.to_string()));
    }
    StartMode::try_from(whole)
        .map_err(|_| StartMode::ENUMERATION.not_a_choice("start.mode", &value.to_string()))
}

/// Checks one value of a settable role on its own: a parameter's range, a
/// setting's choice or range, an input's range (`name` names the variable,
/// only asked for a refusal). An input in range passes inline.
#[inline(always)]
pub fn validate<V>(role: Role<V>, value: f64, name: impl FnOnce() -> String) -> Result<(), String> {
    match role {
        Role::CrankSpeedRate | Role::Input(_)
            if value.is_finite() && value.abs() <= INPUT_LIMIT =>
        {
            Ok(())
        }
        _ => validate_out_of_line(role, value, name),
    }
}

/// [`validate`] for every role (out of line: the call's loop stays small).
#[inline(never)]
fn validate_out_of_line<V>(
    role: Role<V>,
    value: f64,
    name: impl FnOnce() -> String,
) -> Result<(), String> {
    match role {
        Role::Parameter(p) => check_value(p, value).map_err(|e| e.to_string()),
        Role::CrankSpeed => check_value(Param::CrankSpeed, value).map_err(|e| e.to_string()),
        Role::Setting(Setting::StartMode) => {
            start_mode(value).map(|_| ()).map_err(|e| e.to_string())
        }
        Role::Setting(Setting::RmsStartTime) => {
            if value.is_finite() && value.abs() <= RMS_START_LIMIT {
                Ok(())
            } else {
                Err(format!(
                    "rms.startTime = {value} is out of range: valid is [-1e9, 1e9] s"
                ))
            }
        }
        Role::CrankSpeedRate | Role::Input(_) => {
            if value.is_finite() && value.abs() <= INPUT_LIMIT {
                Ok(())
            } else {
                Err(format!(
                    "{} = {value} is out of range: valid is [-1e9, 1e9]",
                    name()
                ))
            }
        }
        _ => Err("the variable cannot be set".to_string()),
    }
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

    /// Writes `(k, value)` into the values or the rates (`which`); a
    /// non-zero one ends rest (`still`). Every index is checked first:
    /// on error nothing is written.
    #[inline]
    pub fn write(
        &mut self,
        changes: &[(u8, f64)],
        still: &mut bool,
        which: impl Fn(&mut RampedInputs) -> &mut Vec<f64>,
    ) -> Result<(), String> {
        let slots = which(self);
        let n = slots.len();
        if let Some((k, _)) = changes.iter().find(|(k, _)| usize::from(*k) >= n) {
            return Err(format!("input {k} is not one of this block's"));
        }
        let mut zero = true;
        for (k, value) in changes {
            slots[usize::from(*k)] = *value;
            zero &= *value == 0.0;
        }
        *still &= zero;
        Ok(())
    }

    /// Whether every value and every rate is zero.
    pub fn is_still(&self) -> bool {
        self.value.iter().chain(&self.rate).all(|x| *x == 0.0)
    }

    /// Whether every rate is zero (the inputs hold over the step).
    pub fn held(&self) -> bool {
        self.rate.iter().all(|r| *r == 0.0)
    }

    /// Checks that the ramps stay within the declared range over a step of
    /// `h`; `names` gives the inputs' names for the message.
    pub fn check_step(&self, h: f64, names: impl Fn(usize) -> String) -> Result<(), String> {
        // (A held value is its own end, checked when it was set.) Not NaN,
        // finite and in range at once; the refusal then finds the culprit.
        let ramps = self.value.iter().zip(&self.rate);
        if ramps.clone().all(|(v, r)| (v + r * h).abs() <= INPUT_LIMIT) {
            return Ok(());
        }
        for (k, (value, rate)) in ramps.enumerate() {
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

    /// Moves the values to the end of a step of `h` and holds them there.
    pub fn advance(&mut self, h: f64) {
        for (value, rate) in self.value.iter_mut().zip(&self.rate) {
            // A held value keeps its bits (the sign of a zero too).
            *value = if *rate != 0.0 {
                *value + *rate * h
            } else {
                *value
            };
        }
        self.rate.iter_mut().for_each(|r| *r = 0.0);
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

/// The crank's inputs beyond the speed (which is the parameter
/// `crank.speed`): its rate and the derivatives Co-Simulation gives both.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CrankInputs {
    /// `crank.speedRate` [Hz/s].
    pub rate: f64,
    /// The derivative of `crank.speed` set for the next step [Hz/s].
    pub speed_derivative: Option<f64>,
    /// The derivative of `crank.speedRate` set for the next step [Hz/s^2].
    pub rate_derivative: f64,
    /// The speed's rate the outputs use now [Hz/s]: the one the last step
    /// ended with, or the one set for the coming step.
    pub rate_now: f64,
}

/// Everything an engine keeps of the importer's values.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values {
    /// Model parameters and the crank-speed input.
    pub params: Parameters,
    /// `start.mode`.
    pub start_mode: StartMode,
    /// `rms.startTime` [s].
    pub rms_start: f64,
    /// The crank's rate input and the inputs' derivatives.
    pub crank: CrankInputs,
    /// The block's raw inputs.
    pub inputs: RampedInputs,
}

/// What a step of Co-Simulation does to the crank: its speed law and the
/// speed and rate at the step's end [Hz, Hz/s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrankStep {
    /// The speed law [rad/s].
    pub law: SpeedLaw,
    /// `crank.speed` at the end [Hz].
    pub end_speed: f64,
    /// `crank.speedRate` at the end [Hz/s].
    pub end_rate: f64,
    /// The speed's rate at the end [Hz/s].
    pub end_rate_now: f64,
}

impl Values {
    /// The values of a freshly instantiated block with `inputs` raw inputs.
    pub fn fresh(inputs: usize) -> Values {
        Values {
            params: Parameters::default(),
            start_mode: StartMode::Periodic,
            rms_start: 0.0,
            crank: CrankInputs {
                rate: 0.0,
                speed_derivative: None,
                rate_derivative: 0.0,
                rate_now: 0.0,
            },
            inputs: RampedInputs::zero(inputs),
        }
    }

    /// The crank speed [Hz].
    pub fn speed(&self) -> f64 {
        self.params[Param::CrankSpeed]
    }

    /// The value of a role these values hold, `None` for any other.
    pub fn read<V>(&self, role: Role<V>) -> Option<f64> {
        Some(match role {
            Role::Parameter(p) => self.params[p],
            Role::CrankSpeed => self.speed(),
            Role::CrankSpeedRate => self.crank.rate,
            Role::Setting(Setting::StartMode) => f64::from(self.start_mode.value()),
            Role::Setting(Setting::RmsStartTime) => self.rms_start,
            Role::Input(k) => *self.inputs.value.get(usize::from(k))?,
            _ => return None,
        })
    }

    /// Writes a validated value; returns whether the model built from the
    /// parameters must be rebuilt (a new value of any parameter but the
    /// crank speed).
    #[inline(always)]
    pub fn write<V: std::fmt::Debug>(&mut self, role: Role<V>, value: f64) -> Result<bool, String> {
        if let Role::Input(k) = role {
            if let Some(slot) = self.inputs.value.get_mut(usize::from(k)) {
                *slot = value;
                return Ok(false);
            }
        }
        self.write_out_of_line(role, value)
    }

    /// [`Values::write`] for every role (out of line: the call's loop stays small).
    #[inline(never)]
    fn write_out_of_line<V: std::fmt::Debug>(
        &mut self,
        role: Role<V>,
        value: f64,
    ) -> Result<bool, String> {
        match role {
            Role::Parameter(p) => {
                if self.params[p] == value {
                    return Ok(false);
                }
                self.params.set(p, value).map_err(|e| e.to_string())?;
                Ok(true)
            }
            Role::CrankSpeed => {
                self.params
                    .set(Param::CrankSpeed, value)
                    .map_err(|e| e.to_string())?;
                // A new input value: the speed holds unless a rate is given.
                self.crank.rate_now = self.crank.speed_derivative.unwrap_or(self.crank.rate);
                Ok(false)
            }
            Role::CrankSpeedRate => {
                self.crank.rate = value;
                if self.crank.speed_derivative.is_none() {
                    self.crank.rate_now = value;
                }
                Ok(false)
            }
            Role::Setting(Setting::StartMode) => {
                self.start_mode = start_mode(value).map_err(|e| e.to_string())?;
                Ok(false)
            }
            Role::Setting(Setting::RmsStartTime) => {
                self.rms_start = value;
                Ok(false)
            }
            Role::Input(k) => {
                let slot = self
                    .inputs
                    .value
                    .get_mut(usize::from(k))
                    .ok_or_else(|| format!("input {k} is not one of this block's"))?;
                *slot = value;
                Ok(false)
            }
            other => Err(format!("{other:?} cannot be set")),
        }
    }

    /// Co-Simulation: the first derivative of an input for the next step only.
    #[inline(always)]
    pub fn set_input_derivative<V: std::fmt::Debug>(
        &mut self,
        role: Role<V>,
        value: f64,
    ) -> Result<(), String> {
        if let Role::Input(k) = role {
            if let Some(slot) = self.inputs.rate.get_mut(usize::from(k)) {
                *slot = value;
                return Ok(());
            }
        }
        self.set_input_derivative_out_of_line(role, value)
    }

    /// [`Values::set_input_derivative`] for every role (out of line).
    #[inline(never)]
    fn set_input_derivative_out_of_line<V: std::fmt::Debug>(
        &mut self,
        role: Role<V>,
        value: f64,
    ) -> Result<(), String> {
        match role {
            Role::CrankSpeed => {
                self.crank.speed_derivative = Some(value);
                self.crank.rate_now = value;
            }
            Role::CrankSpeedRate => self.crank.rate_derivative = value,
            Role::Input(k) => {
                let slot = self
                    .inputs
                    .rate
                    .get_mut(usize::from(k))
                    .ok_or_else(|| format!("input {k} is not one of this block's"))?;
                *slot = value;
            }
            other => return Err(format!("{other:?} is not an input")),
        }
        Ok(())
    }

    /// The crank over a Co-Simulation step of `h` [s]: the speed ramps at the
    /// derivative of `crank.speed` when one is set for the step, else at
    /// `crank.speedRate`, whose own derivative (when set) ramps the rate. A
    /// law that leaves the declared ranges is refused.
    #[inline]
    pub fn crank_step(&self, h: f64) -> Result<CrankStep, String> {
        let speed = self.speed();
        let held = self.crank.speed_derivative.is_none()
            && self.crank.rate == 0.0
            && self.crank.rate_derivative == 0.0;
        if held {
            return Ok(CrankStep {
                law: SpeedLaw::ramp(TAU * speed, 0.0),
                end_speed: speed,
                end_rate: 0.0,
                end_rate_now: 0.0,
            });
        }
        self.ramping_crank_step(h)
    }

    /// [`Values::crank_step`] while the speed or its rate changes.
    #[inline(never)]
    fn ramping_crank_step(&self, h: f64) -> Result<CrankStep, String> {
        let speed = self.speed();
        let alpha = self.crank.speed_derivative.unwrap_or(self.crank.rate);
        let jerk = self.crank.rate_derivative;
        let law = SpeedLaw {
            omega: TAU * speed,
            alpha: TAU * alpha,
            jerk: TAU * jerk,
        };
        let (_, end_omega, end_alpha) = law.at(h);
        let end_speed = end_omega / TAU;
        let end_rate_now = end_alpha / TAU;
        if !law.is_constant() {
            let valid = Param::CrankSpeed.spec().range;
            // The speed's extreme within the step (where its rate crosses zero).
            let turn = if jerk != 0.0 { -alpha / jerk } else { -1.0 };
            let inner =
                (turn > 0.0 && turn < h).then_some(speed + turn * (alpha + 0.5 * jerk * turn));
            for reached in std::iter::once(end_speed).chain(inner) {
                if !valid.contains(reached) {
                    return Err(format!(
                        "crank.speed ramps from {speed} Hz at {alpha} Hz/s (rate changing at \
                         {jerk} Hz/s2) to {reached} Hz, outside {valid} Hz"
                    ));
                }
            }
        }
        let end_rate = self.crank.rate + jerk * h;
        if !(end_rate.is_finite() && end_rate.abs() <= INPUT_LIMIT) {
            return Err(format!(
                "crank.speedRate ramps from {} Hz/s at {jerk} Hz/s2 to {end_rate} Hz/s, outside [-1e9, 1e9]",
                self.crank.rate
            ));
        }
        Ok(CrankStep {
            law,
            end_speed,
            end_rate,
            end_rate_now,
        })
    }

    /// After a Co-Simulation step: the inputs at their ramps' ends, held
    /// (`inputs_moving` false: every raw input is known to be zero and held).
    pub fn advance(
        &mut self,
        crank: &CrankStep,
        h: f64,
        inputs_moving: bool,
    ) -> Result<(), String> {
        if !crank.law.is_constant() {
            self.params
                .set(Param::CrankSpeed, crank.end_speed)
                .map_err(|e| e.to_string())?;
        }
        // A held step after a ramp ends the ramp's rate too.
        self.crank.rate_now = crank.end_rate_now;
        if self.crank.speed_derivative.is_some() || self.crank.rate_derivative != 0.0 {
            self.crank.rate = crank.end_rate;
            self.crank.speed_derivative = None;
            self.crank.rate_derivative = 0.0;
        }
        if inputs_moving {
            self.inputs.advance(h);
        }
        Ok(())
    }

    /// Every value finite and in range, consistent: what a restored state
    /// must satisfy (the parameters were checked one by one while decoding).
    pub fn check(&self, inputs: usize) -> Result<(), String> {
        if !(self.rms_start.is_finite() && self.rms_start.abs() <= RMS_START_LIMIT) {
            return Err(format!(
                "rms.startTime = {} is outside [-1e9, 1e9] s",
                self.rms_start
            ));
        }
        check_value(Param::CrankSpeed, self.speed()).map_err(|e| e.to_string())?;
        let c = &self.crank;
        let rates = [
            c.rate,
            c.rate_derivative,
            c.rate_now,
            c.speed_derivative.unwrap_or(0.0),
        ];
        if !rates
            .iter()
            .all(|r| r.is_finite() && r.abs() <= INPUT_LIMIT)
        {
            return Err(
                "a crank-speed rate or derivative is not finite or out of range".to_string(),
            );
        }
        self.inputs.check(inputs)
    }
}

/// Checks that `changes`, applied together to `params`, leave a model that
/// `build` accepts. Changes of the inputs and settings alone need no check.
pub fn check_parameter_changes<V, T>(
    params: &Parameters,
    changes: &[(Role<V>, f64)],
    build: impl FnOnce(&Parameters) -> Result<T, ModelError>,
) -> Result<(), String> {
    if !changes
        .iter()
        .any(|(role, _)| matches!(role, Role::Parameter(_)))
    {
        return Ok(());
    }
    let mut candidate = params.clone();
    for (role, value) in changes {
        if let Role::Parameter(p) = role {
            candidate.set(*p, *value).map_err(|e| e.to_string())?;
        }
    }
    build(&candidate).map(|_| ()).map_err(|e| e.to_string())
}
