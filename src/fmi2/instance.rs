//! One FMU instance of any model in safe Rust: the state machine, value
//! references, all-or-nothing set, time, logging and FMU states. The model's
//! own work is its [`Binding`]'s; the C shims in `ffi` only translate
//! pointers and reach an instance through the object-safe [`Fmu`] trait.
//!
//! A refused call (illegal sequence, unknown value reference, bad value)
//! changes nothing and returns an error; the instance stays in its phase.

use crate::fmi2::binding::Binding;
use crate::fmi2::clock::Clock;
use crate::fmi2::machine::{Call, Phase};
use crate::fmi2::snapshot;
pub use crate::fmi2::status::{error, CallResult, Category, LogSink, Refusal, Status};
use crate::fmi2::table::{CallKind, Causality, Variability, Variable, LOG_CATEGORIES};

/// One instance of model `M`.
pub struct Instance<M: Binding> {
    name: String,
    log: LogSink,
    logging: [bool; 3],
    initial_logging: [bool; 3],
    clock: Clock,
    model: M,
}

/// Most values one `fmi2Set*` call validates before applying them without
/// allocating; longer calls are checked in an allocated list.
const SET_INLINE: usize = 16;

impl<M: Binding> Instance<M> {
    /// A freshly instantiated instance; `logging_on` enables the debug category.
    pub fn new(name: &str, log: LogSink, logging_on: bool) -> Self {
        let logging = [true, true, logging_on];
        Instance {
            name: name.to_string(),
            log,
            logging,
            initial_logging: logging,
            clock: Clock::fresh(),
            model: M::fresh(),
        }
    }

    /// The model's values (for tests and the binding's own checks).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The clock (phase and time).
    pub fn clock(&self) -> &Clock {
        &self.clock
    }

    #[inline(always)]
    fn variable(&self, vr: u32, function: &str) -> CallResult<&'static Variable<M::Source>> {
        let table = M::table();
        table.get(vr as usize).ok_or_else(|| {
            error(format!(
                "{function}: value reference {vr} is not a variable of this FMU (valid: 0 to {})",
                table.len() - 1
            ))
        })
    }

    #[inline(always)]
    fn typed_variable(
        &self,
        vr: u32,
        function: &str,
        kind: CallKind,
    ) -> CallResult<&'static Variable<M::Source>> {
        let v = self.variable(vr, function)?;
        if v.value_type.accepts(kind) {
            Ok(v)
        } else {
            Err(error(format!(
                "{function}: value reference {vr} ({}) is of type {}, not {}",
                v.name,
                v.value_type.name(),
                kind.name()
            )))
        }
    }

    /// Whether `v` may be set now; the message says why not.
    fn check_settable(&self, v: &Variable<M::Source>, function: &str) -> CallResult {
        let ok = match (v.causality, v.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => !self.clock.is_initialised(),
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let what = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed) => {
                "is a fixed parameter and cannot be set after fmi2ExitInitializationMode"
            }
            (Causality::CalculatedParameter, _) => "is a calculated parameter and cannot be set",
            (Causality::Output, _) => "is an output and cannot be set",
            _ => "is the independent variable and cannot be set",
        };
        Err(error(format!("{function}: {} {what}", v.name)))
    }

    /// `value` for the variable `vr` checked for an `fmi2Set*` call of `kind`.
    /// (Inlined into the call's loop: a result returned through memory
    /// costs a store-forwarding stall per value.)
    #[inline(always)]
    fn settable_value(
        &self,
        function: &str,
        kind: CallKind,
        vr: u32,
        value: f64,
    ) -> CallResult<(M::Source, f64)> {
        let v = self.typed_variable(vr, function, kind)?;
        self.check_settable(v, function)?;
        M::validate(v.source, value).map_err(|e| error(format!("{function}: {e}")))?;
        Ok((v.source, value))
    }

    fn apply(&mut self, function: &str, checked: &[(M::Source, f64)]) -> CallResult {
        // Between steps, a tunable change that makes an impossible combination
        // is refused here, with the values it names, and nothing is applied.
        if self.clock.phase == Phase::StepComplete {
            self.model
                .check_combination(checked)
                .map_err(|e| error(format!("{function}: {e}")))?;
        }
        for (source, value) in checked {
            self.model
                .write(*source, *value)
                .map_err(|e| error(format!("{function}: {e}")))?;
        }
        Ok(())
    }
}

/// The FMI calls on an instance of any model, as the C shims make them.
pub trait Fmu {
    /// The instance name given at instantiation.
    fn name(&self) -> &str;
    /// Current phase.
    fn phase(&self) -> Phase;
    /// Sends a message to the importer's logger when its category is on.
    fn log(&self, status: Status, category: Category, message: &str);
    /// Whether debug logging of calls is on (to skip formatting when off).
    fn logs_calls(&self) -> bool;
    /// Moves to Fatal after a panic; nothing but freeing is allowed afterwards.
    fn set_fatal(&mut self);
    /// Checks that `call` (named `function`) is legal now.
    fn check_phase(&self, call: Call, function: &str) -> CallResult;
    /// The number of variables: no value array of one call is longer.
    fn variable_count(&self) -> usize;
    /// `fmi2SetDebugLogging`.
    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult;
    /// `fmi2SetupExperiment`.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> CallResult;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> CallResult;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> CallResult;
    /// `fmi2Reset`: back to the freshly instantiated instance.
    fn reset(&mut self) -> CallResult;
    /// `fmi2Get*` into `f64`s.
    fn get(
        &mut self,
        function: &str,
        kind: CallKind,
        vrs: &[u32],
        values: &mut [f64],
    ) -> CallResult;
    /// `fmi2Set*` from `values(i)`: every value is checked before any is applied.
    fn set(
        &mut self,
        function: &str,
        kind: CallKind,
        vrs: &[u32],
        values: &dyn Fn(usize) -> f64,
    ) -> CallResult;
    /// `fmi2SetRealInputDerivatives`.
    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> CallResult;
    /// `fmi2GetRealOutputDerivatives`: every request is checked before any
    /// value is written.
    fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult;
    /// `fmi2DoStep` from `t` over `h`.
    fn do_step(&mut self, t: f64, h: f64) -> CallResult;
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    fn last_successful_time(&self) -> CallResult<f64>;
    /// `fmi2GetBooleanStatus(fmi2Terminated)`: whether the FMU asks to stop.
    fn terminated(&self) -> CallResult<bool>;
    /// `fmi2GetFMUstate` and serialisation: the instance as bytes.
    fn save(&self) -> CallResult<Vec<u8>>;
    /// `fmi2SetFMUstate`: restores bytes made by [`Fmu::save`] for the same
    /// model, in this or another instance or process. Refused bytes leave the
    /// instance as it was.
    fn restore(&mut self, bytes: &[u8]) -> CallResult;
    /// `fmi2DeSerializeFMUstate`: checks that bytes restore, without applying them.
    fn check_state_bytes(&self, bytes: &[u8]) -> CallResult;
    /// A refused call for a function the FMU does not provide.
    fn unsupported(&self, function: &str, why: &str) -> Refusal;
}

impl<M: Binding> Fmu for Instance<M> {
    fn name(&self) -> &str {
        &self.name
    }

    fn phase(&self) -> Phase {
        self.clock.phase
    }

    fn log(&self, status: Status, category: Category, message: &str) {
        if self.logging[category as usize] {
            (self.log)(status, LOG_CATEGORIES[category as usize].0, message);
        }
    }

    #[inline]
    fn logs_calls(&self) -> bool {
        self.logging[Category::Calls as usize]
    }

    fn set_fatal(&mut self) {
        self.clock.phase = Phase::Fatal;
    }

    #[inline]
    fn check_phase(&self, call: Call, function: &str) -> CallResult {
        if call.is_allowed_in(self.clock.phase) {
            Ok(())
        } else {
            Err(phase_refusal(self.clock.phase, function))
        }
    }

    fn variable_count(&self) -> usize {
        M::table().len()
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        self.check_phase(Call::SetDebugLogging, "fmi2SetDebugLogging")?;
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            let index = LOG_CATEGORIES
                .iter()
                .position(|(known, _)| known == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    error(format!(
                        "fmi2SetDebugLogging: unknown log category '{name}'; the categories are {}",
                        known.join(", ")
                    ))
                })?;
            indices.push(index);
        }
        if indices.is_empty() {
            self.logging = [on; 3];
        } else {
            for index in indices {
                self.logging[index] = on;
            }
        }
        Ok(())
    }

    /// The tolerance is not used: every model of this library is integrated
    /// exactly (to rounding) for any step.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        self.check_phase(Call::SetupExperiment, "fmi2SetupExperiment")?;
        if !start.is_finite() {
            return Err(error(format!(
                "fmi2SetupExperiment: startTime = {start} must be finite"
            )));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(error(format!(
                    "fmi2SetupExperiment: stopTime = {stop} must be finite and not before startTime = {start}"
                )));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(error(format!(
                    "fmi2SetupExperiment: tolerance = {tol} must be positive and finite"
                )));
            }
        }
        self.clock.stop_time = stop;
        self.clock.restart(start);
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> CallResult {
        self.check_phase(Call::EnterInitializationMode, "fmi2EnterInitializationMode")?;
        self.clock.phase = Phase::InitializationMode;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> CallResult {
        let function = "fmi2ExitInitializationMode";
        self.check_phase(Call::ExitInitializationMode, function)?;
        let start = self.clock.start_time;
        self.clock.restart(start);
        self.model
            .initialize(&self.clock)
            .map_err(|e| error(format!("{function}: {e}")))?;
        self.clock.phase = Phase::StepComplete;
        Ok(())
    }

    fn terminate(&mut self) -> CallResult {
        self.check_phase(Call::Terminate, "fmi2Terminate")?;
        self.clock.phase = Phase::Terminated;
        Ok(())
    }

    fn reset(&mut self) -> CallResult {
        self.check_phase(Call::Reset, "fmi2Reset")?;
        self.clock = Clock::fresh();
        self.model = M::fresh();
        self.logging = self.initial_logging;
        Ok(())
    }

    fn get(
        &mut self,
        function: &str,
        kind: CallKind,
        vrs: &[u32],
        values: &mut [f64],
    ) -> CallResult {
        self.check_phase(Call::GetValues, function)?;
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            let v = self.typed_variable(*vr, function, kind)?;
            *value = self
                .model
                .read(&self.clock, v.source)
                .map_err(|e| error(format!("{function}: {}: {e}", v.name)))?;
        }
        Ok(())
    }

    fn set(
        &mut self,
        function: &str,
        kind: CallKind,
        vrs: &[u32],
        values: &dyn Fn(usize) -> f64,
    ) -> CallResult {
        self.check_phase(Call::SetValues, function)?;
        let check = |k: usize, vr: u32| self.settable_value(function, kind, vr, values(k));
        if vrs.len() <= SET_INLINE {
            let mut checked = [(M::table()[0].source, 0.0); SET_INLINE];
            for (k, vr) in vrs.iter().enumerate() {
                checked[k] = check(k, *vr)?;
            }
            self.apply(function, &checked[..vrs.len()])
        } else {
            let checked = vrs
                .iter()
                .enumerate()
                .map(|(k, vr)| check(k, *vr))
                .collect::<CallResult<Vec<_>>>()?;
            self.apply(function, &checked)
        }
    }

    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> CallResult {
        let function = "fmi2SetRealInputDerivatives";
        self.check_phase(Call::SetInputDerivatives, function)?;
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let v = self.variable(*vr, function)?;
            if v.causality != Causality::Input {
                return Err(error(format!("{function}: {} is not an input", v.name)));
            }
            if *order != 1 {
                return Err(error(format!(
                    "{function}: derivative order {order} of {} is not supported (only 1)",
                    v.name
                )));
            }
            if !value.is_finite() {
                return Err(error(format!(
                    "{function}: d({})/dt = {value} must be finite",
                    v.name
                )));
            }
        }
        for (vr, value) in vrs.iter().zip(values) {
            let source = self.variable(*vr, function)?.source;
            self.model
                .set_input_derivative(source, *value)
                .map_err(|e| error(format!("{function}: {e}")))?;
        }
        Ok(())
    }

    fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        let function = "fmi2GetRealOutputDerivatives";
        if M::MAX_OUTPUT_DERIVATIVE_ORDER == 0 {
            return Err(self.unsupported(function, "maxOutputDerivativeOrder is 0"));
        }
        self.check_phase(Call::GetOutputDerivatives, function)?;
        let mut requests = Vec::with_capacity(vrs.len());
        for (vr, order) in vrs.iter().zip(orders) {
            let v = self.typed_variable(*vr, function, CallKind::Real)?;
            if v.causality != Causality::Output || v.variability != Variability::Continuous {
                return Err(error(format!(
                    "{function}: {} is not a continuous output",
                    v.name
                )));
            }
            let max = M::MAX_OUTPUT_DERIVATIVE_ORDER;
            let order = u32::try_from(*order)
                .ok()
                .filter(|o| (1..=max).contains(o))
                .ok_or_else(|| {
                    error(format!(
                        "{function}: derivative order {order} of {} is out of range: \
                         valid is [1, {max}] (maxOutputDerivativeOrder)",
                        v.name
                    ))
                })?;
            requests.push((v, order));
        }
        for ((v, order), value) in requests.into_iter().zip(values.iter_mut()) {
            *value = self
                .model
                .output_derivative(&self.clock, v.source, order)
                .map_err(|e| error(format!("{function}: {}: {e}", v.name)))?;
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let function = "fmi2DoStep";
        self.check_phase(Call::DoStep, function)?;
        self.clock.check_step(function, t, h).map_err(error)?;
        self.model
            .step(&self.clock, h)
            .map_err(|e| error(format!("{function}: {e}")))?;
        self.clock.advance(h);
        Ok(())
    }

    fn last_successful_time(&self) -> CallResult<f64> {
        self.check_phase(Call::GetStatus, "fmi2GetRealStatus")?;
        Ok(self.clock.last_successful_time)
    }

    fn terminated(&self) -> CallResult<bool> {
        self.check_phase(Call::GetStatus, "fmi2GetBooleanStatus")?;
        Ok(self.clock.terminated)
    }

    fn save(&self) -> CallResult<Vec<u8>> {
        self.check_phase(Call::SaveState, "fmi2GetFMUstate")?;
        snapshot::encode::<M>(&self.clock, &self.model.save())
            .map_err(|e| error(format!("fmi2GetFMUstate: {e}")))
    }

    fn restore(&mut self, bytes: &[u8]) -> CallResult {
        self.check_phase(Call::RestoreState, "fmi2SetFMUstate")?;
        let (clock, model) =
            validated_state::<M>(bytes).map_err(|e| error(format!("fmi2SetFMUstate: {e}")))?;
        self.clock = clock;
        self.model = model;
        Ok(())
    }

    fn check_state_bytes(&self, bytes: &[u8]) -> CallResult {
        self.check_phase(Call::SaveState, "fmi2DeSerializeFMUstate")?;
        validated_state::<M>(bytes)
            .map(|_| ())
            .map_err(|e| error(format!("fmi2DeSerializeFMUstate: {e}")))
    }

    fn unsupported(&self, function: &str, why: &str) -> Refusal {
        if self.clock.phase == Phase::Fatal {
            return Refusal {
                status: Status::Fatal,
                message: format!("{function}: the instance is in state Fatal"),
            };
        }
        error(format!("{function}: not supported: {why}"))
    }
}

/// The refusal of a call that `phase` does not allow (kept out of line: the
/// legal path formats nothing).
#[cold]
#[inline(never)]
fn phase_refusal(phase: Phase, function: &str) -> Refusal {
    if phase == Phase::Fatal {
        Refusal {
            status: Status::Fatal,
            message: format!(
                "{function}: the instance is in state Fatal; only fmi2FreeInstance is allowed"
            ),
        }
    } else {
        error(format!(
            "{function}: illegal call sequence: not allowed in state {}",
            phase.name()
        ))
    }
}

/// Decodes FMU-state bytes of model `M` and rebuilds the model from them.
fn validated_state<M: Binding>(bytes: &[u8]) -> Result<(Clock, M), String> {
    let (clock, saved) = snapshot::decode::<M>(bytes)?;
    let model = M::restore(saved, &clock)?;
    Ok((clock, model))
}
