//! One FMU instance of any block in safe Rust, for either interface and
//! either FMI version: the state machines, value references, all-or-nothing
//! set, time, logging, FMU states, Model Exchange's calls, directional and
//! adjoint derivatives. The dynamics are the [`Engine`]'s; the C shims in
//! `ffi` only translate pointers and reach an instance through the
//! object-safe [`Fmu`] trait. The trait's methods are named after FMI 2.0's
//! functions; each names the function of the instance's version in its
//! messages.
//!
//! A refused call (illegal sequence, unknown value reference, bad value)
//! changes nothing and returns an error; the instance stays in its phase
//! (in FMI 3.0 the call wrapper then moves it to Terminated, [`Fmu::refused`]).

use compressor_physics::blocks::table::LOG_CATEGORIES;
use compressor_physics::blocks::{Causality, Role, ValueType, Variability, Variable};

use compressor_physics::blocks::rows::INPUT_LIMIT;

use crate::generic::clock::Clock;
use crate::generic::engine::values::validate;
use crate::generic::engine::{name_of, Engine, EventInfo};
use crate::generic::machine::{Call, Kind, Phase, Version};
use crate::generic::snapshot;
pub use crate::generic::status::{
    error, CallResult, Category, LogSink, Refusal, Status, CATEGORIES,
};

/// The C type family of an `fmi2Get*` / `fmi2Set*` or `fmi3Get*` /
/// `fmi3Set*` call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CallKind {
    /// `fmi2GetReal` / `fmi2SetReal`, `fmi3GetFloat64` / `fmi3SetFloat64`.
    Real,
    /// `fmi2GetInteger` / `fmi2SetInteger` (integers and enumerations).
    Integer,
    /// `fmi3GetInt32` / `fmi3SetInt32` (integers).
    Int32,
    /// `fmi3GetInt64` / `fmi3SetInt64` (enumerations).
    Int64,
    /// `fmi2GetBoolean` / `fmi2SetBoolean`, `fmi3GetBoolean` / `fmi3SetBoolean`.
    Boolean,
    /// `fmi2GetString` / `fmi2SetString` (no variable of these FMUs).
    String,
    /// An FMI 3.0 type no variable of these FMUs has (`Float32`, `Int8`,
    /// `UInt64`, `Binary`, ...), by name.
    Absent(&'static str),
}

impl CallKind {
    /// The kind's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            CallKind::Real => "Real",
            CallKind::Integer => "Integer",
            CallKind::Int32 => "Int32",
            CallKind::Int64 => "Int64",
            CallKind::Boolean => "Boolean",
            CallKind::String => "String",
            CallKind::Absent(name) => name,
        }
    }

    /// Whether a call of this kind reads or writes a variable of `value_type`.
    pub fn accepts(self, value_type: ValueType) -> bool {
        matches!(
            (value_type, self),
            (ValueType::Real, CallKind::Real)
                | (
                    ValueType::Integer | ValueType::Enumeration(_),
                    CallKind::Integer
                )
                | (ValueType::Integer, CallKind::Int32)
                | (ValueType::Enumeration(_), CallKind::Int64)
                | (ValueType::Boolean, CallKind::Boolean)
        )
    }

    /// The phase mask of a set call of this kind.
    fn set_call(self) -> Call {
        match self {
            CallKind::Real => Call::SetReal,
            _ => Call::SetDiscrete,
        }
    }
}

/// The name of `value_type` in the standard of `version` (FMI 3.0 calls
/// Real Float64 and Integer Int32).
fn type_name(value_type: ValueType, version: Version) -> &'static str {
    match (value_type, version) {
        (ValueType::Real, Version::Fmi3) => "Float64",
        (ValueType::Integer, Version::Fmi3) => "Int32",
        (ValueType::Enumeration(_), Version::Fmi3) => "Enumeration (use fmi3GetInt64/fmi3SetInt64)",
        _ => value_type.name(),
    }
}

/// What Model Exchange's `fmi2CompletedIntegratorStep` reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepCompletion {
    /// The FMU asks for an event now.
    pub enter_event_mode: bool,
    /// The FMU asks to end the run.
    pub terminate: bool,
}

/// One instance of the block served by engine `E`.
pub struct Instance<E: Engine> {
    name: String,
    guid: &'static str,
    /// The block's variable table (held: its lazily built static is not
    /// looked up on every call).
    table: &'static [Row<E>],
    log: LogSink,
    logging: [bool; CATEGORIES],
    initial_logging: [bool; CATEGORIES],
    clock: Clock,
    engine: E,
}

/// Why an FMI 3.0 Co-Simulation instance refuses the calls of Event Mode.
pub const NO_EVENT_MODE: &str = "this FMU has no event mode in Co-Simulation (hasEventMode = \
     false): it steps through the drive's switch times itself";

/// Most values one `fmi2Set*` call validates before applying them without
/// allocating; longer calls are checked in an allocated list.
const SET_INLINE: usize = 16;

/// A variable of the table of `E`.
type Row<E> = Variable<Role<<E as Engine>::Value>>;

impl<E: Engine> Instance<E> {
    /// An ME call that fills one value per continuous state: the phase and
    /// the count checked, then the engine's `fill`.
    #[inline]
    fn state_vector(
        &mut self,
        call: Call,
        function: &'static str,
        out: &mut [f64],
        fill: fn(&mut E, &Clock, &mut [f64]) -> Result<(), String>,
    ) -> CallResult {
        self.check_call(call, function)?;
        Self::check_state_count(function, "nx", out.len())?;
        fill(&mut self.engine, &self.clock, out).map_err(Self::engine_error(function))
    }

    /// A freshly instantiated instance of the model `guid` (its GUID, or its
    /// instantiation token in FMI 3.0) for `kind` and `version`;
    /// `logging_on` enables the debug categories.
    pub fn new(
        name: &str,
        guid: &'static str,
        (kind, version): (Kind, Version),
        log: LogSink,
        logging_on: bool,
    ) -> Self {
        let logging = [true, true, logging_on, logging_on];
        Instance {
            name: name.to_string(),
            guid,
            table: &E::interface().variables,
            log,
            logging,
            initial_logging: logging,
            clock: Clock::fresh(kind, version),
            engine: E::fresh(),
        }
    }

    /// The engine (for tests).
    pub fn engine(&self) -> &E {
        &self.engine
    }

    /// The clock (phase and time).
    pub fn clock(&self) -> &Clock {
        &self.clock
    }

    #[inline(always)]
    fn variable(&self, vr: u32, function: &str) -> CallResult<&'static Row<E>> {
        match self.table.get(vr as usize) {
            Some(v) => Ok(v),
            None => Err(self.unknown_reference(vr, function)),
        }
    }

    #[cold]
    #[inline(never)]
    fn unknown_reference(&self, vr: u32, function: &str) -> Refusal {
        error(format!(
            "{function}: value reference {vr} is not a variable of this FMU (valid: 0 to {})",
            self.table.len() - 1
        ))
    }

    #[inline(always)]
    fn typed_variable(
        &self,
        vr: u32,
        function: &str,
        kind: CallKind,
    ) -> CallResult<&'static Row<E>> {
        match self.table.get(vr as usize) {
            Some(v) if kind.accepts(v.value_type) => Ok(v),
            _ => Err(self.mistyped(vr, function, kind)),
        }
    }

    #[cold]
    #[inline(never)]
    fn mistyped(&self, vr: u32, function: &str, kind: CallKind) -> Refusal {
        match self.table.get(vr as usize) {
            Some(v) => error(format!(
                "{function}: value reference {vr} ({}) is of type {}, not {}",
                v.name,
                type_name(v.value_type, self.clock.version),
                kind.name()
            )),
            None => self.unknown_reference(vr, function),
        }
    }

    /// Whether `v` may be set now; the message says why not.
    #[inline(always)]
    fn check_settable(&self, v: &Row<E>, function: &str) -> CallResult {
        // An input is settable in every phase that allows the call.
        if v.causality == Causality::Input {
            return Ok(());
        }
        self.check_settable_out_of_line(v, function)
    }

    #[inline(never)]
    fn check_settable_out_of_line(&self, v: &Row<E>, function: &str) -> CallResult {
        let phase = self.clock.phase;
        let before = matches!(phase, Phase::Instantiated | Phase::InitializationMode);
        let ok = match (v.causality, v.variability) {
            // Continuous-time mode: continuous inputs only.
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => {
                before || matches!(phase, Phase::StepComplete | Phase::EventMode)
            }
            (Causality::Parameter, Variability::Fixed) => before,
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let exit = self
            .version()
            .pick("fmi2ExitInitializationMode", "fmi3ExitInitializationMode");
        let fixed = format!("is a fixed parameter and cannot be set after {exit}");
        let what = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed) => fixed.as_str(),
            (Causality::Parameter, _) => {
                "is a tunable parameter: it can be set between steps or in Event Mode, \
                 not in Continuous-Time Mode"
            }
            (Causality::CalculatedParameter, _) => "is a calculated parameter and cannot be set",
            (Causality::Output, _) => "is an output and cannot be set",
            (Causality::Local, _) => "is computed by the model and cannot be set",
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
    ) -> CallResult<Role<E::Value>> {
        let v = self.typed_variable(vr, function, kind)?;
        self.check_settable(v, function)?;
        validate(v.role, value, || v.name.to_string())
            .map_err(|e| error(format!("{function}: {e}")))?;
        Ok(v.role)
    }

    fn apply(&mut self, function: &str, checked: &[(Role<E::Value>, f64)]) -> CallResult {
        // After initialisation, a tunable change that makes an impossible
        // combination is refused here, with the values it names, and nothing
        // is applied.
        if self.clock.is_initialised() {
            self.engine
                .check_combination(checked)
                .map_err(|e| error(format!("{function}: {e}")))?;
        }
        self.engine
            .write(checked)
            .map_err(|e| error(format!("{function}: {e}")))
    }

    /// Checks the `n` values of one call, `value(k)`, by `check` (which
    /// gives the variable's role; the first refusal returns, nothing
    /// applied), then hands them all to `apply`: in place for up to
    /// [`SET_INLINE`] values, in an allocated list beyond. (The check returns
    /// the role alone: a `(role, value)` pair read back whole from the
    /// result just written stalls on store forwarding, once per value.)
    #[inline]
    fn checked_then(
        &mut self,
        n: usize,
        value: impl Fn(usize) -> f64,
        check: impl Fn(&Self, usize, f64) -> CallResult<Role<E::Value>>,
        apply: impl FnOnce(&mut Self, &[(Role<E::Value>, f64)]) -> CallResult,
    ) -> CallResult {
        if n <= SET_INLINE {
            let mut checked = [(Role::Time, 0.0); SET_INLINE];
            for (k, slot) in checked[..n].iter_mut().enumerate() {
                let value = value(k);
                slot.0 = check(self, k, value)?;
                slot.1 = value;
            }
            apply(self, &checked[..n])
        } else {
            let checked = (0..n)
                .map(|k| {
                    let value = value(k);
                    check(self, k, value).map(|role| (role, value))
                })
                .collect::<CallResult<Vec<_>>>()?;
            apply(self, &checked)
        }
    }

    /// The importer's call between steps, `fmi2SetReal` of raw inputs only,
    /// each within the declared range: checked and handed to the engine in
    /// one pass, without the general path's roles. `None` when any value is
    /// something else (the general path then checks all and names the culprit).
    #[inline]
    fn set_raw_inputs(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &dyn Fn(usize) -> f64,
    ) -> Option<CallResult> {
        if vrs.len() > SET_INLINE {
            return None;
        }
        let mut inputs = [(0u8, 0.0); SET_INLINE];
        for (k, (slot, vr)) in inputs.iter_mut().zip(vrs).enumerate() {
            let v = self.table.get(*vr as usize)?;
            let (Role::Input(index), Causality::Input) = (v.role, v.causality) else {
                return None;
            };
            let value = values(k);
            if !(value.is_finite() && value.abs() <= INPUT_LIMIT) {
                return None;
            }
            *slot = (index, value);
        }
        Some(
            self.engine
                .write_raw_inputs(&inputs[..vrs.len()])
                .map_err(|e| error(format!("{function}: {e}"))),
        )
    }

    /// `fmi2SetRealInputDerivatives` of raw inputs only, first order, each
    /// finite, as [`Instance::set_raw_inputs`] takes their values.
    #[inline]
    fn set_raw_input_rates(
        &mut self,
        function: &str,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Option<CallResult> {
        let n = vrs.len();
        if n > SET_INLINE || orders.len() != n || values.len() != n {
            return None;
        }
        let mut rates = [(0u8, 0.0); SET_INLINE];
        for (slot, ((vr, order), value)) in rates.iter_mut().zip(vrs.iter().zip(orders).zip(values))
        {
            let v = self.table.get(*vr as usize)?;
            let (Role::Input(index), Causality::Input) = (v.role, v.causality) else {
                return None;
            };
            if *order != 1 || !value.is_finite() {
                return None;
            }
            *slot = (index, *value);
        }
        Some(
            self.engine
                .set_raw_input_rates(&rates[..n])
                .map_err(|e| error(format!("{function}: {e}"))),
        )
    }

    /// Checks that `call` belongs to this instance's interface and is legal
    /// in its phase.
    #[inline]
    fn check_call(&self, call: Call, function: &str) -> CallResult {
        if let Some(kind) = call.interface() {
            if kind != self.clock.kind {
                return Err(interface_refusal(function, kind, self.clock.kind));
            }
        }
        if call.is_allowed_in(self.clock.version, self.clock.phase) {
            Ok(())
        } else {
            Err(phase_refusal(
                self.clock.phase,
                self.clock.version,
                function,
            ))
        }
    }

    /// Refuses `function`, a call of Event Mode, for a Co-Simulation
    /// instance of FMI 3.0: these FMUs have no event mode.
    fn check_event_mode(&self, function: &str) -> CallResult {
        if self.clock.version == Version::Fmi3 && self.clock.kind == Kind::CoSimulation {
            return Err(self.unsupported(function, NO_EVENT_MODE));
        }
        Ok(())
    }

    /// A call whose one effect, once checked, is the move to `phase`;
    /// `names` are its 2.0 and 3.0 function names.
    fn transition(
        &mut self,
        call: Call,
        (fmi2, fmi3): (&'static str, &'static str),
        phase: Phase,
    ) -> CallResult {
        self.check_call(call, self.version().pick(fmi2, fmi3))?;
        self.clock.phase = phase;
        Ok(())
    }

    /// The roles of the real variables `vrs` for `function` (derivatives).
    fn real_roles(&self, vrs: &[u32], function: &str) -> CallResult<Vec<Role<E::Value>>> {
        vrs.iter().map(|vr| self.real_role(*vr, function)).collect()
    }

    /// A real variable's role for `function` (directional derivatives).
    fn real_role(&self, vr: u32, function: &str) -> CallResult<Role<E::Value>> {
        Ok(self.typed_variable(vr, function, CallKind::Real)?.role)
    }

    /// Checks that `n` is the number of continuous states.
    fn check_state_count(function: &str, name: &str, n: usize) -> CallResult {
        let states = E::state_count();
        if n != states {
            return Err(error(format!(
                "{function}: {name} = {n}, but this FMU has {states} continuous states"
            )));
        }
        Ok(())
    }

    fn engine_error(function: &str) -> impl Fn(String) -> Refusal + '_ {
        move |e| error(format!("{function}: {e}"))
    }
}

/// The FMI calls on an instance of any block, as the C shims make them.
pub trait Fmu {
    /// The instance name given at instantiation.
    fn name(&self) -> &str;
    /// The interface the instance serves.
    fn kind(&self) -> Kind;
    /// Current phase.
    fn phase(&self) -> Phase;
    /// Sends a message to the importer's logger when its category is on.
    fn log(&self, status: Status, category: Category, message: &str);
    /// Whether debug logging of calls is on (to skip formatting when off).
    fn logs_calls(&self) -> bool;
    /// Moves to Fatal after a panic; nothing but freeing is allowed afterwards.
    fn set_fatal(&mut self);
    /// Checks that `call` (named `function`) belongs to the instance's
    /// interface and is legal now.
    fn check_phase(&self, call: Call, function: &str) -> CallResult;
    /// The FMI version whose functions the instance serves.
    fn version(&self) -> Version;
    /// The FMU's time now (after a step: where it ended).
    fn current_time(&self) -> f64;
    /// What a refused call with `status` does to the phase: in FMI 3.0, an
    /// `fmi3Error` leaves the instance Terminated (section 2.3.1); in 2.0
    /// the instance stays where it was.
    fn refused(&mut self, status: Status);
    /// `fmi3GetNumberOfContinuousStates` and
    /// `fmi3GetNumberOfEventIndicators`: the two counts.
    fn numbers(&self, function: &str) -> CallResult<(usize, usize)>;
    /// The number of variables: no value array of one call is longer.
    fn variable_count(&self) -> usize;
    /// The number of continuous states (Model Exchange).
    fn state_count(&self) -> usize;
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
    /// `fmi2GetDirectionalDerivative`.
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult;
    /// `fmi3GetAdjointDerivative`: `out[j]` = sum over i of `seed[i]` times
    /// d unknown i / d known j, exact (from the same derivatives as
    /// [`Fmu::directional_derivative`]).
    fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult;
    /// `fmi2DoStep` from `t` over `h`.
    fn do_step(&mut self, t: f64, h: f64) -> CallResult;
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    fn last_successful_time(&self) -> CallResult<f64>;
    /// `fmi2GetBooleanStatus(fmi2Terminated)`: whether the FMU asks to stop.
    fn terminated(&self) -> CallResult<bool>;
    /// `fmi2SetTime`.
    fn set_time(&mut self, t: f64) -> CallResult;
    /// `fmi2SetContinuousStates`.
    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult;
    /// `fmi2GetContinuousStates`.
    fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult;
    /// `fmi2GetDerivatives`.
    fn get_derivatives(&mut self, dx: &mut [f64]) -> CallResult;
    /// `fmi2GetNominalsOfContinuousStates`.
    fn get_nominals(&mut self, x: &mut [f64]) -> CallResult;
    /// `fmi2GetEventIndicators` of `ni` values (this library's blocks have none).
    fn get_event_indicators(&mut self, ni: usize) -> CallResult;
    /// `fmi2EnterEventMode`.
    fn enter_event_mode(&mut self) -> CallResult;
    /// `fmi2NewDiscreteStates`.
    fn new_discrete_states(&mut self) -> CallResult<EventInfo>;
    /// `fmi2EnterContinuousTimeMode`.
    fn enter_continuous_time_mode(&mut self) -> CallResult;
    /// `fmi2CompletedIntegratorStep`.
    fn completed_integrator_step(&mut self) -> CallResult<StepCompletion>;
    /// `fmi2GetFMUstate` and serialisation: the instance as bytes.
    fn save(&mut self) -> CallResult<Vec<u8>>;
    /// `fmi2SetFMUstate`: restores bytes made by [`Fmu::save`] for the same
    /// model and interface, in this or another instance or process. Refused
    /// bytes leave the instance as it was.
    fn restore(&mut self, bytes: &[u8]) -> CallResult;
    /// `fmi2DeSerializeFMUstate`: checks that bytes restore, without applying them.
    fn check_state_bytes(&self, bytes: &[u8]) -> CallResult;
    /// A refused call for a function the FMU does not provide.
    fn unsupported(&self, function: &str, why: &str) -> Refusal;
}

impl<E: Engine> Fmu for Instance<E> {
    fn name(&self) -> &str {
        &self.name
    }

    fn kind(&self) -> Kind {
        self.clock.kind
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
        self.check_call(call, function)
    }

    fn current_time(&self) -> f64 {
        self.clock.time
    }

    #[inline]
    fn version(&self) -> Version {
        self.clock.version
    }

    fn refused(&mut self, status: Status) {
        if self.clock.version == Version::Fmi3
            && status == Status::Error
            && self.clock.phase != Phase::Fatal
        {
            self.clock.phase = Phase::Terminated;
        }
    }

    fn numbers(&self, function: &str) -> CallResult<(usize, usize)> {
        self.check_call(Call::GetNumbers, function)?;
        Ok((E::state_count(), 0))
    }

    fn variable_count(&self) -> usize {
        self.table.len()
    }

    fn state_count(&self) -> usize {
        E::state_count()
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        self.check_call(
            Call::SetDebugLogging,
            self.version()
                .pick("fmi2SetDebugLogging", "fmi3SetDebugLogging"),
        )?;
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            let index = LOG_CATEGORIES
                .iter()
                .position(|(known, _)| known == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    error(format!(
                        "{}: unknown log category '{name}'; the categories are {}",
                        self.version()
                            .pick("fmi2SetDebugLogging", "fmi3SetDebugLogging"),
                        known.join(", ")
                    ))
                })?;
            indices.push(index);
        }
        if indices.is_empty() {
            self.logging = [on; CATEGORIES];
        } else {
            for index in indices {
                self.logging[index] = on;
            }
        }
        Ok(())
    }

    /// The tolerance is not used by Co-Simulation (every step is exact to
    /// rounding) nor by Model Exchange (the importer's solver integrates).
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        let function = self
            .version()
            .pick("fmi2SetupExperiment", "fmi3EnterInitializationMode");
        self.check_call(Call::SetupExperiment, function)?;
        if !start.is_finite() {
            return Err(error(format!(
                "{function}: startTime = {start} must be finite"
            )));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(error(format!(
                    "{function}: stopTime = {stop} must be finite and not before startTime = {start}"
                )));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(error(format!(
                    "{function}: tolerance = {tol} must be positive and finite"
                )));
            }
        }
        self.clock.stop_time = stop;
        self.clock.restart(start);
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> CallResult {
        self.transition(
            Call::EnterInitializationMode,
            ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
            Phase::InitializationMode,
        )
    }

    fn exit_initialization_mode(&mut self) -> CallResult {
        let function = self
            .version()
            .pick("fmi2ExitInitializationMode", "fmi3ExitInitializationMode");
        self.check_call(Call::ExitInitializationMode, function)?;
        let start = self.clock.start_time;
        self.clock.restart(start);
        let kind = self.clock.kind;
        self.engine
            .initialize(&self.clock, kind)
            .map_err(Self::engine_error(function))?;
        self.clock.phase = Phase::running(kind);
        Ok(())
    }

    fn terminate(&mut self) -> CallResult {
        self.transition(
            Call::Terminate,
            ("fmi2Terminate", "fmi3Terminate"),
            Phase::Terminated,
        )
    }

    fn reset(&mut self) -> CallResult {
        self.check_call(Call::Reset, self.version().pick("fmi2Reset", "fmi3Reset"))?;
        self.clock = Clock::fresh(self.clock.kind, self.clock.version);
        self.engine = E::fresh();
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
        self.check_call(Call::GetValues, function)?;
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            let v = self.typed_variable(*vr, function, kind)?;
            match self.engine.read(&self.clock, v.role) {
                Ok(read) => *value = read,
                Err(e) => return Err(unreadable(function, v.name, e)),
            }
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
        self.check_call(kind.set_call(), function)?;
        if kind == CallKind::Real {
            if let Some(done) = self.set_raw_inputs(function, vrs, values) {
                return done;
            }
        }
        self.checked_then(
            vrs.len(),
            values,
            |inst, k, value| inst.settable_value(function, kind, vrs[k], value),
            |inst, checked| inst.apply(function, checked),
        )
    }

    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> CallResult {
        let function = "fmi2SetRealInputDerivatives";
        self.check_call(Call::SetInputDerivatives, function)?;
        if !E::interface().capabilities.can_interpolate_inputs {
            return Err(self.unsupported(function, "canInterpolateInputs is false"));
        }
        if let Some(done) = self.set_raw_input_rates(function, vrs, orders, values) {
            return done;
        }
        let n = vrs.len().min(orders.len()).min(values.len());
        self.checked_then(
            n,
            |k| values[k],
            |inst, k, value| {
                let order = orders[k];
                let v = inst.variable(vrs[k], function)?;
                if v.causality != Causality::Input {
                    return Err(error(format!("{function}: {} is not an input", v.name)));
                }
                if order != 1 {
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
                Ok(v.role)
            },
            |inst, checked| {
                inst.engine
                    .set_input_derivatives(checked)
                    .map_err(Self::engine_error(function))
            },
        )
    }

    fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        let function = self
            .version()
            .pick("fmi2GetRealOutputDerivatives", "fmi3GetOutputDerivatives");
        let max = E::max_output_derivative_order();
        if max == 0 {
            return Err(self.unsupported(function, "maxOutputDerivativeOrder is 0"));
        }
        self.check_call(Call::GetOutputDerivatives, function)?;
        let mut requests = Vec::with_capacity(vrs.len());
        for (vr, order) in vrs.iter().zip(orders) {
            let v = self.typed_variable(*vr, function, CallKind::Real)?;
            if v.causality != Causality::Output || v.variability != Variability::Continuous {
                return Err(error(format!(
                    "{function}: {} is not a continuous output",
                    v.name
                )));
            }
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
                .engine
                .output_derivative(&self.clock, v.role, order)
                .map_err(|e| error(format!("{function}: {}: {e}", v.name)))?;
        }
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        let function = self.version().pick(
            "fmi2GetDirectionalDerivative",
            "fmi3GetDirectionalDerivative",
        );
        self.check_call(Call::GetDirectionalDerivative, function)?;
        let unknown_roles = self.real_roles(unknowns, function)?;
        let known_roles = knowns
            .iter()
            .zip(seed)
            .map(|(vr, s)| {
                if !s.is_finite() {
                    return Err(error(format!("{function}: seed {s} must be finite")));
                }
                Ok((self.real_role(*vr, function)?, *s))
            })
            .collect::<CallResult<Vec<_>>>()?;
        let kind = self.clock.kind;
        self.engine
            .directional_derivative(&self.clock, kind, &unknown_roles, &known_roles, out)
            .map_err(Self::engine_error(function))
    }

    fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        let function = "fmi3GetAdjointDerivative";
        self.check_call(Call::GetDirectionalDerivative, function)?;
        if let Some(s) = seed.iter().find(|s| !s.is_finite()) {
            return Err(error(format!("{function}: seed {s} must be finite")));
        }
        let unknown_roles = self.real_roles(unknowns, function)?;
        let known_roles = self.real_roles(knowns, function)?;
        // One column of the Jacobian per known: exact, as the directional
        // derivative is, and the product with the seed is a dot product.
        let kind = self.clock.kind;
        let mut column = vec![0.0; unknowns.len()];
        for (known, slot) in known_roles.iter().zip(out.iter_mut()) {
            self.engine
                .directional_derivative(
                    &self.clock,
                    kind,
                    &unknown_roles,
                    &[(*known, 1.0)],
                    &mut column,
                )
                .map_err(Self::engine_error(function))?;
            *slot = column.iter().zip(seed).map(|(d, s)| d * s).sum();
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let function = self.version().pick("fmi2DoStep", "fmi3DoStep");
        self.check_call(Call::DoStep, function)?;
        self.clock.check_step(function, t, h).map_err(error)?;
        self.engine
            .step(&self.clock, h)
            .map_err(Self::engine_error(function))?;
        self.clock.advance(h);
        Ok(())
    }

    fn last_successful_time(&self) -> CallResult<f64> {
        self.check_call(Call::GetStatus, "fmi2GetRealStatus")?;
        Ok(self.clock.last_successful_time)
    }

    fn terminated(&self) -> CallResult<bool> {
        self.check_call(Call::GetStatus, "fmi2GetBooleanStatus")?;
        Ok(self.clock.terminated)
    }

    fn set_time(&mut self, t: f64) -> CallResult {
        let function = self.version().pick("fmi2SetTime", "fmi3SetTime");
        self.check_call(Call::SetTime, function)?;
        if t != self.clock.time {
            self.clock.set_time(function, t).map_err(error)?;
            self.engine.time_changed();
        }
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        let function = self
            .version()
            .pick("fmi2SetContinuousStates", "fmi3SetContinuousStates");
        self.check_call(Call::SetContinuousStates, function)?;
        Self::check_state_count(function, "nx", x.len())?;
        self.engine
            .set_states(x)
            .map_err(Self::engine_error(function))
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        self.state_vector(
            Call::GetContinuousStates,
            self.version()
                .pick("fmi2GetContinuousStates", "fmi3GetContinuousStates"),
            x,
            E::states,
        )
    }

    #[inline]
    fn get_derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        self.state_vector(
            Call::GetDerivatives,
            self.version()
                .pick("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
            dx,
            E::derivatives,
        )
    }

    fn get_nominals(&mut self, x: &mut [f64]) -> CallResult {
        self.state_vector(
            Call::GetNominals,
            self.version().pick(
                "fmi2GetNominalsOfContinuousStates",
                "fmi3GetNominalsOfContinuousStates",
            ),
            x,
            E::nominals,
        )
    }

    fn get_event_indicators(&mut self, ni: usize) -> CallResult {
        let function = self
            .version()
            .pick("fmi2GetEventIndicators", "fmi3GetEventIndicators");
        self.check_call(Call::GetEventIndicators, function)?;
        if ni != 0 {
            return Err(error(format!(
                "{function}: ni = {ni}, but this FMU has no event indicators \
                 (numberOfEventIndicators = 0)"
            )));
        }
        Ok(())
    }

    fn enter_event_mode(&mut self) -> CallResult {
        self.check_event_mode("fmi3EnterEventMode")?;
        self.transition(
            Call::EnterEventMode,
            ("fmi2EnterEventMode", "fmi3EnterEventMode"),
            Phase::EventMode,
        )
    }

    fn new_discrete_states(&mut self) -> CallResult<EventInfo> {
        self.check_event_mode("fmi3UpdateDiscreteStates")?;
        self.check_call(
            Call::NewDiscreteStates,
            self.version()
                .pick("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
        )?;
        let info = self.engine.new_discrete_states(&self.clock);
        if self.logging[Category::Events as usize] {
            let next = info
                .next_time_event
                .map_or("none".to_string(), |t| format!("{t} s"));
            self.log(
                Status::Ok,
                Category::Events,
                &format!(
                    "{} at {} s: next time event {next}",
                    self.version()
                        .pick("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
                    self.clock.time
                ),
            );
        }
        Ok(info)
    }

    fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.transition(
            Call::EnterContinuousTimeMode,
            ("fmi2EnterContinuousTimeMode", "fmi3EnterContinuousTimeMode"),
            Phase::ContinuousTimeMode,
        )
    }

    fn completed_integrator_step(&mut self) -> CallResult<StepCompletion> {
        self.check_call(
            Call::CompletedIntegratorStep,
            self.version()
                .pick("fmi2CompletedIntegratorStep", "fmi3CompletedIntegratorStep"),
        )?;
        Ok(StepCompletion {
            enter_event_mode: false,
            terminate: false,
        })
    }

    fn save(&mut self) -> CallResult<Vec<u8>> {
        let function = self.version().pick("fmi2GetFMUstate", "fmi3GetFMUState");
        self.check_call(Call::SaveState, function)?;
        snapshot::encode::<E>(self.guid, &self.clock, &self.engine.save())
            .map_err(|e| error(format!("{function}: {e}")))
    }

    fn restore(&mut self, bytes: &[u8]) -> CallResult {
        let function = self.version().pick("fmi2SetFMUstate", "fmi3SetFMUState");
        self.check_call(Call::RestoreState, function)?;
        let (clock, engine) = validated_state::<E>(self.guid, self.clock.kind, bytes)
            .map_err(|e| error(format!("{function}: {e}")))?;
        self.clock = clock;
        self.engine = engine;
        Ok(())
    }

    fn check_state_bytes(&self, bytes: &[u8]) -> CallResult {
        let function = self
            .version()
            .pick("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState");
        self.check_call(Call::SaveState, function)?;
        validated_state::<E>(self.guid, self.clock.kind, bytes)
            .map(|_| ())
            .map_err(|e| error(format!("{function}: {e}")))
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
fn phase_refusal(phase: Phase, version: Version, function: &str) -> Refusal {
    if phase == Phase::Fatal {
        Refusal {
            status: Status::Fatal,
            message: format!(
                "{function}: the instance is in state Fatal; only {}FreeInstance is allowed",
                version.prefix()
            ),
        }
    } else {
        error(format!(
            "{function}: illegal call sequence: not allowed in state {}",
            phase.name(version)
        ))
    }
}

/// The refusal of a read the engine could not serve.
#[cold]
#[inline(never)]
fn unreadable(function: &str, name: &str, why: String) -> Refusal {
    error(format!("{function}: {name}: {why}"))
}

/// The refusal of a call of the other interface.
#[cold]
#[inline(never)]
fn interface_refusal(function: &str, of: Kind, instance: Kind) -> Refusal {
    error(format!(
        "{function}: a {} function, and this instance was instantiated for {}",
        of.name(),
        instance.name()
    ))
}

/// Decodes FMU-state bytes of the model `guid` for an instance of `kind`
/// and rebuilds the engine from them.
fn validated_state<E: Engine>(guid: &str, kind: Kind, bytes: &[u8]) -> Result<(Clock, E), String> {
    let (clock, saved) = snapshot::decode::<E>(guid, bytes)?;
    if clock.kind != kind {
        return Err(format!(
            "the FMU state is of a {} instance, not of this {} instance",
            clock.kind.name(),
            kind.name()
        ));
    }
    let engine = E::restore(saved, &clock)?;
    Ok((clock, engine))
}

/// The name of a variable of `E`'s table by role (for the engines' messages).
pub fn variable_name<E: Engine>(role: Role<E::Value>) -> String {
    name_of(E::interface(), role)
}
