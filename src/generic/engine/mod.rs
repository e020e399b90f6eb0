//! The engines: what serves a block's dynamics to the FMI layer, written
//! once per kind of block instead of once per model.
//!
//! * [`linear::LinearEngine`] serves every [`LinearBlock`]: the exact
//!   Co-Simulation step with input ramps and the split at `rms.startTime`,
//!   Model Exchange's state vector, derivatives, nominals and time event,
//!   the output groups (each computed alone when first read, kept until a
//!   value changes), exact directional derivatives, FMU states.
//! * [`explicit::ExplicitEngine`] serves every [`ExplicitBlock`] (closed
//!   forms of time with switching times as time events).
//!
//! [`Engine`] is what the generic [`crate::generic::instance::Instance`] asks
//! of either; [`values`] holds the parameters, settings and inputs both keep.
//!
//! [`LinearBlock`]: compressor_physics::blocks::LinearBlock
//! [`ExplicitBlock`]: compressor_physics::blocks::ExplicitBlock

pub mod explicit;
pub mod linear;
pub mod squares;
pub mod values;

use std::fmt::Debug;

use compressor_physics::blocks::{Interface, Role};

use crate::generic::clock::Clock;
use crate::generic::machine::Kind;

/// What Model Exchange's `fmi2NewDiscreteStates` reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventInfo {
    /// The next time event, if any.
    pub next_time_event: Option<f64>,
}

/// A block's dynamics as the FMI layer drives them. Errors are plain
/// messages; the layer prefixes the FMI function's name.
pub trait Engine: Sized + 'static {
    /// The block's own values.
    type Value: Copy + PartialEq + Debug + 'static;
    /// The engine's part of an FMU state: self-contained and pointer-free.
    type Saved: serde::Serialize + serde::de::DeserializeOwned;

    /// Model identifier (library and archive name).
    const IDENTIFIER: &'static str;

    /// The block's interface (the variable table: a value reference is an index).
    fn interface() -> &'static Interface<Role<Self::Value>>;

    /// The block as freshly instantiated: start values.
    fn fresh() -> Self;

    /// The value of `role` now (integers and booleans as whole numbers).
    /// Before initialisation, the values the run would start from.
    fn read(&mut self, clock: &Clock, role: Role<Self::Value>) -> Result<f64, String>;

    /// Checks that `changes`, applied together between steps or at an
    /// event, leave a valid model. Nothing is applied.
    fn check_combination(&self, changes: &[(Role<Self::Value>, f64)]) -> Result<(), String>;

    /// Applies, in order, the values of one set call that
    /// [`values::validate`] and, after initialisation,
    /// [`Engine::check_combination`] accepted.
    fn write(&mut self, changes: &[(Role<Self::Value>, f64)]) -> Result<(), String>;

    /// Co-Simulation: the first time derivatives of inputs over the next
    /// step, checked finite, from one `fmi2SetRealInputDerivatives` call.
    fn set_input_derivatives(&mut self, changes: &[(Role<Self::Value>, f64)])
        -> Result<(), String>;

    /// Writes raw input values `(k, value)` of [`Role::Input`]`(k)`, each
    /// checked in range (the importer's call between steps): what
    /// [`Engine::write`] does with them, without the other roles' cases.
    fn write_raw_inputs(&mut self, inputs: &[(u8, f64)]) -> Result<(), String> {
        let changes: Vec<_> = inputs.iter().map(|(k, v)| (Role::Input(*k), *v)).collect();
        self.write(&changes)
    }

    /// Sets raw inputs' first derivatives `(k, rate)`, each checked finite:
    /// what [`Engine::set_input_derivatives`] does with them.
    fn set_raw_input_rates(&mut self, rates: &[(u8, f64)]) -> Result<(), String> {
        let changes: Vec<_> = rates.iter().map(|(k, v)| (Role::Input(*k), *v)).collect();
        self.set_input_derivatives(&changes)
    }

    /// The highest order of `fmi2GetRealOutputDerivatives` served (0: none).
    fn max_output_derivative_order() -> u32 {
        Self::interface().capabilities.max_output_derivative_order
    }

    /// Co-Simulation: the derivative of `order` of the continuous output `role` now.
    fn output_derivative(
        &mut self,
        clock: &Clock,
        role: Role<Self::Value>,
        order: u32,
    ) -> Result<f64, String>;

    /// `fmi2ExitInitializationMode`: checks the values together and places
    /// the block on its start state at `clock.start_time`.
    fn initialize(&mut self, clock: &Clock, kind: Kind) -> Result<(), String>;

    /// Co-Simulation: advances from `clock.time` by `h`; on error nothing has changed.
    fn step(&mut self, clock: &Clock, h: f64) -> Result<(), String>;

    /// Model Exchange: the number of continuous states.
    fn state_count() -> usize;

    /// Model Exchange: the continuous states.
    fn states(&mut self, clock: &Clock, out: &mut [f64]) -> Result<(), String>;

    /// Model Exchange: sets the continuous states (each checked finite and
    /// bounded); on error nothing has changed.
    fn set_states(&mut self, values: &[f64]) -> Result<(), String>;

    /// Model Exchange: the states' derivatives now.
    fn derivatives(&mut self, clock: &Clock, out: &mut [f64]) -> Result<(), String>;

    /// Model Exchange: the nominal magnitude of every state (all positive).
    fn nominals(&mut self, clock: &Clock, out: &mut [f64]) -> Result<(), String>;

    /// Model Exchange: the time moved (to `clock.time`); drops what depends on it.
    fn time_changed(&mut self);

    /// Model Exchange: `fmi2NewDiscreteStates` at `clock.time`: the discrete
    /// modes move to the new instant; the next time event after it.
    fn new_discrete_states(&mut self, clock: &Clock) -> EventInfo;

    /// The derivatives of `unknowns` along the seed `seed` of `knowns`
    /// (`fmi2GetDirectionalDerivative`), exact.
    fn directional_derivative(
        &mut self,
        clock: &Clock,
        kind: Kind,
        unknowns: &[Role<Self::Value>],
        knowns: &[(Role<Self::Value>, f64)],
        out: &mut [f64],
    ) -> Result<(), String>;

    /// The engine's part of an FMU state (work it has left pending is done
    /// first, so that the instance continues as a restored one does).
    fn save(&mut self) -> Self::Saved;

    /// The engine from saved values, each checked (finite, in range,
    /// consistent with `clock`); refused values give an error.
    fn restore(saved: Self::Saved, clock: &Clock) -> Result<Self, String>;
}

/// The name of the variable with `role` in the block's table (for messages).
pub fn name_of<V: Copy + PartialEq + Debug + 'static>(
    interface: &Interface<Role<V>>,
    role: Role<V>,
) -> String {
    interface
        .variables
        .iter()
        .find(|v| v.role == role)
        .map_or_else(|| format!("{role:?}"), |v| v.name.to_string())
}

/// Largest magnitude a state component may reach in a step that is
/// accepted.
///
/// Every output is a linear map of the state (and of the inputs, each bounded
/// by the declared input range, and of the crank force, bounded by the
/// parameters' ranges) with matrices whose entries the parameter ranges bound
/// far below 1e100 (stiffness at most 1e9 N/m per spring over masses and
/// inertias of at least 1e-9). So a state within 1e100 gives finite outputs:
/// a step checks the state, and the outputs need no check of their own when
/// they are read.
pub const STATE_LIMIT: f64 = 1e100;

/// Whether every value is finite and within [`STATE_LIMIT`] (NaN is not).
pub fn bounded<'a>(values: impl IntoIterator<Item = &'a f64>) -> bool {
    values.into_iter().all(|x| x.abs() <= STATE_LIMIT)
}
